"""The shapes of the campaign endpoints (server.campaigns_api); the scenario and the dispersions
are impulso's own models (impulso.scenario.Scenario, impulso.campaign.Dispersions)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from impulso.campaign.dispersions import Dispersions
from impulso.scenario import Scenario

CampaignStatus = Literal["queued", "running", "done", "failed", "cancelled"]


class CampaignCreate(BaseModel):
    """The body of POST /api/campaigns: `impulso mc SCENARIO --dispersions FILE --samples N --seed S`."""

    model_config = ConfigDict(extra="forbid")

    scenario: Scenario = Field(description="the base scenario, as POST /api/runs takes it")  # type: ignore[valid-type]
    dispersions: Dispersions = Field(
        description="what to vary (docs/campaigns.md, schema/dispersions.schema.json)"
    )
    samples: int | None = Field(
        None,
        ge=1,
        description="samples (per grid point with a grid); overrides dispersions.samples",
    )
    seed: int | None = Field(
        None, ge=0, lt=2**63, description="root seed; overrides dispersions.seed (default 0)"
    )


class CampaignCreated(BaseModel):
    id: str
    total: int = Field(description="samples in all (grid points × samples)")
    warnings: list[str] = Field(
        default_factory=list, description="e.g. the fraction of draws that are invalid scenarios"
    )


class CampaignInfo(BaseModel):
    id: str
    name: str = Field(description="the base scenario's name")
    status: CampaignStatus
    done: int = Field(description="samples finished (saved)")
    total: int = Field(description="samples in all")
    samples_per_s: float | None = Field(
        None, description="samples finished per second of the campaign so far"
    )
    error: str | None = None
    created_at: float = Field(description="seconds since the Unix epoch")
    started_at: float | None = None
    finished_at: float | None = None
    cluster: str = Field(
        description="`local` (a LocalCluster made for it) or the scheduler's address"
    )
    samples: int | None = Field(None, description="as requested")
    seed: int | None = Field(None, description="as requested")
    elapsed_s: float = Field(
        0.0,
        description="what the user waited: from submission to the end (to now while it "
        "runs), summed over its runs (a resume adds its own run, not the pause)",
    )
    runs: int = Field(0, description="times the campaign was started: 1, plus one per resume")
    stage: Literal["starting", "sampling", "writing"] | None = Field(
        None,
        description="while running: starting the cluster, running the samples, or writing the summary and "
        "the report once every sample is saved",
    )


class CampaignDetail(CampaignInfo):
    scenario: dict[str, Any] = Field(description="the base scenario")
    dispersions: dict[str, Any] = Field(description="the dispersions")


class CampaignEvent(BaseModel):
    """The data of each server-sent event of /api/campaigns/{id}/events (event name: `progress`)."""

    id: str
    status: CampaignStatus
    done: int
    total: int
    samples_per_s: float | None = None
    error: str | None = None


class CampaignSamples(BaseModel):
    """format=json: one array per column of samples.parquet (null where a value is missing or not finite)."""

    columns: list[str]
    rows: int
    total_rows: int
    data: dict[str, list[float | int | str | None]]

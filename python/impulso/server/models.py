"""The shapes the HTTP API answers with (the scenario itself is impulso.Scenario)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

RunStatus = Literal["queued", "running", "done", "failed", "cancelled"]


class Health(BaseModel):
    status: Literal["ok"] = "ok"
    version: str
    core: bool = Field(description="whether the compiled core is importable")
    workers: int
    active_runs: int
    max_active_runs: int


class PresetInfo(BaseModel):
    name: str
    title: str | None = None


_CODE = 'a stable name of the rule, for a client that words it itself (docs/web.md, "Message codes"); empty when it has none'
_PARAMS = "the rule's numbers and names, by the names docs/web.md gives for its code"


class ScenarioWarning(BaseModel):
    field: str = Field(description="the path in the scenario the warning concerns")
    msg: str = Field(description="what the run will not model faithfully, and why")
    code: str = Field("", description=_CODE)
    params: dict[str, Any] = Field(default_factory=dict, description=_PARAMS)


class RunCreated(BaseModel):
    id: str
    warnings: list[ScenarioWarning] = Field(
        default_factory=list, description="valid, but worth a word (docs/scenario.md)"
    )


class CompareCreated(BaseModel):
    group_id: str
    nonlinear: str = Field(description="id of the run with model.attitude = nonlinear")
    thesis_linear: str = Field(description="id of the run with model.attitude = thesis_linear")


class RunInfo(BaseModel):
    id: str
    name: str
    status: RunStatus
    progress: float = Field(ge=0, le=1)
    error: str | None = None
    model: str | None = Field(None, description="the attitude model of the run's scenario")
    group_id: str | None = Field(None, description="runs started together by /api/compare share it")
    created_at: float = Field(description="seconds since the Unix epoch")
    started_at: float | None = None
    finished_at: float | None = None
    duration_s: float | None = Field(None, description="the scenario's simulated duration")


class RunDetail(RunInfo):
    scenario: dict[str, Any] = Field(
        description="the scenario as validated (the body POST /api/runs took)"
    )


class RunPatch(BaseModel):
    """What a PATCH may change: the name (an unknown key, `status` say, is a 422 naming it)."""

    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1, max_length=200)


class ProgressEvent(BaseModel):
    """The data of each server-sent event of /api/runs/{id}/events (event name: `progress`)."""

    id: str
    status: RunStatus
    progress: float
    error: str | None = None


class Timeseries(BaseModel):
    """format=json: one array per column (null where a value is not finite)."""

    columns: list[str]
    rows: int = Field(description="rows returned (after max_points thinning)")
    total_rows: int
    data: dict[str, list[float | int | None]]


class ValidationOk(BaseModel):
    ok: Literal[True] = True
    output_points: int
    warnings: list[ScenarioWarning] = Field(
        default_factory=list, description="valid, but worth a word (docs/scenario.md)"
    )


class ValidationIssue(BaseModel):
    loc: list[str | int]
    field: str = Field(
        description="the path in the scenario, e.g. firings[0].end_s, or the parameter or header "
        "(run_id, host); empty when msg is about the request as a whole"
    )
    msg: str = Field(description="the message in English")
    type: str = Field(
        description="the kind of error: value_error, not_found, busy, limit, disk_full, internal, ..."
    )
    code: str = Field("", description=_CODE)
    params: dict[str, Any] = Field(default_factory=dict, description=_PARAMS)


class ValidationFailure(BaseModel):
    """The body of every error answer, 4xx or 5xx."""

    detail: list[ValidationIssue]


class ValidationReport(BaseModel):
    """POST /api/scenarios/validate?report=1: valid or not, a 200."""

    ok: bool
    output_points: int | None = Field(
        description="the output table's rows; null when the scenario is invalid"
    )
    warnings: list[ScenarioWarning] = Field(
        default_factory=list, description="valid, but worth a word (docs/scenario.md)"
    )
    issues: list[ValidationIssue] = Field(
        default_factory=list, description="what a 422 would list; empty when ok"
    )

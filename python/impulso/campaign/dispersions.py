"""The dispersions file (docs/campaigns.md): what a campaign varies and what it collects.

```yaml
samples: 1000                 # optional; --samples overrides (per grid point with a grid)
seed: 7                       # optional; --seed overrides
vary:                         # typed field paths into the scenario, each with a distribution
  spacecraft.mass_kg: {uniform: {low: 4.8, high: 5.2}}
  thrusters.thrust_N: {normal: {sigma_pct: 5}}        # each thruster's real thrust
  thrusters.misalignment_deg: {cone: {half_angle_deg: 0.5}}
  firings[*].start_s: {jitter: {sigma_s: 0.002}}
  attitude.rate_rad_s: {normal: {sigma: 0.001}}
grid:                         # a full factorial sweep of the named paths
  firings[0].end_s: [5.05, 5.1, 5.2]
collect: {times_s: [5.0], columns: [wx_rad_s]}
target: {reference: lvlh, yaw_deg: 0, pitch_deg: 0, roll_deg: 0}
```
This module is the one definition of the file (its JSON Schema, schema/dispersions.schema.json,
is generated from it); `sampling.py` checks it against the scenario.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from impulso.campaign.distributions import Distribution
from impulso.errors import FieldIssue, ScenarioError
from impulso.scenario.io import load_yaml, read_text
from impulso.scenario.issues import Rule, issues_from_pydantic

MAX_SAMPLES = 10_000_000
MAX_GRID_VALUES = 10_000
MAX_COLLECT_TIMES = 1000


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)


class Collect(_Strict):
    """Time-series columns read at chosen times, each a figure named `COLUMN@Ts` (`wx_rad_s@5s`)."""

    times_s: Annotated[
        list[Annotated[float, Field(ge=0.0, allow_inf_nan=False)]],
        Field(min_length=1, max_length=MAX_COLLECT_TIMES),
    ] = Field(description="Times, s, within the run.")
    columns: Annotated[list[str], Field(min_length=1, max_length=64)] = Field(
        description='Time-series columns (docs/scenario.md, "Results"), e.g. altitude_m, wx_rad_s.'
    )

    @field_validator("times_s")
    @classmethod
    def _ascending(cls, v: list[float]) -> list[float]:
        for k in range(1, len(v)):
            if not v[k] > v[k - 1]:
                raise Rule("must be ascending, each time once", k, code="ascending")
        return v


class Target(_Strict):
    """The attitude the `attitude_error_deg` figure is measured from."""

    reference: Literal["lvlh", "eci"] = "lvlh"
    yaw_deg: Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False)] = 0.0
    pitch_deg: Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False)] = 0.0
    roll_deg: Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False)] = 0.0


class Dispersions(_Strict):
    """What a campaign varies (`vary:` draws, `grid:` sweeps) and what it collects."""

    samples: Annotated[int, Field(ge=1, le=MAX_SAMPLES)] | None = Field(
        None,
        description="Samples (per grid point when there is a grid); the command line's --samples overrides.",
    )
    seed: Annotated[int, Field(ge=0, lt=2**63)] | None = Field(
        None,
        description="Root seed (default 0); sample k draws from the seed sequence (seed, k). --seed overrides.",
    )
    vary: dict[str, Distribution] = Field(
        default_factory=dict,
        description="Field path -> distribution. Paths as in the scenario: spacecraft.mass_kg, thrusters.custom[3].thrust_N, "
        "firings[*].start_s, attitude.rate_rad_s[1]; thrusters.thrust_N and thrusters.misalignment_deg draw each "
        "thruster's real thrust and tilt (docs/campaigns.md).",
    )
    grid: dict[str, Annotated[list[Any], Field(min_length=1, max_length=MAX_GRID_VALUES)]] = Field(
        default_factory=dict,
        description="Field path -> the values to sweep; the campaign runs every combination.",
    )
    collect: Collect | None = Field(
        None, description="Time-series columns to read at chosen times."
    )
    target: Target | None = Field(
        None,
        description="Target of attitude_error_deg (default: the undispersed run's final attitude relative to LVLH).",
    )


def dispersions_from_data(data: Any) -> Dispersions:
    if isinstance(data, Dispersions):
        return data
    if data is None:
        raise ScenarioError(FieldIssue("", "the dispersions file is empty", "empty_file", {}))
    if not isinstance(data, dict):
        raise ScenarioError(
            FieldIssue(
                "",
                "a dispersions file must be a mapping (vary:, grid:, samples:, ...)",
                "not_a_mapping",
                {},
            )
        )
    # The entries of vary: and grid: are checked one by one: their keys are paths with dots and
    # brackets, which the issue's location must keep whole (`vary.firings[*].start_s`).
    issues: list[FieldIssue] = []
    for section, check in (("vary", _check_distribution), ("grid", _check_values)):
        entries = data.get(section)
        if isinstance(entries, dict):
            for key, value in entries.items():
                if not isinstance(key, str):
                    issues.append(
                        FieldIssue(
                            f"{section}.{key}",
                            "a path must be text such as spacecraft.mass_kg",
                            "path_not_text",
                            {},
                        )
                    )
                    continue
                issues += [
                    FieldIssue(
                        f"{section}.{key}" + (f".{i.field}" if i.field else ""),
                        i.reason,
                        i.code,
                        i.params,
                    )
                    for i in check(value)
                ]
    try:
        model = Dispersions.model_validate(data)
    except ValidationError as e:
        kept = ValidationError.from_exception_data(
            e.title,
            [
                x
                for x in e.errors()
                if not (x["loc"][:1] in (("vary",), ("grid",)) and len(x["loc"]) > 1)
            ],
        )
        issues += issues_from_pydantic(kept) if kept.error_count() else []
        raise ScenarioError(_ours(issues)) from None
    if issues:
        raise ScenarioError(_ours(issues))
    return model


def _ours(issues: list[FieldIssue]) -> list[FieldIssue]:
    # The shared wording points at the scenario's schema; these are the dispersions file's fields.
    return [
        FieldIssue(
            i.field,
            i.reason.replace("scenario.schema.json", "dispersions.schema.json"),
            i.code,
            i.params,
        )
        for i in issues
    ]


def _check_distribution(value: Any) -> list[FieldIssue]:
    try:
        Distribution.model_validate(value)
    except ValidationError as e:
        return issues_from_pydantic(e)
    return []


def _check_values(value: Any) -> list[FieldIssue]:
    if not isinstance(value, list):
        return [FieldIssue("", "must be a list of the values to sweep", "not_a_list", {})]
    if not 1 <= len(value) <= MAX_GRID_VALUES:
        return [
            FieldIssue(
                "",
                f"must have 1 to {MAX_GRID_VALUES:,} values",
                "grid_values",
                {"max": MAX_GRID_VALUES},
            )
        ]
    return []


def load_dispersions(source: Any) -> Dispersions:
    """From a Dispersions, a dict, or a YAML/JSON file path."""
    if isinstance(source, (Dispersions, dict)) or source is None:
        return dispersions_from_data(source)
    p = Path(source)
    text = read_text(p, "dispersions", "--dispersions")
    return dispersions_from_data(load_yaml(text, source=str(p)))

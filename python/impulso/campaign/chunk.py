"""One chunk of samples, as a worker runs it: realise each sample, propagate the valid ones in
one call of the core's batch (rows at the collect times and the end only), and return a table of
one row per sample with its realised values, figures, status and error.

A chunk is a pure function of the campaign's spec and its sample range, so a chunk lost with its
worker is simply run again elsewhere with the same result.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache

import pyarrow as pa

from impulso.campaign import figures as fig
from impulso.campaign.dispersions import Dispersions, Target
from impulso.campaign.plan import Plan, build_plan
from impulso.errors import ScenarioError
from impulso.scenario import Scenario

OK, INVALID, FAILED = "ok", "invalid", "failed"


@dataclass(frozen=True)
class CampaignSpec:
    """Everything a worker needs, as plain JSON text (cheap to ship, hashable for the cache)."""

    scenario_json: str
    dispersions_json: str
    samples: int  # per grid point
    seed: int
    target_json: str  # the resolved target (the file's, or the undispersed run's final attitude)

    def plan(self) -> Plan:
        return _plan(self)

    def target(self) -> Target:
        return Target.model_validate_json(self.target_json)


@lru_cache(maxsize=8)
def _plan(spec: CampaignSpec) -> Plan:
    s = Scenario.model_validate_json(spec.scenario_json)
    d = Dispersions.model_validate_json(spec.dispersions_json)
    return build_plan(s, d, samples=spec.samples, seed=spec.seed)


def schema(plan: Plan) -> pa.Schema:
    has_control = plan.scenario.control is not None
    fields = [pa.field("sample", pa.int64())]
    fields += [pa.field(c, pa.float64() if numeric else pa.string()) for c, numeric in plan.columns().items()]
    fields += [pa.field(f, pa.float64()) for f in fig.names(has_control, plan.collect)]
    fields += [pa.field("status", pa.string()), pa.field("error", pa.string())]
    return pa.schema(fields)


def run_chunk(spec: CampaignSpec, start: int, stop: int) -> pa.Table:
    """Samples start..stop-1 of the campaign."""
    from impulso.native import core

    plan = spec.plan()
    target = spec.target()
    has_control = plan.scenario.control is not None
    times = fig.output_times(plan.collect)
    sch = schema(plan)
    rows: list[dict] = []
    problems: list[str] = []
    pending: list[dict] = []
    for k in range(start, stop):
        row: dict = {"sample": k, "status": OK, "error": None}
        try:
            values, s = plan.scenario_of(k)
            row.update(values)
            problem = s.compile()
            if times:
                problem["output_times"] = times
            else:  # one row, at the end: the figures need no series
                problem["output_step"] = problem["duration"]
            problems.append(json.dumps(problem, separators=(",", ":")))
            pending.append(row)
        except ScenarioError as e:
            row.update(plan.realise(k)[0])
            row.update(status=INVALID, error="; ".join(str(i) for i in e.issues))
        rows.append(row)
    outs = core().propagate_many(problems) if problems else []
    for row, out in zip(pending, outs):
        if isinstance(out, BaseException):
            row.update(status=FAILED, error=f"{type(out).__name__}: {out}")
        else:
            try:
                row.update(fig.figures(out[0], out[1], target, plan.collect, has_control))
            except (ValueError, KeyError, ArithmeticError) as e:
                row.update(status=FAILED, error=f"figures: {type(e).__name__}: {e}")
    columns = {f.name: [r.get(f.name, _missing(f.type)) for r in rows] for f in sch}
    return pa.table(columns, schema=sch)


def _missing(kind: pa.DataType):
    return math.nan if kind == pa.float64() else None

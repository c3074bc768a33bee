"""One chunk of samples, as a worker runs it: realise each sample, propagate the valid ones in
one call of the core's batch (rows at the collect times and the end only), and return a table of
one row per sample with its realised values, figures, status and error.

A chunk is a pure function of the campaign's spec and its sample range, so a chunk lost with its
worker is simply run again elsewhere with the same result. A chunk on a thread of the process
that runs the campaign stops with it: `run_campaign` registers a cancel token under its run's
name, raised when the campaign is cancelled, and the chunk hands it to the core (one on another
process stops when its cluster is closed).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pyarrow as pa

from impulso.campaign import figures as fig
from impulso.campaign.dispersions import Dispersions, Target
from impulso.campaign.patches import Patches
from impulso.campaign.sampling import Plan, build_plan
from impulso.errors import CancelledError, ScenarioError
from impulso.native import core
from impulso.scenario import Scenario

OK, INVALID, FAILED = "ok", "invalid", "failed"

# The cancel tokens of the campaigns this process runs, by run name (run_campaign's).
TOKENS: dict[str, object] = {}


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

    def patches(self) -> Patches | None:
        return _patches(self)

    def problem_json(self) -> str:
        """The base's problem as the patches' samples start from."""
        return _problem_json(self)


@lru_cache(maxsize=8)
def _plan(spec: CampaignSpec) -> Plan:
    s = Scenario.model_validate_json(spec.scenario_json)
    d = Dispersions.model_validate_json(spec.dispersions_json)
    return build_plan(s, d, samples=spec.samples, seed=spec.seed)


@lru_cache(maxsize=8)
def _patches(spec: CampaignSpec) -> Patches | None:
    return Patches.of(spec.plan())


@lru_cache(maxsize=8)
def _problem_json(spec: CampaignSpec) -> str:
    return json.dumps(
        _for_campaign(spec.patches().problem.copy(), spec.plan()), separators=(",", ":")
    )


def schema(plan: Plan) -> pa.Schema:
    has_control = plan.scenario.control is not None
    fields = [pa.field("sample", pa.int64())]
    fields += [
        pa.field(c, pa.float64() if numeric else pa.string())
        for c, numeric in plan.columns().items()
    ]
    fields += [pa.field(f, pa.float64()) for f in fig.names(has_control, plan.collect)]
    fields += [pa.field("status", pa.string()), pa.field("error", pa.string())]
    return pa.schema(fields)


def run_chunk(spec: CampaignSpec, start: int, stop: int, run: str | None = None) -> pa.Table:
    """Samples start..stop-1 of the campaign: those `Patches` accepts as patches of the base's
    problem in one call of the core, the others realised, validated and compiled each. A chunk
    whose campaign `run` is cancelled raises CancelledError (its samples are not results)."""
    token = TOKENS.get(run) if run is not None else None
    plan = spec.plan()
    target = spec.target()
    has_control = plan.scenario.control is not None
    sch = schema(plan)
    n = stop - start
    names = list(plan.columns())
    values: dict[str, list] = {c: [_missing(sch.field(c).type)] * n for c in names}
    status, error = [OK] * n, [None] * n
    outs: list = [None] * n
    ks = np.arange(start, stop)
    fast = spec.patches()
    accepted = np.zeros(n, bool)
    if fast is not None:
        drawn, accepted, rows = fast.realise(ks)
        for j, c in enumerate(names):
            values[c] = drawn[:, j].tolist()
        if len(rows):
            done = core().propagate_patched(spec.problem_json(), fast.pointers, rows, None, token)
            for i, out in zip(np.flatnonzero(accepted).tolist(), done):
                outs[i] = out
    problems: list[str] = []
    pending: list[int] = []
    for i in np.flatnonzero(~accepted).tolist():
        try:
            realised, s = plan.scenario_of(start + i)
            problems.append(json.dumps(_for_campaign(s.compile(), plan), separators=(",", ":")))
            pending.append(i)
        except ScenarioError as e:
            realised = plan.realise(start + i)[0]
            status[i], error[i] = INVALID, "; ".join(str(x) for x in e.issues)
        for c, v in realised.items():
            values[c][i] = v
    for i, out in zip(pending, core().propagate_many(problems, None, token) if problems else []):
        outs[i] = out
    if token is not None and token.cancelled:
        raise CancelledError(f"cancelled: samples {start} to {stop - 1} of a campaign stopped")
    figures = {f: [math.nan] * n for f in fig.names(has_control, plan.collect)}
    for i, out in enumerate(outs):
        if out is None:
            continue
        if isinstance(out, BaseException):
            status[i], error[i] = FAILED, f"{type(out).__name__}: {out}"
            continue
        try:
            got = fig.figures(out[0], out[1], target, plan.collect, has_control)
        except (ValueError, KeyError, ArithmeticError) as e:
            status[i], error[i] = FAILED, f"figures: {type(e).__name__}: {e}"
            continue
        for f, x in got.items():
            figures[f][i] = x
    columns = {"sample": ks, **values, **figures, "status": status, "error": error}
    return pa.table(columns, schema=sch)


def _for_campaign(problem: dict, plan: Plan) -> dict:
    """The rows a campaign needs: at the collect times and the end (the figures need no series)."""
    times = fig.output_times(plan.collect)
    if times:
        problem["output_times"] = times
    else:
        problem["output_step"] = problem["duration"]
    return problem


def _missing(kind: pa.DataType):
    return math.nan if kind == pa.float64() else None

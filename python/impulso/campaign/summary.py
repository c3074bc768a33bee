"""summary.json of a campaign: the statistics and percentiles of every figure over the samples
that ran, the same per grid point for a sweep, the failures with their errors, the worst cases,
and what the campaign was (dispersions, seed, target, provenance)."""

from __future__ import annotations

import json
from collections import Counter
from datetime import datetime, timezone

import numpy as np
import pyarrow as pa

from impulso.campaign import figures as fig
from impulso.campaign.sampling import Plan
from impulso.results.result import _version, jsonable

PERCENTILES = (1, 5, 25, 50, 75, 95, 99)
MAX_LISTED_FAILURES = 100
WORST = 5
WORST_BY = "attitude_error_deg"  # the worst cases are the farthest from the target attitude


def stats(x: np.ndarray) -> dict:
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return {"count": 0}
    return {
        "count": len(x),
        "mean": float(np.mean(x)),
        "std": float(np.std(x, ddof=1)) if len(x) > 1 else 0.0,
        "min": float(np.min(x)),
        "max": float(np.max(x)),
        "percentiles": {
            f"p{p}": float(v) for p, v in zip(PERCENTILES, np.percentile(x, PERCENTILES))
        },
    }


def summarise(table: pa.Table, plan: Plan, *, wall_time_s: float, samples_run: int) -> dict:
    names = fig.names(plan.scenario.control is not None, plan.collect)
    status = np.array(table.column("status").to_pylist(), dtype=object)
    ok = status == "ok"
    cols = {n: table.column(n).to_numpy(zero_copy_only=False).astype(float) for n in names}
    errors = table.column("error").to_pylist()
    samples = table.column("sample").to_numpy()
    failures = [
        {"sample": int(samples[k]), "status": str(status[k]), "error": errors[k]}
        for k in np.flatnonzero(~ok)[:MAX_LISTED_FAILURES]
    ]
    rank = WORST_BY
    order = [k for k in np.argsort(-np.nan_to_num(cols[rank], nan=-np.inf)) if ok[k]][:WORST]
    varied = list(plan.columns())
    out = {
        "name": plan.scenario.name,
        "samples": len(table),
        "ok": int(ok.sum()),
        "invalid": int((status == "invalid").sum()),
        "failed": int((status == "failed").sum()),
        "seed": plan.seed,
        "grid_points": plan.points,
        "samples_per_point": plan.per_point,
        "figures": {n: stats(cols[n][ok]) for n in names},
        "varied": {
            c: stats(table.column(c).to_numpy(zero_copy_only=False).astype(float))
            for c, numeric in plan.columns().items()
            if numeric
        },
        "failures": failures,
        # By what broke: the field of an invalid sample's first rule, the error type of a failed run.
        "failure_reasons": dict(
            Counter(e.split(":")[0] for e, s in zip(errors, status) if s != "ok").most_common(20)
        ),
        "worst": {
            "by": rank,
            "cases": [
                {
                    "sample": int(samples[k]),
                    **{c: _value(table, c, k) for c in varied},
                    rank: float(cols[rank][k]),
                }
                for k in order
            ],
        },
        "wall_time_s": wall_time_s,
        "samples_run": samples_run,  # by the last call (less than samples when it resumed)
        "samples_per_s": samples_run / wall_time_s if wall_time_s > 0 else None,
        "dispersions": json.loads(plan.dispersions.model_dump_json(exclude_none=True)),
        "provenance": {
            "impulso_version": _version(),
            "scenario_sha256": plan.scenario.sha256(),
            "created_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        },
    }
    if plan.sweeps:
        out["grid"] = _per_point(table, plan, names, cols, ok)
    return jsonable(out)


def _value(table: pa.Table, column: str, k: int):
    return table.column(column)[int(k)].as_py()


def _per_point(
    table: pa.Table, plan: Plan, names: list[str], cols: dict, ok: np.ndarray
) -> list[dict]:
    point = table.column("sample").to_numpy() // plan.per_point
    swept = [leaf.name for s in plan.sweeps for leaf in s.leaves]
    out = []
    for p in range(plan.points):
        rows = np.flatnonzero((point == p) & ok)
        first = p * plan.per_point
        out.append(
            {
                "point": p,
                "values": {c: _value(table, c, first) for c in swept},
                "ok": len(rows),
                "figures": {
                    n: {
                        "mean": float(np.mean(cols[n][rows])) if len(rows) else None,
                        "std": float(np.std(cols[n][rows], ddof=1)) if len(rows) > 1 else None,
                    }
                    for n in names
                },
            }
        )
    return out

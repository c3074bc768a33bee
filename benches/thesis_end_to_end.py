"""End-to-end wall time of the thesis preset through the Python layer (not a test).

    python benches/thesis_end_to_end.py [REPEATS]

Prints median and minimum over REPEATS runs of: compile (scenario -> problem), propagate (the
core), table (pyarrow), summary (elements, the post-impulse cross-check, provenance), the four
together, and save (Parquet + summary.json + report.png); then what a user calls,
`impulso.simulate` of the preset (from its file, and from a Scenario), against the core's call.
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import impulso
from impulso.native import core
from impulso.results import Result


def timed(fn):
    t0 = time.perf_counter()
    value = fn()
    return value, time.perf_counter() - t0


def main(repeats: int) -> None:
    s = impulso.presets.get("thesis")
    rows: dict[str, list[float]] = {
        k: [] for k in ("compile", "propagate", "table", "summary", "end to end", "save")
    }
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeats):
            problem, t_compile = timed(s.compile)
            (cols, stats), t_prop = timed(
                lambda problem=problem: core().propagate(json.dumps(problem))
            )
            r = Result(s, problem, cols, stats)
            _, t_table = timed(lambda r=r: r.timeseries)
            _, t_summary = timed(lambda r=r: r.summary)
            _, t_save = timed(lambda r=r, k=k: r.save(Path(tmp) / str(k)))
            for key, v in zip(
                rows,
                (
                    t_compile,
                    t_prop,
                    t_table,
                    t_summary,
                    t_compile + t_prop + t_table + t_summary,
                    t_save,
                ),
            ):
                rows[key].append(v)
    print(
        f"thesis preset ({len(r)} rows, {stats['steps']} steps, {stats['method']}), {repeats} repetitions"
    )
    print(f"{'stage':12} {'median ms':>10} {'min ms':>10}")
    for key, v in rows.items():
        print(f"{key:12} {statistics.median(v) * 1e3:10.3f} {min(v) * 1e3:10.3f}")
    # Warm, one after the other (the stages above alternate with drawing a report).
    problem_json = json.dumps(s.compile())
    core_ms = min(timed(lambda: core().propagate(problem_json))[1] for _ in range(repeats)) * 1e3
    path = impulso.presets.path("thesis")
    calls = {
        "impulso.simulate(preset file)": lambda: impulso.simulate(path),
        "impulso.simulate(preset file) + summary": lambda: impulso.simulate(path).summary,
        "impulso.simulate(presets.get)": lambda: impulso.simulate(impulso.presets.get("thesis")),
        "impulso.simulate(Scenario)": lambda: impulso.simulate(s),
    }
    print(
        f"\nthe call a user makes, min of {repeats}, against the core's own call ({core_ms:.3f} ms):"
    )
    for name, fn in calls.items():
        best = min(timed(fn)[1] for _ in range(repeats)) * 1e3
        print(f"{name:42} {best:8.3f} ms  {best / core_ms:5.2f}x the core")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)

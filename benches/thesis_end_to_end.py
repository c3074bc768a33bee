"""End-to-end wall time of the thesis preset through the Python layer (not a test).

    python benches/thesis_end_to_end.py [REPEATS]

Prints median and minimum over REPEATS runs of: compile (scenario -> problem), propagate (the
core), table (pyarrow), summary (elements, §7, provenance), the three together, and save
(Parquet + summary.json + report.png).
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
    rows: dict[str, list[float]] = {k: [] for k in ("compile", "propagate", "table", "summary", "end to end", "save")}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeats):
            problem, t_compile = timed(s.compile)
            (cols, stats), t_prop = timed(lambda: core().propagate(json.dumps(problem)))
            r = Result(s, problem, cols, stats)
            _, t_table = timed(lambda: r.timeseries)
            _, t_summary = timed(lambda: r.summary)
            _, t_save = timed(lambda: r.save(Path(tmp) / str(k)))
            for key, v in zip(rows, (t_compile, t_prop, t_table, t_summary, t_compile + t_prop + t_table + t_summary, t_save)):
                rows[key].append(v)
    print(f"thesis preset ({len(r)} rows, {stats['steps']} steps, {stats['method']}), {repeats} repetitions")
    print(f"{'stage':12} {'median ms':>10} {'min ms':>10}")
    for key, v in rows.items():
        print(f"{key:12} {statistics.median(v) * 1e3:10.3f} {min(v) * 1e3:10.3f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)

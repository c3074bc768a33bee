"""Samples per second of a Monte Carlo campaign through `impulso mc`, end to end (not a test).

    python benches/campaign.py [SAMPLES]

The `thesis` preset dispersed in thrust (each thruster, 5 %), firing time (2 ms jitter) and
initial rates (1 mrad/s per axis), SAMPLES samples (default 10,000), run as a user runs it:
`impulso mc` in a fresh process, once with one worker and once with one per core (threads of
the command's process: these samples are patches of the base's problem, campaign/patches.py).
Prints for each the whole command's wall time (start-up, the check of the draws, the campaign,
the three result files) and the campaign alone (summary.json's samples_per_s: from the
campaign's start to the results written), then what a sample costs in this process (thread CPU
time, best of three, the core on one thread): drawn and screened, in the core's batch, its figures.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

DISPERSIONS = {
    "seed": 1,
    "vary": {
        "thrusters.thrust_N": {"normal": {"sigma_pct": 5}},
        "firings[*].start_s": {"jitter": {"sigma_s": 0.002}},
        "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
    },
}


def run(samples: int, workers: int, tmp: Path) -> tuple[float, float]:
    impulso = Path(sys.executable).with_name("impulso")
    out = tmp / f"mc-{workers}"
    scenario, dispersions = tmp / "thesis.yaml", tmp / "dispersions.yaml"
    t0 = time.perf_counter()
    subprocess.run(
        [
            str(impulso),
            "mc",
            str(scenario),
            "--dispersions",
            str(dispersions),
            "--samples",
            str(samples),
            "--out",
            str(out),
            "--workers",
            str(workers),
        ],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    wall = time.perf_counter() - t0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["ok"] == samples, summary["failure_reasons"]
    return wall, summary["samples_per_s"]


def breakdown(n: int = 2000) -> None:
    """CPU per sample of each stage of a chunk, in this process (the core's batch on one thread)."""
    import numpy as np

    from impulso import presets
    from impulso.campaign import build_plan, figures
    from impulso.campaign.chunk import run_chunk
    from impulso.campaign.dispersions import dispersions_from_data
    from impulso.campaign.runner import make_spec
    from impulso.native import core

    s, d = presets.get("thesis"), dispersions_from_data(DISPERSIONS)
    spec = make_spec(s, d, build_plan(s, d, samples=n))
    fast, ks = spec.patches(), np.arange(n)
    _, _, rows = fast.realise(ks)
    outs = core().propagate_patched(spec.problem_json(), fast.pointers, rows)
    target = spec.target()

    def us(f) -> float:
        best = math.inf
        for _ in range(3):
            t = time.thread_time()
            f()
            best = min(best, time.thread_time() - t)
        return best / n * 1e6

    stages = {
        "whole chunk": lambda: run_chunk(spec, 0, n),
        "drawn and screened": lambda: fast.realise(ks),
        "core batch": lambda: core().propagate_patched(spec.problem_json(), fast.pointers, rows),
        "figures": lambda: [figures.figures(o[0], o[1], target, None, False) for o in outs],
    }
    print(
        f"  a sample's CPU ({n:,} samples, one thread): "
        + ", ".join(f"{k} {us(f):.0f} us" for k, f in stages.items())
    )


def main(samples: int) -> None:
    from impulso import presets

    cores = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        (tmp / "thesis.yaml").write_text(presets.text("thesis"))
        (tmp / "dispersions.yaml").write_text(yaml.safe_dump(DISPERSIONS, sort_keys=False))
        print(
            f"impulso mc, thesis preset, {samples:,} samples dispersed in thrust, firing time and initial rates"
        )
        for workers in sorted({1, cores}):
            wall, campaign = run(samples, workers, tmp)
            print(
                f"  {workers} worker{'s' if workers > 1 else ''}: {samples / wall:8,.0f} samples/s end to end "
                f"({wall:.2f} s), {campaign:8,.0f} samples/s in the campaign"
            )
    os.environ["RAYON_NUM_THREADS"] = "1"  # before the core's first batch in this process
    breakdown()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000)

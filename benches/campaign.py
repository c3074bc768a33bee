"""Samples per second of a Monte Carlo campaign through `impulso mc`, end to end (not a test).

    python benches/campaign.py [SAMPLES]

The `thesis` preset dispersed in thrust (each thruster, 5 %), firing time (2 ms jitter) and
initial rates (1 mrad/s per axis), SAMPLES samples (default 10,000), run as a user runs it:
`impulso mc` in a fresh process, once with one worker process and once with one per core. Prints
for each the whole command's wall time (start-up, the local cluster, the check of the draws,
the campaign, the three result files) and the campaign alone (summary.json's samples_per_s:
from the cluster's start to the results written).
"""

from __future__ import annotations

import json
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
        [str(impulso), "mc", str(scenario), "--dispersions", str(dispersions), "--samples", str(samples),
         "--out", str(out), "--workers", str(workers)],
        check=True, stdout=subprocess.DEVNULL,
    )  # fmt: skip
    wall = time.perf_counter() - t0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["ok"] == samples, summary["failure_reasons"]
    return wall, summary["samples_per_s"]


def main(samples: int) -> None:
    from impulso import presets

    cores = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        (tmp / "thesis.yaml").write_text(presets.text("thesis"))
        (tmp / "dispersions.yaml").write_text(yaml.safe_dump(DISPERSIONS, sort_keys=False))
        print(f"impulso mc, thesis preset, {samples:,} samples dispersed in thrust, firing time and initial rates")
        for workers in sorted({1, cores}):
            wall, campaign = run(samples, workers, tmp)
            print(f"  {workers} worker{'s' if workers > 1 else ''}: {samples / wall:8,.0f} samples/s end to end "
                  f"({wall:.2f} s), {campaign:8,.0f} samples/s in the campaign")  # fmt: skip


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000)

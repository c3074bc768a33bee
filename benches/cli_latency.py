"""What a user waits for at the command line, beside `python -c pass` (not a test).

    python benches/cli_latency.py [--rounds 3] [--mc-samples 10000] [--control-samples 100]

Each row is a fresh process, as a user runs it, best of ROUNDS wall times: `impulso --version`,
`impulso presets`, `impulso validate`-free paths (`new`), `impulso run` of the thesis preset with
and without report.png, `impulso run` of `cubesat-3u-control` with report.png, and two campaigns
(`impulso mc`): the thesis preset dispersed in thrust, timing and rates (then with the mass too),
and `cubesat-3u-control` with the thrust dispersed 5 %. Campaign rows give samples per second of
the whole command. The CPU model and the load average are printed beside the figures.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

IMPULSO = str(Path(sys.executable).with_name("impulso"))


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def best(cmd: list[str], rounds: int, cwd: Path) -> float:
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        done = subprocess.run(
            cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
        )
        times.append(time.perf_counter() - t0)
        if done.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed ({done.returncode}): {done.stderr[-2000:]}")
    return min(times)


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--mc-samples", type=int, default=10_000)
    p.add_argument("--control-samples", type=int, default=100)
    args = p.parse_args()
    print(
        f"{cpu_model()}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}; best of {args.rounds}"
    )
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        for preset, name in (("thesis", "thesis.yaml"), ("cubesat-3u-control", "control.yaml")):
            (d / name).write_text(
                subprocess.run(
                    [IMPULSO, "new", "--preset", preset], capture_output=True, text=True, check=True
                ).stdout
            )
        open_loop = {
            "seed": 1,
            "vary": {
                "thrusters.thrust_N": {"normal": {"sigma_pct": 5}},
                "firings[*].start_s": {"jitter": {"sigma_s": 0.002}},
                "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
            },
        }
        with_mass = {
            "seed": 1,
            "vary": {**open_loop["vary"], "spacecraft.mass_kg": {"normal": {"sigma_pct": 2}}},
        }
        control = {"seed": 1, "vary": {"thrusters.thrust_N": {"normal": {"sigma_pct": 5}}}}
        for name, body in (
            ("open.yaml", open_loop),
            ("mass.yaml", with_mass),
            ("control-d.yaml", control),
        ):
            (d / name).write_text(yaml.safe_dump(body))
        rows = [
            ("python -c pass", [sys.executable, "-c", "pass"], None),
            ("impulso --version", [IMPULSO, "--version"], None),
            ("impulso presets", [IMPULSO, "presets"], None),
            ("impulso new --preset thesis", [IMPULSO, "new", "--preset", "thesis"], None),
            (
                "impulso run thesis.yaml (report.png)",
                [IMPULSO, "run", "thesis.yaml", "--out", "o1"],
                None,
            ),
            (
                "impulso run thesis.yaml --no-report",
                [IMPULSO, "run", "thesis.yaml", "--out", "o2", "--no-report"],
                None,
            ),
            (
                "impulso run cubesat-3u-control (report.png)",
                [IMPULSO, "run", "control.yaml", "--out", "o3"],
                None,
            ),
            (
                f"impulso mc thesis, {args.mc_samples} samples",
                [
                    IMPULSO,
                    "mc",
                    "thesis.yaml",
                    "--dispersions",
                    "open.yaml",
                    "--samples",
                    str(args.mc_samples),
                    "--out",
                    "m1",
                ],
                args.mc_samples,
            ),
            (
                f"impulso mc thesis + mass, {args.mc_samples} samples",
                [
                    IMPULSO,
                    "mc",
                    "thesis.yaml",
                    "--dispersions",
                    "mass.yaml",
                    "--samples",
                    str(args.mc_samples),
                    "--out",
                    "m2",
                ],
                args.mc_samples,
            ),
            (
                f"impulso mc cubesat-3u-control, {args.control_samples} samples",
                [
                    IMPULSO,
                    "mc",
                    "control.yaml",
                    "--dispersions",
                    "control-d.yaml",
                    "--samples",
                    str(args.control_samples),
                    "--out",
                    "m3",
                ],
                args.control_samples,
            ),
        ]
        for label, cmd, samples in rows:
            rounds = 1 if samples else args.rounds
            s = best(cmd, rounds, d)
            extra = f"   {samples / s:8.0f} samples/s" if samples else ""
            print(f"  {label:<48} {s:7.2f} s{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

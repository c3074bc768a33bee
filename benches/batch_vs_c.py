"""The batch (issue 11) against a careful C batch loop of the same equations, in one run.

1024 copies of the day scenario over one orbit (5 677 s, 56 770 RK4 steps of 0.1 s), final row
only. Builds `benches/batch_loop.c` (-O3: generic x86-64; -march=native; -march=native with
512-bit vectors) and the Rust `batch` benchmark, runs them in turn for a few rounds and keeps
each one's best: thread CPU time on one thread, wall time on two. Checks that all land on the
same final position (to 1 mm) before it prints impulso's ratio to each C build, and prints the
machine's load average (its two cores are shared).

    python benches/batch_vs_c.py [--rounds 5]
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET = ROOT / "target"
C_LINE = re.compile(
    r"1 thread ([0-9.]+) ns/satellite-step.* 2 threads ([0-9.]+) ns/satellite-step.*threads ([0-9.]+)\)"
    r".*final r_eci (\S+) (\S+) (\S+) m"
)
RUST_LINE = re.compile(
    r"1 thread ([0-9.]+) ns/satellite-step.*2 threads ([0-9.]+) ns/satellite-step.*threads ([0-9.]+)\)"
    r".*scalar path ([0-9.]+) ns/satellite-step.*final r_eci (\S+) (\S+) (\S+) m"
)
SAME_STATE_M = 1e-3
IMPULSO = "impulso (Rust core)"
# GCC with -march=native contracts a*b + c into fused multiply-adds (fewer instructions, other
# roundings); impulso does not (its lanes give the scalar path's numbers to the bit, and the
# scalar path runs on generic x86-64, which has no FMA): -ffp-contract=off is the C loop of the
# same arithmetic. GCC prefers 256-bit vectors for this processor unless told otherwise.
C_BUILDS = {
    "C -O3 generic": [],
    "C -O3 -march=native": ["-march=native"],
    "C -O3 -march=native 512-bit": ["-march=native", "-mprefer-vector-width=512"],
    "C ... 512-bit, no FMA": ["-march=native", "-mprefer-vector-width=512", "-ffp-contract=off"],
}


def build() -> dict[str, list[str]]:
    TARGET.mkdir(exist_ok=True)
    src = str(ROOT / "benches" / "batch_loop.c")
    runs: dict[str, list[str]] = {}
    for k, (name, flags) in enumerate(C_BUILDS.items()):
        exe = TARGET / f"batch_loop_{k}"
        cmd = ["cc", "-O3", "-fno-math-errno", "-fopenmp", *flags, "-o", str(exe), src, "-lm"]
        subprocess.run(cmd, check=True)
        runs[name] = [str(exe), "2", "2"]
    out = subprocess.run(
        [
            "cargo",
            "bench",
            "-p",
            "impulso-core",
            "--bench",
            "batch",
            "--no-run",
            "--message-format=json",
        ],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    exe = [m for m in re.findall(r'"executable":"([^"]+)"', out) if "/batch-" in m][-1]
    runs[IMPULSO] = [exe]
    return runs


def measure(name: str, cmd: list[str]) -> tuple[list[float], tuple[float, float, float]]:
    """ns per satellite-step (1 thread, 2 threads' wall, 2 threads' CPU[, scalar path]) and the final position."""
    env = {"IMPULSO_BENCH_RUNS": "1", "PATH": "/usr/bin:/bin"}
    text = subprocess.run(cmd, check=True, capture_output=True, text=True, env=env).stdout
    m = (RUST_LINE if name == IMPULSO else C_LINE).search(text)
    if not m:
        sys.exit(f"unexpected output of {cmd[0]}: {text}")
    g = [float(x) for x in m.groups()]
    return g[:-3], (g[-3], g[-2], g[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    rounds = ap.parse_args().rounds
    runs = build()
    best: dict[str, list[float]] = {}
    final: dict[str, tuple[float, float, float]] = {}
    loads = [os.getloadavg()[0]]
    for _ in range(rounds):
        for name, cmd in runs.items():
            figures, r = measure(name, cmd)
            best[name] = [
                min(a, b) for a, b in zip(best.get(name, [float("inf")] * len(figures)), figures)
            ]
            final[name] = r
        loads.append(os.getloadavg()[0])
    ref = final[IMPULSO]
    agree = True
    for name, r in final.items():
        d = sum((a - b) ** 2 for a, b in zip(r, ref)) ** 0.5
        print(f"  final position of {name:<28} {d:.2e} m from impulso's")
        agree &= d <= SAME_STATE_M
    if not agree:
        sys.exit(
            f"a build does not reach impulso's final state (> {SAME_STATE_M} m): not the same computation, no ratio"
        )
    print(
        f"1024 satellites x one orbit of the day scenario (56 770 RK4 steps of 0.1 s), ns per satellite-step, best of "
        f"{rounds} rounds: 1 thread in thread CPU time, 2 threads in wall time (and the 2 threads' CPU time)"
    )
    print(
        f"  {'':<28} {'1 thread':>9} {'2 threads':>10} {'(CPU)':>8}   impulso / this: 1 thread, 2 threads"
    )
    ours = best[IMPULSO]
    for name, b in best.items():
        ratio = "" if name == IMPULSO else f"   {ours[0] / b[0]:.2f}x, {ours[1] / b[1]:.2f}x"
        print(f"  {name:<28} {b[0]:9.2f} {b[1]:10.2f} {b[2]:8.2f}{ratio}")
    print(
        f"  impulso's scalar path (each problem through propagate, 1 thread): {ours[3]:.2f} ns/satellite-step"
    )
    print(
        f"  load average (1 min) during the rounds: {min(loads):.2f} to {max(loads):.2f} on {os.cpu_count()} cores "
        "(shared with other engineers' builds: a 2-thread wall time near the 2 threads' CPU time means one core was taken)"
    )


if __name__ == "__main__":
    main()

"""The day scenario's RK4 step against a careful C loop of the same equations, in one run.

Builds `benches/plain_loop.c` with -O3 twice (generic x86-64, and -march=native) and the Rust
`day` benchmark, then runs the three in turn for a few rounds and keeps each one's best thread
CPU time per step (the cost of the loop itself, not what other processes took). Checks that the
three land on the same final position (to 1 mm) and prints impulso's ratio to each C build.

    python benches/day_vs_c.py [--rounds 5]
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET = ROOT / "target"
STEP = re.compile(r"([0-9.]+) ns/step.*final r_eci (\S+) (\S+) (\S+) m")
SAME_STATE_M = 1e-3


def build() -> dict[str, list[str]]:
    TARGET.mkdir(exist_ok=True)
    src = str(ROOT / "benches" / "plain_loop.c")
    c_generic, c_native = TARGET / "plain_loop", TARGET / "plain_loop_native"
    subprocess.run(["cc", "-O3", "-o", str(c_generic), src, "-lm"], check=True)
    subprocess.run(["cc", "-O3", "-march=native", "-o", str(c_native), src, "-lm"], check=True)
    out = subprocess.run(
        [
            "cargo",
            "bench",
            "-p",
            "impulso-core",
            "--bench",
            "day",
            "--no-run",
            "--message-format=json",
        ],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    exe = [m for m in re.findall(r'"executable":"([^"]+)"', out) if "/day-" in m][-1]
    return {
        "C -O3 generic": [str(c_generic), "3"],
        "C -O3 -march=native": [str(c_native), "3"],
        "impulso (Rust core)": [exe],
    }


def measure(cmd: list[str]) -> tuple[float, tuple[float, float, float]]:
    env = {"IMPULSO_BENCH_METHODS": "rk4", "IMPULSO_BENCH_RUNS": "3", "PATH": "/usr/bin:/bin"}
    text = subprocess.run(cmd, check=True, capture_output=True, text=True, env=env).stdout
    m = STEP.search(text)
    if not m:
        sys.exit(f"unexpected output of {cmd[0]}: {text}")
    return float(m.group(1)), (float(m.group(2)), float(m.group(3)), float(m.group(4)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    rounds = ap.parse_args().rounds
    runs = build()
    best: dict[str, float] = {}
    final: dict[str, tuple[float, float, float]] = {}
    for _ in range(rounds):
        for name, cmd in runs.items():
            ns, r = measure(cmd)
            best[name] = min(best.get(name, float("inf")), ns)
            final[name] = r
    ours = best["impulso (Rust core)"]
    print(
        f"day scenario, RK4 at 0.1 s, 864 000 steps: best of {rounds} rounds x 3 runs, thread CPU time"
    )
    for name, ns in best.items():
        ratio = "" if name.startswith("impulso") else f"   impulso / this = {ours / ns:.2f}x"
        print(f"  {name:<22} {ns:7.2f} ns/step{ratio}")
    ref = final["impulso (Rust core)"]
    for name, r in final.items():
        d = sum((a - b) ** 2 for a, b in zip(r, ref)) ** 0.5
        print(f"  final position of {name:<22} {d:.2e} m from impulso's")
        if d > SAME_STATE_M:
            sys.exit(
                f"{name} does not reach the same final state ({d:.3e} m > {SAME_STATE_M} m): not the same computation"
            )


if __name__ == "__main__":
    main()

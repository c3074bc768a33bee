"""The day scenario with every perturbation on, against the same day with J2 only, in one run;
and the lifetime of examples/lifetime-3u.yaml (a 3U from 400 km).

The day scenario (benches/README.md): a 3U at 500 km, 51.6°, LVLH start, cube8 pulses every
600 s, RK4 at 0.1 s, 86 400 s, a row every 10 s. "Everything on" adds the EGM2008 field to
degree and order 20, NRLMSISE-00 drag on the box's faces, SRP on the faces with the conical
shadow, the Sun and the Moon, and the IGRF field with a 0.01 A·m² residual dipole. Each case is
the core's propagate call on the compiled problem, timed in thread CPU time (the core releases
the GIL but runs on the calling thread), best of `--rounds`.

    python benches/environment_day.py [--rounds 3] [--no-lifetime]
"""

from __future__ import annotations

import argparse
import json
import time

from impulso import Scenario
from impulso.analysis.lifetime import lifetime
from impulso.native import core


def day(environment: dict, update_s: float | None = None) -> dict:
    """The day scenario's problem. The pulses go into the compiled problem, as benches/day.rs
    has them: the scenario's own step check bounds the spin by adding up every pulse's, which
    these alternating couples never reach."""
    s = Scenario.from_dict(
        {
            "name": "day",
            "duration_s": 86400.0,
            "output_step_s": 10.0,
            "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
            "thrusters": {"layout": "cube8", "thrust_N": 0.01},
            "orbit": {
                "epoch": "2026-03-20T00:00:00Z",
                "circular": {"altitude_km": 500.0, "inclination_deg": 51.6},
            },
            "environment": {
                "gravity_gradient": True,
                **environment,
                **({} if update_s is None else {"update_s": update_s}),
            },
            "integrator": {"method": "rk4", "step_s": 0.1},
        }
    )
    problem = s.compile()
    firings = []
    for k in range(144):
        t = 600.0 * k
        firings += [
            {"thruster": 0, "start": t, "end": t + 0.5},
            {"thruster": 5, "start": t, "end": t + 0.5},
            {"thruster": 1, "start": t + 60, "end": t + 60.5},
            {"thruster": 4, "start": t + 60, "end": t + 60.5},
        ]
    problem["firings"] = firings
    return problem


EVERYTHING = {
    "gravity": {"field": "egm2008", "degree": 20, "order": 20},
    "third_bodies": ["sun", "moon"],
    "drag": {"atmosphere": "nrlmsise00", "shape": "facets"},
    "srp": {"shape": "facets", "shadow": "conical"},
    "magnetic": {"residual_dipole_A_m2": [0.0, 0.0, 0.01]},
}


def cpu_per_step(problem: dict, rounds: int) -> tuple[float, int]:
    problem = json.dumps(problem)
    best, steps = float("inf"), 0
    for _ in range(rounds):
        t0 = time.thread_time()
        _, stats = core().propagate(problem, None, None)
        best = min(best, time.thread_time() - t0)
        steps = stats["steps"]
    return best / steps * 1e9, steps


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--no-lifetime", action="store_true")
    args = ap.parse_args()
    j2, steps = cpu_per_step(day({"gravity": {"zonal": 2}}), args.rounds)
    print(f"day, J2 only:              {j2:7.0f} ns/step ({steps} steps)")
    for update in (None, 1.0, 0.0):
        full, _ = cpu_per_step(day(EVERYTHING, update), args.rounds)
        name = f"{day(EVERYTHING, update)['environment']['update']:.2f}" + (
            " (default)" if update is None else ""
        )
        print(f"day, everything, update_s {name}: {full:7.0f} ns/step, {full / j2:5.2f}x J2 only")
    if not args.no_lifetime:
        from pathlib import Path

        from impulso.scenario import load

        s = load(str(Path(__file__).resolve().parents[1] / "examples" / "lifetime-3u.yaml"))
        t0 = time.perf_counter()
        life = lifetime(s)
        wall = time.perf_counter() - t0
        sm = life.summary()
        print(
            f"lifetime, examples/lifetime-3u.yaml (3U from 400 km, NRLMSISE-00 at F10.7 150, Ap 15): "
            f"{sm['lifetime_days']:.1f} days, {sm['orbits']:.0f} orbits, {sm['steps']} steps, {wall:.2f} s wall"
        )


if __name__ == "__main__":
    main()

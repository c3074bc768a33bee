"""What each relative tolerance buys: final position and attitude errors against a converged run.

    python benches/accuracy.py

Two cases, each run with dop853 at rtol 1e-8 .. 1e-13 and compared with the same run at 1e-14:
- the day scenario (benches/README.md): 3U, 500 km at 51.6°, J2 and gravity gradient, pulse
  pairs every 600 s, 86 400 s;
- a tumbler: the same vehicle coasting for 6 h at (0.3, −0.5, 1.0) rad/s, about 26 000 rad of
  rotation.
Prints, per rtol, the distance between final positions, the angle between final attitudes,
the accepted steps and the core's wall time. These are the figures of docs/accuracy.md.
"""

from __future__ import annotations

import math

import impulso

ROWS = [1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13]
REFERENCE_RTOL = 1e-14


def day(rtol: float) -> impulso.Scenario:
    d = impulso.presets.get("cubesat-3u").to_dict()
    firings = []
    for k in range(144):
        t = 600.0 * k
        firings += [
            {"thruster": 1, "start_s": t, "end_s": t + 0.5},
            {"thruster": 6, "start_s": t, "end_s": t + 0.5},
            {"thruster": 2, "start_s": t + 60, "end_s": t + 60.5},
            {"thruster": 5, "start_s": t + 60, "end_s": t + 60.5},
        ]
    d.update(name="day", duration_s=86400.0, output_step_s=600.0, firings=firings)
    d["thrusters"]["isp_s"] = None
    d["attitude"]["rate_rad_s"] = [0.0, 0.0, 0.0]
    d["integrator"] = {"method": "dop853", "rtol": rtol}
    return impulso.Scenario.from_dict(d)


def tumbler(rtol: float) -> impulso.Scenario:
    d = day(rtol).to_dict()
    d.update(name="tumbler", duration_s=6 * 3600.0, firings=[])
    d["attitude"]["rate_rad_s"] = [0.3, -0.5, 1.0]
    return impulso.Scenario.from_dict(d)


def final(res: impulso.Result) -> tuple[list[float], list[float]]:
    c = res.columns
    return [float(c[k][-1]) for k in ("x_m", "y_m", "z_m")], [
        float(c[k][-1]) for k in ("qw", "qx", "qy", "qz")
    ]


def main() -> None:
    for make in (day, tumbler):
        r_ref, q_ref = final(impulso.simulate(make(REFERENCE_RTOL)))
        print(f"{make.__name__}: dop853 against its own run at rtol {REFERENCE_RTOL:g}")
        print(f"  {'rtol':>7} {'position':>12} {'attitude':>12} {'steps':>8} {'core time':>10}")
        for rtol in ROWS:
            res = impulso.simulate(make(rtol))
            r, q = final(res)
            cos_half = min(1.0, abs(sum(a * b for a, b in zip(q, q_ref))))
            angle_deg = math.degrees(2.0 * math.acos(cos_half))
            print(
                f"  {rtol:7.0e} {math.dist(r, r_ref) * 1e3:9.3f} mm {angle_deg:8.1e} deg "
                f"{res.stats['steps']:8d} {res.stats['wall_time_s'] * 1e3:7.1f} ms"
            )


if __name__ == "__main__":
    main()

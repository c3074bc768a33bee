"""The control figures set beside Basilisk's in docs/control.md ("Beside Basilisk"), on its test
vehicle: a 4 kg 3U, cube8 at 10 mN, Isp 60 s, a 10 ms minimum on-time, 10 Hz control, J2 and
gravity gradient, starting on LVLH (not a test; prints).

    python benches/control_cases.py

For a few bandwidths: a 90° yaw slew (when it stays within 0.5° of the target, the propellant
by then, over 600 s, and the hold's RMS from 300 s), a detumble from 10°/s per axis (when every
axis stays below 0.1°/s, on how much), and one orbit of LVLH hold (RMS, propellant).
"""
import copy
import math

import numpy as np

import impulso

VEHICLE = {
    "name": "basilisk-vehicle",
    "output_step_s": 0.5,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0, "min_on_time_s": 0.01},
    "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
    "environment": {"gravity": {"zonal": 2}, "gravity_gradient": True},
}
LVLH_RATE = [0.0, -0.0011, 0.0]  # about the orbit rate at 500 km: at rest in LVLH


def fly(bandwidth_hz: float, modes: list, duration_s: float, rate=LVLH_RATE):
    d = copy.deepcopy(VEHICLE)
    d.update(duration_s=duration_s, attitude={"rate_rad_s": rate})
    d["control"] = {"rate_hz": 10.0, "gains": {"bandwidth_hz": bandwidth_hz, "damping": 0.9}, "modes": modes}
    return impulso.simulate(impulso.Scenario.from_dict(d))


def used_g(r, k: int) -> float:
    return (4.0 - r.columns["mass_kg"][k]) * 1e3


def off_deg(r, yaw_deg: float = 0.0) -> np.ndarray:
    c = r.columns
    return np.sqrt((np.asarray(c["yaw_deg"]) - yaw_deg) ** 2 + np.asarray(c["pitch_deg"]) ** 2 + np.asarray(c["roll_deg"]) ** 2)


def first_time_staying_below(t: np.ndarray, x: np.ndarray, bound: float) -> tuple[float, int]:
    above = np.where(x > bound)[0]
    k = 0 if not len(above) else above[-1] + 1
    return (float(t[k]), k) if k < len(t) else (float("nan"), len(t) - 1)


def main() -> None:
    for bw in (0.016, 0.03, 0.05):
        r = fly(bw, [{"at_s": 0.0, "mode": "slew", "reference": "lvlh", "yaw_deg": 90.0, "max_rate_deg_s": 3.0}], 600.0)
        t, off = np.asarray(r.columns["t_s"]), off_deg(r, 90.0)
        settle, k = first_time_staying_below(t, off, 0.5)
        hold = off[t >= 300.0]
        print(f"{bw:5.3f} Hz  90° slew: within 0.5° from {settle:.0f} s on {used_g(r, k):.3f} g; 600 s: "
              f"{r.summary['propellant_kg'] * 1e3:.3f} g, hold RMS from 300 s {np.sqrt(np.mean(hold**2)):.3f}°")
    w0 = np.radians(10.0)
    for bw in (0.05, 0.1):
        r = fly(bw, [{"at_s": 0.0, "mode": "detumble"}], 120.0, rate=[w0, -w0, w0])
        t = np.asarray(r.columns["t_s"])
        per_axis = np.degrees(np.max(np.abs(np.vstack([r.columns[c] for c in ("wx_rad_s", "wy_rad_s", "wz_rad_s")])), axis=0))
        below, k = first_time_staying_below(t, per_axis, 0.1)
        print(f"{bw:5.3f} Hz  detumble from 10°/s: below 0.1°/s per axis from {below:.0f} s on {used_g(r, k):.3f} g; "
              f"rests at {per_axis[-1]:.3f}°/s")
    for bw in (0.016, 0.03):
        r = fly(bw, [{"at_s": 0.0, "mode": "hold", "reference": "lvlh"}], 5677.0)
        print(f"{bw:5.3f} Hz  one orbit of LVLH hold: {np.sqrt(np.mean(off_deg(r) ** 2)):.3f}° RMS on "
              f"{r.summary['propellant_kg'] * 1e3:.3f} g")


if __name__ == "__main__":
    main()

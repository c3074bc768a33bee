"""The control figures of docs/control.md (not a test; prints), on the vehicle Basilisk's team
flew: a 4 kg 3U (0.1 × 0.1 × 0.34 m), cube8 at 10 mN, Isp 60 s, a 10 ms minimum on-time, 10 Hz
control, a 500 km circular orbit at 51.6°.

    python benches/control_cases.py --basilisk   # "Beside Basilisk": the same set-up side by side
    python benches/control_cases.py --mpc        # "Model predictive control": four cases × {PD, MPC}
    python benches/control_cases.py              # what impulso's own tuning buys

Basilisk's set-up: MRP feedback with K = 8.206e-4 N·m and P = 4.103e-3 N·m·s on every axis,
which is `kp = K/4` (an MRP is a quarter of the rotation vector for small angles) and `kd = P`
in impulso's explicit gains; point-mass gravity and the gravity-gradient torque; the tests are
the principal angle to the target staying below 0.5° (the 90° step slew, from LVLH) and |ω|
staying below 0.1°/s (the detumble from (10, 10, 10)°/s); the hold is one orbit of LVLH from
1°/1°/1° (3-2-1 angles), its RMS over the orbit. impulso integrates with DOP853 at rtol 1e-10
(its pulses are segment edges); Basilisk with its RK4 at `--step-ms` (1 by default).
"""

from __future__ import annotations

import argparse
import copy
import math
import os
import platform
import sys
import time

import numpy as np

import impulso

K, P = 8.206e-4, 4.103e-3  # Basilisk's MRP feedback gains, N·m and N·m·s
MU, R_EARTH = 3.986004418e14, 6378.137e3
N_ORBIT = math.sqrt(MU / (R_EARTH + 500e3) ** 3)
LVLH_RATE = [0.0, -N_ORBIT, 0.0]  # at rest in LVLH
ORBIT_S = 2 * math.pi / N_ORBIT
VEHICLE = {
    "name": "basilisk-vehicle",
    "output_step_s": 0.1,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0, "min_on_time_s": 0.01},
    "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
    "environment": {"gravity": "point_mass", "gravity_gradient": True},
}
BASILISK_GAINS = {"kp_N_m_per_rad": [K / 4] * 3, "kd_N_m_s_per_rad": [P] * 3}
# The MPC beside PD (docs/control.md, "Model predictive control"): its defaults and a rate
# limit, 1°/s for the slews and the detumble, 0.12°/s (about twice the orbit rate) for the hold.
MPC = {
    "step": {"max_rate_deg_s": 1.0},
    "ramp": {"max_rate_deg_s": 1.0},
    "detumble": {"max_rate_deg_s": 1.0},
    "hold": {"max_rate_deg_s": 0.12},
}

# name: modes, window (s), initial rate, initial 3-2-1 angles from LVLH (deg), the test
CASES = {
    "step": (
        [{"at_s": 0.0, "mode": "hold", "reference": "lvlh", "yaw_deg": 90.0}],
        600.0,
        LVLH_RATE,
        (0, 0, 0),
    ),
    "ramp": (
        [
            {
                "at_s": 0.0,
                "mode": "slew",
                "reference": "lvlh",
                "yaw_deg": 90.0,
                "max_rate_deg_s": 1.5,
            }
        ],
        600.0,
        LVLH_RATE,
        (0, 0, 0),
    ),
    "detumble": ([{"at_s": 0.0, "mode": "detumble"}], 120.0, [math.radians(10.0)] * 3, (0, 0, 0)),
    "hold": ([{"at_s": 0.0, "mode": "hold", "reference": "lvlh"}], ORBIT_S, LVLH_RATE, (1, 1, 1)),
}
TITLES = {
    "step": "90° yaw step from LVLH",
    "ramp": "90° yaw slew at 1.5°/s from LVLH",
    "detumble": "detumble from (10, 10, 10)°/s",
    "hold": "one orbit of LVLH hold from 1°/1°/1°",
}


def scenario(
    case: str,
    *,
    law: str = "pd",
    gains: dict | None = None,
    mpc: dict | None = None,
    gravity="point_mass",
    duration_s: float | None = None,
    rate=None,
    angles=None,
) -> dict:
    modes, window, rate0, angles0 = CASES[case]
    d = copy.deepcopy(VEHICLE)
    y, p, r = angles if angles is not None else angles0
    d.update(
        duration_s=duration_s or window,
        attitude={"rate_rad_s": rate or rate0, "yaw_deg": y, "pitch_deg": p, "roll_deg": r},
    )
    d["environment"]["gravity"] = gravity
    d["control"] = {"rate_hz": 10.0, "law": law, "gains": gains or BASILISK_GAINS, "modes": modes}
    if mpc:
        d["control"]["mpc"] = mpc
    return d


def dcm321(yaw, pitch, roll):
    """[T R] of 3-2-1 angles (deg), vectorised over arrays."""
    y, p, r = (np.radians(np.asarray(a, dtype=float)) for a in (yaw, pitch, roll))
    c, s, o, z = np.cos, np.sin, np.ones_like(y), np.zeros_like(y)
    r3 = np.array([[c(y), s(y), z], [-s(y), c(y), z], [z, z, o]])
    r2 = np.array([[c(p), z, -s(p)], [z, o, z], [s(p), z, c(p)]])
    r1 = np.array([[o, z, z], [z, c(r), s(r)], [z, -s(r), c(r)]])
    return np.einsum("ij...,jk...,kl...->...il", r1, r2, r3)


def principal_deg(c, yaw_deg: float) -> np.ndarray:
    """The principal angle from the body to yaw_deg in LVLH, from the time series' 3-2-1 angles."""
    body = dcm321(c["yaw_deg"], c["pitch_deg"], c["roll_deg"])
    target = dcm321(yaw_deg, 0.0, 0.0)
    return np.degrees(np.arccos(np.clip((np.einsum("nij,ij->n", body, target) - 1) / 2, -1, 1)))


def stays_below(t: np.ndarray, x: np.ndarray, bound: float) -> tuple[float, int]:
    """The first time from which x stays at or below bound, and its row (NaN if never)."""
    above = np.where(x > bound)[0]
    k = 0 if not len(above) else above[-1] + 1
    return (float(t[k]), k) if k < len(t) else (float("nan"), len(t) - 1)


def figures(case: str, t, error_deg, rate_deg_s, used_kg, total_kg, fallbacks=0) -> dict:
    """The table's figures from a run's samples (every 0.1 s)."""
    if case == "detumble":
        settle, k = stays_below(t, rate_deg_s, 0.1)
    else:
        settle, k = stays_below(t, error_deg, 0.5)
    out = {
        "settle_s": settle,
        "to_settle_g": used_kg[k] * 1e3,
        "total_g": total_kg * 1e3,
        "peak_deg_s": float(np.max(rate_deg_s)),
        "fallbacks": fallbacks,
    }
    if case == "hold":
        out["rms_deg"] = float(np.sqrt(np.mean(np.asarray(error_deg) ** 2)))
    return out


def fly(case: str, **kw) -> tuple[dict, dict, float]:
    """impulso on a case: its figures, the t = 0 state (for Basilisk), the run's CPU time."""
    t0 = time.process_time()
    r = impulso.simulate(impulso.Scenario.from_dict(scenario(case, **kw)))
    cpu = time.process_time() - t0
    c = r.columns
    t = np.asarray(c["t_s"])
    w = np.degrees(
        np.linalg.norm(np.vstack([c[k] for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")]), axis=0)
    )
    err = (
        principal_deg(c, 90.0)
        if case == "ramp"
        else np.asarray(c["attitude_error_deg"], dtype=float)
    )
    used = 4.0 - np.asarray(c["mass_kg"])
    f = figures(
        case, t, err, w, used, r.summary["propellant_kg"], r.summary["control"]["solver_fallbacks"]
    )
    start = {
        "r_m": [c[k][0] for k in ("x_m", "y_m", "z_m")],
        "v_m_s": [c[k][0] for k in ("vx_m_s", "vy_m_s", "vz_m_s")],
        "q": [c[k][0] for k in ("qw", "qx", "qy", "qz")],
        "w_rad_s": [c[k][0] for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")],
    }
    return f, start, cpu


def row(name: str, f: dict) -> str:
    rms = f"{f['rms_deg']:.3f}°" if "rms_deg" in f else "–"
    return (
        f"| {name} | {f['settle_s']:.1f} s | {f['to_settle_g']:.4f} g | {f['total_g']:.4f} g | {rms} | "
        f"{f['peak_deg_s']:.2f}°/s | {f['fallbacks']} |"
    )


HEADER = "| case | settles at | propellant to settle | over the window | hold RMS | peak rate | fallbacks |\n| --- | --- | --- | --- | --- | --- | --- |"


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def beside_basilisk(step_ms: float) -> None:
    try:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import basilisk_chain
        from Basilisk import __version__ as bsk_version
    except ImportError:
        print("Basilisk is not installed: pip install bsk")
        raise SystemExit(2) from None
    print(
        f"Basilisk {bsk_version} (RK4 at {step_ms:g} ms), impulso {impulso.__version__} (DOP853, rtol 1e-10); {cpu_model()}"
    )
    print(HEADER)
    for case in ("step", "detumble", "hold"):
        mine, start, _ = fly(case)
        modes, window, _, _ = CASES[case]
        spec = {
            "mass_kg": 4.0,
            "size_m": [0.1, 0.1, 0.34],
            "thrust_N": 0.01,
            "isp_s": 60.0,
            "min_on_time_s": 0.01,
            "K": K,
            "P": P,
            "duration_s": window,
            "mode": modes[0]["mode"],
            "yaw_deg": modes[0].get("yaw_deg", 0.0),
        }
        b = basilisk_chain.fly(spec, start, step_s=step_ms * 1e-3)
        theirs = figures(
            case, b["t_s"], b["error_deg"], b["rate_deg_s"], b["used_kg"], b["total_kg"]
        )
        print(row(f"{TITLES[case]}, Basilisk", theirs))
        print(row(f"{TITLES[case]}, impulso PD", mine), flush=True)


def mpc_beside_pd() -> None:
    print(
        f"impulso {impulso.__version__}; MPC {MPC} (other settings at their defaults); {cpu_model()}"
    )
    print("CPU: the run's process time (the MPC's is nearly all its solves)")
    print(HEADER.replace("fallbacks |\n", "fallbacks | CPU |\n") + " --- |")
    for case in ("step", "ramp", "detumble", "hold"):
        for law in ("pd", "mpc"):
            f, _, cpu = fly(case, law=law, mpc=MPC[case] if law == "mpc" else None)
            print(row(f"{TITLES[case]}, {law.upper()}", f) + f" {cpu:.1f} s |", flush=True)


def own_tuning() -> None:
    """The bandwidth form (the same loop on every axis whatever the inertia), J2, exact LVLH."""
    print("bandwidth gains, ζ = 0.9; J2 and gravity gradient; starting on LVLH at rest in it")
    print(HEADER)
    for bw in (0.016, 0.05):
        gains = {"bandwidth_hz": bw, "damping": 0.9}
        f, _, _ = fly("ramp", gains=gains, gravity={"zonal": 2})
        print(row(f"{TITLES['ramp']}, {bw} Hz", f))
        f, _, _ = fly("step", gains=gains, gravity={"zonal": 2})
        print(row(f"{TITLES['step']}, {bw} Hz", f))
        f, _, _ = fly("detumble", gains=gains, gravity={"zonal": 2})
        print(row(f"{TITLES['detumble']}, {bw} Hz", f), flush=True)
    for bw in (0.016, 0.03):
        f, _, _ = fly(
            "hold",
            gains={"bandwidth_hz": bw, "damping": 0.9},
            gravity={"zonal": 2},
            angles=(0, 0, 0),
        )
        print(row(f"one orbit of LVLH hold from LVLH, {bw} Hz", f), flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--basilisk", action="store_true", help="Basilisk's set-up, both simulators")
    ap.add_argument("--mpc", action="store_true", help="the four cases under PD and MPC")
    ap.add_argument("--step-ms", type=float, default=1.0, help="Basilisk's integration step, ms")
    a = ap.parse_args()
    if a.basilisk:
        beside_basilisk(a.step_ms)
    elif a.mpc:
        mpc_beside_pd()
    else:
        own_tuning()


if __name__ == "__main__":
    main()

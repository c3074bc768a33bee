"""The figures of one sample (docs/campaigns.md, "Figures"), from the rows the core returned at
the collect times and at the end of the run, and its run statistics.

Names follow summary.json's `final` (`a_m`, `e`, `roll_deg`, ...), plus `delta_v_m_s` (net), `delta_v_gross_m_s`,
`impulse_N_s`, `propellant_kg`, `attitude_error_deg` (to the campaign's target), `rate_rad_s`
(|ω|), the controller's totals when the scenario has `control:`, and `COLUMN@Ts` per collected
column and time.
"""

from __future__ import annotations

import math

from impulso.constants import MU_EARTH, R_EARTH
from impulso.native import core
from impulso.results.elements import row_elements, row_state

FINAL = (
    "attitude_error_deg", "rate_rad_s", "wx_rad_s", "wy_rad_s", "wz_rad_s",
    "roll_deg", "pitch_deg", "yaw_deg",
    "delta_v_m_s", "delta_v_gross_m_s", "impulse_N_s", "propellant_kg", "mass_kg",
    "a_m", "e", "i_deg", "apogee_altitude_m", "perigee_altitude_m", "altitude_m", "speed_m_s",
)  # fmt: skip
CONTROL = ("pulses", "on_time_s", "last_attitude_error_deg")
# The final row's columns the figures read (a run returns some thirty).
_READ = (
    "x_m",
    "y_m",
    "z_m",
    "vx_m_s",
    "vy_m_s",
    "vz_m_s",
    "qw",
    "qx",
    "qy",
    "qz",
    "wx_rad_s",
    "wy_rad_s",
    "wz_rad_s",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
    "mass_kg",
    "a_m",
    "e",
    "i_deg",
    "altitude_m",
    "speed_m_s",
)


def collected_name(column: str, t: float) -> str:
    return f"{column}@{t:g}s"


def names(has_control: bool, collect) -> list[str]:
    out = list(FINAL) + (list(CONTROL) if has_control else [])
    if collect is not None:
        out += [collected_name(c, t) for t in collect.times_s for c in collect.columns]
    return out


def output_times(collect) -> list[float]:
    """The rows the core is asked for (it adds the final one)."""
    return [] if collect is None else list(collect.times_s)


def attitude_error_deg(q: list[float], r: list[float], v: list[float], target) -> float:
    """Angle of the rotation from the target attitude (3-2-1 angles relative to LVLH or ECI at
    the final state) to the body's, deg."""
    qt = core().q_eci_from_b(
        r,
        v,
        target.reference,
        math.radians(target.yaw_deg),
        math.radians(target.pitch_deg),
        math.radians(target.roll_deg),
    )
    dot = abs(sum(a * b for a, b in zip(q, qt))) / math.sqrt(sum(a * a for a in q))
    return math.degrees(2.0 * math.acos(min(1.0, dot)))


def figures(columns: dict, stats: dict, target, collect, has_control: bool) -> dict[str, float]:
    last = {c: float(columns[c][-1]) for c in _READ}
    r, v = row_state(columns, -1)
    q = [last["qw"], last["qx"], last["qy"], last["qz"]]
    el = row_elements(columns, -1, MU_EARTH)
    out = {
        k: last[k]
        for k in (
            "wx_rad_s",
            "wy_rad_s",
            "wz_rad_s",
            "roll_deg",
            "pitch_deg",
            "yaw_deg",
            "mass_kg",
            "a_m",
            "e",
            "i_deg",
            "altitude_m",
            "speed_m_s",
        )
    }
    out.update(
        attitude_error_deg=attitude_error_deg(q, r, v, target),
        rate_rad_s=math.sqrt(last["wx_rad_s"] ** 2 + last["wy_rad_s"] ** 2 + last["wz_rad_s"] ** 2),
        delta_v_m_s=math.sqrt(sum(float(x) ** 2 for x in stats["delta_v_eci_m_s"])),
        delta_v_gross_m_s=float(stats["delta_v_m_s"]),
        impulse_N_s=float(stats["impulse_N_s"]),
        propellant_kg=float(stats["propellant_kg"]),
        apogee_altitude_m=el["apoapsis"] - R_EARTH,
        perigee_altitude_m=el["periapsis"] - R_EARTH,
    )
    if has_control:
        c = stats.get("control") or {}
        out.update(
            pulses=float(sum(c.get("pulses", []))),
            on_time_s=float(sum(c.get("on_time_s", []))),
            last_attitude_error_deg=float(c.get("last_attitude_error_deg", math.nan)),
        )
    if collect is not None:
        ts = list(columns["t_s"])
        for t in collect.times_s:
            row = ts.index(t)
            for c in collect.columns:
                out[collected_name(c, t)] = float(columns[c][row])
    return out

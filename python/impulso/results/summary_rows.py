"""The final state of a run as (quantity, value) rows in words and units: the command line's
summary table and a notebook's display of a Result show the same rows."""

from __future__ import annotations

import math
from typing import Any


def fmt(x: Any, spec: str = ".6g", unit: str = "") -> str:
    if x is None:
        return "—"
    if isinstance(x, (int, float)):
        return f"{x:{spec}}" + (f" {unit}" if unit else "")
    return str(x)


def _ground(f: dict) -> str:
    """WGS84 latitude, longitude and height of the last row (NaN without Earth orientation)."""
    lat, lon, h = f.get("lat_deg"), f.get("lon_deg"), f.get("height_m")
    if not all(isinstance(x, float) and math.isfinite(x) for x in (lat, lon, h)):
        return "-"
    return f"{lat:.4f} / {lon:.4f} deg, {h / 1e3:.4f} km (WGS84)"


def _environment_rows(env: dict | None) -> list[tuple[str, str]]:
    if not env:
        return []
    rows = []
    if env.get("reentry_s") is not None:
        rows.append(("reentry", f"at t = {env['reentry_s']:.6g} s"))
    if "eclipse" in env:
        e = env["eclipse"]
        rows.append(
            (
                "in the Earth's shadow",
                f"{e['passages']} passage{'' if e['passages'] == 1 else 's'}, {100 * e['umbra_fraction']:.3g} % of the run in umbra",
            )
        )
    if "density_kg_m3" in env:
        d = env["density_kg_m3"]
        rows.append(("air density met", f"{d['min']:.3g} to {d['max']:.3g} kg/m³"))
    if "b_T" in env:
        b = env["b_T"]
        rows.append(("geomagnetic field |B|", f"{b['min'] * 1e9:.5g} to {b['max'] * 1e9:.5g} nT"))
    return rows


def title(result) -> str:
    return f"{result.scenario.name}: final state at t = {result.summary['final']['t_s']:g} s"


def summary_rows(result) -> list[tuple[str, str]]:
    s = result.summary
    f, a, sol = s["final"], s["analytic"], s["solver"]
    km = lambda m: None if m is None else m / 1e3  # noqa: E731
    rows = [
        ("semi-major axis", fmt(km(f["a_m"]), ".6f", "km")),
        ("Δa (simulated)", fmt(f["a_m"] - float(result.columns["a_m"][0]), ".6g", "m")),
        *(
            [("Δa (mean, zonal motion averaged)", fmt(s["mean"]["delta_a_m"], ".6g", "m"))]
            if s.get("mean")
            else []
        ),
        ("Δa (impulse estimate)", fmt(a["delta_a_m"], ".6g", "m")),
        ("eccentricity", fmt(f["e"], ".6g")),
        ("inclination", fmt(f["i_deg"], ".6g", "deg")),
        ("apogee altitude", fmt(km(f["apogee_altitude_m"]), ".4f", "km")),
        ("perigee altitude", fmt(km(f["perigee_altitude_m"]), ".4f", "km")),
        ("orbit", f["orbit_kind"] + ("" if f["orbit_kind"] == "elliptic" else " (escape)")),
        ("period", fmt(f["period_s"], ".6f", "s")),
        ("orbital speed", fmt(f["speed_m_s"], ".6f", "m/s")),
        ("latitude / longitude / height", _ground(f)),
        (
            "roll / pitch / yaw",
            f"{f['roll_deg']:.4f} / {f['pitch_deg']:.4f} / {f['yaw_deg']:.4f} deg",
        ),
        (
            "body rate x / y / z",
            " / ".join(f"{v:.5g}" for v in (f["wx_rad_s"], f["wy_rad_s"], f["wz_rad_s"]))
            + " rad/s",
        ),
        ("Δv (net, |∫F/m dt|)", fmt(s["delta_v_m_s"], ".6g", "m/s")),
        ("Δv spent by the thrusters (Σ∫|F|/m dt)", fmt(s["delta_v_gross_m_s"], ".6g", "m/s")),
        ("impulse", fmt(s["impulse_N_s"], ".6g", "N·s")),
        ("propellant", fmt(s["propellant_kg"], ".6g", "kg")),
        ("final mass", fmt(f["mass_kg"], ".6g", "kg")),
        *_environment_rows(s.get("environment")),
        *(
            [
                (
                    "control",
                    f"{sum(s['control']['pulses'].values())} pulses, "
                    f"{sum(s['control']['on_time_s'].values()):.4g} s on; last hold error "
                    f"{s['control']['last_attitude_error_deg']:.3g} deg",
                ),
                *(
                    ("burn", f"at {b['at_s']:g} s: {b['given_m_s']:.6g} of {b['dv_m_s']:g} m/s")
                    for b in s["control"]["burns"]
                ),
                *(
                    [("flight software", f"{x['exchanges']} periods exchanged, {x['late']} late")]
                    if (x := s["control"].get("external"))
                    else []
                ),
            ]
            if s.get("control")
            else []
        ),
        (
            "solver",
            f"{sol['method']}: {sol['steps']} steps ({sol['rejected']} rejected), "
            f"{sol['evaluations']} evaluations, {sol['wall_time_s'] * 1e3:.1f} ms",
        ),
    ]
    return rows


# The comparison's quantities: (key of Comparison.max_abs, label, unit).
COMPARISON_ROWS = (
    ("wx_deg_s", "rate x", "deg/s"),
    ("wy_deg_s", "rate y", "deg/s"),
    ("wz_deg_s", "rate z", "deg/s"),
    ("roll_deg", "roll", "deg"),
    ("pitch_deg", "pitch", "deg"),
    ("yaw_deg", "yaw", "deg"),
    ("radius_m", "radius", "m"),
    ("speed_m_s", "speed", "m/s"),
)


def comparison_rows(comparison) -> list[tuple[str, str]]:
    """(quantity, largest |other − reference|) rows: the command line's comparison table and a
    notebook's display of a Comparison show the same rows."""
    m = comparison.max_abs()
    return [(label, f"{m[key]:.4g} {unit}") for key, label, unit in COMPARISON_ROWS]

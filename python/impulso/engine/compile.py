"""Scenario -> the core's resolved numeric problem (`crates/impulso-core/src/spec/, schema/problem.schema.json`).

The one translation point between what users write (units in names, presets, layouts) and what
the engine takes (SI, body-axis vectors, 0-based thruster indices). Everything here is a plain
function of the scenario, so the same scenario always compiles to the same problem.
"""

from __future__ import annotations

import math

from impulso.constants import J_EARTH, MU_EARTH, R_EARTH
from impulso.environment import earth_orientation
from impulso.environment.space_weather import compile_space_weather
from impulso.environment.teme import gcrf_from_teme
from impulso.environment.time_scales import decimal_year, mjd_utc
from impulso.native import core
from impulso.scenario.limits import CORE_MAX_STEPS
from impulso.scenario.models import Scenario
from impulso.scenario.thruster_faults import real_thrusters
from impulso.scenario.tle import teme_at

MAX_STEPS = CORE_MAX_STEPS


def snap(t: float) -> float:
    """Firing edges rounded to the nanosecond (decimal rounding: 5.05 stays 5.05). Distinct edges
    are then at least 1 ns apart, and no segment is so short that the first step underflows."""
    return round(t, 9)


def _core():
    return core()


def thrusters_b(s: Scenario) -> list[dict]:
    """Thruster k (1-based id) lands at index k-1, so `thrusters_on` bit k-1 is thruster k.

    Gaps in custom ids are filled with zero-thrust placeholders that never fire."""
    th = s.thrusters
    if th.custom is None:
        # docs/conventions.md's cube8 table, from the core's one copy of it.
        return [
            dict(t) for t in _core().cube8(list(s.spacecraft.size_m), float(th.thrust_N), th.isp_s)
        ]
    by_id = {t.id: t for t in th.custom}
    out = []
    for tid in range(1, max(by_id, default=0) + 1):
        t = by_id.get(tid)
        if t is None:
            out.append(
                {
                    "position_b": [0.0, 0.0, 0.0],
                    "direction_b": [1.0, 0.0, 0.0],
                    "thrust": 0.0,
                    "isp": None,
                }
            )
        else:
            out.append(
                {
                    "position_b": list(t.position_m),
                    "direction_b": t.unit_direction(),
                    "thrust": t.thrust_N,
                    "isp": t.isp_s,
                }
            )
    return out


# ---------------------------------------------------------------- the places campaigns patch
# A campaign compiles its base once and writes each sample's numbers into the problem at these
# JSON pointers (campaign/patches.py): they are named here, beside the code that writes those
# fields, so that the problem's layout and the patches cannot drift apart.


def firing_order(s: Scenario) -> list[int]:
    """The scenario's firings (their indices) in the order the problem lists them: by start,
    then thruster."""
    return [
        k for k, _ in sorted(enumerate(s.firings), key=lambda kf: (kf[1].start_s, kf[1].thruster))
    ]


def thrust_pointer(tid: int) -> str:
    """Thruster `tid`'s (1-based id) thrust, N."""
    return f"/thrusters/{tid - 1}/thrust"


def direction_pointers(tid: int) -> list[str]:
    """Thruster `tid`'s unit direction, body axes."""
    return [f"/thrusters/{tid - 1}/direction_b/{j}" for j in range(3)]


def firing_pointers(position: int) -> list[str]:
    """The start and end, s, of the firing at `position` of `firing_order`."""
    return [f"/firings/{position}/start", f"/firings/{position}/end"]


def rate_pointer(axis: int) -> str:
    """The initial body rate about body axis `axis` (0, 1, 2), rad/s."""
    return f"/omega_b/{axis}"


def real_thrusters_b(s: Scenario) -> list[dict]:
    """The thrusters as the hardware has them: the table with each one's magnitude error and misalignment."""
    return real_thrusters(thrusters_b(s), s.thrusters.errors)


def initial_state(s: Scenario) -> tuple[list[float], list[float]]:
    """Initial ECI position and velocity, m and m/s."""
    o = s.orbit
    if o.state is not None:
        return [float(x) for x in o.state.r_m], [float(x) for x in o.state.v_m_s]
    if o.tle is not None:
        r_teme, v_teme = o._teme or teme_at(*o.tle, o.epoch)
        r, v = gcrf_from_teme(r_teme, v_teme, o.epoch, s.environment.eop_table())
        return [float(x) for x in r], [float(x) for x in v]
    core = _core()
    if o.circular is not None:
        c = o.circular
        # e = 0, argp = 0: the true anomaly is the argument of latitude, speed sqrt(mu/r).
        r, v = core.keplerian_to_state(
            MU_EARTH,
            R_EARTH + c.altitude_km * 1e3,
            0.0,
            math.radians(c.inclination_deg),
            math.radians(c.raan_deg),
            0.0,
            math.radians(c.arg_latitude_deg),
        )
    else:
        k = o.keplerian
        r, v = core.keplerian_to_state(
            MU_EARTH,
            k.a_km * 1e3,
            k.e,
            math.radians(k.i_deg),
            math.radians(k.raan_deg),
            math.radians(k.argp_deg),
            math.radians(k.nu_deg),
        )
    return [float(x) for x in r], [float(x) for x in v]


def compile_scenario(s: Scenario) -> dict:
    r_eci, v_eci = initial_state(s)
    att = s.attitude
    q = _core().q_eci_from_b(
        r_eci,
        v_eci,
        att.reference,
        math.radians(att.yaw_deg),
        math.radians(att.pitch_deg),
        math.radians(att.roll_deg),
    )
    it = s.integrator
    return {
        "duration": s.duration_s,
        "output_step": s.output_step_s,
        "body": {"mu": MU_EARTH, "radius": R_EARTH, "j": list(J_EARTH)},
        "zonal_degree": s.environment.zonal_degree(),
        "gravity_gradient": s.environment.gravity_gradient,
        "mass": s.spacecraft.mass_kg,
        "inertia_b": s.spacecraft.inertia_b().tolist(),
        "inertia_scales_with_mass": True,
        "com_b": [0.0, 0.0, 0.0],
        "thrusters": real_thrusters_b(s),
        "firings": [
            {
                "thruster": f.thruster - 1,
                "start": snap(f.start_s),
                "end": min(snap(f.end_s), s.duration_s),
            }
            for f in (s.firings[k] for k in firing_order(s))
        ],
        "r_eci": r_eci,
        "v_eci": v_eci,
        "q_eci_from_b": [float(x) for x in q],
        "omega_b": [float(x) for x in att.rate_rad_s],
        "model": s.model.attitude,
        "integrator": {
            "method": it.method,
            "step": it.step_s,
            "rtol": it.rtol,
            "max_step": it.max_step_s,
            "max_steps": MAX_STEPS,
        },
        "min_altitude": 0.0,
        "control": _control(s),
        "valves": {"ramp_up": s.thrusters.ramp_up_s, "ramp_down": s.thrusters.ramp_down_s},
        "failures": [
            {"thruster": f.thruster - 1, "at": snap(f.at_s), "stuck": f.stuck}
            for f in s.thrusters.failures
        ],
        "earth_orientation": earth_orientation.tabulate(
            s.orbit.epoch, s.duration_s, s.environment.eop_table()
        ),
        "output_times": None,  # a row every output_step; a campaign asks for a few chosen times instead
        "environment": _environment(s),
        "end_at_reentry": False,  # impulso lifetime ends its run at reentry instead
    }


def _environment(s: Scenario) -> dict | None:
    """The real environment's part of the problem (crates/impulso-core/src/perturbations.rs), or
    None in the thesis's world (point mass or zonal terms and the gravity gradient only)."""
    env = s.environment
    if not env.is_real():
        return None
    f = env.field()
    sc = s.spacecraft
    surface = {"cd": sc.surface.cd, "specular": sc.surface.specular, "diffuse": sc.surface.diffuse}
    panels = [
        {
            "area": p.area_m2,
            "normal_b": p.unit_normal(),
            "centre_b": [float(x) for x in p.centre_m],
            "cd": p.cd,
            "specular": p.specular,
            "diffuse": p.diffuse,
        }
        for p in sc.facets
    ]
    return {
        "gravity_field": None
        if f is None
        else {"name": f.field, "degree": f.degree, "order": f.order},
        "sun": "sun" in env.third_bodies,
        "moon": "moon" in env.third_bodies,
        "drag": _drag(s),
        "srp": None
        if env.srp is None
        else {"shape": _shape(env.srp.shape, "cr"), "shadow": env.srp.shadow},
        "magnetic": None
        if env.magnetic is None
        else {"dipole_b": [float(x) for x in env.magnetic.residual_dipole_A_m2]},
        "box_size": [float(x) for x in sc.size_m],
        "surface": surface,
        "panels": panels,
        "update": update_interval(s) if env.update_s is None else env.update_s,
        "utc0_mjd": mjd_utc(s.orbit.epoch),
        "year0": decimal_year(s.orbit.epoch),
        "force_columns": s.output.forces,
    }


def update_interval(s: Scenario) -> float:
    """The default `environment.update_s` (docs/environment.md, "How often the environment is
    evaluated"): a tenth of the time the field's shortest wavelength takes to pass at perigee,
    1/(10 N ω_p) for degree N (20 without a field) and ω_p the angular rate there, at most 5 s.
    The quadratic's error over Δ is about (N ω_p Δ)³/6 of the degree-N terms: 2e-4 of them, less
    than a thousandth of what stopping the field at degree N leaves out."""
    f = s.environment.field()
    degree = f.degree if f is not None else 20
    r, v = initial_state(s)
    rn, v2, rv = math.hypot(*r), sum(x * x for x in v), sum(a * b for a, b in zip(r, v))
    # the eccentricity vector (v² − μ/r) r/μ − (r·v) v/μ, and h² = μ p
    e = math.hypot(*((v2 - MU_EARTH / rn) * a - rv * b for a, b in zip(r, v))) / MU_EARTH
    h2 = rn * rn * v2 - rv * rv
    perigee = h2 / MU_EARTH / (1.0 + e)
    # ω at perigee: h / r_p²
    return min(5.0, 0.1 * perigee * perigee / (degree * math.sqrt(h2)))


def _shape(shape, coefficient: str) -> str | dict:
    if shape == "facets":
        return "facets"
    ball = shape.cannonball
    return {"cannonball": {"area": ball.area_m2, "coefficient": getattr(ball, coefficient)}}


def _drag(s: Scenario) -> dict | None:
    d = s.environment.drag
    if d is None:
        return None
    if d.atmosphere == "harris_priester":
        n = d.harris_priester_n or _harris_priester_n(s)
        atmosphere: str | dict = {"harris_priester": {"n": n}}
    else:
        atmosphere = d.atmosphere
    return {
        "atmosphere": atmosphere,
        "space_weather": compile_space_weather(d.space_weather, s.orbit.epoch, s.duration_s),
        "shape": _shape(d.shape, "cd"),
    }


def _harris_priester_n(s: Scenario) -> int:
    """Montenbruck & Gill §3.5.2: n = 2 for low inclinations, 6 for polar orbits; between, the
    nearest integer on a line in the inclination."""
    r, v = initial_state(s)
    i = _core().state_to_elements(MU_EARTH, r, v)["i"]
    tilt = min(i, math.pi - i) / (math.pi / 2)
    return round(2 + 4 * tilt)


def _control(s: Scenario) -> dict | None:
    c = s.control
    if c is None:
        return None
    modes = []
    for m in c.modes:
        spec = {"start": snap(m.at_s), "mode": m.mode}
        if m.mode in ("hold", "slew"):
            # The target relative to its frame, as the quaternion of a body at those 3-2-1 angles.
            q = _core().q_eci_from_b(
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                "eci",
                math.radians(m.yaw_deg),
                math.radians(m.pitch_deg),
                math.radians(m.roll_deg),
            )
            spec.update(reference=m.reference, q_ref_from_target=[float(x) for x in q])
        if m.mode == "slew":
            spec["max_rate"] = math.radians(m.max_rate_deg_s)
        if m.mode in ("point", "burn"):
            unit = lambda v: [x / math.hypot(*v) for x in v]  # noqa: E731
            spec.update(axis_b=unit(m.axis_b), toward=m.toward, direction_eci=unit(m.direction_eci))
        if m.mode == "burn":
            spec.update(dv=m.dv_m_s, align=math.radians(m.align_deg))
        modes.append(spec)
    spec = {
        "period": c.period_s(),
        "natural_frequency": 2.0 * math.pi * c.gains.bandwidth_hz,
        "damping": c.gains.damping,
        "min_on_time": s.thrusters.min_on_time_s,
        "modes": modes,
        "knows_failures": c.knows_failures,
        "law": _law(c),
    }
    if c.gains.explicit():
        spec.update(kp=list(c.gains.kp_N_m_per_rad), kd=list(c.gains.kd_N_m_s_per_rad))
    if c.modulation.kind == "pwpf":
        m = c.modulation
        spec["modulation"] = {
            "kind": "pwpf",
            "km": m.km,
            "tau": m.tau_s,
            "u_on": m.u_on,
            "u_off": m.u_off,
        }
    sn = c.sensors
    spec["sensors"] = {
        "attitude_noise": math.radians(sn.attitude_noise_deg),
        "attitude_bias": [math.radians(x) for x in sn.attitude_bias_deg],
        "rate_noise": math.radians(sn.rate_noise_deg_s),
        "rate_bias": [math.radians(x) for x in sn.rate_bias_deg_s],
        "seed": sn.seed,
    }
    if s.thrusters.errors:
        spec["nominal_thrusters"] = thrusters_b(s)  # the allocation flies the table
    if c.law == "external":
        e = c.external
        spec["external"] = {
            "listen": e.address(),
            "realtime": e.realtime,
            "speed": e.speed,
            "timeout": e.timeout_s,
            "wait": e.wait_s,
        }
    return spec


def _law(c) -> str | dict:
    if c.law != "mpc":  # pd, and external (its own field)
        return "pd"
    m = c.mpc
    law = {
        "horizon": m.horizon,
        "attitude_weight": m.attitude_weight_per_rad2,
        "rate_weight": m.rate_weight_s2_per_rad2,
        "propellant_weight": m.propellant_weight_per_g * 1e3,  # per kg
        "terminal_weight": m.terminal_weight,
    }
    if m.max_rate_deg_s is not None:
        law["max_rate"] = math.radians(m.max_rate_deg_s)
    return {"mpc": law}

"""What a scenario will cost the core, judged before it runs (docs/scenario.md, "Cost").

Before the run only what is certain is refused; what depends on the trajectory is followed
during it (the core's fixed-step check of the body's turn per step and its step limit, each
naming the time and the value), and a bound that may be pessimistic is a warning.

The motion the firings make:
- rotation: a net torque τ spins the body up at |I⁻¹ τ| (I falls with the mass). In general only
  an upper bound is known before the run, ω(t) ≤ |ω0| + ∫ |I⁻¹ τ| dt: it adds every firing's
  spin whatever its sign (a later firing may stop a turn, or not once the body tumbles). Where
  the rates follow the torques linearly, the rates are known exactly: ω(t) = ω0 + ∫ I⁻¹ τ dt,
  signs and all. That is so under the thesis's linear model, and under the nonlinear one for a
  body whose principal moments are equal (then ω × Iω = 0 and the gravity gradient's torque is
  0) with no other torque: no control, no valve ramps, no faceted drag or pressure, no dipole;
- orbit: the orbit's angular rate is at most n0 + Δv(t) / R_E, with Δv(t) = ∫ |F| / m dt over
  the thrusters on at once (a large Δv can drop the periapsis to the surface, where the rate is
  highest), and never more than a path grazing the surface can keep: sqrt(2μ/R_E³ + a/R_E), a
  the thrust acceleration; plus π for a hyperbolic flyby.
The adaptive integrators take about C · rtol^(−1/order) steps per radian the fastest motion turns
through, rotation or orbit.

Refused (`check`, raising `Rule` naming the field), each certain:
- thrusters on at once pushing the vehicle beyond 100 m/s² (`motion`: exact per segment);
- rk4 taking more than MAX_RK4_STEPS steps (duration_s / step_s);
- rk4 past its stability limit on the motion known before the run: a step over which the
  initial orbit, or the body at its initial rate or at the peak of an exactly known spin-up,
  turns more than 2√2 rad (RK4's amplification of an oscillation, |R(iθ)|, exceeds 1 for
  θ > 2√2: the solution grows without bound; the rates' own oscillation, the nutation, reaches
  |ω| for the flattest bodies). The core stops a run at the first such step (its run check),
  so the refusal only says so before the run;
- an adaptive run whose max_step_s alone gives more than MAX_ADAPTIVE_STEPS steps, or whose
  exactly known motion needs more than twice the core's step limit (the steps per radian are a
  fit, and the runs take 0.94 to 1.27 times its estimate on tumbling bodies, tests/unit/
  test_cost.py: the run would have to be twice as efficient as the fit to finish);
- a Δv beyond MAX_DELTA_V_M_S where it is known: the rotation known and none at all, so that the
  thrust keeps its inertial direction.
Warned (`warnings`): rk4 steps that turn the initial orbit or the body (known or bounded) more
than 1/100 of a turn, an adaptive estimate beyond MAX_ADAPTIVE_STEPS on a bound, a Δv bound beyond
MAX_DELTA_V_M_S. The gravity-gradient torque is left out of the bounds (it makes the body
librate at the orbit rate; it does not spin it up).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from impulso.constants import G0, MU_EARTH, R_EARTH
from impulso.engine.compile import initial_state, real_thrusters_b
from impulso.errors import CoreMissingError, FieldIssue
from impulso.scenario.issues import Rule
from impulso.scenario.limits import CORE_MAX_STEPS, MAX_DELTA_V_M_S, MAX_THRUST_ACCEL_M_S2

# Adaptive steps per radian of rotation (or of orbit) ≈ C · rtol^(−1/order): fitted to the core's
# dop853 and dopri5 on tumbling bodies (1.7 and 15 steps/rad at rtol 1e-10).
STEPS_PER_RAD = {"dop853": (0.095, 8), "dopri5": (0.151, 5)}
# Beyond this estimate a warning says the run may reach the core's step limit (CORE_MAX_STEPS).
MAX_ADAPTIVE_STEPS = 20_000_000
MAX_RK4_STEPS = 20_000_000
# rk4's fixed step should resolve the motion: at most this fraction of the orbit's period and of
# the rotation's period (2π/ω) at its fastest (a warning beyond it; the core's run check warns
# at the same fraction).
RK4_MAX_STEP_PER_PERIOD = 1.0 / 100.0
# RK4 is unstable on an oscillation of angular frequency λ when λ·h > 2√2 (|R(iθ)|² = 1 − θ⁶/72
# + θ⁸/576 exceeds 1). A body's rates oscillate at up to |ω| (the nutation of the flattest body
# the triangle inequality of the moments allows), so the core stops an rk4 run at the first step
# that turns the body more than 2√2 rad (its run check), and a step beyond it on the known
# motion is refused.
RK4_STABILITY = 2.0 * math.sqrt(2.0)
RK4_MAX_TURN_PER_STEP_RAD = RK4_STABILITY


@dataclass(frozen=True)
class Motion:
    """How fast the vehicle turns and moves over the run: upper bounds, or, where `exact`, the
    rotation as it will be (module docstring)."""

    spin_peak: float  # rad/s: the fastest the body turns (exact or bounded)
    spin_peak_at: float  # s: when
    spin_radians: float  # ∫ ω dt
    spin_from_firings: float  # rad/s the firings add to the peak beyond the initial rate
    orbit_radians: float  # ∫ n dt
    delta_v: float  # m/s, ∫ |F| / m dt over the thrusters on at once: at least the net Δv
    exact: bool  # the rotation is known before the run (rates linear in the torques)
    orbit_rate: float  # rad/s, the orbit's angular rate at the start
    # m/s, |∫ F / m dt| where it is known before the run: the rotation known and none at all,
    # so that the body's forces keep their inertial directions; else None
    delta_v_net: float | None = None


Vec = tuple[float, float, float]


def _cross(p, f) -> Vec:
    return (p[1] * f[2] - p[2] * f[1], p[2] * f[0] - p[0] * f[2], p[0] * f[1] - p[1] * f[0])


def _sum(vs) -> Vec:
    x = y = z = 0.0
    for v in vs:
        x, y, z = x + v[0], y + v[1], z + v[2]
    return (x, y, z)


def _norm(v) -> float:
    return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def _inverse_inertia(sc):
    """torque (body) -> I⁻¹ τ (rad/s², body), at the initial inertia."""
    d = sc.diagonal_inertia()
    if d is not None:  # plain floats: the common case costs no numpy call
        inv = [1.0 / x for x in d]
        return lambda t: (t[0] * inv[0], t[1] * inv[1], t[2] * inv[2])
    inv_m = np.linalg.inv(sc.inertia_b())
    return lambda t: tuple(float(x) for x in inv_m @ np.asarray(t))


def rates_are_linear(s) -> bool:
    """The body rates follow the torques linearly (ω = ω0 + ∫ I⁻¹ τ dt), so the firings' spin
    is known before the run (module docstring)."""
    if s.model.attitude == "thesis_linear":
        return True
    if s.model.attitude != "nonlinear" or s.control is not None:
        return False
    if s.thrusters.ramp_up_s or s.thrusters.ramp_down_s:
        return False
    env = s.environment
    faceted = any(f is not None and f.shape == "facets" for f in (env.drag, env.srp))
    if faceted or (env.magnetic is not None and any(env.magnetic.residual_dipole_A_m2)):
        return False
    moments = np.linalg.eigvalsh(s.spacecraft.inertia_b())
    return bool(moments[-1] - moments[0] <= 1e-12 * moments[-1])


def initial_orbit_rate(s) -> float:
    """The orbit's angular rate at the start, |r × v| / r², rad/s (the circular rate at the
    initial radius when the state needs the core and it is missing)."""
    if s.orbit.circular is None:
        try:
            r, v = initial_state(s)
            return _norm(_cross(r, v)) / (r[0] ** 2 + r[1] ** 2 + r[2] ** 2)
        except CoreMissingError:
            pass
    return 2 * math.pi / s.orbit.local_period()


def _torques_and_forces(s, ids) -> dict[int, tuple[Vec, Vec]]:
    """Per thruster id that fires: (torque about the centre of mass, N·m; force, N), body axes."""
    try:
        table = real_thrusters_b(s)  # cube8 from the core's one copy of the table
    except CoreMissingError:
        table = None
    out = {}
    if table is not None:
        for tid in ids:
            t = table[tid - 1]
            f = tuple(t["thrust"] * x for x in t["direction_b"])
            out[tid] = (_cross(t["position_b"], f), f)
        return out
    # Without the core (schema export, docs): a cube8 thruster sits at a corner, so its torque is
    # at most F times the half-diagonal; summed over the thrusters on, the bound is conservative.
    half_diagonal = 0.5 * math.sqrt(sum(x * x for x in s.spacecraft.size_m))
    for tid in ids:
        thrust = s.thrusters.thrust_of(tid)
        out[tid] = ((thrust * half_diagonal, 0.0, 0.0), (thrust, 0.0, 0.0))
    return out


def motion(s, spans: dict[int, list[tuple[float, float]]]) -> Motion:
    """The motion, from the merged firing spans of each thruster (start, end).

    The mass falls while thrusters with an Isp fire; the acceleration and the spin-up are taken
    at each segment's lowest mass (its end), and ∫ 1/m dt exactly (the rocket equation). Raises
    `Rule` when the thrusters on at once push the vehicle beyond MAX_THRUST_ACCEL_M_S2 (exact)."""
    sc = s.spacecraft
    w0 = tuple(float(w) for w in s.attitude.rate_rad_s)
    spin0 = _norm(w0)
    n0 = initial_orbit_rate(s)
    duration = s.duration_s
    events: dict[float, list[tuple[int, bool]]] = {0.0: [], duration: []}
    for tid, sp in spans.items():
        for a, b in sp:
            events.setdefault(a, []).append((tid, True))
            events.setdefault(b, []).append((tid, False))
    table = _torques_and_forces(s, list(spans)) if spans else {}
    try:
        exact = rates_are_linear(s) and bool(spans)
    except CoreMissingError:
        exact = False
    flow = {}  # kg/s while each thruster fires
    for tid in spans:
        thrust, isp = s.thrusters.thrust_of(tid), s.thrusters.by_id(tid)[1]
        flow[tid] = thrust / (isp * G0) if isp is not None else 0.0
    m0 = sc.mass_kg
    alpha_of = _inverse_inertia(sc) if spans else None  # at the initial inertia
    times = sorted(events)
    active: set[int] = set()
    bound, dv, spin_rad, orbit_rad, peak_accel, at, mass = spin0, 0.0, 0.0, 0.0, 0.0, 0.0, m0
    w, peak, peak_at = w0, spin0, 0.0  # the exact rates (where `exact`) and their largest size
    dv_b = (0.0, 0.0, 0.0)  # ∫ F / m dt in body axes: inertial too while the body never turns
    for a, b in itertools.pairwise(times):
        for tid, starts in sorted(events[a], key=lambda e: e[1]):  # offs first, then ons
            (active.add if starts else active.discard)(tid)
        dt = b - a
        alpha = accel = 0.0
        dw = (0.0, 0.0, 0.0)
        end_mass = mass
        if active:
            mdot = sum(flow[t] for t in active)
            end_mass = mass - mdot * dt
            force = _norm(_sum(table[t][1] for t in active))
            alpha0 = alpha_of(_sum(table[t][0] for t in active))  # I scales with m: α ∝ 1/m
            # ∫ 1/m dt over the segment, the rocket equation's logarithm when the mass falls.
            per_mass = math.log(mass / end_mass) / mdot if mdot > 0 and end_mass > 0 else dt / mass
            accel = force / end_mass
            alpha = _norm(alpha0) * m0 / end_mass
            dw = tuple(x * m0 * per_mass for x in alpha0)
            dv += force * per_mass
            dv_b = tuple(x + y * per_mass for x, y in zip(dv_b, _sum(table[t][1] for t in active)))
            if accel > peak_accel:
                peak_accel, at = accel, (b if mdot > 0 else a)
        if exact:
            w_end = (w[0] + dw[0], w[1] + dw[1], w[2] + dw[2])
            # |ω| is convex along the segment's straight path in ω: the trapezoid, and the peak at an end
            spin_rad += 0.5 * (_norm(w) + _norm(w_end)) * dt
            w = w_end
            if _norm(w) > peak:
                peak, peak_at = _norm(w), b
        else:
            spin_rad += bound * dt + 0.5 * alpha * dt * dt
        bound += _norm(dw)
        # The orbit's angular rate: the initial one plus what the Δv can add (v/r at the surface),
        # but never more than an orbit grazing the surface can sustain: v²/R_E ≤ 2μ/R_E² + accel.
        grazing = math.sqrt(2 * MU_EARTH / R_EARTH**3 + accel / R_EARTH)
        orbit_rad += max(n0, min(n0 + dv / R_EARTH, grazing)) * dt
        mass = end_mass
    if peak_accel > MAX_THRUST_ACCEL_M_S2:
        raise Rule(
            f"at t = {at:g} s the thrusters on push the vehicle at {peak_accel:.4g} m/s² (thrust / mass); "
            f"at most {MAX_THRUST_ACCEL_M_S2:g} m/s² (about 10 g): lower thrust_N or raise spacecraft.mass_kg",
            "firings",
            code="thrust_accel",
            params={"t_s": at, "accel_m_s2": peak_accel, "limit_m_s2": MAX_THRUST_ACCEL_M_S2},
        )
    if dv > 0:
        orbit_rad += math.pi  # a hyperbolic flyby sweeps at most π, fast, near periapsis
    net = _norm(dv_b) if exact and peak == 0.0 else None
    if not exact:
        peak, peak_at = bound, duration
    return Motion(peak, peak_at, spin_rad, max(0.0, peak - spin0), orbit_rad, dv, exact, n0, net)


def _adaptive_steps(s, radians: float) -> float:
    it = s.integrator
    c, order = STEPS_PER_RAD[it.method]
    return c * it.rtol ** (-1.0 / order) * radians


def check(s, m: Motion) -> None:
    """Refuse what is certainly beyond the core (module docstring), naming the cause."""
    if m.delta_v_net is not None and m.delta_v_net > MAX_DELTA_V_M_S:
        raise Rule(
            f"give a Δv of {m.delta_v_net:.4g} m/s (∫ thrust / mass dt: the body never turns, so the thrust keeps its "
            f"direction); at most {MAX_DELTA_V_M_S:g} m/s, ten times the most any spacecraft has made: shorten the "
            "firings or lower thrust_N",
            "firings",
            code="delta_v",
            params={"delta_v_m_s": m.delta_v_net, "limit_m_s": MAX_DELTA_V_M_S},
        )
    it = s.integrator
    if it.method == "rk4":
        _check_rk4(s, m)
        return
    if it.max_step_s is not None:
        capped = s.duration_s / it.max_step_s
        if capped > MAX_ADAPTIVE_STEPS:
            raise Rule(
                f"gives at least {capped:,.0f} steps over duration_s; at most {MAX_ADAPTIVE_STEPS:,}",
                "integrator",
                "max_step_s",
                code="max_step_steps",
                params={"steps": capped, "limit": MAX_ADAPTIVE_STEPS},
            )
    # Known motion only: with firings whose spin is only bounded, the run's own step limit judges.
    known = m.exact or not s.firings
    if not known or s.control is not None:
        return
    steps = _adaptive_steps(s, m.spin_radians + m.orbit_radians)
    if steps <= 2 * CORE_MAX_STEPS:
        return
    need = f"about {steps:,.0f} {it.method} steps, twice the core's limit of {CORE_MAX_STEPS:,} and more"
    if s.firings and m.spin_from_firings > 0.5 * m.spin_peak:
        raise Rule(
            f"spin the vehicle up to {m.spin_peak:.4g} rad/s (at t = {m.spin_peak_at:g} s): {need}; shorten the "
            "firings, fire opposite thrusters together, lower thrust_N or shorten duration_s",
            "firings",
            code="spin_steps",
            params={"rate_rad_s": m.spin_peak, "t_s": m.spin_peak_at, "steps": steps},
        )
    raise Rule(
        f"turning at {m.spin_peak:.3g} rad/s for this long needs {need}: shorten duration_s, "
        "slow attitude.rate_rad_s or loosen integrator.rtol",
        "duration_s",
        code="spin_steps_duration",
        params={"rate_rad_s": m.spin_peak, "steps": steps},
    )


def _check_rk4(s, m: Motion) -> None:
    h = s.integrator.step_s
    steps = s.duration_s / h
    if steps > MAX_RK4_STEPS:
        raise Rule(
            f"rk4 would take {steps:,.0f} steps; at most {MAX_RK4_STEPS:,}",
            "integrator",
            "step_s",
            code="rk4_steps",
            params={"steps": steps, "limit": MAX_RK4_STEPS},
        )
    if m.orbit_rate * h > RK4_STABILITY:
        raise Rule(
            f"must be at most {RK4_STABILITY / m.orbit_rate:.4g} s: over a longer step the initial orbit turns more than "
            f"2√2 rad (it turns at {m.orbit_rate:.4g} rad/s), past rk4's stability",
            "integrator",
            "step_s",
            code="rk4_unstable_orbit",
            params={"limit_s": RK4_STABILITY / m.orbit_rate, "rate_rad_s": m.orbit_rate},
        )
    spin0 = _norm(s.attitude.rate_rad_s)
    rate, when = (m.spin_peak, m.spin_peak_at) if m.exact else (spin0, 0.0)
    if rate * h > RK4_MAX_TURN_PER_STEP_RAD:
        raise Rule(
            f"must be at most {RK4_MAX_TURN_PER_STEP_RAD / rate:.4g} s: at t = {when:g} s the body turns at "
            f"{rate:.4g} rad/s, and over a longer step it turns past rk4's stability (2√2 rad a step), where "
            "the run would stop",
            "integrator",
            "step_s",
            code="rk4_unstable_rotation",
            params={"limit_s": RK4_MAX_TURN_PER_STEP_RAD / rate, "rate_rad_s": rate, "t_s": when},
        )


def warnings(s, m: Motion) -> list[FieldIssue]:
    """What may be too much for the integrator but cannot be known before the run (module
    docstring); each names its field."""
    out: list[FieldIssue] = []
    it = s.integrator
    fraction = 2 * math.pi * RK4_MAX_STEP_PER_PERIOD
    if it.method == "rk4":
        h = it.step_s
        if m.orbit_rate * h > fraction:
            out.append(
                FieldIssue(
                    "integrator.step_s",
                    f"turns the initial orbit {m.orbit_rate * h / (2 * math.pi):.3g} of a revolution a step (more than 1/100): "
                    f"rk4's error grows as the fourth power of that; {fraction / m.orbit_rate:.4g} s or less follows the orbit",
                    "rk4_coarse_orbit",
                    {"turn": m.orbit_rate * h / (2 * math.pi), "limit_s": fraction / m.orbit_rate},
                )
            )
        if m.spin_peak * h > fraction:
            turn = m.spin_peak * h / (2 * math.pi)
            if m.exact or not s.firings:
                reason = (
                    f"at t = {m.spin_peak_at:g} s the body turns at {m.spin_peak:.4g} rad/s, {turn:.3g} of a turn a "
                    f"step (more than 1/100): {fraction / m.spin_peak:.4g} s or less follows the rotation"
                )
                code = "rk4_coarse_rotation"
            else:
                reason = (
                    f"the firings could spin the body up to {m.spin_peak:.4g} rad/s if none undid another (an upper "
                    f"bound), {turn:.3g} of a turn a step: the run warns if a step turns the body more than 1/100 "
                    f"of a turn, and stops past rk4's stability"
                )
                code = "rk4_spin_bound"
            out.append(
                FieldIssue(
                    "integrator.step_s",
                    reason,
                    code,
                    {"rate_rad_s": m.spin_peak, "t_s": m.spin_peak_at, "turn": turn},
                )
            )
    elif s.control is None and not m.exact and s.firings:
        steps = _adaptive_steps(s, m.spin_radians + m.orbit_radians)
        if steps > MAX_ADAPTIVE_STEPS:
            out.append(
                FieldIssue(
                    "firings",
                    f"could spin the vehicle up to {m.spin_peak:.4g} rad/s if none undid another (an upper bound); at that "
                    f"rate {it.method} would need about {steps:,.0f} steps: if the run reaches the core's limit of "
                    f"{CORE_MAX_STEPS:,} it stops there, naming the time and the rate",
                    "spin_steps_bound",
                    {"rate_rad_s": m.spin_peak, "steps": steps, "limit": CORE_MAX_STEPS},
                )
            )
    if s.control is not None:
        c = s.control
        segments = s.duration_s * c.rate_hz * (len(s.thrusters.ids()) + 1)
        if segments > CORE_MAX_STEPS:
            out.append(
                FieldIssue(
                    "control.rate_hz",
                    f"gives up to {segments:,.0f} segments (duration_s × rate_hz × (thrusters + 1): each period and each "
                    f"valve's close), each at least one step: if the run reaches the core's limit of {CORE_MAX_STEPS:,} "
                    "steps it stops there, naming the time",
                    "control_segments_bound",
                    {"segments": segments, "limit": CORE_MAX_STEPS},
                )
            )
    if m.delta_v_net is None and m.delta_v > MAX_DELTA_V_M_S:
        out.append(
            FieldIssue(
                "firings",
                f"could give a Δv of up to {m.delta_v:.4g} m/s (∫ thrust / mass dt over the thrusters on at once, an upper "
                f"bound on the net Δv): beyond {MAX_DELTA_V_M_S:g} m/s, ten times the most any spacecraft has made",
                "delta_v_bound",
                {"delta_v_m_s": m.delta_v, "limit_m_s": MAX_DELTA_V_M_S},
            )
        )
    return out

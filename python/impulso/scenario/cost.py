"""What a scenario will cost the core, estimated before it runs (docs/scenario.md, "Cost").

An adaptive integrator takes about C · rtol^(−1/order) steps per radian the fastest motion
turns through, rotation or orbit. Both grow with the firings:
- rotation: a net torque τ spins the body up at |I⁻¹ τ| (I falls with the mass); the rate
  bound ω(t) = |ω0| + ∫ |I⁻¹ τ| dt adds every firing's spin, whatever its sign (a later firing
  may stop a turn, or not once the body tumbles);
- orbit: the orbit's angular rate is at most n0 + Δv(t) / R_E, with Δv(t) = ∫ |F| / m dt
  (a large Δv can drop the periapsis to the surface, where the rate is highest), and never
  more than a path grazing the surface can keep: sqrt(2μ/R_E³ + a/R_E), a the thrust
  acceleration; plus π for a hyperbolic flyby.
The estimate ignores the gravity-gradient torque (it makes the body librate at the orbit rate,
it does not spin it up). `check` raises `Rule` naming the cause when the estimate is over the
limit, so that an accepted scenario runs within the core's step limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from impulso.constants import G0, MU_EARTH, R_EARTH
from impulso.scenario.issues import Rule
from impulso.scenario.limits import MAX_DELTA_V_M_S, MAX_THRUST_ACCEL_M_S2

# Adaptive steps per radian of rotation (or of orbit) ≈ C · rtol^(−1/order): fitted to the core's
# dop853 and dopri5 on tumbling bodies (1.7 and 15 steps/rad at rtol 1e-10). The estimate keeps
# accepted runs well inside the core's 50,000,000-step limit (about 1 µs per step).
STEPS_PER_RAD = {"dop853": (0.095, 8), "dopri5": (0.151, 5)}
MAX_ADAPTIVE_STEPS = 20_000_000
MAX_RK4_STEPS = 20_000_000
# rk4's fixed step must resolve the motion: at most this fraction of the orbit's period and of
# the rotation's period (2π/ω) at its fastest.
RK4_MAX_STEP_PER_PERIOD = 1.0 / 100.0


@dataclass(frozen=True)
class Motion:
    """Upper bounds on how fast the vehicle turns and moves over the run."""

    spin_peak: float  # rad/s, the initial rate plus what the firings can add
    spin_radians: float  # ∫ ω dt
    spin_from_firings: float  # rad/s the firings can add
    orbit_radians: float  # ∫ n dt
    delta_v: float  # m/s, ∫ |F| / m dt over every firing


Vec = tuple[float, float, float]


def _cross(p, f) -> Vec:
    return (p[1] * f[2] - p[2] * f[1], p[2] * f[0] - p[0] * f[2], p[0] * f[1] - p[1] * f[0])


def _sum(vs) -> Vec:
    x = y = z = 0.0
    for v in vs:
        x, y, z = x + v[0], y + v[1], z + v[2]
    return (x, y, z)


def _angular_acceleration(sc, scale: float):
    """torque (body) -> |I⁻¹ τ|, rad/s², for the inertia at `scale` times its initial value."""
    d = sc.diagonal_inertia()
    if d is not None:  # plain floats: the common case costs no numpy call
        inv = [1.0 / (scale * x) for x in d]
        return lambda t: math.sqrt(sum((ti * ii) ** 2 for ti, ii in zip(t, inv)))
    inv_m = np.linalg.inv(sc.inertia_b() * scale)
    return lambda t: float(np.linalg.norm(inv_m @ np.asarray(t)))


def _torques_and_forces(s, ids) -> dict[int, tuple[Vec, Vec]]:
    """Per thruster id that fires: (torque about the centre of mass, N·m; force, N), body axes."""
    from impulso.errors import CoreMissingError
    from impulso.scenario.compile import real_thrusters_b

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
    """Bounds on the motion, from the merged firing spans of each thruster (start, end).

    The mass falls while thrusters with an Isp fire; the acceleration and the spin-up are taken
    at each segment's lowest mass (its end), and Δv = ∫ F/m dt exactly (the rocket equation)."""
    sc = s.spacecraft
    spin0 = math.sqrt(sum(w * w for w in s.attitude.rate_rad_s))
    n0 = 2 * math.pi / s.orbit.local_period()
    duration = s.duration_s
    events: dict[float, list[tuple[int, bool]]] = {0.0: [], duration: []}
    for tid, sp in spans.items():
        for a, b in sp:
            events.setdefault(a, []).append((tid, True))
            events.setdefault(b, []).append((tid, False))
    table = _torques_and_forces(s, list(spans)) if spans else {}
    flow = {}  # kg/s while each thruster fires
    for tid in spans:
        thrust, isp = s.thrusters.thrust_of(tid), s.thrusters.by_id(tid)[1]
        flow[tid] = thrust / (isp * G0) if isp is not None else 0.0
    m0 = sc.mass_kg
    alpha_of = _angular_acceleration(sc, 1.0) if spans else None  # at the initial inertia
    times = sorted(events)
    active: set[int] = set()
    spin, dv, spin_rad, orbit_rad, peak_accel, at, mass = spin0, 0.0, 0.0, 0.0, 0.0, 0.0, m0
    for a, b in zip(times[:-1], times[1:]):
        for tid, starts in sorted(events[a], key=lambda e: e[1]):  # offs first, then ons
            (active.add if starts else active.discard)(tid)
        dt = b - a
        alpha = accel = dspin = 0.0
        end_mass = mass
        if active:
            mdot = sum(flow[t] for t in active)
            end_mass = mass - mdot * dt
            force = math.hypot(*_sum(table[t][1] for t in active))
            alpha0 = alpha_of(_sum(table[t][0] for t in active))  # I scales with m: α ∝ 1/m
            # ∫ 1/m dt over the segment, the rocket equation's logarithm when the mass falls.
            per_mass = math.log(mass / end_mass) / mdot if mdot > 0 and end_mass > 0 else dt / mass
            accel = force / end_mass
            alpha = alpha0 * m0 / end_mass
            dspin = alpha0 * m0 * per_mass
            dv += force * per_mass
            if accel > peak_accel:
                peak_accel, at = accel, (b if mdot > 0 else a)
        spin_rad += spin * dt + 0.5 * alpha * dt * dt
        spin += dspin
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
        )
    if dv > 0:
        orbit_rad += math.pi  # a hyperbolic flyby sweeps at most π, fast, near periapsis
    return Motion(spin, spin_rad, spin - spin0, orbit_rad, dv)


def check(s, m: Motion) -> None:
    """Reject a scenario the core would take too many steps over, or whose firings give an
    unphysical Δv, naming the cause."""
    _check_steps(s, m)
    if m.delta_v > MAX_DELTA_V_M_S:
        raise Rule(
            f"give a Δv of up to {m.delta_v:.4g} m/s (∫ thrust / mass dt); at most {MAX_DELTA_V_M_S:g} m/s, ten "
            "times the most any spacecraft has made: shorten the firings or lower thrust_N",
            "firings",
        )


def _check_steps(s, m: Motion) -> None:
    it = s.integrator
    if it.method == "rk4":
        steps = s.duration_s / it.step_s
        if steps > MAX_RK4_STEPS:
            raise Rule(f"rk4 would take {steps:,.0f} steps; at most {MAX_RK4_STEPS:,}", "integrator", "step_s")
        limit = s.orbit.local_period() * RK4_MAX_STEP_PER_PERIOD
        if it.step_s > limit:
            raise Rule(
                f"must be at most {limit:.4g} s (1/100 of the orbit's period) for rk4 to follow the orbit",
                "integrator",
                "step_s",
            )
        if m.spin_peak > 0:
            limit = 2 * math.pi / m.spin_peak * RK4_MAX_STEP_PER_PERIOD
            if it.step_s > limit:
                raise Rule(
                    f"must be at most {limit:.4g} s (1/100 of a turn at {m.spin_peak:.4g} rad/s, the fastest "
                    "the vehicle can spin with these firings) for rk4 to follow the rotation",
                    "integrator",
                    "step_s",
                )
        return
    c, order = STEPS_PER_RAD[it.method]
    per_rad = c * it.rtol ** (-1.0 / order)
    steps = per_rad * (m.spin_radians + m.orbit_radians)
    if it.max_step_s is not None:
        capped = s.duration_s / it.max_step_s
        if capped > MAX_ADAPTIVE_STEPS:
            raise Rule(
                f"gives at least {capped:,.0f} steps over duration_s; at most {MAX_ADAPTIVE_STEPS:,}",
                "integrator",
                "max_step_s",
            )
    if steps <= MAX_ADAPTIVE_STEPS:
        return
    need = f"about {steps:,.0f} {it.method} steps (at most {MAX_ADAPTIVE_STEPS:,})"
    spin0 = m.spin_peak - m.spin_from_firings
    # With the acceleration and Δv bounds the orbit alone stays far below the limit (30 days
    # grazing at 10 g: 1e4 rad); the rotation is what runs away.
    from_firings = m.spin_radians - spin0 * s.duration_s
    if from_firings > 0.5 * (m.spin_radians + m.orbit_radians):
        raise Rule(
            f"spin the vehicle up to {m.spin_peak:.4g} rad/s: {need}; shorten the firings, "
            "fire opposite thrusters together, lower thrust_N or shorten duration_s",
            "firings",
        )
    raise Rule(
        f"turning at {spin0:.3g} rad/s for this long needs {need}: shorten duration_s, "
        "slow attitude.rate_rad_s or loosen integrator.rtol",
        "duration_s",
    )

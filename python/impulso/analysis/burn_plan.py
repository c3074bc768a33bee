"""Burn planning: from an orbit target to a controlled 6-DOF manoeuvre (docs/plan.md).

`plan(scenario, target)` finds the impulse that meets the target on the scenario's initial
orbit (two-body: vis-viva for the size, a rotation of the velocity for the plane), when to give
it (at once, at perigee, at apogee or at a node), the body axis the thrusters push along best
with no torque, and how long they must push (Tsiolkovsky). It writes that as `control` modes,
a `point` from the start (the slew) and a `burn` centred on the impulse's time, and
`simulate_plan` flies them and measures what was achieved.
"""

from __future__ import annotations

import copy
import math
from dataclasses import asdict, dataclass, field

import numpy as np

from impulso.constants import G0, MU_EARTH, R_EARTH
from impulso.engine.compile import initial_state
from impulso.engine.layout import AXIS_B, Layout, layout_of, max_along
from impulso.errors import FieldIssue, ScenarioError
from impulso.native import core
from impulso.scenario import Scenario
from impulso.scenario.control import BURN_MAX_DV_M_S
from impulso.simulate import simulate

TARGETS = {
    "delta_a_m": "a change of the semi-major axis, m",
    "apogee_km": "the apogee height, km (set at perigee)",
    "perigee_km": "the perigee height, km (set at apogee)",
    "delta_i_deg": "a change of the inclination, deg (at a node)",
    "dv_eci_m_s": "a Δv vector in ECI, m/s, at --at-s",
}
# Settling after the burn before the run ends, s; the alignment a burn waits for, deg.
SETTLE_S = 30.0
MAX_DV_M_S = BURN_MAX_DV_M_S
ALIGN_DEG = 2.0


@dataclass
class Target:
    kind: str
    value: float | list[float]
    at_s: float | None = None

    @classmethod
    def parse(cls, text: str, at_s: float | None = None) -> Target:
        """`delta_a_m=100`, `apogee_km=520`, `dv_eci_m_s=0.1,0,0` (with `at_s`)."""
        key, sep, raw = text.partition("=")
        key = key.strip()
        if not sep or key not in TARGETS:
            raise _bad(
                "--target", f"must be KEY=VALUE with KEY one of {', '.join(TARGETS)} (got {text!r})"
            )
        try:
            nums = [float(x) for x in raw.split(",")]
        except ValueError:
            raise _bad("--target", f"{key}: {raw!r} is not a number") from None
        if not all(math.isfinite(x) for x in nums):
            raise _bad("--target", f"{key}: must be finite")
        if key == "dv_eci_m_s":
            if len(nums) != 3:
                raise _bad("--target", "dv_eci_m_s takes three numbers, x,y,z")
            if at_s is None:
                raise _bad("--at-s", "dv_eci_m_s needs the time of the impulse")
            if not math.hypot(*nums) > 0:
                raise _bad("--target", "dv_eci_m_s must not be zero")
            return cls(key, nums, at_s)
        if len(nums) != 1:
            raise _bad("--target", f"{key} takes one number")
        if nums[0] == 0 and key in ("delta_a_m", "delta_i_deg"):
            raise _bad("--target", f"{key} must not be zero: there is nothing to do")
        return cls(key, nums[0], at_s)


@dataclass
class Plan:
    target: Target
    # The impulse: when (s), its Δv in ECI (m/s), and where the burn points.
    impulse_at_s: float
    dv_eci_m_s: list[float]
    dv_m_s: float
    toward: str  # velocity, anti_velocity or inertial
    direction_eci: list[float]
    # The burn as flown: the body axis, the force along it with no torque, start and length.
    axis: str
    force_N: float
    isp_s: float | None
    burn_start_s: float
    burn_s: float
    slew_s: float
    propellant_tsiolkovsky_kg: float
    scenario: object = field(repr=False)
    # The control loop the plan flies with: rate_hz, bandwidth_hz, damping.
    loop: tuple[float, float, float] = (10.0, 0.05, 0.9)

    def to_dict(self) -> dict:
        d = asdict(self)
        d.pop("scenario")
        d.pop("loop")
        return d


def _bad(where: str, why: str) -> ScenarioError:
    return ScenarioError(FieldIssue(where, why))


# ---------------------------------------------------------------- two-body geometry


def _core():
    return core()


def _state_at(el: dict, t: float) -> tuple[np.ndarray, np.ndarray]:
    """The two-body state `t` seconds after the elements `el` (the core's state_to_elements)."""
    a, e = el["a"], el["e"]
    n = math.sqrt(MU_EARTH / a**3)
    nu0 = el["nu"] if not el["circular"] else el["arg_latitude"]
    ecc0 = 2 * math.atan2(
        math.sqrt(1 - e) * math.sin(nu0 / 2), math.sqrt(1 + e) * math.cos(nu0 / 2)
    )
    m = ecc0 - e * math.sin(ecc0) + n * t
    ecc = m
    for _ in range(50):  # Newton on Kepler's equation
        step = (ecc - e * math.sin(ecc) - m) / (1 - e * math.cos(ecc))
        ecc -= step
        if abs(step) < 1e-14:
            break
    nu = 2 * math.atan2(math.sqrt(1 + e) * math.sin(ecc / 2), math.sqrt(1 - e) * math.cos(ecc / 2))
    argp = el["argp"] if not el["circular"] else 0.0
    r, v = _core().keplerian_to_state(MU_EARTH, a, e, el["i"], el["raan"], argp, nu)
    return np.array(r), np.array(v)


def _next_time(el: dict, after: float, angle_of, goal: float) -> float:
    """The first time after `after` at which `angle_of(r, v)` passes `goal` (mod 2π)."""
    period = 2 * math.pi * math.sqrt(el["a"] ** 3 / MU_EARTH)
    step = period / 720
    wrap = lambda x: (x - goal + math.pi) % (2 * math.pi) - math.pi  # noqa: E731
    t0, f0 = after, wrap(angle_of(*_state_at(el, after)))
    for _ in range(2 * 720):
        t1 = t0 + step
        f1 = wrap(angle_of(*_state_at(el, t1)))
        if f0 <= 0 < f1 and f1 - f0 < math.pi:  # rising through the goal, not the wrap
            for _ in range(60):  # bisection to the microsecond
                tm = 0.5 * (t0 + t1)
                fm = wrap(angle_of(*_state_at(el, tm)))
                t0, t1 = (tm, t1) if fm <= 0 else (t0, tm)
                if t1 - t0 < 1e-6:
                    break
            return 0.5 * (t0 + t1)
        t0, f0 = t1, f1
    raise _bad("--target", "the orbit never reaches the point the burn needs")


def _true_anomaly(r, v) -> float:
    h = np.cross(r, v)
    e_vec = np.cross(v, h) / MU_EARTH - r / np.linalg.norm(r)
    if np.linalg.norm(e_vec) < 1e-9:
        return 0.0
    cos_nu = np.dot(e_vec, r) / (np.linalg.norm(e_vec) * np.linalg.norm(r))
    nu = math.acos(max(-1.0, min(1.0, cos_nu)))
    return nu if np.dot(r, v) >= 0 else 2 * math.pi - nu


def _arg_latitude(r, v) -> float:
    h = np.cross(r, v)
    node = np.cross([0.0, 0.0, 1.0], h)
    if np.linalg.norm(node) < 1e-9 * np.linalg.norm(h):
        raise _bad(
            "--target", "delta_i_deg: an equatorial orbit has no node; give dv_eci_m_s instead"
        )
    node /= np.linalg.norm(node)
    u = math.acos(max(-1.0, min(1.0, np.dot(node, r) / np.linalg.norm(r))))
    return u if r[2] >= 0 else 2 * math.pi - u


def _tangential(r, v, a_new: float) -> float:
    """The Δv along the velocity that makes the semi-major axis `a_new` at (r, v) (vis-viva)."""
    rn = np.linalg.norm(r)
    if a_new <= R_EARTH:
        raise _bad(
            "--target", f"the semi-major axis would be {a_new / 1e3:.6g} km, inside the Earth"
        )
    v_new_sq = MU_EARTH * (2 / rn - 1 / a_new)
    if v_new_sq <= 0:
        raise _bad("--target", "no tangential burn there reaches that orbit (it would escape)")
    return math.sqrt(v_new_sq) - np.linalg.norm(v)


def _inclination(r, v) -> float:
    h = np.cross(r, v)
    return math.acos(h[2] / np.linalg.norm(h))


def _plane_change(r, v, delta_i: float) -> np.ndarray:
    """The Δv that turns the velocity about the radius so the inclination changes by delta_i."""
    r_hat = r / np.linalg.norm(r)
    i0 = _inclination(r, v)

    def turned(angle):
        k = r_hat
        return (
            v * math.cos(angle)
            + np.cross(k, v) * math.sin(angle)
            + k * np.dot(k, v) * (1 - math.cos(angle))
        )

    # At a node a turn by δ changes the inclination by ±δ; take the sign that goes the right way.
    best = min(
        (turned(s * abs(delta_i)) for s in (1, -1)),
        key=lambda w: abs(_inclination(r, w) - i0 - delta_i),
    )
    return best - v


# ---------------------------------------------------------------- the burn


def best_axis(lay: Layout) -> tuple[str, float]:
    """The body axis the thrusters push along hardest with no torque, and that force, N."""
    pushes = {name: max_along(lay.f_b, d, free_of=lay.tau_b) for name, d in AXIS_B.items()}
    name = max(pushes, key=lambda k: pushes[k])
    if pushes[name] <= 0:
        raise _bad(
            "thrusters",
            "no body axis the layout can push along without turning the body: it cannot burn",
        )
    return name, pushes[name]


def _effective_isp(lay: Layout, axis: str) -> float | None:
    """The thrust-weighted Isp of the thrusters with a component along the axis (None: no propellant use)."""
    use = lay.direction_b @ AXIS_B[axis] > 1e-9
    if np.all(np.isnan(lay.isp[use])):
        return None
    thrust, isp = lay.thrust[use], np.nan_to_num(lay.isp[use], nan=np.inf)
    return float(np.sum(thrust) / np.sum(thrust / isp))


def _burn_time(mass: float, dv: float, force: float, isp: float | None) -> tuple[float, float]:
    """(burn time, s; propellant, kg) for `dv` at constant `force` (Tsiolkovsky when an Isp is given)."""
    if isp is None:
        return mass * dv / force, 0.0
    burnt = mass * (1 - math.exp(-dv / (isp * G0)))
    return burnt * isp * G0 / force, burnt


def _slew_time(lay: Layout, inertia_b: np.ndarray, gains_wn: float, zeta: float) -> float:
    """Time to turn the body half round and settle: bang-bang on the weakest axis, plus the loop's
    settling, 2 √(π I / τ) + 8 / (ζ ωn)."""
    inertia = np.diag(inertia_b)
    weakest = min(max_along(lay.tau_b, d) / inertia[k // 2] for k, d in enumerate(AXIS_B.values()))
    if weakest <= 0:
        raise _bad(
            "thrusters", "the layout cannot turn the body about every axis: it cannot point a burn"
        )
    return 2 * math.sqrt(math.pi / weakest) + 8 / (zeta * gains_wn)


def plan(scenario, target: Target) -> Plan:
    """The manoeuvre that meets `target` from the scenario's initial orbit."""
    s = scenario
    r0, v0 = (np.array(x, float) for x in initial_state(s))
    el = _core().state_to_elements(MU_EARTH, list(r0), list(v0))
    if el["kind"] != "elliptic":
        raise _bad("orbit", "burn planning needs a closed orbit")
    control = s.control
    rate_hz = control.rate_hz if control else 10.0
    bandwidth_hz, zeta = (
        (control.gains.bandwidth_hz, control.gains.damping) if control else (0.05, 0.9)
    )
    wn = 2 * math.pi * bandwidth_hz
    lay = layout_of(s)
    axis, force = best_axis(lay)
    isp = _effective_isp(lay, axis)
    ready = _slew_time(lay, s.spacecraft.inertia_b(), wn, zeta)
    mass = s.spacecraft.mass_kg

    def impulse_at(t: float):
        """(Δv vector, toward, direction) of the impulse given at t."""
        r, v = _state_at(el, t)
        if target.kind == "delta_a_m":
            dv = _tangential(r, v, el["a"] + target.value)
        elif target.kind in ("apogee_km", "perigee_km"):
            other = R_EARTH + target.value * 1e3
            dv = _tangential(r, v, 0.5 * (np.linalg.norm(r) + other))
        elif target.kind == "delta_i_deg":
            vec = _plane_change(r, v, math.radians(target.value))
            return vec, "inertial"
        else:
            vec = np.array(target.value, float)
            return vec, "inertial"
        return dv * v / np.linalg.norm(v), "velocity" if dv > 0 else "anti_velocity"

    # A first pass for the burn's length, then the time: the burn is centred on the impulse,
    # which comes once the body has turned.
    t_imp = ready
    for _ in range(3):
        vec, toward = impulse_at(t_imp)
        burn, _ = _burn_time(mass, float(np.linalg.norm(vec)), force, isp)
        earliest = ready + burn / 2
        if target.kind == "dv_eci_m_s":
            if target.at_s < earliest:
                raise _bad(
                    "--at-s",
                    f"is too soon: the slew and half the {burn:.4g} s burn need {earliest:.4g} s",
                )
            t_imp = target.at_s
        elif target.kind == "apogee_km" and not el["circular"]:
            t_imp = _next_time(el, earliest, _true_anomaly, 0.0)
        elif target.kind == "perigee_km" and not el["circular"]:
            t_imp = _next_time(el, earliest, _true_anomaly, math.pi)
        elif target.kind == "delta_i_deg":
            t_imp = min(
                _next_time(el, earliest, _arg_latitude, 0.0),
                _next_time(el, earliest, _arg_latitude, math.pi),
            )
        else:
            t_imp = earliest
    vec, toward = impulse_at(t_imp)
    dv = float(np.linalg.norm(vec))
    if toward == "inertial" and target.kind == "delta_i_deg":
        # A push held fixed in ECI over an arc of the orbit turns the plane by sinc(nT/2) of an
        # impulse's worth: ask for that much more.
        n = math.sqrt(MU_EARTH / el["a"] ** 3)
        for _ in range(5):
            burn, _ = _burn_time(mass, dv, force, isp)
            x = n * burn / 2
            dv = float(np.linalg.norm(vec)) / (math.sin(x) / x if x > 0 else 1.0)
    p = Plan(
        target=target,
        impulse_at_s=t_imp,
        dv_eci_m_s=vec.tolist(),
        dv_m_s=dv,
        toward=toward,
        direction_eci=(vec / np.linalg.norm(vec)).tolist(),
        axis=axis,
        force_N=force,
        isp_s=isp,
        burn_start_s=0.0,
        burn_s=0.0,
        slew_s=ready,
        propellant_tsiolkovsky_kg=0.0,
        scenario=None,
    )
    return with_dv(p, s, dv, (rate_hz, bandwidth_hz, zeta))


def with_dv(p: Plan, s, dv: float, loop: tuple[float, float, float]) -> Plan:
    """The plan `p` with its burn giving `dv`, still centred on the impulse's time."""
    mass = s.spacecraft.mass_kg
    if dv > MAX_DV_M_S:
        raise _bad(
            "--target", f"needs a Δv of {dv:.6g} m/s, more than one burn gives ({MAX_DV_M_S:g} m/s)"
        )
    burn, burnt = _burn_time(mass, dv, p.force_N, p.isp_s)
    if burnt > mass - 1e-3:
        raise _bad("--target", f"needs {burnt:.4g} kg of propellant, more than the spacecraft has")
    start = p.impulse_at_s - burn / 2
    if start < 0:
        raise _bad("--target", "the burn would have to start before the run does")
    planned = _planned_scenario(s, p.axis, p.toward, p.direction_eci, dv, start, burn, *loop)
    q = copy.copy(p)
    q.dv_m_s, q.burn_start_s, q.burn_s, q.propellant_tsiolkovsky_kg, q.scenario = (
        dv,
        start,
        burn,
        burnt,
        planned,
    )
    q.loop = loop
    return q


def fly(
    scenario, target: Target, *, simulate_fn=None, tolerance: float = 1e-3, corrections: int = 2
):
    """Plan, fly in 6-DOF, and where the finite burn missed by more than `tolerance` of the
    change asked (an arc of the orbit, a slew's cosine loss), scale the Δv by what it missed and
    fly again, at most `corrections` times. Returns (plan, result, achieved figures)."""
    run = simulate_fn or simulate
    p = plan(scenario, target)
    result = run(p.scenario)
    figures = achieved(p, result)
    for k in range(corrections):
        if target.kind == "dv_eci_m_s" or figures["relative_error"] <= tolerance:
            break
        got, asked = figures["change_achieved"], figures["change_asked"]
        if not (got and got * asked > 0):
            break
        p = with_dv(p, scenario, p.dv_m_s * asked / got, p.loop)
        result = run(p.scenario)
        figures = achieved(p, result)
        figures["corrections"] = k + 1
    return p, result, figures


def _planned_scenario(s, axis, toward, direction, dv, start, burn, rate_hz, bandwidth_hz, zeta):
    d = s.model_dump(mode="json")
    pointing = {"axis_b": AXIS_B[axis].tolist(), "toward": toward, "direction_eci": direction}
    d["name"] = f"{s.name} (planned)"
    d["duration_s"] = start + burn + SETTLE_S
    rows = d["duration_s"] / d["output_step_s"]
    if rows > 20_000:  # a plan's run is for its figures: a row a second is plenty
        d["output_step_s"] = max(d["output_step_s"], d["duration_s"] / 20_000)
    control = copy.deepcopy(d.get("control") or {})
    control.update(
        rate_hz=rate_hz,
        gains=control.get("gains") or {"bandwidth_hz": bandwidth_hz, "damping": zeta},
        modes=[
            {"at_s": 0.0, "mode": "point", **pointing},
            {
                "at_s": round(start, 6),
                "mode": "burn",
                **pointing,
                "dv_m_s": dv,
                "align_deg": ALIGN_DEG,
            },
        ],
    )
    d["control"] = control
    d["model"] = {"attitude": "nonlinear"}
    return Scenario.from_dict(d)


# ---------------------------------------------------------------- what was achieved


def achieved(p: Plan, result) -> dict:
    """The target's quantity after the run, against the asked one."""
    el0, el1 = result.elements(0), result.elements(len(result) - 1)
    kind = p.target.kind
    mean = result.mean_elements()
    note = ""
    if kind == "delta_a_m":
        got = mean["delta_a_m"] if mean else el1["a"] - el0["a"]
        note = "mean (the zonal motion averaged)" if mean else "osculating"
    elif kind == "apogee_km":
        got = (el1["apoapsis"] - R_EARTH) / 1e3
    elif kind == "perigee_km":
        got = (el1["periapsis"] - R_EARTH) / 1e3
    elif kind == "delta_i_deg":
        got = math.degrees(el1["i"] - el0["i"])
    else:
        got = list(result.summary["delta_v_eci_m_s"])
    if kind == "dv_eci_m_s":
        want = np.array(p.target.value, float)
        error = float(np.linalg.norm(np.array(got) - want) / np.linalg.norm(want))
    else:
        want = p.target.value
        # Heights are judged by the change they ask for, not by the height itself.
        base = {
            "apogee_km": (el0["apoapsis"] - R_EARTH) / 1e3,
            "perigee_km": (el0["periapsis"] - R_EARTH) / 1e3,
        }
        asked = want - base.get(kind, 0.0)
        error = abs(got - want) / abs(asked) if asked else float("inf")
        change = got - base.get(kind, 0.0)
        if kind in ("apogee_km", "perigee_km", "delta_i_deg") and (
            mean or result.problem.get("zonal_degree", 0) >= 2
        ):
            note = "osculating: J2's short-period swing is in it"
    if kind == "dv_eci_m_s":
        asked = change = None
    return {
        "target": {p.target.kind: p.target.value},
        "achieved": got,
        "relative_error": error,
        "change_asked": asked,
        "change_achieved": change,
        "corrections": 0,
        "note": note,
        "propellant_kg": result.summary["propellant_kg"],
        "propellant_tsiolkovsky_kg": p.propellant_tsiolkovsky_kg,
        "impulsive_dv_m_s": p.dv_m_s,
        "burn": {
            "axis_b": p.axis,
            "force_N": p.force_N,
            "start_s": p.burn_start_s,
            "duration_s": p.burn_s,
            "toward": p.toward,
            "direction_eci": p.direction_eci,
        },
    }

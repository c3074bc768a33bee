"""What a thruster layout can do (docs/layouts.md): pure functions of its thrusters.

The geometry and the linear programmes; the report of every figure (`analyse`) is
`impulso.analysis.layout`'s. Here, below the scenario's checks, because the controller's
controllability check (engine/checks.py) asks `unreached_axes` of the layout.

With the valve duties `u ∈ [0, 1]ⁿ`, the torque is `tau_b = T u` and the force `f_b = F u`, the
columns of `T` and `F` being each thruster's torque `p × f` and force `f` at full thrust, about the
centre of mass in body axes. The attainable sets are the images of the unit cube: zonotopes, the
sums of the segments `[0, t_k]`. Everything below is either exact geometry of those zonotopes
(vertices from the generators' planes, volume by Shephard's sum of determinants, the inscribed
ball from the facet normals) or a small linear programme on `u`, solved by the core's dual
simplex (`_core.linprog`: a vertex of the optimal face, rows met to 1e-10).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from impulso.constants import G0
from impulso.engine.compile import real_thrusters_b, thrusters_b
from impulso.errors import FieldIssue, ScenarioError
from impulso.native import core

AXES = ("+x", "-x", "+y", "-y", "+z", "-z")
AXIS_B = dict(
    zip(
        AXES, np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    )
)
# Decisions (an axis reached, a torque cancelled) compare figures with TOL times the set's scale:
# the LPs run on columns scaled to unit length with a feasibility tolerance of 1e-10, summed over
# at most 64 columns (6.4e-9); the exact geometry rounds at n·1e-16.
TOL = 1e-8
ANGLE_TOL = 1e-9  # rad: generators closer in direction than this are taken as parallel


# ---------------------------------------------------------------- the layout


@dataclass(frozen=True, eq=False)
class Layout:
    """Thrusters about the centre of mass, body axes: one row each, numbered by `ids`."""

    ids: tuple[int, ...]
    position_b: np.ndarray  # (n, 3), m
    direction_b: np.ndarray  # (n, 3), unit
    thrust: np.ndarray  # (n,), N
    isp: np.ndarray  # (n,), s; NaN where no propellant is used

    @classmethod
    def from_thrusters(cls, thrusters: list[dict], ids: list[int] | None = None) -> Layout:
        """From dicts with `position_b`, `direction_b`, `thrust`, `isp` (compile.thrusters_b's form)."""
        ids = list(ids) if ids is not None else list(range(1, len(thrusters) + 1))
        if not thrusters:
            raise ScenarioError(
                FieldIssue("thrusters", "the layout has no thrusters: nothing to analyse")
            )
        issues = []
        for tid, t in zip(ids, thrusters):
            thrust, d = float(t["thrust"]), np.asarray(t["direction_b"], float)
            if not (np.isfinite(thrust) and thrust > 0):
                issues.append(
                    FieldIssue(
                        f"thrusters[{tid}].thrust_N", f"must be greater than 0 (got {thrust:g})"
                    )
                )
            if not (np.all(np.isfinite(d)) and np.linalg.norm(d) > 0):
                issues.append(
                    FieldIssue(f"thrusters[{tid}].direction", "must be a finite, non-zero vector")
                )
            if not np.all(np.isfinite(np.asarray(t["position_b"], float))):
                issues.append(FieldIssue(f"thrusters[{tid}].position_m", "must be finite"))
        if issues:
            raise ScenarioError(issues)
        d = np.array([t["direction_b"] for t in thrusters], float)
        return cls(
            ids=tuple(ids),
            position_b=np.array([t["position_b"] for t in thrusters], float),
            direction_b=d / np.linalg.norm(d, axis=1, keepdims=True),
            thrust=np.array([t["thrust"] for t in thrusters], float),
            isp=np.array([np.nan if t.get("isp") is None else t["isp"] for t in thrusters], float),
        )

    @property
    def n(self) -> int:
        return len(self.ids)

    @property
    def f_b(self) -> np.ndarray:
        """(3, n): each thruster's force at full thrust, N."""
        return (self.direction_b * self.thrust[:, None]).T

    @property
    def tau_b(self) -> np.ndarray:
        """(3, n): each thruster's torque about the centre of mass at full thrust, N·m."""
        return np.cross(self.position_b, self.f_b.T).T

    @property
    def mass_flow(self) -> np.ndarray:
        """(n,): propellant flow at full thrust, kg/s (0 where no Isp is given)."""
        return np.where(
            np.isnan(self.isp), 0.0, self.thrust / (np.nan_to_num(self.isp, nan=1.0) * G0)
        )


def layout_of(scenario, real: bool = False) -> Layout:
    """The scenario's thrusters as the engine resolves them, gaps in custom ids left out: the
    table (compile.thrusters_b, what the allocation uses), or with `real` the hardware
    (compile.real_thrusters_b: `thrusters.errors` applied; a thruster at −100 % is left out)."""
    resolved = (real_thrusters_b if real else thrusters_b)(scenario)
    ids = [
        i for i in sorted(scenario.thrusters.ids()) if not (real and resolved[i - 1]["thrust"] == 0)
    ]
    return Layout.from_thrusters([resolved[i - 1] for i in ids], ids)


# ---------------------------------------------------------------- zonotope geometry


def _scale(g: np.ndarray) -> float:
    return float(np.max(np.linalg.norm(g, axis=0), initial=0.0))


def rank(g: np.ndarray) -> int:
    s = _scale(g)
    return 0 if s == 0 else int(np.linalg.matrix_rank(g / s, tol=TOL))


def plane_normals(g: np.ndarray) -> np.ndarray:
    """Unit normals of the planes spanned by pairs of non-parallel generators, one per plane
    (up to sign): for a full-rank zonotope these are its facet normals (each gives a facet pair)."""
    cols = g.T[np.linalg.norm(g, axis=0) > TOL * _scale(g)]
    if len(cols) < 2:
        return np.zeros((0, 3))
    i, j = np.triu_indices(len(cols), 1)
    c = np.cross(cols[i], cols[j])
    size = np.linalg.norm(c, axis=1)
    keep = size > TOL * np.linalg.norm(cols[i], axis=1) * np.linalg.norm(cols[j], axis=1)
    c = c[keep] / size[keep, None]
    # One sign per plane (first clearly non-zero component positive), then duplicates merged.
    first = np.argmax(np.abs(c) > 1e-6, axis=1)
    c *= np.sign(c[np.arange(len(c)), first])[:, None]
    _, idx = np.unique(np.round(c, 9), axis=0, return_index=True)
    return c[np.sort(idx)]


def vertex_duties(g: np.ndarray) -> np.ndarray:
    """(m, n) 0/1 duties whose images `g @ u` are the zonotope's vertices, exactly.

    A vertex is where a direction `w` is supported: `u_k = 1` where `w · g_k > 0`. The sign
    pattern changes only where `w` crosses a generator's normal plane, so every pattern is met
    next to a facet normal `v`: there generators off the plane take the sign of `v · g_k` (for
    `v` and `−v`), and those in it the signs of a direction `w` turning in the plane, one
    between each pair of the in-plane generators' consecutive critical angles."""
    n = g.shape[1]
    s = _scale(g)
    if s == 0:
        return np.zeros((1, n))
    r = rank(g)
    if r == 1:
        axis = g[:, np.argmax(np.linalg.norm(g, axis=0))] / s
        p = axis @ g  # every generator lies along ±axis: the two ends of the segment
        return np.array([p > TOL * s, -p > TOL * s], float)
    rows = []
    for v in plane_normals(g):
        p = v @ g
        in_plane = np.abs(p) <= TOL * s
        e1 = g[:, np.argmax(np.where(in_plane, np.linalg.norm(g, axis=0), -1))]
        e1 = e1 / np.linalg.norm(e1)
        e2 = np.cross(v, e1)
        theta = np.arctan2(e2 @ g[:, in_plane], e1 @ g[:, in_plane])
        critical = np.unique(
            np.mod(np.concatenate([theta + np.pi / 2, theta - np.pi / 2]), 2 * np.pi)
        )
        # Parallel generators share a critical angle up to rounding: one angle, or a sliver
        # between them would put w on their common normal, where their signs are arbitrary.
        critical = critical[np.append(True, np.diff(critical) > ANGLE_TOL)]
        if len(critical) > 1 and critical[0] + 2 * np.pi - critical[-1] <= ANGLE_TOL:
            critical = critical[:-1]
        mid = (critical + np.diff(np.append(critical, critical[0] + 2 * np.pi)) / 2)[:, None]
        w = np.cos(mid) * e1 + np.sin(mid) * e2
        inside = (w @ g[:, in_plane]) > 0
        for sign in (1.0,) if r == 2 else (1.0, -1.0):
            u = np.zeros((len(mid), n))
            u[:, in_plane] = inside
            u[:, ~in_plane] = sign * p[~in_plane] > 0
            rows.append(u)
    return np.unique(np.vstack(rows), axis=0)


def vertices(g: np.ndarray) -> np.ndarray:
    """(m, 3) the zonotope's vertices, duplicates merged."""
    pts = vertex_duties(g) @ g.T
    s = _scale(g) or 1.0
    _, idx = np.unique(np.round(pts / s, 9), axis=0, return_index=True)
    return pts[np.sort(idx)]


def volume(g: np.ndarray) -> float:
    """Shephard's formula: a zonotope's volume is the sum of |det| over triples of generators."""
    if g.shape[1] < 3:
        return 0.0
    triples = np.array(list(itertools.combinations(range(g.shape[1]), 3)))
    return float(np.abs(np.linalg.det(np.transpose(g[:, triples], (1, 2, 0)))).sum())


def support(g: np.ndarray, w: np.ndarray) -> np.ndarray:
    """h(w) = max over the set of w · x = Σ max(0, w · g_k), for each row of w."""
    return np.maximum(np.atleast_2d(w) @ g, 0.0).sum(axis=1)


def inscribed_radius(g: np.ndarray) -> float:
    """The largest ball about the origin inside the set: the magnitude available in every
    direction. It is the least support over the facet normals (0 unless the set is full rank)."""
    if rank(g) < 3:
        return 0.0
    v = plane_normals(g)
    return float(max(0.0, min(support(g, v).min(), support(g, -v).min())))


# ---------------------------------------------------------------- linear programmes


@dataclass(frozen=True)
class _Optimum:
    x: np.ndarray
    fun: float


def _solve(c, a_eq=None, b_eq=None, a_ub=None, b_ub=None, bounds=None) -> _Optimum | None:
    """min c·x with A_eq x = b_eq, A_ub x ≤ b_ub and (lo, hi) bounds per variable (hi None: no
    upper bound); None when the programme is infeasible or unbounded."""
    c = np.asarray(c, float)
    n = len(c)

    def rows(a, b):
        if a is None:
            return [], []
        return np.asarray(a, float).reshape(-1, n).ravel().tolist(), np.atleast_1d(
            np.asarray(b, float)
        ).tolist()

    bounds = bounds or [(0.0, None)] * n
    lower = [float(lo) for lo, _ in bounds]
    upper = [float("inf") if hi is None else float(hi) for _, hi in bounds]
    r = core().linprog(c.tolist(), *rows(a_eq, b_eq), *rows(a_ub, b_ub), lower, upper)
    return _Optimum(np.asarray(r["x"]), float(r["fun"])) if r["status"] == "optimal" else None


def _duty_bounds(
    n: int, off: int | None = None, on: int | None = None
) -> list[tuple[float, float]]:
    b = [(0.0, 1.0)] * n
    if off is not None:
        b[off] = (0.0, 0.0)
    if on is not None:
        b[on] = (1.0, 1.0)
    return b


def max_along(
    g: np.ndarray, axis: np.ndarray, bounds=None, free_of: np.ndarray | None = None
) -> float:
    """The largest s ≥ 0 with `s · axis = g u` for duties within `bounds` (the unit cube by
    default), and `free_of @ u = 0` when given (e.g. a force with no torque). 0 if none."""
    n = g.shape[1]
    s = _scale(g)
    if s == 0:
        return 0.0
    a = np.hstack([g / s, -axis[:, None]])
    if free_of is not None and _scale(free_of) > 0:
        a = np.vstack([a, np.hstack([free_of / _scale(free_of), np.zeros((3, 1))])])
    c = np.zeros(n + 1)
    c[-1] = -1.0
    r = _solve(c, a, np.zeros(len(a)), bounds=(bounds or _duty_bounds(n)) + [(0.0, None)])
    return 0.0 if r is None else max(0.0, float(r.x[-1] * s))  # max: no -0.0


def _l1_block(m: np.ndarray) -> np.ndarray:
    """Columns [-I, I] that split `m u` into p − q, p, q ≥ 0: then Σ(p + q) = |m u|₁ at the optimum."""
    k = m.shape[0]
    return np.hstack([-np.eye(k), np.eye(k)])


def min_force_per_torque(tau: np.ndarray, f: np.ndarray, axis: np.ndarray) -> float | None:
    """min |f u|₁ over u ≥ 0 with `tau u = axis`: the net force (N) per unit pure torque (N·m)
    along `axis`, for torques small enough that no duty saturates. None if no pure torque."""
    st, sf = _scale(tau), _scale(f)
    n = tau.shape[1]
    if st == 0:
        return None
    if sf == 0:
        return 0.0
    a_eq = np.vstack(
        [
            np.hstack([tau / st, np.zeros((3, 6))]),
            np.hstack([f / sf, _l1_block(f)]),
        ]
    )
    c = np.concatenate([np.zeros(n), np.ones(6)])
    r = _solve(c, a_eq, np.concatenate([axis, np.zeros(3)]), bounds=[(0.0, None)] * (n + 6))
    return None if r is None else float(r.fun * sf / st)


def min_propellant_per_torque(tau: np.ndarray, flow: np.ndarray, axis: np.ndarray) -> float | None:
    """min flow · u over u ≥ 0 with `tau u = axis`: propellant (kg) per unit angular impulse
    (N·m·s) about `axis`. None if no pure torque, or no thruster uses propellant."""
    st, sm = _scale(tau), float(np.max(flow, initial=0.0))
    if st == 0 or sm == 0:
        return None
    r = _solve(flow / sm, tau / st, axis, bounds=[(0.0, None)] * tau.shape[1])
    return None if r is None else float(r.fun * sm / st)


def cancel_stuck_on(tau: np.ndarray, f: np.ndarray, k: int) -> tuple[float, np.ndarray, np.ndarray]:
    """Thruster k at full thrust for good, the others doing their best: first the least residual
    torque |tau u|₁ (returned, N·m), then, keeping it, the least residual force |f u|₁. Returns
    that least torque and the residual torque (N·m) and force (N) vectors, body axes."""
    n = tau.shape[1]
    st, sf = _scale(tau) or 1.0, _scale(f) or 1.0
    bounds = _duty_bounds(n, on=k)
    # Variables: u (n), torque split (6); always feasible, any duties leave some residual.
    a_tau = np.hstack([tau / st, _l1_block(tau)])
    best = _solve(
        np.concatenate([np.zeros(n), np.ones(6)]),
        a_tau,
        np.zeros(3),
        bounds=bounds + [(0.0, None)] * 6,
    ).fun
    # The torque residual held at its least (to the LP's feasibility), then the least force: u, 6, 6.
    a_eq = np.vstack(
        [
            np.hstack([a_tau, np.zeros((3, 6))]),
            np.hstack([f / sf, np.zeros((3, 6)), _l1_block(f)]),
        ]
    )
    a_ub = np.concatenate([np.zeros(n), np.ones(6), np.zeros(6)])[None, :]
    c = np.concatenate([np.zeros(n + 6), np.ones(6)])
    u = _solve(c, a_eq, np.zeros(6), a_ub, [best + 1e-10], bounds=bounds + [(0.0, None)] * 12).x[:n]
    return float(best * st), tau @ u, f @ u


# ---------------------------------------------------------------- reach


def _reached(value: float, scale: float) -> bool:
    return value > TOL * scale


def unreached_axes(g: np.ndarray) -> list[str]:
    """The signed body axes along which `g`'s columns (torques or forces) give nothing."""
    scale = _scale(g)
    return [a for a in AXES if not _reached(max_along(g, AXIS_B[a]), scale)]


def pushing_axes(force_per_torque: dict[str, float | None]) -> dict[str, float]:
    """The axes about which a pure rotation costs a net force, and that force per torque."""
    return {a: v for a, v in force_per_torque.items() if v is not None and v > TOL}

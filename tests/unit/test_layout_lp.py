"""The layout's linear programmes (the core's `linprog`, microlp's dual simplex) against an
independent solver, SciPy's HiGHS, on random layouts: every optimum agrees to 1e-9 of the set's
scale (both hold rows to 1e-10 on columns of unit length), and infeasibility is told alike."""

from __future__ import annotations

import numpy as np
import pytest

from impulso.engine import layout as lay

linprog = pytest.importorskip("scipy.optimize").linprog


def _highs(c, a_eq=None, b_eq=None, a_ub=None, b_ub=None, bounds=None):
    r = linprog(
        c,
        A_ub=a_ub,
        b_ub=b_ub,
        A_eq=a_eq,
        b_eq=b_eq,
        bounds=bounds,
        method="highs-ds",
        options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10},
    )
    return r if r.status == 0 else None


def _random_layout(rng, n):
    position = rng.uniform(-0.2, 0.2, (n, 3))
    direction = rng.normal(size=(n, 3))
    thrust = rng.uniform(0.001, 1.0, n)
    isp = rng.uniform(30, 300, n)
    return lay.Layout.from_thrusters(
        [
            {"position_b": p, "direction_b": d, "thrust": t, "isp": s}
            for p, d, t, s in zip(position, direction, thrust, isp)
        ]
    )


@pytest.mark.parametrize("seed", range(40))
def test_every_programme_agrees_with_highs(seed):
    rng = np.random.default_rng(seed)
    layout = _random_layout(rng, int(rng.integers(2, 13)))
    tau, f, flow = layout.tau_b, layout.f_b, layout.mass_flow
    st = lay._scale(tau)
    for axis in lay.AXES:
        e = lay.AXIS_B[axis]
        # the largest pure torque along the axis
        n = tau.shape[1]
        ref = _highs(
            np.r_[np.zeros(n), -1.0],
            np.hstack([tau / st, -e[:, None]]),
            np.zeros(3),
            bounds=[(0, 1)] * n + [(0, None)],
        )
        got = lay.max_along(tau, e)
        assert got == pytest.approx(0.0 if ref is None else -ref.fun * st, abs=1e-9 * st)
        # the least propellant per unit angular impulse about it
        ref = _highs(flow / flow.max(), tau / st, e, bounds=[(0, None)] * n)
        got = lay.min_propellant_per_torque(tau, flow, e)
        assert (got is None) == (ref is None)
        if ref is not None:
            assert got == pytest.approx(ref.fun * flow.max() / st, rel=1e-8)
    # a thruster stuck on: the least residual torque the others leave
    for k in range(layout.n):
        bounds = lay._duty_bounds(layout.n, on=k) + [(0.0, None)] * 6
        ref = _highs(
            np.r_[np.zeros(layout.n), np.ones(6)],
            np.hstack([tau / st, lay._l1_block(tau)]),
            np.zeros(3),
            bounds=bounds,
        )
        least, tau_left, _ = lay.cancel_stuck_on(tau, f, k)
        assert least == pytest.approx(ref.fun * st, abs=1e-9 * st)
        assert np.abs(tau_left).sum() == pytest.approx(least, abs=1e-8 * st)


def test_the_core_programme_tells_infeasible_and_unbounded():
    assert lay._solve([1.0], [[1.0]], [2.0], bounds=[(0.0, 1.0)]) is None
    assert lay._solve([-1.0], bounds=[(0.0, None)]) is None
    r = lay._solve([1.0, 1.0], [[1.0, -1.0]], [0.5], bounds=[(0.0, 1.0), (0.0, 1.0)])
    assert r is not None and r.fun == pytest.approx(0.5) and r.x == pytest.approx([0.5, 0.0])

"""Layout analysis (docs/layouts.md) against figures counted by hand, and its geometry against
brute force over every corner of the duty cube."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from impulso import presets
from impulso.analysis.layout import analyse, analyse_scenario
from impulso.constants import G0
from impulso.engine.layout import (
    AXES,
    Layout,
    inscribed_radius,
    max_along,
    vertices,
    volume,
)
from impulso.errors import ScenarioError

# Figures are exact geometry or LP vertices on unit-scaled columns (feasibility 1e-10): 1e-9
# relative leaves a margin of ten over what the solver may leave.
REL = 1e-9


def approx(x):
    return pytest.approx(x, rel=REL, abs=REL * abs(x) if x else 1e-15)


def cube8(size_m, thrust_N, isp_s=None):
    s = presets.get("thesis").model_copy(deep=True)
    s.spacecraft.size_m = list(size_m)
    s.thrusters.thrust_N, s.thrusters.isp_s = thrust_N, isp_s
    return analyse_scenario(s)


def custom(rows, thrust=1.0, isp=None) -> Layout:
    return Layout.from_thrusters(
        [{"position_b": p, "direction_b": d, "thrust": thrust, "isp": isp} for p, d in rows]
    )


R = 0.2  # arm of the hand-made layouts, m
# One thruster per signed torque axis: torque ±R F along x, y, z; forces only along +x, +y, +z.
SIX_AXIS = [
    ((0, R, 0), (0, 0, 1)),  # +x
    ((0, -R, 0), (0, 0, 1)),  # -x
    ((0, 0, R), (1, 0, 0)),  # +y
    ((0, 0, -R), (1, 0, 0)),  # -y
    ((R, 0, 0), (0, 1, 0)),  # +z
    ((-R, 0, 0), (0, 1, 0)),  # -z
]
# Six thrusters whose lines pass through the centre of mass: they can only push.
PUSH_ONLY = [
    ((R, 0, 0), (-1, 0, 0)),
    ((-R, 0, 0), (1, 0, 0)),
    ((0, R, 0), (0, -1, 0)),
    ((0, -R, 0), (0, 1, 0)),
    ((0, 0, R), (0, 0, -1)),
    ((0, 0, -R), (0, 0, 1)),
]


@pytest.mark.parametrize("size_m", [(0.1, 0.1, 0.1), (0.1, 0.1, 0.34), (0.1, 0.2263, 0.366)])
def test_cube8_torque_set_by_hand(size_m):
    F = 0.01
    a, b, c = (x / 2 for x in size_m)
    r = cube8(size_m, F, 60.0)
    # Pairs 1/2, 3/7, 4/8, 5/6 are antiparallel: the set is the sum of four segments [-t, t].
    # Pure +x: only 7 and 8 have positive x torque (bF each), their other parts cancel.
    assert r.torque.max_along["+x"] == approx(2 * b * F) and r.torque.max_along["-x"] == approx(
        2 * b * F
    )
    # Pure y: 2 + 5 give 2cF, 4 + 7 give 2aF, with their x and z parts cancelling.
    assert r.torque.max_along["+y"] == approx(2 * (a + c) * F) and r.torque.max_along[
        "-y"
    ] == approx(2 * (a + c) * F)
    assert r.torque.max_along["+z"] == approx(2 * b * F) and r.torque.max_along["-z"] == approx(
        2 * b * F
    )
    # Shephard: 8 (= 2³) times the |det| of the four triples of t1, t5, t3, t4: 2b²c, 2b²c, 2ab², 2ab².
    assert r.torque.volume == approx(32 * F**3 * b**2 * (a + c))
    assert r.torque.rank == 3 and len(r.torque.vertices) == 4 * 3 + 2  # n(n-1) + 2 for 4 generators
    # Facets: normals x and z (support 2bF) and the four (±a, b, ±c) diagonals (2b(a+c)F/|(a,b,c)|).
    assert r.torque.inscribed_radius == approx(
        min(2 * b * F, 2 * b * (a + c) * F / math.sqrt(a * a + b * b + c * c))
    )
    assert r.controllable and all(r.axes_controllable.values())


def test_cube8_pure_couples_and_cost():
    F, isp = 0.01, 60.0
    a, b, c = 0.05, 0.05, 0.17
    r = cube8((2 * a, 2 * b, 2 * c), F, isp)
    lay = r.layout
    # The couple 7 + 8 about x: torque 2·F·b, no force.
    u = np.zeros(8)
    u[[6, 7]] = 1
    assert lay.tau_b @ u == pytest.approx([2 * b * F, 0, 0], abs=1e-15)
    assert lay.f_b @ u == pytest.approx([0, 0, 0], abs=1e-15)
    # Every axis has a pure couple, so a pure rotation costs no net force.
    assert all(r.force_per_torque[ax] == pytest.approx(0, abs=1e-12) for ax in AXES)
    # Propellant per angular impulse: the best torque per thrust is the arm b (x, z) or max(a, c) (y).
    for ax, arm in (("+x", b), ("-x", b), ("+y", c), ("-y", c), ("+z", b), ("-z", b)):
        assert r.propellant_per_angular_impulse[ax] == approx(1 / (arm * isp * G0))
    # The forces lie in the xz plane: no y force at all; ±x (1+2, 5+6) and ±z (4+8, 3+7) torque-free.
    assert r.force.rank == 2 and r.force.volume == 0 and r.force.inscribed_radius == 0
    for ax, want in (
        ("+x", 2 * F),
        ("-x", 2 * F),
        ("+y", 0),
        ("-y", 0),
        ("+z", 2 * F),
        ("-z", 2 * F),
    ):
        assert r.force_max_torque_free[ax] == approx(want)


def test_cube8_without_isp_has_no_propellant_figure():
    r = cube8((0.1, 0.1, 0.1), 1.0, None)
    assert all(r.propellant_per_angular_impulse[ax] is None for ax in AXES)


@pytest.mark.parametrize("size_m", [(0.1, 0.1, 0.1), (0.1, 0.1, 0.34)])
def test_cube8_thruster_1_stuck_off_by_hand(size_m):
    F = 1.0
    a, b, c = (x / 2 for x in size_m)
    r = cube8(size_m, F)
    off = r.stuck_off[0]
    assert off.thruster == 1
    # Without 1, -y loses the 2c part (1 + 6): 2aF is left (3 + 8).
    # -z needs 1 and 5 (2bF); 5 alone gives bF if its y torque cF can be cancelled by 3 or 8 (aF
    # each, so up to 2aF): bF · min(1, 2a/c).
    want = dict(r.torque.max_along) | {"-y": 2 * a * F, "-z": b * F * min(1.0, 2 * a / c)}
    for ax in AXES:
        assert off.torque_max[ax] == approx(want[ax]), ax
    assert off.lost_axes == () and off.controllable
    # Stuck on, 2 (collinear and opposite in torque) cancels it; 5 + 6 then cancel the force.
    on = r.stuck_on[0]
    assert on.cancellable
    assert on.residual_torque_b == pytest.approx(
        [0, 0, 0], abs=1e-12
    ) and on.residual_force_b == pytest.approx([0, 0, 0], abs=1e-12)


def test_six_axis_layout_by_hand():
    F = 0.5
    r = analyse(custom(SIX_AXIS, F))
    # The torque set is the box [-RF, RF]³.
    assert r.torque.volume == approx(8 * (R * F) ** 3) and r.torque.inscribed_radius == approx(
        R * F
    )
    assert all(r.torque.max_along[ax] == approx(R * F) for ax in AXES)
    assert r.controllable
    # Each pure torque comes from one thruster: F per RF of torque.
    assert all(r.force_per_torque[ax] == approx(1 / R) for ax in AXES)
    # The force set is the box [0, 2F]³: the origin is a corner, no force towards -x, -y, -z.
    assert r.force.volume == approx(8 * F**3) and r.force.inscribed_radius == 0
    assert r.force.max_along["+x"] == approx(2 * F) and r.force.max_along["-x"] == 0
    # Thruster 1 off takes exactly +x away, and 3-axis control with it; the rest is untouched.
    off = r.stuck_off[0]
    assert off.lost_axes == ("+x",) and not off.controllable
    assert off.torque_max["+x"] == 0 and all(off.torque_max[ax] == approx(R * F) for ax in AXES[1:])
    # Thruster 1 on: thruster 2 cancels its torque, and their forces add along +z.
    on = r.stuck_on[0]
    assert on.cancellable and on.residual_force_b == pytest.approx([0, 0, 2 * F], rel=REL)


def test_push_only_layout_gives_no_torque():
    F = 0.1
    r = analyse(custom(PUSH_ONLY, F))
    assert r.torque.rank == 0 and r.torque.volume == 0 and not r.controllable
    assert not any(r.axes_controllable.values()) and all(r.torque.max_along[ax] == 0 for ax in AXES)
    assert all(r.force_per_torque[ax] is None for ax in AXES)
    # It pushes in every direction: the force set is the box [-F, F]³.
    assert r.force.volume == approx(8 * F**3) and r.force.inscribed_radius == approx(F)


def test_a_layout_that_turns_one_way_is_not_controllable():
    # Torques +x, +y, +z only: a full-rank set with the origin at a corner.
    r = analyse(custom(SIX_AXIS[::2], 1.0))
    assert r.torque.rank == 3 and r.torque.volume == approx(R**3)
    assert r.torque.inscribed_radius == 0 and not r.controllable
    assert r.axes_controllable == {"x": False, "y": False, "z": False}
    assert r.torque.max_along["+x"] == approx(R) and r.torque.max_along["-x"] == 0


def test_every_axis_both_ways_is_3_axis_control():
    # The ±axis points span an octahedron about the origin: the two criteria must agree.
    for rows in (SIX_AXIS, SIX_AXIS[:5], SIX_AXIS[::2], PUSH_ONLY):
        r = analyse(custom(rows))
        assert r.controllable == all(r.axes_controllable.values())


def _generators(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 10))  # with three coplanar columns, still full rank
    g = rng.normal(size=(3, n))
    if seed % 3 == 1:  # antiparallel and parallel columns, as cube8 has
        g[:, 1], g[:, 2] = -2 * g[:, 0], 0.5 * g[:, 0]
    if seed % 3 == 2:  # three coplanar columns
        g[:, 2] = g[:, 0] - 3 * g[:, 1]
    return g


@pytest.mark.parametrize("seed", range(12))
def test_zonotope_geometry_matches_the_hull_of_every_corner(seed):
    g = _generators(seed)
    corners = np.array(list(itertools.product((0.0, 1.0), repeat=g.shape[1]))) @ g.T
    hull = ConvexHull(corners)
    want = {tuple(np.round(p, 9)) for p in corners[hull.vertices]}
    assert {tuple(np.round(p, 9)) for p in vertices(g)} == want
    assert volume(g) == pytest.approx(hull.volume, rel=1e-9)
    # Ball about the origin: the least facet offset (0 if the origin is outside or on the hull).
    offsets = -hull.equations[:, 3]
    assert inscribed_radius(g) == pytest.approx(max(0.0, offsets.min()), rel=1e-9, abs=1e-12)
    # Reach along an axis: the ray s·e meets the facets n·x = d at s = d / (n·e); the origin may
    # lie outside, so compare only where the origin is inside.
    if offsets.min() > 0:
        for e in np.eye(3):
            ne = hull.equations[:, :3] @ e
            assert max_along(g, e) == pytest.approx(np.min(offsets[ne > 0] / ne[ne > 0]), rel=1e-9)


def test_bad_layouts_name_the_field():
    with pytest.raises(ScenarioError, match=r"^thrusters: the layout has no thrusters"):
        Layout.from_thrusters([])
    with pytest.raises(ScenarioError, match=r"thrusters\[2\]\.thrust_N: must be greater than 0"):
        Layout.from_thrusters(
            [
                {"position_b": [0, 0, 1], "direction_b": [1, 0, 0], "thrust": 1.0},
                {"position_b": [0, 0, 1], "direction_b": [1, 0, 0], "thrust": 0.0},
            ]
        )


def test_cube8_thruster_1_off_makes_turning_about_minus_z_push_the_orbit():
    F, isp = 0.01, 60.0
    a, b, c = 0.05, 0.05, 0.17
    off = cube8((2 * a, 2 * b, 2 * c), F, isp).stuck_off[0]
    # Only 1 and 5 turn about -z; without 1, thruster 5 (force -F x, torque (0, cF, -bF)) needs
    # 3 + 8 at c/2a of its duty to cancel its y torque; their forces cancel, 5's does not.
    assert off.force_per_torque["-z"] == approx(1 / b)
    assert off.propellant_per_angular_impulse["-z"] == approx((1 + c / a) / (b * isp * G0))
    assert all(off.force_per_torque[ax] == pytest.approx(0, abs=1e-12) for ax in AXES if ax != "-z")


@pytest.mark.parametrize("seed", range(40))
def test_parallel_generators_turned_add_no_false_vertex(seed):
    # Two pairs of parallel torques (two thrusters side by side), turned: parallel only to
    # rounding. A sliver of direction between their normals would fire one of a pair and not
    # the other, a point inside an edge.
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    g = rng.normal(size=(3, 6))
    g[:, 1], g[:, 3] = 0.7 * g[:, 0], 0.3 * g[:, 2]
    g = Rotation.random(random_state=seed).as_matrix() @ g
    corners = np.array(list(itertools.product((0.0, 1.0), repeat=6))) @ g.T
    want = {tuple(np.round(p, 9)) for p in corners[ConvexHull(corners).vertices]}
    assert {tuple(np.round(p, 9)) for p in vertices(g)} == want


@pytest.mark.parametrize(
    "rows, rank", [(PUSH_ONLY, 0), (SIX_AXIS[:2], 1), (SIX_AXIS[:3], 2), (SIX_AXIS, 3)]
)
def test_layout_png_for_every_rank(rows, rank, tmp_path):
    from impulso.analysis.layout_plot import render_layout

    r = analyse(custom(rows), f"rank {rank}")
    assert r.torque.rank == rank
    assert render_layout(r, tmp_path / "layout.png").read_bytes()[:4] == b"\x89PNG"

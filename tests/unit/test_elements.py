"""Element conversions of the core, round trips (hypothesis), including e → 0, i → 0, e ≥ 1."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from impulso import _core
from impulso.constants import MU_EARTH

TWO_PI = 2 * math.pi
angle = st.floats(0.0, TWO_PI, exclude_max=True)


def wrap_diff(a: float, b: float) -> float:
    return abs((a - b + math.pi) % TWO_PI - math.pi)


@settings(max_examples=200, deadline=None)
@given(
    a=st.floats(6.6e6, 4.5e7),
    e=st.floats(1e-3, 0.9),
    i=st.floats(1e-2, math.pi - 1e-2),
    raan=angle,
    argp=angle,
    nu=angle,
)
def test_generic_round_trip(a, e, i, raan, argp, nu):
    r, v = _core.keplerian_to_state(MU_EARTH, a, e, i, raan, argp, nu)
    el = _core.state_to_elements(MU_EARTH, r, v)
    assert el["kind"] == "elliptic"
    assert math.isclose(el["a"], a, rel_tol=1e-9)
    assert math.isclose(el["e"], e, rel_tol=1e-8, abs_tol=1e-12)
    assert math.isclose(el["i"], i, abs_tol=1e-10)
    assert wrap_diff(el["raan"], raan) < 1e-8
    assert wrap_diff(el["argp"], argp) < 1e-7
    assert wrap_diff(el["nu"], nu) < 1e-7
    assert math.isclose(el["period"], TWO_PI * math.sqrt(a**3 / MU_EARTH), rel_tol=1e-9)


@settings(max_examples=100, deadline=None)
@given(
    a=st.floats(6.6e6, 4.5e7),
    e=st.sampled_from([0.0, 1e-14, 1e-10]),
    i=st.floats(0.05, 3.0),
    raan=angle,
    argp=angle,
    nu=angle,
)
def test_near_circular_keeps_the_argument_of_latitude(a, e, i, raan, argp, nu):
    r, v = _core.keplerian_to_state(MU_EARTH, a, e, i, raan, argp, nu)
    el = _core.state_to_elements(MU_EARTH, r, v)
    assert all(math.isfinite(el[k]) for k in ("raan", "argp", "nu", "arg_latitude"))
    assert wrap_diff(el["arg_latitude"], argp + nu) < 1e-8
    assert wrap_diff(el["raan"], raan) < 1e-8


@settings(max_examples=100, deadline=None)
@given(
    a=st.floats(6.6e6, 4.5e7),
    e=st.floats(0.0, 0.5),
    i=st.sampled_from([0.0, 1e-15]),
    raan=angle,
    argp=angle,
    nu=angle,
)
def test_near_equatorial_keeps_the_true_longitude(a, e, i, raan, argp, nu):
    r, v = _core.keplerian_to_state(MU_EARTH, a, e, i, raan, argp, nu)
    el = _core.state_to_elements(MU_EARTH, r, v)
    assert el["equatorial"]
    assert all(math.isfinite(el[k]) for k in ("raan", "argp", "nu", "true_longitude"))
    assert wrap_diff(el["true_longitude"], raan + argp + nu) < 1e-8
    assert math.isclose(el["a"], a, rel_tol=1e-9)


@settings(max_examples=100, deadline=None)
@given(
    p=st.floats(6.6e6, 2e7),
    e=st.floats(1.01, 5.0),
    i=st.floats(0.05, 3.0),
    raan=angle,
    argp=angle,
    frac=st.floats(-0.9, 0.9),
)
def test_hyperbolic_round_trip(p, e, i, raan, argp, frac):
    nu = frac * math.acos(-1 / e)  # inside the asymptotes
    a = p / (1 - e * e)  # negative
    r, v = _core.keplerian_to_state(MU_EARTH, a, e, i, raan, argp, nu)
    el = _core.state_to_elements(MU_EARTH, r, v)
    assert el["kind"] == "hyperbolic"
    assert math.isclose(el["e"], e, rel_tol=1e-9)
    assert math.isclose(el["a"], a, rel_tol=1e-8)
    assert math.isnan(el["period"]) and math.isinf(el["apoapsis"])
    assert math.isclose(el["periapsis"], p / (1 + e), rel_tol=1e-9)
    assert wrap_diff(el["nu"], nu) < 1e-7


def test_escape_speed_is_parabolic_and_defined():
    r = [7e6, 0.0, 0.0]
    v = [0.0, math.sqrt(2 * MU_EARTH / 7e6), 0.0]
    el = _core.state_to_elements(MU_EARTH, r, v)
    assert el["kind"] == "parabolic" and math.isclose(el["e"], 1.0, abs_tol=1e-12)
    assert math.isclose(el["periapsis"], 7e6, rel_tol=1e-12)


def test_circular_equatorial_state_is_fully_defined():
    r, v = _core.keplerian_to_state(MU_EARTH, 7e6, 0.0, 0.0, 0.0, 0.0, 1.0)
    el = _core.state_to_elements(MU_EARTH, r, v)
    assert el["circular"] and el["equatorial"]
    assert wrap_diff(el["true_longitude"], 1.0) < 1e-12
    assert np.isfinite([el[k] for k in ("raan", "argp", "nu", "arg_latitude")]).all()

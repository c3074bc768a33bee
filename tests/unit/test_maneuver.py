"""The post-impulse orbit (docs/models.md, corrected), the thesis's numbers (docs/validation.md),
and the thesis's formulas as published."""

from __future__ import annotations

import math

import numpy as np
import pytest

from impulso import _core
from impulso.constants import MU_EARTH, R_EARTH
from impulso.engine.maneuver import from_altitude, post_impulse_orbit

R = R_EARTH + 1e6


def test_section_8_numbers():
    o = from_altitude(1e6, 0.01, 0.0)
    # Published to the digits shown; each tolerance is half a unit of the last digit.
    assert o.v0_m_s == pytest.approx(7350.1386, abs=5e-5)
    assert 2 * math.pi * math.sqrt(R**3 / MU_EARTH) == pytest.approx(6307.119, abs=5e-4)
    assert math.sqrt(MU_EARTH / R**3) == pytest.approx(9.962052e-4, abs=5e-11)
    assert o.delta_a_m == pytest.approx(20.076, abs=5e-4)
    assert o.e == pytest.approx(2.721e-6, abs=5e-10)
    assert o.apogee_altitude_m / 1e3 == pytest.approx(1000.0402, abs=5e-5)
    assert o.perigee_altitude_m / 1e3 == pytest.approx(1000.0000, abs=5e-5)
    assert not o.escape and o.kind == "elliptic"


@pytest.mark.parametrize(
    "dv, chi_deg", [(0.01, 0), (1.0, 30), (50.0, 120), (200.0, -75), (3.0, 90), (10.0, 180)]
)
def test_agrees_with_the_osculating_elements_of_the_kicked_state(dv, chi_deg):
    """The corrected orbit is exact for an impulse on a circular orbit: compare with the core's element conversion."""
    chi = math.radians(chi_deg)
    o = post_impulse_orbit(R, dv, chi)
    v0 = math.sqrt(MU_EARTH / R)
    r = np.array([R, 0, 0])
    v = np.array([0, v0, 0]) + dv * np.array([math.sin(chi), math.cos(chi), 0])  # +x is outward
    el = _core.state_to_elements(MU_EARTH, r.tolist(), v.tolist())
    assert o.a_m == pytest.approx(el["a"], rel=1e-12)
    assert o.e == pytest.approx(el["e"], rel=1e-8, abs=1e-15)
    assert o.perigee_altitude_m + R_EARTH == pytest.approx(el["periapsis"], rel=1e-12)


def test_stable_eccentricity_is_the_published_formula():
    o = post_impulse_orbit(R, 100.0, math.radians(30))
    e_formula = math.sqrt(1 + 2 * o.energy_J_kg * o.h_m2_s**2 / o.mu_m3_s2**2)
    assert o.e == pytest.approx(e_formula, rel=1e-12)


def test_radial_impulse_changes_shape_not_energy_to_first_order():
    o = post_impulse_orbit(R, 1.0, math.radians(90))
    v0 = math.sqrt(MU_EARTH / R)
    assert o.e == pytest.approx(1.0 / v0, rel=1e-4)
    assert abs(o.delta_a_m) < 2 * R * (1.0 / v0) ** 2 * 1.01


def test_retrograde_impulse_lowers_the_orbit():
    o = post_impulse_orbit(R, 0.01, math.pi)
    assert o.delta_a_m == pytest.approx(-20.076, abs=1e-3)
    assert o.apogee_altitude_m == pytest.approx(1e6, abs=1e-6)


def test_escape_is_reported_not_raised():
    o = from_altitude(1e6, 4000.0)
    assert o.escape and o.kind == "hyperbolic" and o.e > 1
    assert math.isinf(o.apoapsis_radius_m) and math.isinf(o.period_s) and o.a_m < 0
    d = o.to_dict()
    assert d["apogee_altitude_m"] is None and d["period_s"] is None and "escape" in d["note"]
    assert o.perigee_altitude_m == pytest.approx(1e6, rel=1e-12)


def test_exact_escape_speed_is_parabolic():
    v0 = math.sqrt(MU_EARTH / R)
    o = post_impulse_orbit(R, (math.sqrt(2) - 1) * v0, 0.0)
    assert o.escape and o.e == pytest.approx(1.0, abs=1e-12)


def test_thesis_published_formulas_differ_where_they_are_wrong():
    fixed = from_altitude(1e6, 0.01, 0.0)
    thesis = from_altitude(1e6, 0.01, 0.0, thesis_published=True)
    # No square root: the thesis's "e" is e² (with its own μ), so apogee and perigee coincide.
    assert thesis.e == pytest.approx(fixed.e**2, rel=1e-3)
    assert thesis.apogee_altitude_m - thesis.perigee_altitude_m < 1e-3
    assert fixed.apogee_altitude_m - fixed.perigee_altitude_m == pytest.approx(40.15, abs=0.01)
    # h = r Vf cos χ instead of cos γ: differs once the impulse is off the velocity.
    f2 = post_impulse_orbit(R, 100.0, math.radians(60))
    t2 = post_impulse_orbit(R, 100.0, math.radians(60), thesis_published=True)
    assert t2.h_m2_s == pytest.approx(R * t2.vf_m_s * 0.5, rel=1e-12)
    assert abs(t2.h_m2_s - f2.h_m2_s) / f2.h_m2_s > 0.4
    assert thesis.mu_m3_s2 == 3.986004e14 and fixed.mu_m3_s2 == MU_EARTH


def test_rejects_nonsense():
    with pytest.raises(ValueError):
        post_impulse_orbit(-1.0, 0.01)
    with pytest.raises(ValueError):
        post_impulse_orbit(R, float("nan"))

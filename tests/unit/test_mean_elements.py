"""The mean semi-major axis in the summary and the CLI table (docs/models.md, "Mean elements").

The precise checks against closed forms are the core's (tests/validation/mean_elements.rs: the
mean a holds to a millimetre over a day of zonal gravity, and finds an impulse's Δa where the
osculating a does not); these check that the product reports it where a user looks."""

import pytest

import impulso
from impulso.cli.run import summary_table


def test_cubesat_3u_mean_delta_a_is_the_burn_and_the_osculating_one_is_not():
    res = impulso.simulate(impulso.presets.get("cubesat-3u"))
    s = res.summary
    mean, estimate = s["mean"]["delta_a_m"], s["analytic"]["delta_a_m"]
    osculating = s["final"]["a_m"] - float(res.columns["a_m"][0])
    # The 60 s burn is not one impulse, and the theory leaves J2²·a (≈ 8 m): 10 % of 495 m.
    assert abs(mean - estimate) < 0.1 * abs(estimate), (mean, estimate)
    # J2's short-period swing of the osculating a (±5.9 km at 500 km, 51.6°) hides it.
    assert abs(osculating - estimate) > 1000.0, (osculating, estimate)


def test_mean_elements_only_with_zonal_harmonics():
    assert impulso.simulate(impulso.presets.get("thesis")).summary["mean"] is None


def test_the_cli_table_shows_the_mean_delta_a_beside_the_osculating_one():
    table = summary_table(impulso.simulate(impulso.presets.get("cubesat-3u")))
    labels = list(table.columns[0]._cells)
    assert labels.index("Δa (mean, zonal motion averaged)") == labels.index("Δa (simulated)") + 1


def test_the_control_presets_couples_move_the_orbit_by_nothing_in_the_summary():
    """cubesat-3u-control fires pure couples: 0.062 m/s of Δv spent, 2.7e-5 m/s net, and a mean
    Δa of a millimetre beside the impulse estimate's 2.4 mm (the first-order mean said 4.673 m)."""
    s = impulso.simulate(impulso.presets.get("cubesat-3u-control")).summary
    assert s["delta_v_gross_m_s"] > 0.05
    assert s["delta_v_m_s"] < 1e-4
    assert s["delta_v_m_s"] == pytest.approx(s["analytic"]["dv_m_s"], rel=0.01)
    assert abs(s["mean"]["delta_a_m"]) < 0.01, s["mean"]
    assert abs(s["mean"]["delta_a_m"] - s["analytic"]["delta_a_m"]) < 0.01

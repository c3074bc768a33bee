"""What a scenario costs, judged before the run (engine/cost.py, docs/scenario.md "Cost"):
refused only where the excess is certain, warned where it rests on a bound; realistic families
(long pulse trains, closed-loop runs, lifetimes) are accepted."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import impulso
from impulso.engine import cost
from impulso.errors import ScenarioError

DAY = 86400.0
SETTINGS = settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)


def day_of_pulses(**integrator) -> dict:
    """The benchmarks' day: a 3U at 500 km, J2 and gravity gradient, 144 pairs of 0.5 s pulses on
    thrusters 1+6, each undone by 2+5 sixty seconds later."""
    firings = []
    for k in range(144):
        t0 = 600.0 * k
        firings += [
            {"thruster": 1, "start_s": t0, "end_s": t0 + 0.5},
            {"thruster": 6, "start_s": t0, "end_s": t0 + 0.5},
            {"thruster": 2, "start_s": t0 + 60, "end_s": t0 + 60.5},
            {"thruster": 5, "start_s": t0 + 60, "end_s": t0 + 60.5},
        ]
    return {
        "name": "day",
        "duration_s": DAY,
        "output_step_s": 60.0,
        "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
        "thrusters": {"layout": "cube8", "thrust_N": 0.01},
        "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
        "environment": {"gravity": {"zonal": 2}, "gravity_gradient": True},
        "integrator": integrator or {"method": "rk4", "step_s": 0.1},
        "firings": firings,
    }


def test_the_day_of_alternating_pulses_is_accepted_with_the_bound_as_a_warning():
    # It was refused: "must be at most 0.005373 s (1/100 of a turn at 11.69 rad/s ...)".
    s = impulso.Scenario.from_dict(day_of_pulses())
    warned = {w.code: w for w in s.warnings()}
    assert set(warned) == {"rk4_spin_bound"}, warned
    assert warned["rk4_spin_bound"].params["rate_rad_s"] == pytest.approx(11.69, rel=1e-3)
    impulso.Scenario.from_dict(day_of_pulses(method="dop853"))


def test_a_known_spin_up_is_the_closed_form():
    """On the thesis's cube (equal moments) the rates are ω0 + ∫ I⁻¹ τ dt: thruster 1 for 0.05 s
    gives (0, −0.3, −0.3) rad/s (the thesis, section 5.4.2), and the run ends at that rate."""
    s = impulso.presets.get("thesis")
    m = cost.motion(s, s._check_firings())
    assert m.exact
    assert m.spin_peak == pytest.approx(0.3 * math.sqrt(2), rel=1e-12)
    assert m.spin_peak_at == pytest.approx(5.05)
    r = impulso.simulate(s)
    w = np.array([r.summary["final"][k] for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")])
    assert np.linalg.norm(w) == pytest.approx(m.spin_peak, rel=1e-9)
    # Undone by thruster 2 (thesis-single): the peak stays, the end rate is 0.
    s = impulso.presets.get("thesis-single")
    m = cost.motion(s, s._check_firings())
    assert m.exact and m.spin_peak == pytest.approx(0.3 * math.sqrt(2), rel=1e-12)


def test_what_is_only_bounded_is_not_exact():
    s = impulso.Scenario.from_dict(day_of_pulses())
    assert not cost.rates_are_linear(s)  # a 3U: unequal moments
    cube = impulso.presets.get("thesis").to_dict()
    for change in (
        {"control": impulso.presets.get("cubesat-3u-control").to_dict()["control"]},
        {"thrusters": {**cube["thrusters"], "ramp_up_s": 0.01}},
    ):
        try:
            assert not cost.rates_are_linear(impulso.Scenario.from_dict({**cube, **change}))
        except ScenarioError:
            pass  # a cube8 of 1 N on 5 kg may not suit the control preset's modes: not this test's point


def test_rk4_past_its_stability_on_the_initial_orbit_is_refused():
    d = impulso.presets.get("thesis").to_dict()
    d.update(firings=[], duration_s=20000.0, output_step_s=100.0)
    # 1000 km: n = 9.96e-4 rad/s; 2√2 / n = 2839 s.
    d["integrator"] = {"method": "rk4", "step_s": 3000.0}
    with pytest.raises(ScenarioError, match="at most 2839 s") as e:
        impulso.Scenario.from_dict(d)
    assert e.value.field == "integrator.step_s"
    d["integrator"] = {"method": "rk4", "step_s": 100.0}  # 1/63 of a revolution: warned
    codes = [w.code for w in impulso.Scenario.from_dict(d).warnings()]
    assert codes == ["rk4_coarse_orbit"]


def test_the_fit_of_adaptive_steps_is_within_a_factor_two():
    """The refusal of a known motion at twice the core's limit is certain only if runs take at
    least half the estimate: torque-free tumbling bodies of three shapes, both methods."""
    for method, rtol in (("dop853", 1e-10), ("dopri5", 1e-8)):
        for size, w in (
            ([0.1, 0.1, 0.1], [1, 0.5, 0.2]),
            ([0.1, 0.1, 0.34], [1, 0.5, 0.2]),
            ([0.1, 0.2, 0.34], [0.3, 3, 0.2]),
        ):
            s = impulso.Scenario.from_dict(
                {
                    "duration_s": 500.0,
                    "output_step_s": 10.0,
                    "spacecraft": {"mass_kg": 4.0, "size_m": size},
                    "orbit": {"circular": {"altitude_km": 500}},
                    "attitude": {"rate_rad_s": w},
                    "firings": [],
                    "integrator": {"method": method, "rtol": rtol},
                }
            )
            m = cost.motion(s, {})
            ratio = impulso.simulate(s).stats["steps"] / cost._adaptive_steps(
                s, m.spin_radians + m.orbit_radians
            )
            assert 0.5 < ratio < 2.0, (method, size, ratio)


def test_control_periods_beyond_the_core_limit_are_refused_and_their_segments_warned():
    c = impulso.presets.get("cubesat-3u-control").to_dict()
    c.update(duration_s=30 * DAY, output_step_s=600.0)
    c["control"]["rate_hz"] = 20.0  # 51.8 million periods
    with pytest.raises(ScenarioError, match="51,840,000 control periods") as e:
        impulso.Scenario.from_dict(c)
    assert e.value.field == "control.rate_hz"
    c.update(duration_s=7 * DAY)
    c["control"]["rate_hz"] = 10.0  # 6 million periods, up to 54 million segments
    codes = [w.code for w in impulso.Scenario.from_dict(c).warnings()]
    assert "control_segments_bound" in codes


# ---------------------------------------------------------------- realistic families: accepted

CUBESATS = [
    (1.3, [0.1, 0.1, 0.1135]),
    (4.0, [0.1, 0.1, 0.34]),
    (10.0, [0.1, 0.2263, 0.366]),
    (24.0, [0.2263, 0.2263, 0.366]),
]


@st.composite
def pulse_trains(draw):
    """A CubeSat on cold gas firing couples, each undone by the opposite couple: hours to weeks."""
    mass, size = draw(st.sampled_from(CUBESATS))
    duration = draw(st.floats(3600.0, 14 * DAY))
    pairs = draw(st.integers(1, 400))
    spacing = duration / pairs
    pulse = draw(st.floats(0.01, min(2.0, spacing / 4)))
    gap = draw(st.floats(pulse, spacing / 2))
    couple, undo = draw(st.sampled_from([((1, 6), (2, 5)), ((3, 8), (4, 7)), ((1, 3), (2, 4))]))
    firings = []
    for k in range(pairs):
        t0 = k * spacing
        firings += [{"thruster": t, "start_s": t0, "end_s": t0 + pulse} for t in couple]
        firings += [{"thruster": t, "start_s": t0 + gap, "end_s": t0 + gap + pulse} for t in undo]
    integrator = draw(
        st.sampled_from(
            [
                {"method": "rk4", "step_s": 0.1},
                {"method": "rk4", "step_s": 0.5},
                {"method": "dop853"},
                {"method": "dopri5", "rtol": 1e-8},
            ]
        )
    )
    return {
        "duration_s": duration,
        "output_step_s": max(duration / 2000, 1.0),
        "spacecraft": {"mass_kg": mass, "size_m": size},
        "thrusters": {
            "layout": "cube8",
            "thrust_N": draw(st.floats(1e-3, 0.1)),
            "isp_s": draw(st.sampled_from([None, 40.0, 70.0])),
        },
        "orbit": {
            "circular": {
                "altitude_km": draw(st.floats(300, 1200)),
                "inclination_deg": draw(st.floats(0, 98)),
            }
        },
        "environment": {"gravity": {"zonal": 2}, "gravity_gradient": True},
        "integrator": integrator,
        "firings": firings,
    }


@SETTINGS
@given(pulse_trains())
def test_long_pulse_trains_are_accepted(data):
    impulso.Scenario.from_dict(data)


@st.composite
def control_runs(draw):
    mass, size = draw(st.sampled_from(CUBESATS))
    duration = draw(st.floats(60.0, 2 * DAY))
    rate = draw(st.sampled_from([1.0, 2.0, 5.0, 10.0, 20.0]))
    modes = draw(
        st.sampled_from(
            [
                [{"at_s": 0.0, "mode": "detumble"}],
                [{"at_s": 0.0, "mode": "hold", "reference": "lvlh"}],
                [
                    {"at_s": 0.0, "mode": "detumble"},
                    {"at_s": 30.0, "mode": "slew", "reference": "lvlh", "yaw_deg": 90.0},
                ],
                [{"at_s": 0.0, "mode": "point", "axis_b": [0, 0, 1], "toward": "nadir"}],
            ]
        )
    )
    modes = [m for m in modes if m["at_s"] < duration]
    return {
        "duration_s": duration,
        "output_step_s": max(duration / 2000, 0.1),
        "spacecraft": {"mass_kg": mass, "size_m": size},
        "thrusters": {
            "layout": "cube8",
            "thrust_N": draw(st.floats(5e-3, 0.05)),
            "isp_s": 60.0,
            "min_on_time_s": min(0.01, 0.5 / rate),
        },
        "orbit": {"circular": {"altitude_km": draw(st.floats(300, 1200)), "inclination_deg": 51.6}},
        "attitude": {"rate_rad_s": draw(st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3))},
        "environment": {"gravity": {"zonal": 2}, "gravity_gradient": True},
        "control": {"rate_hz": rate, "modes": modes},
    }


@SETTINGS
@given(control_runs())
def test_closed_loop_runs_are_accepted(data):
    impulso.Scenario.from_dict(data)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(st.sampled_from(CUBESATS), st.floats(250, 700), st.floats(0.5, 25.0))
def test_lifetimes_are_accepted(sat, altitude_km, years):
    from impulso.analysis.lifetime import lifetime_problem

    mass, size = sat
    s = impulso.Scenario.from_dict(
        {
            "spacecraft": {"mass_kg": mass, "size_m": size},
            "orbit": {"circular": {"altitude_km": altitude_km, "inclination_deg": 51.6}},
            "environment": {
                "gravity": {"zonal": 2},
                "drag": {
                    "atmosphere": "nrlmsise00",
                    "shape": {"cannonball": {"area_m2": 0.03, "cd": 2.2}},
                },
            },
            "model": {"attitude": "none"},
            "integrator": {"method": "dop853", "rtol": 1e-9},
            "firings": [],
        }
    )
    lifetime_problem(s, max_years=years, stop_altitude_km=100.0, row_step_s=6 * 3600.0)

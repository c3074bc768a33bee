"""Real thrusters (magnitude errors, misalignment, stuck valves) and real sensors through the
product. The closed forms of the controller's answers to them are checked in the core
(crates/impulso-core/tests/validation/control_realism.rs); these check the scenario's fields, what
they compile to, and the impulse a hand-written firing delivers."""

import copy
import math

import numpy as np
import pytest

import impulso
from impulso.errors import ScenarioError
from impulso.scenario.thruster_faults import tilt

# One thruster at the centre of mass pushing along body x: 1 N for 1 s is 1 N·s.
CENTRAL = {
    "name": "faults",
    "duration_s": 4.0,
    "output_step_s": 0.5,
    "thrusters": {
        "custom": [
            {
                "id": 1,
                "position_m": [0.0, 0.0, 0.0],
                "direction": [1.0, 0.0, 0.0],
                "thrust_N": 1.0,
                "isp_s": 100.0,
            }
        ]
    },
    "firings": [{"thruster": 1, "start_s": 1.0, "end_s": 2.0}],
}


def _with(base, **thrusters):
    d = copy.deepcopy(base)
    d["thrusters"].update(thrusters)
    return impulso.Scenario.from_dict(d)


def test_a_magnitude_error_scales_the_impulse_and_the_propellant():
    res = impulso.simulate(_with(CENTRAL, errors=[{"thruster": 1, "thrust_pct": -20.0}]))
    assert res.summary["impulse_N_s"] == pytest.approx(0.8, rel=1e-12)
    assert res.summary["propellant_kg"] == pytest.approx(0.8 / (100.0 * 9.80665), rel=1e-9)


def test_a_misaligned_thruster_pushes_off_its_axis_by_the_angle():
    res = impulso.simulate(
        _with(CENTRAL, errors=[{"thruster": 1, "misalignment_deg": 2.0, "azimuth_deg": 0.0}])
    )
    # body x: e1 = unit(x × z) = −y, so the push tilts towards −y by 2°; the body is still (a
    # central thruster has no arm), so the Δv is that direction in ECI.
    dv = np.array(res.summary["delta_v_eci_m_s"])
    m = 5.0 - res.summary["propellant_kg"] / 2  # the Δv of 1 N·s on a body losing mass
    c = res.columns
    q = [c[k][0] for k in ("qw", "qx", "qy", "qz")]
    w, x, y, z = q
    dcm_eci_from_b = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    d_b = dcm_eci_from_b.T @ (dv / np.linalg.norm(dv))
    a = math.radians(2.0)
    assert d_b == pytest.approx([math.cos(a), -math.sin(a), 0.0], abs=1e-9)
    assert np.linalg.norm(dv) == pytest.approx(1.0 / m, rel=1e-6)


@pytest.mark.parametrize("d", [[1, 0, 0], [0, 0, 1], [0, 0, -1], [0.3, -0.4, 0.5]])
@pytest.mark.parametrize("angle, azimuth", [(0.0, 0.0), (1.5, 0.0), (10.0, 90.0), (45.0, -135.0)])
def test_tilt_turns_the_direction_by_the_misalignment(d, angle, azimuth):
    d = np.array(d, float) / np.linalg.norm(d)
    t = np.array(tilt(list(d), angle, azimuth))
    assert np.linalg.norm(t) == pytest.approx(1.0, abs=1e-15)
    assert math.degrees(math.acos(np.clip(t @ d, -1, 1))) == pytest.approx(angle, abs=1e-7)


def test_azimuths_a_quarter_turn_apart_tilt_perpendicular_ways():
    d = [0.0, 0.6, 0.8]
    a, b = np.array(tilt(d, 5.0, 30.0)) - d, np.array(tilt(d, 5.0, 120.0)) - d
    # both tilts are about as long, and their sideways parts are perpendicular
    side = lambda v: v - (v @ d) * np.array(d)  # noqa: E731
    assert side(a) @ side(b) == pytest.approx(0.0, abs=1e-15)


def test_a_valve_stuck_off_cuts_the_firing_and_one_stuck_on_fires_to_the_end():
    off = impulso.simulate(_with(CENTRAL, failures=[{"thruster": 1, "stuck": "off", "at_s": 1.25}]))
    assert off.summary["impulse_N_s"] == pytest.approx(0.25, rel=1e-12)
    on = impulso.simulate(_with(CENTRAL, failures=[{"thruster": 1, "stuck": "on", "at_s": 1.5}]))
    assert on.summary["impulse_N_s"] == pytest.approx(3.0, rel=1e-12)  # 1.0 to 4.0 s


@pytest.mark.parametrize(
    "thrusters, field",
    [
        ({"errors": [{"thruster": 9, "thrust_pct": 5.0}]}, "thrusters.errors[0].thruster"),
        ({"errors": [{"thruster": 1}, {"thruster": 1}]}, "thrusters.errors[1].thruster"),
        ({"errors": [{"thruster": 1, "thrust_pct": -150.0}]}, "thrusters.errors[0].thrust_pct"),
        (
            {"errors": [{"thruster": 1, "misalignment_deg": 95.0}]},
            "thrusters.errors[0].misalignment_deg",
        ),
        ({"failures": [{"thruster": 3, "stuck": "on"}]}, "thrusters.failures[0].thruster"),
        ({"failures": [{"thruster": 1, "stuck": "sideways"}]}, "thrusters.failures[0].stuck"),
    ],
)
def test_bad_faults_are_refused_by_name(thrusters, field):
    with pytest.raises(ScenarioError) as info:
        _with(CENTRAL, **thrusters)
    fields = [i.field for i in info.value.issues]
    assert any(f.startswith(field) for f in fields), fields


def test_a_stuck_on_valve_counts_in_the_propellant_check():
    d = copy.deepcopy(CENTRAL)
    d.update(duration_s=3000.0, output_step_s=10.0)
    d["spacecraft"] = {"mass_kg": 1.0, "size_m": [0.1, 0.1, 0.1]}
    d["thrusters"]["custom"][0]["isp_s"] = 10.0  # 1 N at Isp 10 s: 10 g/s, 1 kg in 100 s
    impulso.Scenario.from_dict(d)  # the firing alone burns 10 g
    d["thrusters"]["failures"] = [{"thruster": 1, "stuck": "on", "at_s": 2.0}]
    with pytest.raises(ScenarioError) as info:
        impulso.Scenario.from_dict(d)
    assert any(i.field == "firings" and "propellant" in i.reason for i in info.value.issues)


# ------------------------------------------------------------------ the controller's side

CONTROLLED = {
    "name": "held",
    "duration_s": 30.0,
    "output_step_s": 1.0,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0},
    "orbit": {"circular": {"altitude_km": 500.0}},
    "attitude": {"rate_rad_s": [0.0, -0.0011, 0.0]},
    "control": {
        "rate_hz": 10.0,
        "gains": {"bandwidth_hz": 0.05},
        "modes": [{"at_s": 0.0, "mode": "hold"}],
    },
}


def _controlled(**control):
    d = copy.deepcopy(CONTROLLED)
    d["control"].update(control)
    return d


def test_the_allocation_flies_the_table_and_the_propagation_the_real_thrusters():
    from impulso.engine.compile import compile_scenario

    d = _controlled()
    d["thrusters"]["errors"] = [{"thruster": 2, "thrust_pct": 10.0, "misalignment_deg": 1.0}]
    p = compile_scenario(impulso.Scenario.from_dict(d))
    real, table = p["thrusters"][1], p["control"]["nominal_thrusters"][1]
    assert real["thrust"] == pytest.approx(1.1 * table["thrust"])
    assert math.degrees(
        math.acos(np.dot(real["direction_b"], table["direction_b"]))
    ) == pytest.approx(1.0)
    assert p["thrusters"][0] == p["control"]["nominal_thrusters"][0]
    # without errors the core is given one table
    assert (
        "nominal_thrusters"
        not in compile_scenario(impulso.Scenario.from_dict(_controlled()))["control"]
    )


def test_sensor_noise_repeats_with_its_seed():
    noisy = lambda seed: impulso.Scenario.from_dict(  # noqa: E731
        _controlled(sensors={"attitude_noise_deg": 0.01, "rate_noise_deg_s": 0.001, "seed": seed})
    )
    a, b, c = (impulso.simulate(noisy(s)).columns["attitude_error_deg"] for s in (7, 7, 8))
    assert list(a) == list(b) and list(a) != list(c)


@pytest.mark.parametrize(
    "control, field",
    [
        ({"gains": {"kp_N_m_per_rad": [1e-4] * 3}}, "control.gains.kd_N_m_s_per_rad"),
        (
            {
                "gains": {
                    "kp_N_m_per_rad": [1e-4] * 3,
                    "kd_N_m_s_per_rad": [1e-3] * 3,
                    "damping": 0.7,
                }
            },
            "control.gains.damping",
        ),
        # Iz of the 3U is 6.7e-3 kg·m²: at 10 Hz kp may be at most 25 × 6.7e-3 = 0.17 N·m/rad about z
        (
            {"gains": {"kp_N_m_per_rad": [1e-3, 1e-3, 0.2], "kd_N_m_s_per_rad": [1e-3] * 3}},
            "control.gains.kp_N_m_per_rad",
        ),
        (
            {"modulation": {"kind": "pwpf", "u_on": 0.2, "u_off": 0.3}},
            "control.modulation.pwpf.u_off",
        ),
        ({"sensors": {"rate_noise_deg_s": -1.0}}, "control.sensors.rate_noise_deg_s"),
    ],
)
def test_bad_gains_modulation_and_sensors_are_refused_by_name(control, field):
    with pytest.raises(ScenarioError) as info:
        impulso.Scenario.from_dict(_controlled(**control))
    fields = [i.field for i in info.value.issues]
    assert any(f.startswith(field) for f in fields), fields


def test_explicit_gains_and_pwpf_run_and_hold():
    i = [4.0 / 12 * (0.01 + 0.1156), 4.0 / 12 * (0.01 + 0.1156), 4.0 / 12 * 0.02]
    wn = 2 * math.pi * 0.05
    gains = {
        "kp_N_m_per_rad": [x * wn * wn for x in i],
        "kd_N_m_s_per_rad": [x * 2 * 0.9 * wn for x in i],
    }
    res = impulso.simulate(impulso.Scenario.from_dict(_controlled(gains=gains)))
    assert res.columns["attitude_error_deg"][-1] < 0.1
    pwpf = impulso.simulate(impulso.Scenario.from_dict(_controlled(modulation={"kind": "pwpf"})))
    on = pwpf.summary["control"]["on_time_s"].values()
    assert all(abs(t / 0.1 - round(t / 0.1)) < 1e-9 for t in on)


def test_a_burn_gives_its_dv_and_reports_it():
    d = _controlled(
        modes=[
            {"at_s": 0.0, "mode": "burn", "toward": "velocity", "dv_m_s": 0.02, "align_deg": 3.0}
        ]
    )
    d["environment"] = {"gravity_gradient": False}
    res = impulso.simulate(impulso.Scenario.from_dict(d))
    (burn,) = res.summary["control"]["burns"]
    # the remainder modulator delivers the asked on-time to within one minimum pulse (none here)
    assert burn == {"at_s": 0.0, "dv_m_s": 0.02, "given_m_s": pytest.approx(0.02, rel=1e-9)}
    a = res.columns["a_m"]
    v = res.columns["speed_m_s"][0]
    assert a[-1] - a[0] == pytest.approx(2 * a[0] ** 2 * v * 0.02 / 398600441800000.0, rel=1e-2)
    assert res.columns["mode"][-1] == 4


def test_a_burn_along_an_axis_the_layout_cannot_push_is_named():
    # cube8 pushes along ±x and ±z only
    d = _controlled(modes=[{"at_s": 0.0, "mode": "burn", "axis_b": [0, 1, 0], "dv_m_s": 0.01}])
    with pytest.raises(impulso.ImpulsoError) as info:
        impulso.simulate(impulso.Scenario.from_dict(d))
    assert "control.modes[0].axis_b" in str(info.value) and "cannot push" in str(info.value)


@pytest.mark.parametrize(
    "on, expected", [(1.0, 1.0 - 0.05 + 0.1), (0.05, 0.5 * 0.05 * 0.5 + 0.5 * 0.5 * 0.1)]
)
def test_ramped_valves_deliver_less_on_opening_and_more_on_closing(on, expected):
    d = copy.deepcopy(CENTRAL)
    d["firings"] = [{"thruster": 1, "start_s": 1.0, "end_s": 1.0 + on}]
    res = impulso.simulate(_with(d, ramp_up_s=0.1, ramp_down_s=0.2))
    assert res.summary["impulse_N_s"] == pytest.approx(expected, rel=1e-12)
    assert res.summary["propellant_kg"] == pytest.approx(expected / (100.0 * 9.80665), rel=1e-9)


def test_ramps_need_the_nonlinear_model():
    d = copy.deepcopy(CENTRAL)
    d["model"] = {"attitude": "thesis_linear"}
    with pytest.raises(ScenarioError) as info:
        _with(d, ramp_up_s=0.01)
    assert any(i.field == "thrusters.ramp_up_s" for i in info.value.issues)


def test_point_turns_a_body_axis_to_the_sun():
    d = _controlled(modes=[{"at_s": 0.0, "mode": "point", "axis_b": [0, 0, -1], "toward": "sun"}])
    d["duration_s"] = 300.0
    d["control"]["gains"] = {"bandwidth_hz": 0.05}
    res = impulso.simulate(impulso.Scenario.from_dict(d))
    c = res.columns
    assert c["attitude_error_deg"][-1] < 0.5
    # independently: body −z in ECI against ERFA's Sun at the run's end
    erfa = pytest.importorskip("erfa")
    w, x, y, z = (c[k][-1] for k in ("qw", "qx", "qy", "qz"))
    minus_z_eci = -np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    epoch = res.problem["earth_orientation"]["tt0_days"]
    jd_tt = 2451545.0 + epoch[0] + epoch[1] + c["t_s"][-1] / 86400.0
    heliocentric, _ = erfa.epv00(jd_tt, 0.0)
    sun = -np.asarray(heliocentric["p"], float) * 1.495978707e11
    r = np.array([c["x_m"][-1], c["y_m"][-1], c["z_m"][-1]])
    to_sun = (sun - r) / np.linalg.norm(sun - r)
    assert math.degrees(math.acos(np.clip(minus_z_eci @ to_sun, -1, 1))) < 0.5

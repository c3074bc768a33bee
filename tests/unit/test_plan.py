"""Burn planning (docs/plan.md): each kind of target is planned, flown in 6-DOF with the
thrusters and the controller, and reached within 1 % of the change asked (the issue's bound;
the finite burn's losses are corrected by flying again). Point-mass gravity, so that the
osculating elements are the ones the target speaks of."""

import math

import pytest

import impulso
from impulso.analysis.burn_plan import Target, fly
from impulso.errors import ScenarioError

BASE = {
    "name": "plan",
    "duration_s": 10.0,
    "output_step_s": 1.0,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0, "min_on_time_s": 0.01},
    "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
    "attitude": {"rate_rad_s": [0.0, -0.0011, 0.0]},
    "environment": {"gravity_gradient": False},
}
ELLIPTIC = {
    **BASE,
    "orbit": {
        "keplerian": {
            "a_km": 6978.0,
            "e": 0.01,
            "i_deg": 30.0,
            "raan_deg": 10.0,
            "argp_deg": 40.0,
            "nu_deg": 100.0,
        }
    },
}


def _fly(base, text, at_s=None):
    return fly(impulso.Scenario.from_dict(base), Target.parse(text, at_s))


@pytest.mark.parametrize(
    "base, target",
    [
        (BASE, "delta_a_m=100"),
        (BASE, "delta_a_m=-40"),
        (BASE, "apogee_km=505"),
        (ELLIPTIC, "perigee_km=520"),
        (BASE, "delta_i_deg=0.004"),
    ],
)
def test_a_planned_burn_reaches_its_target_within_one_percent(base, target):
    p, result, figures = _fly(base, target)
    assert figures["relative_error"] < 0.01, figures
    # The burn is what the plan says: the controller gave the Δv it was asked for, to the
    # remainder modulator's carry of a minimum pulse or two of the pushing pair.
    (burn,) = result.summary["control"]["burns"]
    assert abs(burn["given_m_s"] - p.dv_m_s) <= 2 * 0.01 * p.force_N / 4.0 * 1.001
    # Tsiolkovsky counts the burn; the slews and the attitude pulses come on top of it.
    assert figures["propellant_kg"] >= p.propellant_tsiolkovsky_kg * (1 - 1e-3)


def test_an_apogee_burn_waits_for_apogee_on_an_elliptic_orbit():
    from impulso.engine.compile import initial_state
    from impulso.native import core

    p, result, _ = _fly(ELLIPTIC, "perigee_km=520")
    c = result.columns
    # the impulse's time is where the radius peaks
    k = min(range(len(result)), key=lambda j: abs(c["t_s"][j] - p.impulse_at_s))
    radius = c["radius_m"]
    assert radius[k] >= max(radius[max(k - 60, 0) : k + 60]) - 1.0
    assert p.toward == "anti_velocity"  # lowering the perigee: push against the motion
    r, v = initial_state(impulso.Scenario.from_dict(ELLIPTIC))
    assert core().state_to_elements(398600441800000.0, r, v)["e"] == pytest.approx(0.01)


def test_a_dv_vector_is_given_at_its_time():
    p, result, figures = _fly(BASE, "dv_eci_m_s=0.01,-0.02,0.005", at_s=300.0)
    assert p.impulse_at_s == 300.0 and p.toward == "inertial"
    assert figures["relative_error"] < 0.01
    got = result.summary["delta_v_eci_m_s"]
    assert math.dist(got, [0.01, -0.02, 0.005]) < 0.01 * math.hypot(0.01, 0.02, 0.005)


@pytest.mark.parametrize(
    "text, at_s, field",
    [
        ("delta_b_m=3", None, "--target"),
        ("delta_a_m", None, "--target"),
        ("delta_a_m=abc", None, "--target"),
        ("delta_a_m=0", None, "--target"),
        ("dv_eci_m_s=1,2", 100.0, "--target"),
        ("dv_eci_m_s=0.01,0,0", None, "--at-s"),
        ("dv_eci_m_s=0.01,0,0", 1.0, "--at-s"),  # before the slew is done
        ("delta_a_m=1e9", None, "--target"),  # a Δv beyond one burn
        ("delta_a_m=-1e6", None, "--target"),  # inside the Earth
    ],
)
def test_bad_targets_are_refused_by_name(text, at_s, field):
    with pytest.raises(ScenarioError) as info:
        _fly(BASE, text, at_s)
    assert info.value.issues[0].field == field, info.value.issues


def test_a_layout_that_cannot_push_without_turning_cannot_plan():
    d = {
        **BASE,
        "thrusters": {
            "custom": [
                {
                    "id": 1,
                    "position_m": [0.0, 0.05, 0.0],
                    "direction": [1.0, 0.0, 0.0],
                    "thrust_N": 0.01,
                },
                {
                    "id": 2,
                    "position_m": [0.0, -0.05, 0.0],
                    "direction": [-1.0, 0.0, 0.0],
                    "thrust_N": 0.01,
                },
            ]
        },
    }
    with pytest.raises(ScenarioError) as info:
        _fly(d, "delta_a_m=10")
    assert info.value.issues[0].field == "thrusters"


def test_the_cli_writes_the_plan_and_its_run(tmp_path):
    import json

    import yaml

    from impulso.cli import main

    src = tmp_path / "s.yaml"
    src.write_text(yaml.safe_dump(BASE))
    with pytest.raises(SystemExit) as exit_info:
        main(["plan", str(src), "--target", "delta_a_m=30", "--out", str(tmp_path / "out")])
    assert exit_info.value.code in (0, None)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["plan"]["relative_error"] < 0.01 and summary["plan"]["target"] == {
        "delta_a_m": 30.0
    }
    planned = impulso.Scenario.from_file(tmp_path / "out" / "plan.yaml")
    assert [m.mode for m in planned.control.modes] == ["point", "burn"]
    with pytest.raises(SystemExit) as exit_info:
        main(["plan", str(src), "--target", "nonsense"])
    assert exit_info.value.code == 2

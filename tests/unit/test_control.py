"""The `control:` section through the product: scenario, compile, core, summary.

The closed-loop physics is checked in the core (crates/impulso-core/tests/validation/control.rs:
detumble, the minimum-impulse floor, propellant = Σ on-time × flow, LVLH hold within 0.1°);
these check that a user's scenario reaches it and that bad settings are refused by name."""

import pytest

import impulso
from impulso.errors import ScenarioError

BASE = {
    "name": "control",
    "duration_s": 120.0,
    "output_step_s": 1.0,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0, "min_on_time_s": 0.01},
    "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
    "attitude": {"rate_rad_s": [0.1745, -0.1745, 0.1745]},
    "control": {
        "rate_hz": 10.0,
        "gains": {"bandwidth_hz": 0.1, "damping": 0.9},
        "modes": [
            {"at_s": 0.0, "mode": "detumble"},
            {"at_s": 60.0, "mode": "hold", "reference": "lvlh"},
        ],
    },
}


def _scenario(**changes):
    import copy

    d = copy.deepcopy(BASE)
    for path, value in changes.items():
        node = d
        *head, last = path.split(".")
        for key in head:
            node = node[key]
        node[last] = value
    return impulso.Scenario.from_dict(d)


def test_a_detumbled_then_held_cubesat_ends_near_lvlh_with_its_pulses_reported():
    res = impulso.simulate(_scenario())
    s = res.summary
    c = s["control"]
    assert set(c["pulses"]) == {str(k) for k in range(1, 9)}
    on = sum(c["on_time_s"].values())
    mdot = 0.01 / (60.0 * 9.80665)
    assert s["propellant_kg"] == pytest.approx(on * mdot, rel=1e-9)
    assert c["last_attitude_error_deg"] < 0.5
    f = s["final"]
    assert max(abs(f["roll_deg"]), abs(f["pitch_deg"]), abs(f["yaw_deg"])) < 0.5


@pytest.mark.parametrize(
    "changes, field",
    [
        ({"control.gains": {"bandwidth_hz": 2.0, "damping": 0.9}}, "control.gains.bandwidth_hz"),
        ({"thrusters.min_on_time_s": 0.2}, "thrusters.min_on_time_s"),
        ({"control.modes": []}, "control.modes"),
        (
            {"control.modes": [{"at_s": 5.0, "mode": "detumble"}, {"at_s": 1.0, "mode": "hold"}]},
            "control.modes[1].at_s",
        ),
        ({"control.modes": [{"at_s": 0.0, "mode": "spin"}]}, "control.modes[0]"),
        (
            {"duration_s": 30 * 86400.0, "output_step_s": 100.0, "control.rate_hz": 20.0},
            "control.rate_hz",
        ),  # 51.8 million periods
    ],
)
def test_bad_control_settings_are_refused_by_name(changes, field):
    with pytest.raises(ScenarioError) as info:
        _scenario(**changes)
    fields = [i.field for i in info.value.issues]
    assert any(f.startswith(field) for f in fields), fields


def test_control_needs_the_nonlinear_model():
    with pytest.raises(ScenarioError) as info:
        _scenario(**{"model": {"attitude": "thesis_linear"}})
    assert any(i.field == "control" for i in info.value.issues)


def test_the_cli_table_reports_the_controller():
    from impulso.cli.run import summary_table

    table = summary_table(impulso.simulate(_scenario(duration_s=20.0)))
    labels = list(table.columns[0]._cells)
    value = list(table.columns[1]._cells)[labels.index("control")]
    assert "pulses" in value and "s on" in value


def test_a_slew_turns_the_body_to_its_target():
    modes = [
        {"at_s": 0.0, "mode": "hold", "reference": "lvlh"},
        {"at_s": 5.0, "mode": "slew", "reference": "lvlh", "yaw_deg": 30.0, "max_rate_deg_s": 2.0},
    ]
    res = impulso.simulate(
        _scenario(
            **{
                "attitude.rate_rad_s": [0.0, -0.0011, 0.0],
                "control.modes": modes,
                "duration_s": 100.0,
            }
        )
    )
    f = res.summary["final"]
    assert (
        abs(f["yaw_deg"] - 30.0) < 0.5 and abs(f["roll_deg"]) < 0.5 and abs(f["pitch_deg"]) < 0.5
    ), f


def test_the_time_series_carries_the_control_columns():
    import math

    from impulso.results import COLUMNS, CONTROL_COLUMNS

    res = impulso.simulate(_scenario(duration_s=80.0))
    names = res.timeseries.column_names
    assert names == list(COLUMNS) + list(CONTROL_COLUMNS)
    t = res.columns["t_s"]
    mode, err = res.columns["mode"], res.columns["attitude_error_deg"]
    # detumble until 60 s (no target: NaN), hold after
    assert all(m == 0 for m, ti in zip(mode, t) if ti < 60.0) and all(
        m == 1 for m, ti in zip(mode, t) if ti >= 60.0
    )
    assert all(math.isnan(e) for e, ti in zip(err, t) if ti < 60.0)
    assert err[-1] == pytest.approx(
        math.sqrt(
            res.columns["roll_deg"][-1] ** 2
            + res.columns["pitch_deg"][-1] ** 2
            + res.columns["yaw_deg"][-1] ** 2
        ),
        rel=0.05,
    )
    # without control, the table is as before
    plain = impulso.simulate(impulso.presets.get("thesis"))
    assert plain.timeseries.column_names == list(COLUMNS)


def test_point_turns_a_body_axis_to_nadir():
    import numpy as np

    # body x starts along track (LVLH): a 90° turn; the axis is given unnormalised on purpose
    modes = [{"at_s": 0.0, "mode": "point", "axis_b": [2.0, 0.0, 0.0], "toward": "nadir"}]
    res = impulso.simulate(
        _scenario(
            **{
                "attitude.rate_rad_s": [0.0, -0.0011, 0.0],
                "control.modes": modes,
                "duration_s": 200.0,
            }
        )
    )
    c = res.columns
    q = [c[k][-1] for k in ("qw", "qx", "qy", "qz")]
    w, x, y, z = q
    # body x in ECI: the first column of the rotation matrix of q
    z_eci = np.array([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)])
    r = np.array([c["x_m"][-1], c["y_m"][-1], c["z_m"][-1]])
    off = np.degrees(np.arccos(np.clip(z_eci @ (-r / np.linalg.norm(r)), -1, 1)))
    assert off < 0.5, off
    assert c["mode"][-1] == 3 and abs(c["attitude_error_deg"][-1] - off) < 1e-6


def test_mpc_reaches_the_core_and_slews_the_body():
    s = _scenario(
        **{
            "attitude.rate_rad_s": [0.0, -0.0011, 0.0],
            "control.law": "mpc",
            "control.mpc": {"horizon": 10, "propellant_weight_per_g": 2.0},
            "control.modes": [
                {"at_s": 0.0, "mode": "hold", "reference": "lvlh"},
                {
                    "at_s": 5.0,
                    "mode": "slew",
                    "reference": "lvlh",
                    "yaw_deg": 30.0,
                    "max_rate_deg_s": 2.0,
                },
            ],
            "duration_s": 100.0,
        }
    )
    law = s.compile()["control"]["law"]
    assert law == {
        "mpc": {
            "horizon": 10,
            "attitude_weight": 1.0,
            "rate_weight": 0.0,
            "propellant_weight": 2000.0,
            "terminal_weight": 1.0,
        }
    }
    summary = impulso.simulate(s).summary
    f = summary["final"]
    assert (
        abs(f["yaw_deg"] - 30.0) < 0.5 and abs(f["roll_deg"]) < 0.5 and abs(f["pitch_deg"]) < 0.5
    ), f
    assert summary["control"]["solver_fallbacks"] == 0


def test_pd_is_the_default_law():
    assert _scenario().compile()["control"]["law"] == "pd"


@pytest.mark.parametrize(
    "mpc, field",
    [
        ({"horizon": 0}, "control.mpc.horizon"),
        ({"horizon": 201}, "control.mpc.horizon"),
        ({"attitude_weight_per_rad2": 0.0}, "control.mpc.attitude_weight_per_rad2"),
        ({"propellant_weight_per_g": -1.0}, "control.mpc.propellant_weight_per_g"),
        ({"horizon_s": 2.0}, "control.mpc.horizon_s"),
    ],
)
def test_bad_mpc_settings_are_refused_by_name(mpc, field):
    with pytest.raises(ScenarioError) as info:
        _scenario(**{"control.law": "mpc", "control.mpc": mpc})
    fields = [i.field for i in info.value.issues]
    assert any(f.startswith(field) for f in fields), fields


def test_pointing_statistics_per_mode_read_the_error_column():
    import numpy as np

    res = impulso.simulate(_scenario(duration_s=90.0))
    (hold,) = res.summary["control"]["pointing"]  # the detumble has no target: not listed
    t, err = np.asarray(res.columns["t_s"]), np.asarray(res.columns["attitude_error_deg"])
    span = err[t >= 60.0]
    assert hold["mode"] == "hold" and hold["at_s"] == 60.0
    assert hold["max_deg"] == pytest.approx(span.max()) and hold["last_deg"] == pytest.approx(
        span[-1]
    )
    assert hold["rms_deg"] == pytest.approx(float(np.sqrt(np.mean(span**2))))
    assert hold["last_deg"] <= hold["p95_deg"] <= hold["max_deg"]


def test_a_layout_that_cannot_turn_about_an_axis_is_refused_before_the_run():
    # two thrusters making a couple about z only: nothing turns the body about x or y
    thrusters = {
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
                "direction": [1.0, 0.0, 0.0],
                "thrust_N": 0.01,
            },
        ]
    }
    with pytest.raises(ScenarioError) as info:
        _scenario(thrusters=thrusters)
    (issue,) = [i for i in info.value.issues if i.field == "thrusters"]
    assert "about body +x, -x, +y, -y:" in issue.reason

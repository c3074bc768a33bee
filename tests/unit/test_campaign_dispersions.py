"""The dispersions file: every wrong path and distribution named in its error, the grid gives
exactly the grid, the realised samples are the scenarios the file describes, and the check
before a campaign counts the invalid draws."""

from __future__ import annotations

import itertools
import math

import pytest

from impulso import presets
from impulso.campaign import build_plan
from impulso.campaign.dispersions import dispersions_from_data
from impulso.errors import ScenarioError
from impulso.scenario import Scenario


def thesis(**changes) -> Scenario:
    return Scenario.model_validate({**presets.get("thesis").to_dict(), **changes})


def plan_of(data: dict, scenario: Scenario | None = None, **kw):
    return build_plan(scenario or thesis(), dispersions_from_data(data), **kw)


def error_of(data: dict, scenario: Scenario | None = None, **kw) -> tuple[str, str]:
    with pytest.raises(ScenarioError) as e:
        plan_of(data, scenario, **kw)
    return e.value.field, e.value.reason


N = {"normal": {"sigma": 0.1}}


@pytest.mark.parametrize(
    "data, field, words",
    [
        (
            {"vary": {"spacecraft.mas_kg": N}},
            "vary.spacecraft.mas_kg",
            "spacecraft has no field 'mas_kg'",
        ),
        ({"vary": {"firings[3].start_s": N}}, "vary.firings[3].start_s", "firings has 1 item(s)"),
        (
            {"vary": {"firings[0].thruster": N}},
            "vary.firings[0].thruster",
            "integer field: sweep its values with grid",
        ),
        ({"vary": {"thrusters.isp_s": N}}, "vary.thrusters.isp_s", "not set (null)"),
        ({"vary": {"attitude.reference": N}}, "vary.attitude.reference", "not a number"),
        (
            {"vary": {"control.rate_hz": N}},
            "vary.control.rate_hz",
            "control is not set in the base scenario",
        ),
        ({"vary": {"spacecraft[0]": N}}, "vary.spacecraft[0]", "not a list"),
        ({"vary": {"spacecraft.": N}}, "vary.spacecraft.", "cannot read the path"),
        ({"vary": {"firings[-1].start_s": N}}, "vary.firings[-1].start_s", "cannot read the path"),
        ({"vary": {"a..b": N}}, "vary.a..b", "cannot read the path"),
        ({"vary": {"spacecraft": N}}, "vary.spacecraft", "not a number"),
        (
            {"vary": {"spacecraft.mass_kg": {"cone": {"half_angle_deg": 1}}}},
            "vary.spacecraft.mass_kg.cone",
            "thrusters.misalignment_deg",
        ),
        (
            {"vary": {"spacecraft.mass_kg": {"jitter": {"sigma_s": 1}}}},
            "vary.spacecraft.mass_kg.jitter",
            "shifts a time",
        ),
        (
            {"vary": {"thrusters.misalignment_deg": {"normal": {"sigma": 1, "mean": 2}}}},
            "vary.thrusters.misalignment_deg.normal",
            "sigma only",
        ),
        (
            {"vary": {"thrusters.misalignment_deg": {"uniform": {"low": 0, "high": 95}}}},
            "vary.thrusters.misalignment_deg.uniform",
            "0..90",
        ),
        (
            {"vary": {"thrusters.thrust_N[9]": N}},
            "vary.thrusters.thrust_N[9]",
            "thruster 9 does not exist (cube8 has thrusters 1..8)",
        ),
        (
            {"vary": {"thrusters.thrust_N": {"jitter": {"sigma_s": 1}}}},
            "vary.thrusters.thrust_N",
            "normal or uniform",
        ),
        (
            {"vary": {"attitude.rate_rad_s[1]": {"normal": {"sigma_pct": 5}}}},
            "vary.attitude.rate_rad_s[1].normal.sigma_pct",
            "base value of 0",
        ),
        (
            {"vary": {"spacecraft.mass_kg": {"normal": {"sigma": 0.01, "truncate": [6, 7]}}}},
            "vary.spacecraft.mass_kg.normal.truncate",
            "holds",
        ),
        (
            {
                "vary": {"spacecraft.mass_kg": N},
                "collect": {"times_s": [1], "columns": ["torque_cmd_x_N_m"]},
            },
            "collect.columns[0]",
            "the scenario has no control",
        ),
        (
            {"vary": {"spacecraft.mass_kg": N}, "collect": {"times_s": [11], "columns": ["a_m"]}},
            "collect.times_s[0]",
            "after the end of the run",
        ),
        ({"grid": {"orbit.circular": [1]}}, "grid.orbit.circular", "a section"),
        ({}, "vary", "nothing to vary"),
        ({"vary": {"spacecraft.mass_kg": N}}, "samples", "--samples"),
    ],
)
def test_every_wrong_path_is_named_with_its_rule(data, field, words):
    data = {"samples": 3, **data} if field != "samples" else data
    got_field, reason = error_of(data)
    assert got_field == field
    assert words in reason, reason


@pytest.mark.parametrize(
    "data, field, words",
    [
        ({"vary": {"a.b": {"gauss": {"sigma": 1}}}}, "vary.a.b.gauss", "unknown field"),
        (
            {"vary": {"a.b": {"normal": {"sigma": 1, "sigma_pct": 1}}}},
            "vary.a.b.normal",
            "exactly one of sigma and sigma_pct",
        ),
        (
            {"vary": {"a.b": {"normal": {}}}},
            "vary.a.b.normal",
            "exactly one of sigma and sigma_pct",
        ),
        ({"vary": {"a.b": {"normal": {"sigma": -1}}}}, "vary.a.b.normal.sigma", "greater than 0"),
        (
            {"vary": {"a.b": {"uniform": {"low": 2, "high": 1}}}},
            "vary.a.b.uniform.high",
            "greater than low",
        ),
        (
            {"vary": {"a.b": {"cone": {"half_angle_deg": 100}}}},
            "vary.a.b.cone.half_angle_deg",
            "at most 90",
        ),
        ({"vary": {"a.b": {}}}, "vary.a.b", "exactly one of normal, uniform, cone, jitter"),
        (
            {"vary": {"firings[*].start_s": {"normal": {"sigma": "x"}}}},
            "vary.firings[*].start_s.normal.sigma",
            "number",
        ),
        ({"grid": {"firings[0].end_s": 5}}, "grid.firings[0].end_s", "list of the values"),
        ({"grid": {"firings[0].end_s": []}}, "grid.firings[0].end_s", "1 to"),
        ({"samples": 0, "vary": {}}, "samples", "at least 1"),
        (
            {"sample": 3},
            "sample",
            "unknown field (check the spelling; see schema/dispersions.schema.json)",
        ),
        ({"vary": {1: {"normal": {"sigma": 1}}}}, "vary.1", "a path must be text"),
        ({"collect": {"times_s": [2, 1], "columns": ["a_m"]}}, "collect.times_s[1]", "ascending"),
    ],
)
def test_every_wrong_distribution_is_named_at_load(data, field, words):
    with pytest.raises(ScenarioError) as e:
        dispersions_from_data(data)
    assert e.value.field == field, str(e.value)
    assert words in e.value.reason, e.value.reason


def test_a_grid_sweep_gives_exactly_the_grid():
    ends = [5.06, 5.1, 5.2]
    thrusts = [0.5, 1.0]
    plan = plan_of({"grid": {"firings[0].end_s": ends, "thrusters.thrust_N": thrusts}})
    assert plan.samples == 6
    got = []
    for k in range(plan.samples):
        values, s = plan.scenario_of(k)
        assert values == {
            "firings[0].end_s": s.firings[0].end_s,
            "thrusters.thrust_N": s.thrusters.thrust_N,
        }
        got.append((s.firings[0].end_s, s.thrusters.thrust_N))
    assert got == list(itertools.product(ends, thrusts))  # row-major in the file's order, each once


def test_a_grid_with_draws_runs_the_samples_at_every_point_with_the_same_draws():
    plan = plan_of(
        {
            "grid": {"thrusters.thrust_N": [0.5, 2.0]},
            "vary": {"spacecraft.mass_kg": {"uniform": {"low": 4, "high": 6}}},
        },
        samples=4,
    )
    assert plan.samples == 8
    masses = [plan.realise(k)[0]["spacecraft.mass_kg"] for k in range(8)]
    assert masses[:4] == masses[4:]  # common random numbers across the sweep's points
    assert len(set(masses[:4])) == 4
    assert [plan.realise(k)[0]["thrusters.thrust_N"] for k in range(8)] == [0.5] * 4 + [2.0] * 4


def test_grid_takes_any_value_a_field_accepts():
    plan = plan_of(
        {
            "grid": {
                "integrator.method": ["dop853", "dopri5"],
                "attitude.rate_rad_s": [[0, 0, 0], [0, 0.1, 0]],
            }
        }
    )
    s = [plan.scenario_of(k)[1] for k in range(4)]
    assert [x.integrator.method for x in s] == ["dop853", "dop853", "dopri5", "dopri5"]
    assert s[1].attitude.rate_rad_s == [0, 0.1, 0]
    assert plan.columns() == {
        "integrator.method": False,
        "attitude.rate_rad_s": False,
    }  # text columns


def test_thrust_and_tilt_are_each_thrusters_real_hardware():
    plan = plan_of(
        {
            "vary": {
                "thrusters.thrust_N[2]": {"uniform": {"low": 0.9, "high": 1.1}},
                "thrusters.misalignment_deg": {"cone": {"half_angle_deg": 2}},
            }
        },
        scenario=thesis(
            thrusters={
                "layout": "cube8",
                "thrust_N": 1.0,
                "errors": [{"thruster": 2, "thrust_pct": 3.0}],
            }
        ),
        samples=5,
    )
    values, s = plan.scenario_of(0)
    assert s.thrusters.thrust_N == 1.0  # the table (what a controller allocates with) is kept
    assert math.isclose(s.thrusters.thrust_of(2), values["thrusters.thrust_N[2]"], rel_tol=1e-12)
    errors = {e.thruster: e for e in s.thrusters.errors}
    assert sorted(errors) == list(range(1, 9))
    for tid, e in errors.items():
        assert e.misalignment_deg == values[f"thrusters.misalignment_deg[{tid}]"] <= 2
        assert e.azimuth_deg == values[f"thrusters.azimuth_deg[{tid}]"]


def test_a_firing_start_jitter_moves_the_whole_firing():
    plan = plan_of({"vary": {"firings[*].start_s": {"jitter": {"sigma_s": 0.01}}}}, samples=20)
    for k in range(20):
        values, s = plan.scenario_of(k)
        f = s.firings[0]
        assert f.start_s == values["firings[0].start_s"] != 5.0
        assert math.isclose(f.end_s - f.start_s, 0.05, abs_tol=1e-12)


def test_control_fields_are_paths_too():
    s = presets.get("cubesat-3u-control")
    plan = plan_of(
        {
            "vary": {
                "control.modes[1].yaw_deg": {"normal": {"sigma": 1}},
                "control.rate_hz": {"uniform": {"low": 4, "high": 6}},
            }
        },
        s,
        samples=3,
    )
    values, realised = plan.scenario_of(0)
    assert realised.control.modes[1].yaw_deg == values["control.modes[1].yaw_deg"]
    assert realised.control.rate_hz == values["control.rate_hz"]


def test_the_check_before_a_campaign_counts_the_invalid_draws():
    # mass 5 kg, sigma 5 kg: a mass below 0.001 kg is refused, and so is one below 0.01 kg, which
    # the 1 N thruster would push at more than 100 m/s²: P(mass < 0.01 kg) = Φ(−0.998) = 0.1592.
    # The check says which fraction of the draws is invalid, within its binomial error.
    plan = plan_of({"vary": {"spacecraft.mass_kg": {"normal": {"sigma": 5}}}}, samples=100_000)
    bad, checked, reasons = plan.check_draws(2000)
    p = 0.5 * math.erfc(0.998 / math.sqrt(2))
    assert checked == 2000
    assert abs(bad / checked - p) < 4 * math.sqrt(p * (1 - p) / checked)
    assert set(reasons) - {"spacecraft.mass_kg: must be at least 0.001"} <= {
        r for r in reasons if "at most 100 m/s²" in r
    }
    assert reasons["spacecraft.mass_kg: must be at least 0.001"] > 0.9 * bad


def test_the_same_seed_gives_the_same_sample_whatever_else_is_drawn_before():
    d = {"vary": {"spacecraft.mass_kg": {"normal": {"sigma": 0.1}}}, "seed": 11}
    a, b = plan_of(d, samples=1000), plan_of(d, samples=10)
    assert a.realise(7) == b.realise(
        7
    )  # a sample's numbers are its index's, not its campaign size's
    assert a.realise(7) != a.realise(8)
    assert plan_of(d, samples=10, seed=12).realise(7) != a.realise(7)


def test_the_dispersions_schema_is_generated_and_current():
    from pathlib import Path

    from impulso.campaign.schema_export import dispersions_schema
    from impulso.scenario.schema_export import render

    committed = Path(__file__).parents[2] / "schema" / "dispersions.schema.json"
    assert committed.read_text(encoding="utf-8") == render(dispersions_schema), "run `make schema`"
    assert "Generated" in dispersions_schema()["$comment"]


def test_custom_thrusters_by_list_index_and_by_thruster_number():
    from pathlib import Path

    s = Scenario.from_file(Path(__file__).parents[2] / "examples" / "custom-thrusters.yaml")
    plan = plan_of(
        {
            "vary": {
                "thrusters.custom[2].thrust_N": {
                    "uniform": {"low": 0.009, "high": 0.011}
                },  # the table of custom[2] (id 3)
                "thrusters.thrust_N[4]": {
                    "normal": {"sigma_pct": 10}
                },  # the real thrust of thruster number 4
                "spacecraft.mass_kg": {"normal": {"sigma_pct": 1}},
            }
        },
        s,
        samples=4,
    )
    assert list(plan.columns()) == [
        "thrusters.custom[2].thrust_N",
        "thrusters.thrust_N[4]",
        "spacecraft.mass_kg",
    ]
    values, r = plan.scenario_of(1)
    assert r.thrusters.custom[2].thrust_N == values["thrusters.custom[2].thrust_N"] != 0.01
    assert r.thrusters.errors[0].thruster == 4
    assert math.isclose(r.thrusters.thrust_of(4), values["thrusters.thrust_N[4]"], rel_tol=1e-12)
    assert [t.thrust_N for t in r.thrusters.custom][:2] + [r.thrusters.custom[3].thrust_N] == [
        0.01,
        0.01,
        0.01,
    ]
    with pytest.raises(ScenarioError, match="custom thrusters are 1, 2, 3, 4"):
        plan_of({"vary": {"thrusters.thrust_N[5]": N}, "samples": 2}, s)
    with pytest.raises(ScenarioError, match=r"thrusters.custom has 4 item"):
        plan_of({"vary": {"thrusters.custom[4].thrust_N": N}, "samples": 2}, s)

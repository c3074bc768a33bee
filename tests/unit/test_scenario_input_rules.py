"""Rules of a scenario's input found by probing (the issue's section 7): a YAML file is validated
as strictly as a JSON body (no number from a string, no boolean for a number), an integer too
long to read is named at its field, a valve ramp the run's time cannot resolve is refused with
its bound, and the magnetic field's years are checked before the run."""

from __future__ import annotations

import sys

import pytest

from impulso.errors import ScenarioError
from impulso.presets import get
from impulso.scenario import Scenario
from impulso.scenario.io import scenario_from_text, scenario_to_yaml
from impulso.scenario.limits import shortest_ramp_s

THESIS_YAML = scenario_to_yaml(get("thesis"))


def issues(text: str) -> dict[str, str]:
    with pytest.raises(ScenarioError) as e:
        scenario_from_text(text)
    return {i.field: i.reason for i in e.value.issues}


def with_field(degree: str) -> str:
    d = get("thesis").to_dict()
    d["environment"]["gravity"] = {"field": "egm2008", "degree": 20, "order": 0}
    text = scenario_to_yaml(Scenario.from_dict(d))
    assert text.count("degree: 20") == 1
    return text.replace("degree: 20", f"degree: {degree}")


@pytest.mark.parametrize("degree", ["'20'", "true", "20.5", "'twenty'"])
def test_yaml_is_as_strict_as_json(degree):
    assert issues(with_field(degree)) == {"environment.gravity.degree": "must be an integer"}


def test_yaml_numbers_and_dates_read_as_json_and_yaml_1_2_read_them():
    s = scenario_from_text(with_field("20").replace("duration_s: 10.0", "duration_s: 1e1"))
    assert s.duration_s == 10.0 and s.environment.gravity.degree == 20
    dated = THESIS_YAML.replace("'2026-01-01T00:00:00Z'", "2026-01-01")
    assert scenario_from_text(dated).orbit.epoch.isoformat() == "2026-01-01T00:00:00+00:00"
    assert issues(THESIS_YAML.replace("duration_s: 10.0", "duration_s: '10'")) == {
        "duration_s": "must be a number"
    }


def test_an_integer_too_long_to_read_is_named_at_its_field():
    digits = "9" * (sys.get_int_max_str_digits() + 700)
    text = THESIS_YAML.replace("thruster: 1,", f"thruster: {digits},", 1)
    ((field, reason),) = issues(text).items()
    assert field == "firings[0].thruster" and f"{len(digits)} digits" in reason


@pytest.mark.parametrize("ramp", [1e-15, 1e-300, 3e-14])
@pytest.mark.parametrize("name", ["ramp_up_s", "ramp_down_s"])
def test_a_ramp_shorter_than_the_run_resolves_is_refused_with_its_bound(name, ramp):
    d = get("thesis").to_dict()
    d["thrusters"][name] = ramp
    with pytest.raises(ScenarioError) as e:
        Scenario.from_dict(d)
    (issue,) = e.value.issues
    assert issue.field == f"thrusters.{name}"
    assert f"{shortest_ramp_s(10.0):.3g} s" in issue.reason
    d["thrusters"][name] = shortest_ramp_s(10.0)
    Scenario.from_dict(d)


def test_the_ramp_bound_grows_with_the_run():
    d = get("thesis").to_dict()
    d.update(duration_s=2.1e6, output_step_s=100.0)
    d["thrusters"]["ramp_up_s"] = 1e-10  # a double at 2e6 s resolves 2.3e-10 s
    with pytest.raises(ScenarioError, match=r"at least 7.46e-09 s"):
        Scenario.from_dict(d)


def _magnetic(epoch: str, duration_s: float = 10.0) -> dict:
    d = get("thesis").to_dict()
    d.update(duration_s=duration_s, output_step_s=duration_s / 100)
    d["orbit"]["epoch"] = epoch
    d["environment"] = {"magnetic": {}}
    return d


@pytest.mark.parametrize(
    "epoch", ["2031-01-01T00:00:00Z", "2030-06-01T00:00:00Z", "2150-01-01T00:00:00Z"]
)
def test_a_run_outside_igrfs_years_is_refused_at_the_epoch(epoch):
    with pytest.raises(ScenarioError) as e:
        Scenario.from_dict(_magnetic(epoch))
    (issue,) = e.value.issues
    assert issue.field == "orbit.epoch" and "IGRF-14's years, 1900 to 2030" in issue.reason


def test_the_igrf_years_are_the_cores_and_the_run_is_taken_at_its_middle():
    from impulso.errors import SpecError
    from impulso.native import core
    from impulso.scenario.environment import IGRF_YEARS

    first, last = IGRF_YEARS
    for year in (first, last):
        core().igrf_b_itrf(year, [[7e6, 0.0, 0.0]])
    for year in (first - 0.01, last + 0.01):
        with pytest.raises(SpecError, match="IGRF-14"):
            core().igrf_b_itrf(year, [[7e6, 0.0, 0.0]])
    # 29 days from 2029-12-01: the middle, 15 December, is within the years; from 20 December
    # the middle is 3 January 2030, past the last (1 January 2030), though the epoch is not.
    Scenario.from_dict(_magnetic("2029-12-01T00:00:00Z", 29 * 86400.0))
    with pytest.raises(ScenarioError, match=r"its middle, year 2030.01"):
        Scenario.from_dict(_magnetic("2029-12-20T00:00:00Z", 29 * 86400.0))

"""astropy Quantity and Time values in a scenario (scenario/quantities.py): converted to the unit
the field's name implies, a wrong dimension an error naming the field, plain numbers unchanged."""

from __future__ import annotations

import math
from datetime import datetime, timezone

import pytest

import impulso
from impulso.errors import ScenarioError

u = pytest.importorskip("astropy.units")
Time = pytest.importorskip("astropy.time").Time


def _thesis() -> dict:
    return impulso.presets.get("thesis").to_dict()


def test_quantities_are_converted_to_the_fields_unit():
    d = _thesis()
    d["spacecraft"]["mass_kg"] = 5000 * u.g
    d["duration_s"] = 0.2 * u.min
    d["orbit"]["circular"]["altitude_km"] = 1.0e6 * u.m
    d["orbit"]["circular"]["inclination_deg"] = (math.pi / 2) * u.rad
    d["attitude"]["rate_rad_s"] = [1, 2, 3] * u.deg / u.s
    d["thrusters"]["thrust_N"] = 1000 * u.mN
    d["firings"][0]["end_s"] = 5050 * u.ms
    s = impulso.Scenario.from_dict(d)
    assert s.spacecraft.mass_kg == 5.0 and s.duration_s == pytest.approx(12.0, rel=1e-15)
    assert s.orbit.circular.altitude_km == 1000.0
    assert s.orbit.circular.inclination_deg == pytest.approx(90.0, rel=1e-15)
    assert s.attitude.rate_rad_s == pytest.approx([math.radians(x) for x in (1, 2, 3)], rel=1e-15)
    assert s.thrusters.thrust_N == 1.0 and s.firings[0].end_s == pytest.approx(5.05, rel=1e-15)


def test_a_list_of_quantities_and_model_validate():
    s = impulso.Scenario.model_validate(
        {"attitude": {"rate_rad_s": [0.1 * u.rad / u.s, 0, 0]}, "spacecraft": {"mass_kg": 2 * u.kg}}
    )
    assert s.attitude.rate_rad_s == [0.1, 0, 0] and s.spacecraft.mass_kg == 2.0
    assert (
        impulso.simulate({"duration_s": 1 * u.s, "output_step_s": 0.5 * u.s}).summary["rows"] == 3
    )


def test_a_time_is_the_epoch():
    d = _thesis()
    d["orbit"]["epoch"] = Time("2026-03-01T12:00:00", scale="utc")
    assert impulso.Scenario.from_dict(d).orbit.epoch == datetime(
        2026, 3, 1, 12, tzinfo=timezone.utc
    )
    d["orbit"]["epoch"] = Time(61100.5, format="mjd", scale="tt")  # 69.184 s ahead of UTC in 2026
    epoch = impulso.Scenario.from_dict(d).orbit.epoch
    assert epoch == datetime(
        2026, 3, 1, 11, 58, 50, 816000, tzinfo=timezone.utc
    )  # MJD 61100 is 2026-03-01


@pytest.mark.parametrize(
    "where, value, message",
    [
        (
            ("spacecraft", "mass_kg"),
            5 * u.m,
            "spacecraft.mass_kg: must be in kg or a unit of the same dimension (got m)",
        ),
        (
            ("duration_s",),
            3 * u.km,
            "duration_s: must be in s or a unit of the same dimension (got km)",
        ),
        (("name",), 3 * u.m, "name: takes a plain number, not a quantity in m"),
        (("attitude", "rate_rad_s"), [1, 2, 3] * u.m, "attitude.rate_rad_s: must be in rad / s"),
    ],
)
def test_a_wrong_dimension_names_the_field(where, value, message):
    d = _thesis()
    target = d
    for k in where[:-1]:
        target = target[k]
    target[where[-1]] = value
    with pytest.raises(ScenarioError) as e:
        impulso.Scenario.from_dict(d)
    assert message in str(e.value)


def test_plain_numbers_keep_working_and_give_the_same_scenario():
    d = _thesis()
    d["spacecraft"]["mass_kg"] = 5 * u.kg
    assert impulso.Scenario.from_dict(d).sha256() == impulso.presets.get("thesis").sha256()
    d = _thesis()
    assert impulso.Scenario.from_dict(d) == impulso.presets.get("thesis")

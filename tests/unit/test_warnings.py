"""Warnings: a valid scenario that the run will not model faithfully says so, naming the field."""

import impulso
from impulso.engine.warnings import LOW_PERIGEE_M


def _circular(altitude_km: float):
    d = impulso.presets.get("thesis").to_dict()
    d["orbit"]["circular"]["altitude_km"] = altitude_km
    return impulso.Scenario.from_dict(d)


def test_a_low_circular_orbit_is_warned_about_naming_the_field():
    (w,) = _circular(50).warnings()
    assert w.field == "orbit.circular.altitude_km"
    assert "50 km" in w.reason and "no drag" in w.reason


def test_the_threshold_is_the_perigee_not_the_start():
    assert _circular(LOW_PERIGEE_M / 1e3 + 1).warnings() == []
    d = impulso.presets.get("thesis").to_dict()
    # Starting at apogee, 331 km up, on an orbit whose perigee is 68 km: warned.
    d["orbit"] = {
        "keplerian": {
            "a_km": 6578.0,
            "e": 0.02,
            "i_deg": 51.6,
            "raan_deg": 0,
            "argp_deg": 0,
            "nu_deg": 180,
        }
    }
    s = impulso.Scenario.from_dict(d)
    (w,) = s.warnings()
    assert w.field == "orbit.keplerian"
    perigee_km = 6578.0 * (1 - 0.02) - 6378.137
    assert f"{perigee_km:.0f} km" in w.reason


def test_presets_raise_no_warning():
    for name in impulso.presets.names():
        assert impulso.presets.get(name).warnings() == [], name

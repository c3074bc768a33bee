"""Every preset validates, compiles, is accepted by the core and runs."""

from __future__ import annotations

import json

import pytest

from impulso import _core, presets
from impulso.errors import ScenarioError

EXPECTED = [
    "thesis",
    "thesis-single",
    "thesis-opposite",
    "thesis-collinear",
    "cubesat-1u",
    "cubesat-3u",
    "cubesat-6u",
    "cubesat-3u-control",
]


def test_names_in_order():
    assert presets.names() == EXPECTED


@pytest.mark.parametrize("name", EXPECTED)
def test_preset_compiles_and_runs(name, preset_result):
    s = presets.get(name)
    assert s.name == name and presets.description(name)
    json.dumps(s.compile())  # plain JSON
    r = preset_result(name)
    assert len(r) == round(s.duration_s / s.output_step_s) + 1


def test_thesis_preset_is_the_app_example():
    s = presets.get("thesis")
    assert [(f.thruster, f.start_s, f.end_s) for f in s.firings] == [(1, 5.0, 5.05)]


@pytest.mark.parametrize("name", ["cubesat-1u", "cubesat-3u", "cubesat-6u", "cubesat-3u-control"])
def test_cubesats_use_propellant_and_j2(name, preset_result):
    s = presets.get(name)
    assert (
        s.thrusters.isp_s and s.environment.zonal_degree() == 2 and s.environment.gravity_gradient
    )
    assert s.orbit.circular.altitude_km == 500 and s.spacecraft.size_m[2] == max(
        s.spacecraft.size_m
    )
    r = preset_result(name)
    assert 0 < r.stats["propellant_kg"] < 0.01 * s.spacecraft.mass_kg
    assert r.columns["mass_kg"][-1] == pytest.approx(
        s.spacecraft.mass_kg - r.stats["propellant_kg"], rel=1e-9
    )


def test_unknown_preset_names_the_choices():
    with pytest.raises(ScenarioError, match="cubesat-3u"):
        presets.get("nope")


def test_core_accepts_every_compiled_preset():
    """The core's own checks (spec.rs `validate`) agree with the scenario's."""
    for name in EXPECTED:
        _core.propagate(
            json.dumps({**presets.get(name).compile(), "duration": 0.01, "output_step": 0.01})
        )


@pytest.mark.parametrize("name", EXPECTED)
def test_every_preset_has_a_short_distinct_title(name):
    # GET /api/presets lists these (the server calls presets.describe); they were all null.
    t = presets.title(name)
    assert t and len(t) <= 60 and "\n" not in t
    assert presets.describe(name) == t
    assert len({presets.title(n) for n in EXPECTED}) == len(EXPECTED)


def test_title_of_an_unknown_preset_names_the_choices():
    with pytest.raises(ScenarioError, match="unknown preset 'nope'"):
        presets.title("nope")

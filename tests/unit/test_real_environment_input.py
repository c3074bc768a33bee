"""The real environment's fields: each wrong value is refused naming the field and the rule
(exit 2 on the command line, 422 from the API: the same ScenarioError), and what is right reaches
the compiled problem (crates/impulso-core/src/perturbations.rs, EnvironmentSpec)."""

from __future__ import annotations

from pathlib import Path

import pytest

from impulso.errors import ScenarioError
from impulso.scenario import Scenario

EXCERPT = Path(__file__).parents[1] / "data" / "reference" / "SpaceWeather-excerpt-v1.2.txt"


def scenario(environment=None, **extra) -> Scenario:
    return Scenario.from_dict(
        {
            "orbit": {"epoch": "2026-03-20T00:00:00Z", "circular": {"altitude_km": 500.0}},
            "environment": environment or {},
            **extra,
        }
    )


def fields_of(e: ScenarioError) -> set[str]:
    return {i.field for i in e.issues}


@pytest.mark.parametrize(
    "environment, extra, field, words",
    [
        ({"gravity": {"field": "egm2008", "degree": 121}}, {}, "environment.gravity.degree", "120"),
        (
            {"gravity": {"field": "egm2008", "degree": 20, "order": 21}},
            {},
            "environment.gravity.order",
            "at most the degree",
        ),
        ({"gravity": {"field": "egm96", "degree": 20}}, {}, "environment.gravity.field", "egm2008"),
        ({"third_bodies": ["sun", "sun"]}, {}, "environment.third_bodies", "twice"),
        ({"third_bodies": ["jupiter"]}, {}, "environment.third_bodies[0]", "sun"),
        ({"drag": {"atmosphere": "jacchia"}}, {}, "environment.drag.atmosphere", "nrlmsise00"),
        (
            {"drag": {"shape": {"cannonball": {"area_m2": 0.0}}}},
            {},
            "environment.drag.shape.cannonball.area_m2",
            "greater than 0",
        ),
        (
            {"drag": {"space_weather": {"f107": 1000}}},
            {},
            "environment.drag.space_weather.f107",
            "400",
        ),
        (
            {"srp": {"shape": {"cannonball": {"area_m2": 0.1, "cr": 2.5}}}},
            {},
            "environment.srp.shape.cannonball.cr",
            "2",
        ),
        ({"srp": {"shadow": "penumbral"}}, {}, "environment.srp.shadow", "conical"),
        (
            {"magnetic": {"residual_dipole_A_m2": [0, 0, 500]}},
            {},
            "environment.magnetic.residual_dipole_A_m2",
            "100",
        ),
        ({"update_s": 120}, {}, "environment.update_s", "60"),
        (
            {"drag": {"shape": "facets"}},
            {"model": {"attitude": "none"}},
            "environment.drag.shape",
            "cannonball",
        ),
        ({"srp": {}}, {"model": {"attitude": "thesis_linear"}}, "model.attitude", "nonlinear"),
        (
            {},
            {
                "spacecraft": {
                    "facets": [{"area_m2": 0.1, "normal_b": [0, 1, 0], "centre_m": [0, 0.2, 0]}]
                }
            },
            "spacecraft.facets",
            "drag or SRP",
        ),
        (
            {"srp": {}},
            {
                "spacecraft": {
                    "facets": [{"area_m2": 0.1, "normal_b": [0, 0, 0], "centre_m": [0, 0.2, 0]}]
                }
            },
            "spacecraft.facets[0].normal_b",
            "zero",
        ),
        (
            {"srp": {}},
            {"spacecraft": {"surface": {"specular": 0.7, "diffuse": 0.5}}},
            "spacecraft.surface.diffuse",
            "at most 1",
        ),
    ],
)
def test_a_wrong_value_names_its_field_and_rule(environment, extra, field, words):
    with pytest.raises(ScenarioError) as e:
        scenario(environment, **extra)
    assert field in fields_of(e.value), str(e.value)
    assert words in str(e.value)


def test_a_space_weather_file_is_checked_and_must_cover_the_run(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("not a CSSI file\n")
    with pytest.raises(ScenarioError) as e:
        scenario({"drag": {"space_weather": {"file": str(bad)}}})
    assert "environment.drag.space_weather.file" in fields_of(e.value)
    with pytest.raises(ScenarioError) as e:
        scenario({"drag": {"space_weather": {"file": str(tmp_path / "missing.txt")}}})
    assert "environment.drag.space_weather.file" in fields_of(e.value)
    # The excerpt holds 2026-01-15 to 2026-04-29: a run on 20 March reads its days (from 3
    # before, for the Ap history); one in June is outside it.
    weather = scenario({"drag": {"space_weather": {"file": str(EXCERPT)}}}).compile()[
        "environment"
    ]["drag"]["space_weather"]
    assert weather["table"]["first_mjd"] == 61119 - 3 and len(weather["table"]["ap_3h"]) == 4
    with pytest.raises(ScenarioError) as e:
        Scenario.from_dict(
            {
                "orbit": {"epoch": "2026-06-01T00:00:00Z", "circular": {"altitude_km": 500.0}},
                "environment": {"drag": {"space_weather": {"file": str(EXCERPT)}}},
            }
        )
    assert "environment.drag.space_weather.file" in fields_of(e.value) and "the run needs" in str(
        e.value
    )


def test_what_is_right_reaches_the_problem():
    s = Scenario.from_dict(
        {
            "orbit": {
                "epoch": "2026-03-20T00:00:00Z",
                "circular": {"altitude_km": 500.0, "inclination_deg": 51.6},
            },
            "environment": {
                "gravity": {"field": "egm2008", "degree": 30},
                "third_bodies": ["moon"],
                "drag": {
                    "atmosphere": "harris_priester",
                    "shape": {"cannonball": {"area_m2": 0.03, "cd": 2.1}},
                },
                "srp": {"shadow": "cylindrical"},
                "magnetic": {"residual_dipole_A_m2": [0, 0, 0.02]},
                "update_s": 2.0,
            },
            "spacecraft": {
                "facets": [{"area_m2": 0.06, "normal_b": [0, 2, 0], "centre_m": [0, 0.2, 0]}]
            },
            "output": {"forces": True},
        }
    )
    env = s.compile()["environment"]
    assert env["gravity_field"] == {"name": "egm2008", "degree": 30, "order": 30}
    assert (env["sun"], env["moon"]) == (False, True)
    assert env["drag"]["atmosphere"] == {"harris_priester": {"n": 4}}  # 51.6°: between 2 and 6
    assert env["drag"]["shape"] == {"cannonball": {"area": 0.03, "coefficient": 2.1}}
    assert env["drag"]["space_weather"] == {"constant": {"f107": 150.0, "f107a": 150.0, "ap": 15.0}}
    assert env["srp"] == {"shape": "facets", "shadow": "cylindrical"}
    assert env["panels"][0]["normal_b"] == [0.0, 1.0, 0.0]
    assert env["update"] == 2.0 and env["force_columns"] is True
    assert abs(env["utc0_mjd"] - 61119.0) < 1e-9 and 2026.2 < env["year0"] < 2026.22


def test_the_thesis_world_compiles_as_before():
    assert scenario({"gravity": {"zonal": 2}}).compile()["environment"] is None

"""The scenario model: defaults, I/O round trips, and what `compile()` produces."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from impulso import presets
from impulso.constants import MU_EARTH, R_EARTH
from impulso.errors import ScenarioError
from impulso.scenario import Scenario, load

SPEC_DIR = Path(__file__).parents[2] / "crates/impulso-core/src/spec"


def test_defaults_are_the_thesis_app():
    s = Scenario()
    assert (s.duration_s, s.output_step_s) == (10.0, 0.01)
    assert s.spacecraft.mass_kg == 5.0 and s.spacecraft.size_m == [0.1, 0.1, 0.1]
    assert (
        s.thrusters.layout == "cube8" and s.thrusters.thrust_N == 1.0 and s.thrusters.isp_s is None
    )
    assert s.orbit.circular.altitude_km == 1000.0 and s.orbit.circular.inclination_deg == 0.0
    assert s.attitude.reference == "lvlh" and [
        s.attitude.yaw_deg,
        s.attitude.pitch_deg,
        s.attitude.roll_deg,
    ] == [0, 0, 0]
    assert s.environment.gravity == "point_mass" and s.environment.gravity_gradient is True
    assert s.model.attitude == "nonlinear"
    assert (s.integrator.method, s.integrator.rtol) == ("dop853", 1e-10)
    assert s.firings == []


@pytest.mark.parametrize("name", presets.names())
def test_yaml_and_json_round_trip(name, tmp_path):
    s = presets.get(name)
    assert Scenario.from_yaml(s.to_yaml()) == s
    assert Scenario.from_dict(json.loads(s.to_json())) == s
    p = tmp_path / "s.json"
    p.write_text(s.to_json())
    assert Scenario.from_file(p) == s
    assert load(str(p)) == s and load(s.to_yaml()) == s


def test_hash_is_stable_and_sensitive():
    a, b = presets.get("thesis"), presets.get("thesis")
    assert a.sha256() == b.sha256()
    c = a.model_copy(update={"duration_s": 11.0})
    assert c.sha256() != a.sha256()


def test_all_issues_are_reported():
    with pytest.raises(ScenarioError) as e:
        Scenario.from_dict(
            {"spacecraft": {"mass_kg": -1, "size_m": [0.1, 0, 0.1]}, "duration_s": -5}
        )
    fields = {i.field for i in e.value.issues}
    assert {"spacecraft.mass_kg", "spacecraft.size_m[1]", "duration_s"} <= fields


def _spec_fields(struct: str) -> set[str]:
    text = "".join(p.read_text() for p in sorted(SPEC_DIR.glob("*.rs")))
    body = text.split(f"pub struct {struct} {{", 1)[1].split("\n}", 1)[0]
    return {
        line.split(":")[0].split()[-1]
        for line in body.splitlines()
        if line.strip().startswith("pub ")
    }


def test_compiled_keys_are_the_cores_problem():
    p = presets.get("thesis").compile()
    assert set(p) == _spec_fields("Problem")
    assert set(p["integrator"]) == _spec_fields("IntegratorSpec")
    assert set(p["body"]) == _spec_fields("CentralBody")
    assert set(p["thrusters"][0]) == _spec_fields("ThrusterSpec")
    assert set(p["firings"][0]) == _spec_fields("FiringSpec")


def test_cube8_matches_physics_table():
    """docs/conventions.md, cube8: positions, forces and torques p × F of thrusters 1..8."""
    x, y, z = 0.1, 0.2, 0.3
    s = Scenario.from_dict({"spacecraft": {"size_m": [x, y, z]}, "thrusters": {"thrust_N": 2.0}})
    a, b, c, F = x / 2, y / 2, z / 2, 2.0
    torques = [
        (0, -c * F, -b * F),
        (0, c * F, b * F),
        (-b * F, -a * F, 0),
        (-b * F, a * F, 0),
        (0, c * F, -b * F),
        (0, -c * F, b * F),
        (b * F, a * F, 0),
        (b * F, -a * F, 0),
    ]
    th = s.compile()["thrusters"]
    assert len(th) == 8
    for k, t in enumerate(th):
        tau = np.cross(t["position_b"], np.array(t["direction_b"]) * t["thrust"])
        np.testing.assert_allclose(tau, torques[k], atol=1e-15, err_msg=f"thruster {k + 1}")
        assert all(abs(p) == h for p, h in zip(t["position_b"], (a, b, c)))


def test_box_inertia_and_override():
    p = presets.get("thesis").compile()
    np.testing.assert_allclose(
        np.diag(p["inertia_b"]), [5 / 12 * 0.02] * 3
    )  # 8.3333e-3 (docs/validation.md)
    s = Scenario.from_dict({"spacecraft": {"inertia_kgm2": [0.1, 0.2, 0.25]}})
    np.testing.assert_allclose(s.compile()["inertia_b"], np.diag([0.1, 0.2, 0.25]))


@pytest.mark.parametrize(
    "orbit, r_dir, v_dir",
    [
        ({"altitude_km": 1000}, [1, 0, 0], [0, 1, 0]),
        ({"altitude_km": 1000, "arg_latitude_deg": 90}, [0, 1, 0], [-1, 0, 0]),
        (
            {"altitude_km": 500, "inclination_deg": 90, "arg_latitude_deg": 90},
            [0, 0, 1],
            [-1, 0, 0],
        ),
        ({"altitude_km": 500, "inclination_deg": 90, "raan_deg": 90}, [0, 1, 0], [0, 0, 1]),
    ],
)
def test_circular_orbit_state(orbit, r_dir, v_dir):
    p = Scenario.from_dict({"orbit": {"circular": orbit}}).compile()
    r, v = np.array(p["r_eci"]), np.array(p["v_eci"])
    radius = R_EARTH + orbit["altitude_km"] * 1e3
    np.testing.assert_allclose(r / radius, r_dir, atol=1e-12)
    np.testing.assert_allclose(v / math.sqrt(MU_EARTH / radius), v_dir, atol=1e-12)


def _rotate(q, v):
    w, x, y, z = q
    u = np.array([x, y, z])
    t = 2 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def test_lvlh_attitude_at_zero_angles():
    """docs/conventions.md, LVLH: body x along the velocity, z to the Earth's centre, y against r × v."""
    p = Scenario().compile()  # r along +X, v along +Y
    q = p["q_eci_from_b"]
    np.testing.assert_allclose(_rotate(q, [1, 0, 0]), [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(_rotate(q, [0, 1, 0]), [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(_rotate(q, [0, 0, 1]), [-1, 0, 0], atol=1e-12)


def test_eci_attitude_yaw_turns_about_z():
    p = Scenario.from_dict({"attitude": {"reference": "eci", "yaw_deg": 90}}).compile()
    np.testing.assert_allclose(_rotate(p["q_eci_from_b"], [1, 0, 0]), [0, 1, 0], atol=1e-12)


def test_firings_clip_and_index():
    s = Scenario.from_dict({"firings": [{"thruster": 8, "start_s": 9.0, "end_s": 25.0}]})
    assert s.compile()["firings"] == [{"thruster": 7, "start": 9.0, "end": 10.0}]


def test_custom_thrusters_keep_their_ids_as_bits():
    s = Scenario.from_dict(
        {
            "thrusters": {
                "custom": [
                    {
                        "id": 1,
                        "position_m": [0, 0, -0.1],
                        "direction": [0, 0, 2],
                        "thrust_N": 0.01,
                        "isp_s": 50,
                    },
                    {"id": 3, "position_m": [0, 0.1, 0], "direction": [1, 1, 0], "thrust_N": 0.02},
                ]
            },
            "firings": [{"thruster": 3, "start_s": 1, "end_s": 2}],
        }
    )
    p = s.compile()
    assert len(p["thrusters"]) == 3 and p["thrusters"][1]["thrust"] == 0.0
    np.testing.assert_allclose(p["thrusters"][0]["direction_b"], [0, 0, 1])
    np.testing.assert_allclose(p["thrusters"][2]["direction_b"], [2**-0.5, 2**-0.5, 0])
    assert p["firings"][0]["thruster"] == 2
    assert s.thrusters.custom[1].direction == [1, 1, 0]  # the user's input is kept as written


def test_gravity_and_integrator_translation():
    s = Scenario.from_dict(
        {"environment": {"gravity": {"zonal": 4}}, "integrator": {"method": "rk4", "step_s": 0.01}}
    )
    p = s.compile()
    assert (
        p["zonal_degree"] == 4
        and p["integrator"]["method"] == "rk4"
        and p["integrator"]["step"] == 0.01
    )
    assert Scenario().compile()["zonal_degree"] == 0


def test_propellant_budget_is_checked():
    ok = {
        "thrusters": {"thrust_N": 1.0, "isp_s": 60},
        "firings": [{"thruster": 1, "start_s": 0, "end_s": 10}],
    }
    Scenario.from_dict(ok)
    bad = {**ok, "spacecraft": {"mass_kg": 0.01}}
    with pytest.raises(ScenarioError, match="propellant"):
        Scenario.from_dict(bad)

"""`impulso layout`: tables, --json, --out, and bad input with exit code 2."""

from __future__ import annotations

import json
import math

import pytest
import yaml

from impulso import presets


def _write(tmp_path, data) -> str:
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(data))
    return str(p)


def test_layout_of_a_preset_prints_its_tables(cli):
    r = cli("layout", "-", input=presets.text("cubesat-3u-control"))
    assert r.exit_code == 0, r.output
    for text in (
        "8 thrusters, 3-axis controllable",
        "largest pure torque",
        "stuck off",
        "stuck on",
    ):
        assert text in r.stdout


def test_json_and_out(cli, tmp_path):
    src = _write(tmp_path, presets.get("cubesat-3u-control").to_dict())
    r = cli("layout", src, "--json", "--out", tmp_path / "out")
    assert r.exit_code == 0, r.output
    data = json.loads(r.stdout)  # stdout holds the JSON alone
    # 3U: a = b = 0.05 m, c = 0.17 m, F = 10 mN: +y reaches 2(a + c)F (docs/layouts.md).
    assert data["torque"]["max_N_m"]["+y"] == pytest.approx(2 * 0.22 * 0.01, rel=1e-9)
    assert data["controllable"] is True and data["stuck_off"][0]["lost_axes"] == []
    assert json.loads((tmp_path / "out" / "layout.json").read_text()) == data
    assert (tmp_path / "out" / "layout.png").read_bytes()[:4] == b"\x89PNG"


def test_a_layout_that_cannot_turn_is_reported_as_such(cli, tmp_path):
    data = presets.get("thesis").to_dict()
    # Two thrusters through the centre of mass.
    data["thrusters"] = {
        "custom": [
            {"id": 1, "position_m": [-0.05, 0, 0], "direction": [1, 0, 0], "thrust_N": 1.0},
            {"id": 2, "position_m": [0.05, 0, 0], "direction": [-1, 0, 0], "thrust_N": 1.0},
        ]
    }
    data["firings"] = []
    r = cli("layout", _write(tmp_path, data), "--json")
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert out["controllable"] is False and out["axes_controllable"] == {
        "x": False,
        "y": False,
        "z": False,
    }
    assert "not 3-axis controllable" in cli("layout", _write(tmp_path, data)).stdout


@pytest.mark.parametrize(
    "thrusters, message",
    [
        ({"custom": []}, "error: thrusters: the layout has no thrusters"),
        ({"layout": "cube8", "thrust_N": 0}, "error: thrusters.thrust_N: must be at least 1e-09"),
    ],
)
def test_bad_layouts_exit_2_with_the_field(cli, tmp_path, thrusters, message):
    data = presets.get("thesis").to_dict() | {"thrusters": thrusters, "firings": []}
    r = cli("layout", _write(tmp_path, data))
    assert r.exit_code == 2
    assert message in r.stderr and "Traceback" not in r.output


def test_out_that_is_a_file_exits_2(cli, tmp_path):
    (tmp_path / "taken").write_text("")
    r = cli("layout", "-", "--out", tmp_path / "taken", input=presets.text("thesis"))
    assert r.exit_code == 2 and "--out: " in r.stderr and "is a file, not a directory" in r.stderr


def test_real_applies_the_thruster_errors(cli, tmp_path):
    data = presets.get("thesis").to_dict()
    # Thruster 8 10 % strong: 7 + 8 at full give (2.1bF, -0.1aF, 0); a pure y couple takes the
    # y part away, so +x reaches 2.1bF. Thruster 7 tilted by δ = 1° towards -y (azimuth 0):
    # its force F(0, -sin δ, -cos δ) makes the torque F(b cos δ + c sin δ, a cos δ, -a sin δ);
    # 8 at cos δ cancels the y part and the z forces, the couple 2 + 6 the z torque, and
    # F sin δ along -y is left per (2b cos δ + c sin δ)F of +x torque.
    data["thrusters"]["errors"] = [
        {"thruster": 8, "thrust_pct": 10.0},
        {"thruster": 7, "misalignment_deg": 1.0},
    ]
    src = _write(tmp_path, data)
    table, real = (
        json.loads(cli("layout", src, "--json", *flag).stdout) for flag in ((), ("--real",))
    )
    b = c = 0.05  # the thesis cube
    F = 1.0
    assert table["torque"]["max_N_m"]["+x"] == pytest.approx(2 * b * F, rel=1e-9)
    assert table["force_per_torque_N_per_N_m"]["+x"] == pytest.approx(0, abs=1e-12)
    assert real["name"] == "thesis (real thrusters)"
    d = math.radians(1.0)
    assert real["force_per_torque_N_per_N_m"]["+x"] == pytest.approx(
        math.sin(d) / (2 * b * math.cos(d) + c * math.sin(d)), rel=1e-9
    )
    data["thrusters"]["errors"] = [{"thruster": 8, "thrust_pct": 10.0}]
    real = json.loads(cli("layout", _write(tmp_path, data), "--json", "--real").stdout)
    assert real["torque"]["max_N_m"]["+x"] == pytest.approx(2.1 * b * F, rel=1e-9)
    assert real["force_per_torque_N_per_N_m"]["+x"] == pytest.approx(0, abs=1e-12)


def test_real_leaves_a_dead_thruster_out(cli, tmp_path):
    data = presets.get("thesis").to_dict()
    data["thrusters"]["errors"] = [{"thruster": 3, "thrust_pct": -100.0}]
    out = json.loads(cli("layout", _write(tmp_path, data), "--json", "--real").stdout)
    assert [t["id"] for t in out["thrusters"]] == [1, 2, 4, 5, 6, 7, 8]
    assert out["torque"]["max_N_m"]["-x"] == pytest.approx(
        0.05, rel=1e-9
    )  # 4 alone (bF), as with 3 stuck off

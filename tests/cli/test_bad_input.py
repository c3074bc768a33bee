"""Bad input through `impulso run`: exit code 2, a message naming the field and the rule, and
never a traceback."""

from __future__ import annotations

import copy

import pytest
import yaml

from impulso import presets

BASE = presets.get("thesis").to_dict()


def with_(path: str, value):
    """The thesis scenario with one field (dotted path; [k] for list items) set."""
    data = copy.deepcopy(BASE)
    node = data
    parts = path.replace("]", "").replace("[", ".").split(".")
    for p in parts[:-1]:
        node = node[int(p)] if p.isdigit() else node.setdefault(p, {})
    last = parts[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return data


def without(section: str, key: str):
    data = copy.deepcopy(BASE)
    del data[section][key]
    return data


CUSTOM = {
    "custom": [
        {"id": 1, "position_m": [0, 0, -0.05], "direction": [0, 0, 1], "thrust_N": 0.01},
        {"id": 2, "position_m": [0, 0, 0.05], "direction": [0, 0, -1], "thrust_N": 0.01},
        {"id": 3, "position_m": [0.05, 0, 0], "direction": [0, 0, 0], "thrust_N": 0.01},
    ]
}

# (case id, scenario data or raw text, field path expected in the message, words of the rule)
CASES = [
    ("negative mass", with_("spacecraft.mass_kg", -5), "spacecraft.mass_kg", "at least 0.001"),
    (
        "zero size",
        with_("spacecraft.size_m", [0.1, 0.0, 0.1]),
        "spacecraft.size_m[1]",
        "at least 0.001",
    ),
    ("short vector", with_("spacecraft.size_m", [0.1, 0.1]), "spacecraft.size_m", "3 numbers"),
    ("mass not a number", with_("spacecraft.mass_kg", "heavy"), "spacecraft.mass_kg", "number"),
    (
        "end not after start",
        with_("firings[0].end_s", 5.0),
        "firings[0].end_s",
        "greater than start_s",
    ),
    ("negative start", with_("firings[0].start_s", -1.0), "firings[0].start_s", "at least 0"),
    ("thruster 9 in cube8", with_("firings[0].thruster", 9), "firings[0].thruster", "1..8"),
    (
        "firing after the end",
        with_("firings", [{"thruster": 1, "start_s": 12, "end_s": 13}]),
        "firings[0].start_s",
        "after the end",
    ),
    (
        "altitude below the surface",
        with_("orbit.circular.altitude_km", -100),
        "orbit.circular.altitude_km",
        "greater than 0",
    ),
    (
        "inclination out of range",
        with_("orbit.circular.inclination_deg", 200),
        "orbit.circular.inclination_deg",
        "at most 180",
    ),
    ("unknown top-level key", with_("durations_s", 10), "durations_s", "unknown field"),
    ("unknown nested key", with_("spacecraft.masskg", 5), "spacecraft.masskg", "unknown field"),
    ("NaN", with_("duration_s", float("nan")), "duration_s", "finite"),
    ("infinite thrust", with_("thrusters.thrust_N", float("inf")), "thrusters.thrust_N", "finite"),
    ("absurd duration", with_("duration_s", 1e9), "duration_s", "at most"),
    ("too many output rows", with_("output_step_s", 1e-6), "output_step_s", "output rows"),
    (
        "rk4 without step",
        with_("integrator", {"method": "rk4"}),
        "integrator.step_s",
        "rk4 needs step_s",
    ),
    (
        "rk4 step too long",
        with_("integrator", {"method": "rk4", "step_s": 600}),
        "integrator.step_s",
        "past rk4's stability",
    ),
    ("rtol too small", with_("integrator.rtol", 1e-16), "integrator.rtol", "at least"),
    ("unknown method", with_("integrator.method", "euler"), "integrator.method", "dop853"),
    (
        "e >= 1",
        with_("orbit", {"keplerian": {"a_km": 8000, "e": 1.2}}),
        "orbit.keplerian.e",
        "less than 1",
    ),
    (
        "periapsis below the surface",
        with_("orbit", {"keplerian": {"a_km": 7000, "e": 0.2}}),
        "orbit.keplerian",
        "below the Earth's surface",
    ),
    (
        "state inside the Earth",
        with_("orbit", {"state": {"r_m": [6e6, 0, 0], "v_m_s": [0, 7e3, 0]}}),
        "orbit.state.r_m",
        "below",
    ),
    (
        "radial state",
        with_("orbit", {"state": {"r_m": [7e6, 0, 0], "v_m_s": [1e3, 0, 0]}}),
        "orbit.state.v_m_s",
        "parallel",
    ),
    ("two orbit kinds", with_("orbit.keplerian", {"a_km": 8000}), "orbit", "exactly one"),
    ("bad epoch", with_("orbit.epoch", "yesterday"), "orbit.epoch", "ISO 8601"),
    ("zero direction", with_("thrusters", CUSTOM), "thrusters.custom[2].direction", "non-zero"),
    (
        "layout and custom",
        with_("thrusters", {"custom": CUSTOM["custom"][:2], "layout": "cube8"}),
        "thrusters.layout",
        "not both",
    ),
    (
        "duplicate custom id",
        with_("thrusters", {"custom": [CUSTOM["custom"][0], CUSTOM["custom"][0]]}),
        "thrusters.custom[1].id",
        "duplicate",
    ),
    (
        "non-PD inertia",
        with_("spacecraft.inertia_kgm2", [0.01, -0.01, 0.01]),
        "spacecraft.inertia_kgm2",
        "positive definite",
    ),
    (
        "unphysical inertia",
        with_("spacecraft.inertia_kgm2", [0.01, 0.01, 0.03]),
        "spacecraft.inertia_kgm2",
        "triangle",
    ),
    (
        "asymmetric inertia",
        with_("spacecraft.inertia_kgm2", [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]),
        "spacecraft.inertia_kgm2",
        "symmetric",
    ),
    ("isp zero", with_("thrusters.isp_s", 0), "thrusters.isp_s", "at least 1"),
    (
        "propellant beyond the mass",
        # 10 N at Isp 1 s for 5 s: 5.1 kg of the 5 kg vehicle
        {
            **with_("thrusters", {"layout": "cube8", "thrust_N": 10.0, "isp_s": 1.0}),
            "firings": [{"thruster": 1, "start_s": 0.0, "end_s": 5.0}],
        },
        "firings",
        "propellant",
    ),
    ("zonal 7", with_("environment.gravity", {"zonal": 7}), "environment.gravity.zonal", "2 to 6"),
    ("unknown gravity", with_("environment.gravity", "j2"), "environment.gravity", "point_mass"),
    ("unknown model", with_("model.attitude", "linear"), "model.attitude", "thesis_linear"),
    ("unknown reference", with_("attitude.reference", "body"), "attitude.reference", "lvlh"),
    (
        "rate too high",
        with_("attitude.rate_rad_s", [50, 0, 0]),
        "attitude.rate_rad_s[0]",
        "at most",
    ),
    ("empty name", with_("name", ""), "name", "empty"),
    (
        "missing firing field",
        with_("firings", [{"thruster": 1, "start_s": 1}]),
        "firings[0].end_s",
        "required",
    ),
    # Issue 6: values that passed validation and then crashed the core or the compiled problem.
    ("mass 1e-308", with_("spacecraft.mass_kg", 1e-308), "spacecraft.mass_kg", "at least 0.001"),
    (
        "inertia 1e-200",
        with_("spacecraft.inertia_kgm2", [1e-200] * 3),
        "spacecraft.inertia_kgm2",
        "below 1e-10",
    ),
    (
        "size 1e308",
        with_("spacecraft.size_m", [1e308, 0.1, 0.1]),
        "spacecraft.size_m[0]",
        "at most 100",
    ),
    (
        "altitude 1e308",
        with_("orbit.circular.altitude_km", 1e308),
        "orbit.circular.altitude_km",
        "at most",
    ),
    (
        "epoch overflows in UTC",
        with_("orbit.epoch", "0001-01-01T00:00:00+14:00"),
        "orbit.epoch",
        "1900-01-01",
    ),
    (
        "50 N on 1 kg for 6000 s",
        {
            **with_("spacecraft.mass_kg", 1.0),
            "duration_s": 6000.0,
            "output_step_s": 1.0,
            "thrusters": {"layout": "cube8", "thrust_N": 50.0},
            "firings": [{"thruster": 1, "start_s": 0.0, "end_s": 6000.0}],
        },
        "firings",
        "spin the vehicle up to",
    ),
    ("YAML syntax error", "name: x\nfirings: [\n", "", "not valid YAML at line 3"),
    ("a list, not a mapping", "- 1\n- 2\n", "", "mapping"),
    ("duplicated key", "name: a\nname: b\n", "", "given twice"),
]


@pytest.mark.parametrize("data, field, rule", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_scenario_exits_2_naming_the_field(cli, tmp_path, data, field, rule):
    path = tmp_path / "bad.yaml"
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    r = cli("run", path)
    assert r.exit_code == 2, r.output
    assert "Traceback" not in r.output
    line = next((ln for ln in r.stderr.splitlines() if ln.startswith("error: ")), "")
    assert line.startswith(f"error: {field}") if field else line, r.stderr
    assert rule in r.stderr, r.stderr


def test_there_are_at_least_20_cases():
    assert len(CASES) >= 20


def test_missing_file_and_directory(cli, tmp_path):
    for target in (tmp_path / "nope.yaml", tmp_path):
        r = cli("run", target)
        assert r.exit_code == 2 and "Traceback" not in r.output and str(target) in r.stderr


def test_bad_json_file(cli, tmp_path):
    p = tmp_path / "s.json"
    p.write_text('{"name": "x",}')
    r = cli("run", p)
    assert r.exit_code == 2 and "not valid JSON at line 1" in r.stderr


def test_bad_compare_model(cli, tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(presets.text("thesis"))
    r = cli("run", p, "--compare", "simulink")
    assert r.exit_code == 2 and "--compare" in r.stderr


def test_unknown_preset(cli):
    r = cli("new", "--preset", "nope")
    assert r.exit_code == 2 and "preset: unknown preset 'nope'" in r.stderr


def test_unknown_option_is_a_usage_error(cli):
    assert cli("run", "--frobnicate").exit_code == 2


@pytest.mark.parametrize("args", [["--altitude-km", "-5"], ["--dv-m-s", "-1"], ["--dv-m-s", "nan"]])
def test_maneuver_bad_input(cli, args):
    r = cli("maneuver", *args)
    assert r.exit_code == 2 and args[0] in r.stderr


class PanicException(BaseException):
    """What PyO3 raises for a panic in the core: a BaseException, not an Exception."""


@pytest.mark.parametrize(
    "error", [PanicException("validated positive definite"), RuntimeError("boom\nmore")]
)
def test_an_unexpected_error_is_one_line_and_exit_1(cli, tmp_path, monkeypatch, error):
    import sys

    def boom(*args, **kwargs):
        raise error

    monkeypatch.setattr(sys.modules["impulso.simulate"], "simulate", boom)
    p = tmp_path / "s.yaml"
    p.write_text(presets.text("thesis"))
    r = cli("run", p)
    assert r.exit_code == 1 and "Traceback" not in r.output
    lines = r.stderr.strip().splitlines()
    assert (
        len(lines) == 1
        and lines[0].startswith("error: internal error")
        and type(error).__name__ in lines[0]
    ), r.stderr


def test_an_error_outside_the_commands_is_one_line_and_exit_1(monkeypatch, capsys):
    from impulso import cli as cli_module

    def broken(*args, **kwargs):
        raise PanicException("inside typer")

    monkeypatch.setattr(cli_module, "app", broken)
    with pytest.raises(SystemExit) as e:
        cli_module.main(["--version"])
    assert e.value.code == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error (PanicException: inside typer)" in err

"""`impulso run --json`, `--quiet`, `-` (standard input), and `impulso --version`."""

from __future__ import annotations

import json

import pytest

import impulso


def test_json_prints_the_summary_and_nothing_else(cli, tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text(impulso.presets.text("thesis"))
    r = cli("run", p, "--json", "--out", tmp_path / "out")
    data = json.loads(r.stdout)  # the whole of stdout is one JSON document
    # The thesis's pulse: Δa = +20.076 m from the circular 1000 km orbit (docs/validation.md).
    assert r.exit_code == 0 and data["final"]["a_m"] - (6378137.0 + 1000e3) == pytest.approx(
        20.076, abs=1e-3
    )
    assert data["files"]["summary"].endswith("summary.json")
    saved = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert saved["final"] == data["final"] and saved["analytic"] == data["analytic"]


def test_json_with_compare_has_the_differences(cli, tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text(impulso.presets.text("thesis-single"))
    data = json.loads(cli("run", p, "--json", "--compare", "thesis_linear").stdout)
    assert data["comparison"]["models"] == ["nonlinear", "thesis_linear"]
    assert 2.5 < data["comparison"]["max_abs"]["roll_deg"] < 2.7  # README: roll differs by 2.6°


def test_quiet_prints_nothing(cli, tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text(impulso.presets.text("thesis"))
    r = cli("run", p, "--quiet", "--out", tmp_path / "out")
    assert r.exit_code == 0 and r.stdout == "" and r.stderr == ""
    assert (tmp_path / "out" / "timeseries.parquet").is_file()


def test_a_dash_reads_the_scenario_from_standard_input(cli):
    r = cli("run", "-", "--json", input=impulso.presets.text("thesis"))
    assert r.exit_code == 0 and json.loads(r.stdout)["name"] == "thesis"
    r = cli("run", "-", input="name: [\n")
    assert r.exit_code == 2 and "<stdin>: not valid YAML" in r.stderr


def test_version_names_the_core_build_and_the_revision(cli):
    lines = cli("--version").stdout.splitlines()
    assert lines[0] == f"impulso {impulso.__version__}"
    assert lines[1].startswith(f"core {impulso._core.__version__} (") and " built " in lines[1]
    # The tests run from a checkout: its commit is known.
    assert (
        len(lines) == 3
        and lines[2].startswith("git ")
        and len(lines[2].split()[1].split("+")[0]) == 12
    )


def test_completion_is_offered(cli):
    assert "--install-completion" in cli("--help").stdout

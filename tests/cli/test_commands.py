"""The commands end to end: new | run, presets, maneuver, validate, serve, Ctrl-C, exit codes."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest
import yaml

from impulso import COLUMNS, presets


def test_new_then_run_round_trip(cli, tmp_path):
    new = cli("new", "--preset", "thesis")
    assert new.exit_code == 0 and yaml.safe_load(new.stdout)["name"] == "thesis"
    out = tmp_path / "out"
    r = cli("run", "-", "--out", out, "--csv", input=new.stdout)
    assert r.exit_code == 0, r.output
    assert "semi-major axis" in r.stdout and "7378.157" in r.stdout
    for name in ("timeseries.parquet", "timeseries.csv", "summary.json", "report.png"):
        assert (out / name).is_file(), name
    assert pq.read_table(out / "timeseries.parquet").column_names == list(COLUMNS)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["final"]["apogee_altitude_m"] == pytest.approx(1000040.15, abs=0.01)


def test_new_prints_the_commented_preset_and_renames(cli):
    r = cli("new", "--preset", "cubesat-3u")
    assert r.stdout == presets.text("cubesat-3u") and r.stdout.startswith("# ")
    renamed = cli("new", "--preset", "thesis", "--name", "mine")
    assert yaml.safe_load(renamed.stdout)["name"] == "mine"


def test_run_without_out_writes_nothing(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = tmp_path / "s.yaml"
    p.write_text(presets.text("thesis-collinear"))
    r = cli("run", p)
    assert r.exit_code == 0 and list(tmp_path.iterdir()) == [p]


def test_run_compare(cli, tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(presets.text("thesis-single"))
    r = cli("run", p, "--out", tmp_path / "o", "--compare", "thesis_linear")
    assert r.exit_code == 0, r.output
    assert "thesis_linear − nonlinear" in r.stdout
    assert (tmp_path / "o" / "compare.png").is_file()
    assert (tmp_path / "o" / "compare-thesis_linear" / "timeseries.parquet").is_file()


def test_presets_table(cli):
    r = cli("presets")
    assert r.exit_code == 0
    for n in presets.names():
        assert n in r.stdout


def test_maneuver_shows_section_8_and_the_thesis(cli):
    r = cli("maneuver", "--altitude-km", "1000", "--dv-m-s", "0.01", "--angle-deg", "0")
    assert r.exit_code == 0
    for text in ("7350.1386", "1000.0402", "1000.0000", "20.0763", "2.72104e-06", "7.40441e-12"):
        assert text in r.stdout, text
    j = json.loads(cli("maneuver", "--json").stdout)
    assert (
        j["corrected"]["e"] == pytest.approx(2.721e-6, rel=1e-3)
        and j["thesis_published"]["formulas"] == "thesis_published"
    )


def test_maneuver_escape(cli):
    r = cli("maneuver", "--dv-m-s", "5000")
    assert r.exit_code == 0 and "escape" in r.stdout and "hyperbolic" in r.stdout


def test_validate_passes(cli):
    r = cli("validate")
    assert r.exit_code == 0, r.output
    assert "NO" not in r.stdout and "libration" in r.stdout


def test_validate_fails_with_exit_1(cli, monkeypatch):
    import impulso.analysis.validation as v

    bad = v.Check("always fails", 1.0, 2.0, 0.1)
    monkeypatch.setattr(v, "run_cases", lambda: [bad])
    r = cli("validate")
    assert r.exit_code == 1 and "always fails" in r.stderr


def test_serve_calls_the_server(cli, monkeypatch, tmp_path):
    pytest.importorskip("impulso.server")
    import impulso.server

    seen = {}
    monkeypatch.setattr(impulso.server, "serve", lambda **kw: seen.update(kw))
    r = cli("serve", "--host", "0.0.0.0", "--port", "8123", "--data-dir", tmp_path)
    assert r.exit_code == 0, r.output
    assert seen == {"host": "0.0.0.0", "port": 8123, "data_dir": tmp_path, "build": True}


# serve without the server extra: tests/cli/test_extras.py (a real missing module, in a subprocess).


def test_reentry_exits_1_with_a_message(cli, tmp_path):
    s = presets.get("thesis").to_dict()
    s.update(
        duration_s=4000.0,
        output_step_s=10.0,
        thrusters={"layout": "cube8", "thrust_N": 250.0},
        firings=[
            {"thruster": 5, "start_s": 0.0, "end_s": 4.0},
            {"thruster": 6, "start_s": 0.0, "end_s": 4.0},
        ],
    )  # 5 + 6 at 100 m/s² (the bound) for 4 s: 400 m/s retrograde, perigee inside the Earth
    p = tmp_path / "down.yaml"
    p.write_text(yaml.safe_dump(s))
    r = cli("run", p)
    assert r.exit_code == 1 and "reentry" in r.stderr and "Traceback" not in r.output


def test_version(cli):
    r = cli("--version")
    assert r.exit_code == 0 and r.stdout.startswith("impulso ")


def test_ctrl_c_cancels_cleanly(tmp_path):
    """A long run (about 20 s) interrupted after a second stops promptly with exit 1."""
    s = {
        "name": "long",
        "duration_s": 1.0e6,
        "output_step_s": 100.0,
        "attitude": {"rate_rad_s": [3.0, 5.0, 8.0]},
    }
    p = tmp_path / "long.yaml"
    p.write_text(yaml.safe_dump(s))
    env = {**os.environ, "COLUMNS": "100"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "impulso", "run", str(p), "--out", str(tmp_path / "o")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    time.sleep(1.5)
    assert proc.poll() is None, proc.communicate()
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    _out, err = proc.communicate(timeout=10)
    assert time.monotonic() - t0 < 3.0
    assert proc.returncode == 1, err
    assert "cancelled at t =" in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_run_warns_about_a_low_orbit_and_still_runs(cli):
    text = presets.text("thesis").replace("altitude_km: 1000.0", "altitude_km: 50.0")
    assert "altitude_km: 50.0" in text
    r = cli("run", "-", input=text)
    assert r.exit_code == 0, r.output
    assert "warning: orbit.circular.altitude_km: the perigee is 50 km high" in r.stderr
    assert "semi-major axis" in r.stdout

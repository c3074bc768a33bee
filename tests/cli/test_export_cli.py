"""`impulso run --export`: the files beside the others, and a bad value refused before the run."""

from __future__ import annotations

import json

from impulso import presets
from impulso.results.exports import read_aem, read_oem


def test_run_export_writes_each_format(cli, tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(presets.text("thesis-collinear"))
    out = tmp_path / "out"
    r = cli("run", p, "--out", out, "--no-report", "--export", "oem,aem,czml")
    assert r.exit_code == 0, r.output
    name = presets.get("thesis-collinear").name
    rows = len(read_oem(out / f"{name}.oem").segments[0].epochs)
    assert rows == len(read_aem(out / f"{name}.aem").segments[0].epochs) > 100
    assert (
        len(json.loads((out / f"{name}.czml").read_text())[1]["orientation"]["unitQuaternion"])
        == 5 * rows
    )
    assert f"{name}.oem" in r.stdout


def test_run_export_refuses_an_unknown_format_and_a_missing_out(cli, tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(presets.text("thesis"))
    r = cli("run", p, "--out", tmp_path / "o", "--export", "oem,kml")
    assert r.exit_code == 2
    assert "--export" in r.stderr and "oem, aem, czml" in r.stderr and "'oem,kml'" in r.stderr
    assert not (tmp_path / "o").exists()  # refused before the run
    r = cli("run", p, "--export", "oem")
    assert r.exit_code == 2 and "--export" in r.stderr and "--out" in r.stderr

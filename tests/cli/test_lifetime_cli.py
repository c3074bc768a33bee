"""`impulso lifetime`: a low orbit to reentry (the date, the files, the event at the stop
height), and bad input (exit 2, naming the field or the option) before any work."""

from __future__ import annotations

import json

import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml

pytestmark = pytest.mark.timeout(120)

LOW = {
    "name": "low",
    "spacecraft": {"mass_kg": 1.0},
    "orbit": {
        "epoch": "2026-03-20T00:00:00Z",
        "circular": {"altitude_km": 200.0, "inclination_deg": 0.0},
    },
    "environment": {
        "drag": {"atmosphere": "exponential", "shape": {"cannonball": {"area_m2": 0.01, "cd": 2.2}}}
    },
    "model": {"attitude": "none"},
    "integrator": {"method": "dop853", "rtol": 1e-9},
}


def test_a_low_orbit_reenters_and_the_files_show_it(cli, tmp_path):
    path = tmp_path / "low.yaml"
    path.write_text(yaml.safe_dump(LOW))
    out = tmp_path / "life"
    r = cli("lifetime", path, "--out", out, "--row-step-h", "1", "--max-years", "1")
    assert r.exit_code == 0, r.output
    assert "reentry" in r.output and "below 100 km" in r.output
    summary = json.loads((out / "lifetime.json").read_text())
    assert summary["reentered"] and 0 < summary["lifetime_days"] < 30
    table = pq.read_table(out / "lifetime.parquet")
    t, perigee = table.column("t_s").to_numpy(), table.column("perigee_km").to_numpy()
    # The rows stop at the event: the last is within a row step of it, all above the stop height.
    assert t[-1] <= summary["lifetime_s"] < t[-1] + 3600.0 + 1e-6
    assert np.all(np.diff(perigee[::24]) < 0) and perigee.min() > 100.0
    # The heights fall faster as the air thickens: the last day loses more than the first.
    assert perigee[0] - perigee[24] < perigee[-25] - perigee[-1]
    assert (out / "lifetime.png").stat().st_size > 10_000


def test_the_json_summary_is_the_only_output(cli, tmp_path):
    path = tmp_path / "low.yaml"
    path.write_text(yaml.safe_dump(LOW))
    r = cli("lifetime", path, "--json", "--max-years", "1")
    assert r.exit_code == 0, r.output
    assert json.loads(r.stdout)["reentered"] is True


@pytest.mark.parametrize(
    "change, args, message",
    [
        ({"environment": {}}, [], "environment.drag"),
        ({}, ["--max-years", "0"], "--max-years"),
        ({}, ["--stop-km", "-5"], "--stop-km"),
        ({}, ["--row-step-h", "0.001"], "--row-step-h"),
    ],
)
def test_bad_input_is_exit_2_naming_it(cli, tmp_path, change, args, message):
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({**LOW, **change}))
    r = cli("lifetime", path, *args)
    assert r.exit_code == 2, r.output
    assert message in r.output and "Traceback" not in r.output

"""`impulso run` prints what the run itself found (summary.json's `warnings`), on standard error
beside the scenario's own warnings: a 3U spun up by a couple under rk4 at 0.1 s is accepted (the
spin is only bounded before the run) and warned, at the time its step first turns the body more
than a hundredth of a turn."""

from __future__ import annotations

import json
import math

import yaml

import impulso


def test_the_run_s_own_warning_is_printed_with_its_time(cli, tmp_path):
    d = impulso.presets.get("cubesat-3u").to_dict()
    d.update(
        duration_s=30.0,
        output_step_s=1.0,
        firings=[{"thruster": k, "start_s": 0.0, "end_s": 30.0} for k in (1, 6)],
    )
    d["thrusters"] = {"layout": "cube8", "thrust_N": 0.01}
    d["attitude"]["rate_rad_s"] = [0.0, 0.0, 0.0]
    d["environment"] = {"gravity": {"zonal": 2}, "gravity_gradient": False}
    d["integrator"] = {"method": "rk4", "step_s": 0.1}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(d))
    r = cli("run", tmp_path / "s.yaml", "--out", tmp_path / "o")
    assert r.exit_code == 0, r.output
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    (w,) = summary["warnings"]
    assert w["code"] == "fast_turn"
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("warning:")]
    assert any("integrator.step_s: from t = " in ln for ln in lines), r.stderr
    # α = 2 c F / I_y: the step first turns the body 2π/100 rad at t = 2π/100 / (α h)
    alpha = 2 * 0.17 * 0.01 / impulso.Scenario.from_dict(d).spacecraft.inertia_b()[1][1]
    assert w["params"]["t_s"] >= 2 * math.pi / 100 / (alpha * 0.1)

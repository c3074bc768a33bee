"""A sample's figures are its run's: each one against `impulso.simulate` of the same realised
scenario (its summary, its time series at the collected times), under control too."""

from __future__ import annotations

import math

import numpy as np
import pytest

from impulso import presets, simulate
from impulso.campaign import build_plan
from impulso.campaign.chunk import run_chunk
from impulso.campaign.dispersions import Target, dispersions_from_data
from impulso.campaign.runner import make_spec


def angle_deg(q1, q2) -> float:
    return math.degrees(2 * math.acos(min(1.0, abs(float(np.dot(q1, q2))))))


@pytest.mark.parametrize(
    "preset, extra", [("thesis", {}), ("cubesat-3u-control", {"duration_s": [100.0]})]
)
def test_each_figure_is_the_runs_own(preset, extra):
    s = presets.get(preset)
    d = dispersions_from_data(
        {
            "seed": 4,
            "vary": {
                "thrusters.thrust_N": {"normal": {"sigma_pct": 3}},
                "attitude.rate_rad_s[2]": {"normal": {"sigma": 0.002}},
            },
            "grid": extra,
            "collect": {
                "times_s": [2.5, 7.0],
                "columns": ["wz_rad_s", "altitude_m", "thrusters_on"],
            },
            "target": {"reference": "lvlh", "yaw_deg": 10.0, "pitch_deg": -5.0, "roll_deg": 3.0},
        }
    )
    plan = build_plan(s, d, samples=3)
    rows = run_chunk(make_spec(s, d, plan), 0, 3).to_pylist()
    for k, row in enumerate(rows):
        assert row["status"] == "ok", row["error"]
        r = simulate(plan.scenario_of(k)[1])
        f, c = r.summary["final"], r.columns
        for name in (
            "a_m",
            "e",
            "i_deg",
            "wx_rad_s",
            "wy_rad_s",
            "wz_rad_s",
            "roll_deg",
            "pitch_deg",
            "yaw_deg",
            "mass_kg",
            "altitude_m",
            "speed_m_s",
            "apogee_altitude_m",
            "perigee_altitude_m",
        ):
            assert row[name] == pytest.approx(f[name], rel=1e-9, abs=1e-9), name
        for name in ("delta_v_m_s", "delta_v_gross_m_s", "impulse_N_s", "propellant_kg"):
            assert row[name] == pytest.approx(r.summary[name], rel=1e-12, abs=1e-15), name
        assert row["rate_rad_s"] == pytest.approx(
            math.sqrt(f["wx_rad_s"] ** 2 + f["wy_rad_s"] ** 2 + f["wz_rad_s"] ** 2)
        )
        # The target's attitude at the final state, from its angles relative to LVLH there.
        from impulso.native import core

        r_f, v_f = [f["x_m"], f["y_m"], f["z_m"]], [f["vx_m_s"], f["vy_m_s"], f["vz_m_s"]]
        q_t = core().q_eci_from_b(
            r_f, v_f, "lvlh", math.radians(10.0), math.radians(-5.0), math.radians(3.0)
        )
        assert row["attitude_error_deg"] == pytest.approx(
            angle_deg([f["qw"], f["qx"], f["qy"], f["qz"]], q_t), abs=1e-6
        )
        for t in (2.5, 7.0):
            i = int(np.argmin(np.abs(c["t_s"] - t)))
            assert c["t_s"][i] == pytest.approx(t)
            for col in ("wz_rad_s", "altitude_m", "thrusters_on"):
                assert row[f"{col}@{t:g}s"] == pytest.approx(
                    float(c[col][i]), rel=1e-9, abs=1e-12
                ), (col, t)
        if s.control is not None:
            cs = r.summary["control"]
            assert row["pulses"] == sum(cs["pulses"].values()) > 0
            assert row["on_time_s"] == pytest.approx(sum(cs["on_time_s"].values()), rel=1e-12)
            assert row["last_attitude_error_deg"] == pytest.approx(
                cs["last_attitude_error_deg"], rel=1e-12
            )
        else:
            assert "pulses" not in row


def test_without_a_target_the_error_is_from_the_undispersed_runs_final_attitude():
    s = presets.get("thesis")
    d = dispersions_from_data({"vary": {"spacecraft.mass_kg": {"normal": {"sigma": 1e-300}}}})
    spec = make_spec(s, d, build_plan(s, d, samples=2))
    final = simulate(s).summary["final"]
    assert spec.target() == Target(
        reference="lvlh",
        yaw_deg=final["yaw_deg"],
        pitch_deg=final["pitch_deg"],
        roll_deg=final["roll_deg"],
    )
    row = run_chunk(spec, 0, 1).to_pylist()[0]
    assert row["attitude_error_deg"] < 1e-5  # a draw that changes nothing lands on the target

"""docs/conventions.md, cube8: what the thesis states about its eight thrusters, confirmed through `simulate`.

A 0.1 m cube has equal principal moments, so neither gyroscopic nor gravity-gradient torque
acts: between pulses the body rate is constant to rounding (tolerances of 1e-12 rad/s), and a
pulse changes it by exactly τ·Δt/I = 0.3 rad/s per affected axis.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import impulso
from impulso import presets
from impulso.constants import R_EARTH
from impulso.engine.maneuver import post_impulse_orbit

ROUND = 1e-12  # rad/s: zero torque between pulses leaves only rounding
KICK = 0.3  # rad/s: 0.05 N·m × 0.05 s / 8.3333e-3 kg·m²


def at(result, t: float) -> dict[str, float]:
    c = result.columns
    k = int(np.searchsorted(c["t_s"], t))
    return {name: float(v[k]) for name, v in c.items()}


def dv_eci(result) -> np.ndarray:
    return np.array(result.stats["delta_v_eci_m_s"])


def single(thruster: int):
    s = presets.get("thesis").to_dict()
    s["firings"] = [{"thruster": thruster, "start_s": 5.0, "end_s": 5.05}]
    return impulso.simulate(s)


def test_thruster_1_turns_pitch_and_yaw_negative_and_raises_the_orbit(preset_result):
    r = preset_result("thesis")
    after = at(r, 5.5)
    assert after["wy_rad_s"] == pytest.approx(-KICK, abs=ROUND) and after[
        "wz_rad_s"
    ] == pytest.approx(-KICK, abs=ROUND)
    assert abs(after["wx_rad_s"]) < ROUND
    assert after["pitch_deg"] < 0 and after["yaw_deg"] < 0
    v0 = np.array(r.problem["v_eci"])
    assert (
        dv_eci(r) @ v0 / (np.linalg.norm(dv_eci(r)) * np.linalg.norm(v0)) > 0.9999
    )  # +x: along-track
    assert r.columns["a_m"][-1] > r.columns["a_m"][0] + 20.0


def test_thruster_8_turns_roll_positive_and_pitch_negative():
    r = single(8)
    after = at(r, 5.5)
    assert after["wx_rad_s"] == pytest.approx(KICK, abs=ROUND)
    assert after["wy_rad_s"] == pytest.approx(-KICK, abs=ROUND)
    assert abs(after["wz_rad_s"]) < ROUND
    assert after["roll_deg"] > 0 and after["pitch_deg"] < 0


def test_opposite_pair_turns_pitch_only_without_net_force(preset_result):
    r = preset_result("thesis-opposite")
    mid = at(r, 2.5)
    assert mid["wy_rad_s"] == pytest.approx(-2 * KICK, abs=ROUND)
    assert abs(mid["wx_rad_s"]) < ROUND and abs(mid["wz_rad_s"]) < ROUND
    assert (
        np.max(np.abs(r.columns["roll_deg"])) < 1e-9 and np.max(np.abs(r.columns["yaw_deg"])) < 1e-9
    )
    assert np.linalg.norm(dv_eci(r)) < 1e-15
    assert abs(r.columns["a_m"][-1] - r.columns["a_m"][0]) < 1e-6  # rounding of a from r, v
    # 2 + 5 stop the turn: every rate back to zero.
    end = at(r, 9.0)
    assert max(abs(end[k]) for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")) < ROUND
    # Turned by 0.6 rad/s for 1 s (0.95 s plus two ramps of 0.05 s at half rate): 34.4°, less
    # the LVLH frame's own turn at the orbit rate.
    n = math.sqrt(3.986004418e14 / (R_EARTH + 1e6) ** 3)
    assert end["pitch_deg"] == pytest.approx(
        -math.degrees(0.6 * 1.0) + math.degrees(n * 9.0), abs=1e-6
    )


def test_single_then_stop_turns_about_17_degrees(preset_result):
    """The thesis's Figure 34: pitch and yaw change by about 17° (0.3 rad/s for 1 s)."""
    r = preset_result("thesis-single")
    end = at(r, 9.0)
    assert max(abs(end[k]) for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")) < ROUND
    assert -19 < end["pitch_deg"] < -15 and -19 < end["yaw_deg"] < -15
    assert r.columns["a_m"][-1] > r.columns["a_m"][0]  # two pulses, both mostly along-track


def test_collinear_pair_gives_no_rotation_and_twice_the_delta_v(preset_result):
    r = preset_result("thesis-collinear")
    one = preset_result("thesis")
    for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s"):
        assert np.max(np.abs(r.columns[k])) < ROUND
    assert np.linalg.norm(dv_eci(r)) == pytest.approx(2 * np.linalg.norm(dv_eci(one)), rel=1e-4)
    assert np.linalg.norm(dv_eci(r)) == pytest.approx(0.02, rel=1e-12)
    ref = post_impulse_orbit(R_EARTH + 1e6, 0.02, 0.0)
    # Inertially fixed body: the thrust lags the velocity by n·2 s = 2e-3 rad, a 2e-6 cos loss.
    assert r.columns["a_m"][-1] - r.columns["a_m"][0] == pytest.approx(ref.delta_a_m, abs=1e-4)

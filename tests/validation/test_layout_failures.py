"""A valve stuck off degrades a controlled run the way `impulso layout` predicts (docs/layouts.md).

Detumbles about body axes, ideal valves, no gravity gradient, on a cube (equal moments: no
gyroscopic coupling, so a period's net torque is all that stays of it). The allocation is told
of the failure (`control.knows_failures`).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import impulso
from impulso import presets
from impulso.analysis.layout import analyse_scenario
from impulso.scenario import Scenario

RATE = 0.01  # rad/s


def detumble(rate_b, thrusters=None, stuck_off: int | None = None) -> Scenario:
    d = presets.get("cubesat-3u-control").to_dict()
    d.update(duration_s=120.0, output_step_s=0.1)
    d["spacecraft"]["size_m"] = [0.1, 0.1, 0.1]
    d["attitude"]["rate_rad_s"] = list(rate_b)
    d["thrusters"]["min_on_time_s"] = 0.0
    if thrusters is not None:
        d["thrusters"] = {"custom": thrusters, "min_on_time_s": 0.0}
    d["environment"] = {"gravity": "point_mass", "gravity_gradient": False}
    d["control"]["modes"] = [{"at_s": 0.0, "mode": "detumble"}]
    if stuck_off is not None:
        d["thrusters"]["failures"] = [{"thruster": stuck_off, "stuck": "off", "at_s": 0.0}]
        d["control"]["knows_failures"] = True
    return Scenario.from_dict(d)


def test_cube8_thruster_1_off_makes_the_z_detumble_push_the_orbit_and_cost_double():
    nominal = analyse_scenario(detumble([0, 0, RATE]))
    for stuck, figures in ((None, nominal), (1, nominal.stuck_off[0])):
        s = detumble([0, 0, RATE], stuck_off=stuck)
        r = impulso.simulate(s)
        m = s.spacecraft.mass_kg
        angular_impulse = s.spacecraft.inertia_b()[2][2] * RATE  # about -z, to stop the rate
        # Propellant: the least per angular impulse about -z, times the angular impulse. The mass
        # (and the inertia with it) falls by 1e-6 of itself and the rate is left at about 1e-7 of
        # its start: 1e-5 holds both tenfold.
        want = figures.propellant_per_angular_impulse["-z"] * angular_impulse
        assert r.summary["propellant_kg"] == pytest.approx(want, rel=1e-5)
        # The net push on the orbit: the least force per torque times the angular impulse. The
        # force stays along body -x while the body turns by θ about z: |Δv| lies between cos θ
        # and 1 times it.
        dv = float(np.linalg.norm(r.summary["delta_v_eci_m_s"]))
        push = figures.force_per_torque["-z"] * angular_impulse / m
        theta = float(np.trapezoid(r.columns["wz_rad_s"], r.columns["t_s"]))
        if stuck is None:
            assert push == 0 and dv < 1e-15  # pure couples 1 + 5
        else:
            assert push == pytest.approx(1 / 0.05 * angular_impulse / m)  # 1/b
            assert push * math.cos(theta) * (1 - 1e-5) <= dv <= push * (1 + 1e-5)
    # The propellant doubles: (1 + c/a) / b against 1 / b, a = c.
    assert nominal.stuck_off[0].propellant_per_angular_impulse["-z"] == pytest.approx(
        2 * nominal.propellant_per_angular_impulse["-z"], rel=1e-9
    )


def test_the_axis_a_failure_loses_is_the_one_the_run_cannot_stop():
    # One thruster per signed torque axis: +x, -x, +y, -y, +z, -z.
    e, arm = np.eye(3), 0.05
    six = [
        {
            "id": 2 * k + j + 1,
            "position_m": list(s * arm * e[(k + 1) % 3]),
            "direction": list(e[(k + 2) % 3]),
            "thrust_N": 0.01,
            "isp_s": 60.0,
        }
        for k in range(3)
        for j, s in enumerate((1, -1))
    ]
    rate = [RATE, -RATE, -RATE]  # stopping z needs +z torque
    report = analyse_scenario(detumble(rate, six))
    assert report.stuck_off[4].lost_axes == ("+z",)
    for stuck in (None, 5):
        w = impulso.simulate(detumble(rate, six, stuck)).columns
        # x and y stop either way: 120 s of the loop's 5.6 s time constant would leave e^-21 of
        # the start; the allocation's solver (to about 1e-8 of the layout's torque) floors the
        # rate near 1e-7 of it: 1e-6.
        assert abs(w["wx_rad_s"][-1]) < 1e-6 * RATE and abs(w["wy_rad_s"][-1]) < 1e-6 * RATE
        if stuck is None:
            assert abs(w["wz_rad_s"][-1]) < 1e-6 * RATE
        else:  # no torque about +z at all: the rate keeps its start, to rounding
            assert np.all(w["wz_rad_s"] == pytest.approx(-RATE, rel=1e-12))

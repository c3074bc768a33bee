"""Firing schedules: overlapping pulses, many pulses per thruster (docs/scenario.md, issue 2)."""

import pytest

from impulso import Scenario, simulate


def _run(firings, **extra):
    return simulate(Scenario.from_dict({"firings": firings, **extra}))


def test_overlapping_firings_of_one_thruster_merge_into_their_union():
    merged = _run(
        [
            {"thruster": 1, "start_s": 2.0, "end_s": 2.04},
            {"thruster": 1, "start_s": 2.02, "end_s": 2.05},
        ]
    )
    single = _run([{"thruster": 1, "start_s": 2.0, "end_s": 2.05}])
    # 1 N over the 0.05 s union, not 0.07 s: the thruster's force is not doubled.
    assert merged.summary["impulse_N_s"] == pytest.approx(0.05, abs=1e-12)
    # The extra edges change the step sequence only: agreement to the integrator's rtol (1e-10).
    for name in ("wx_rad_s", "wy_rad_s", "wz_rad_s", "a_m"):
        got, want = merged.timeseries[name][-1].as_py(), single.timeseries[name][-1].as_py()
        assert got == pytest.approx(want, rel=1e-10, abs=1e-12), name


def test_many_pulses_per_thruster_and_thrusters_together():
    pulses = [{"thruster": 3, "start_s": 1.0 + k, "end_s": 1.01 + k} for k in range(5)]
    pulses += [{"thruster": 7, "start_s": 1.0 + k, "end_s": 1.01 + k} for k in range(5)]
    res = _run(pulses)
    # 3 + 7 together: torques (-bF, -aF, 0) + (+bF, +aF, 0) cancel, forces add along -z.
    assert res.summary["impulse_N_s"] == pytest.approx(10 * 0.01, abs=1e-12)
    assert abs(res.timeseries["wy_rad_s"][-1].as_py()) < 1e-12
    assert res.summary["delta_v_m_s"] == pytest.approx(0.1 / 5.0, abs=1e-12)

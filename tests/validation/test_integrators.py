"""A pulse gives the same impulse at every integrator and step size: thruster edges are segment
boundaries, so no step straddles one (docs/models.md)."""

from __future__ import annotations

import numpy as np
import pytest

import impulso
from impulso import presets

SETTINGS = [
    {"method": "dop853"},
    {"method": "dopri5"},
    {"method": "dopri5", "rtol": 1e-7},
    {"method": "dop853", "max_step_s": 0.001},
    {"method": "rk4", "step_s": 0.1},
    {"method": "rk4", "step_s": 0.01},
    {"method": "rk4", "step_s": 0.003},
]


@pytest.fixture(scope="module")
def runs():
    base = presets.get("thesis").to_dict()
    return [impulso.simulate({**base, "integrator": it}) for it in SETTINGS]


@pytest.mark.parametrize("k", range(len(SETTINGS)), ids=[str(s) for s in SETTINGS])
def test_same_impulse(runs, k):
    r, ref = runs[k], runs[0]
    # Constant thrust over a whole segment: every Runge-Kutta method integrates it exactly.
    assert r.stats["impulse_N_s"] == pytest.approx(0.05, rel=1e-12)
    assert r.stats["delta_v_m_s"] == pytest.approx(0.01, rel=1e-12)
    assert r.columns["wy_rad_s"][-1] == pytest.approx(-0.3, abs=1e-12)
    assert r.columns["wz_rad_s"][-1] == pytest.approx(-0.3, abs=1e-12)
    # The ECI direction of the impulse depends on the attitude integrated during the pulse, where
    # the body turns by up to θ = 7.5e-3 rad. One rk4 step over the whole pulse (h = 0.1 s is
    # clipped to the 0.05 s segment) is Simpson's rule on cos θ(t): off by about θ²/20 = 3e-6.
    coarse = SETTINGS[k].get("step_s") == 0.1
    atol = 0.01 * 1e-5 if coarse else 1e-10
    np.testing.assert_allclose(
        r.stats["delta_v_eci_m_s"], ref.stats["delta_v_eci_m_s"], rtol=0, atol=atol
    )
    da = r.columns["a_m"][-1] - r.columns["a_m"][0]
    da_ref = ref.columns["a_m"][-1] - ref.columns["a_m"][0]
    # Δa = 2 r Δv_t / V0 ≈ 2008 s × Δv_t error.
    assert da == pytest.approx(da_ref, abs=2008 * atol + 1e-7)

"""`control.mpc.max_rate_deg_s` through the product: the MPC's limit on the body rate
(docs/control.md, "Model predictive control"). The closed-loop figures are checked in the core
(crates/impulso-core/tests/validation/mpc.rs); these check that the field reaches it, keeps a
90° step to its limit, and is refused by name when it is bad."""

import copy
import math

import numpy as np
import pytest

import impulso
from impulso.errors import ScenarioError

STEP = {
    "name": "mpc-rate-limit",
    "duration_s": 20.0,
    "output_step_s": 0.1,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0, "min_on_time_s": 0.01},
    "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
    "attitude": {"rate_rad_s": [0.0, -0.0011, 0.0]},
    "control": {
        "rate_hz": 10.0,
        "law": "mpc",
        "gains": {"kp_N_m_per_rad": [2.05e-4] * 3, "kd_N_m_s_per_rad": [4.103e-3] * 3},
        "modes": [{"at_s": 0.0, "mode": "hold", "reference": "lvlh", "yaw_deg": 90.0}],
    },
}
# One 10 ms pulse of cube8's z couple (two 10 mN thrusters 0.05 m off the axis) on the 3U's
# Iz = 4/12 · (0.1² + 0.1²): the modulator's quantum, by which a rate can pass the limit.
Z_PULSE_DEG_S = math.degrees(2 * 0.01 * 0.05 * 0.01 / (4.0 / 12.0 * 0.02))


def _step(mpc: dict) -> impulso.Scenario:
    d = copy.deepcopy(STEP)
    d["control"]["mpc"] = mpc
    return impulso.Scenario.from_dict(d)


def _peak_deg_s(s: impulso.Scenario) -> tuple[float, dict]:
    r = impulso.simulate(s)
    w = np.vstack([r.columns[k] for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")])
    return float(np.degrees(np.max(np.linalg.norm(w, axis=0)))), r.summary


def test_the_limit_reaches_the_core_in_radians_and_is_absent_by_default():
    assert _step({"max_rate_deg_s": 1.0}).compile()["control"]["law"]["mpc"][
        "max_rate"
    ] == pytest.approx(math.radians(1.0))
    assert "max_rate" not in _step({}).compile()["control"]["law"]["mpc"]


def test_a_step_keeps_to_the_limit_which_it_passes_without_one():
    limited, summary = _peak_deg_s(_step({"max_rate_deg_s": 1.0}))
    free, _ = _peak_deg_s(_step({}))
    assert limited <= 1.0 + 1.5 * Z_PULSE_DEG_S, limited
    assert free > 2.0, free
    assert summary["control"]["solver_fallbacks"] == 0


@pytest.mark.parametrize("value", [0.0, -1.0, 601.0, float("nan"), "fast"])
def test_a_bad_limit_is_refused_by_name(value):
    with pytest.raises(ScenarioError) as info:
        _step({"max_rate_deg_s": value})
    fields = [i.field for i in info.value.issues]
    assert any(f.startswith("control.mpc.max_rate_deg_s") for f in fields), fields

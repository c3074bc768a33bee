"""The thesis's linear model against the reference model (its section 4.5.2), made visible."""

from __future__ import annotations

import numpy as np
import pytest

import impulso
from impulso import presets


def test_single_thruster_roll_error_grows_when_pitch_and_yaw_both_turn(tmp_path):
    c = impulso.compare(presets.get("thesis-single"), "thesis_linear")
    assert c.models == ("nonlinear", "thesis_linear")
    d = c.differences()
    # docs/models.md, the thesis's model, deviation 1: the thesis saw about 3° of roll error against Spacecraft Dynamics.
    assert 1.0 < np.max(np.abs(d["roll_deg"])) < 10.0
    # Rates agree: both models integrate the same torque on a cube.
    assert np.max(np.abs(d["wy_deg_s"])) < 1e-9
    paths = c.save(tmp_path)
    assert (
        paths["compare_report"].exists()
        and (tmp_path / "compare-thesis_linear" / "summary.json").exists()
    )


def test_collinear_pair_differs_only_by_the_lvlh_rotation():
    """Deviation 3: the linear model does not turn with LVLH (n·10 s = 0.57° of pitch)."""
    c = impulso.compare(presets.get("thesis-collinear"), "thesis_linear")
    m = c.max_abs()
    assert m["roll_deg"] < 1e-9 and m["yaw_deg"] < 1e-9
    assert m["pitch_deg"] == pytest.approx(np.degrees(9.962052e-4 * 10), rel=1e-3)
    assert m["radius_m"] < 1e-6

"""Sweep the direction of a 0.02 m/s pulse in the orbit plane and compare the simulated change of
semi-major axis with the analytic post-impulse orbit (docs/models.md).

    python examples/angle_sweep.py [OUT_DIR]

Setup: the thesis's cube with the collinear pair 1+2 (pure force along body +x, no torque),
pitched by θ in LVLH so the force points θ away from the velocity, in the orbit plane.
Action: all runs in one parallel call. Validation: each Δa matches the impulse's within what a finite pulse
of T = 0.05 s explains: gravity turns the velocity by g·t during it, so a thrust at χ does work
ΔV·g·T/2·sin χ that an impulse would not, and Δa = (2a²/μ)·Δε gives |δΔa| ≈ ΔV·T·|sin χ|.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import impulso
from impulso.constants import R_EARTH

ANGLES_DEG = [-90, -60, -30, 0, 30, 60, 90, 135, 180]
PULSE_S = 0.05


def scenario(pitch_deg: float) -> impulso.Scenario:
    s = impulso.presets.get("thesis-collinear").to_dict()
    s["name"] = f"sweep-{pitch_deg:g}"
    s["attitude"]["pitch_deg"] = pitch_deg
    # Fire at t = 0: the analytic orbit takes the impulse at the initial state (later, the velocity has turned
    # by n·t while the unpowered body has not).
    s["firings"] = [{"thruster": k, "start_s": 0.0, "end_s": PULSE_S} for k in (1, 2)]
    return impulso.Scenario.from_dict(s)


def main(out_dir: Path | None) -> None:
    runs = impulso.simulate_many([scenario(a) for a in ANGLES_DEG])
    lines = ["pitch_deg,chi_deg,delta_a_sim_m,delta_a_analytic_m"]
    for pitch, r in zip(ANGLES_DEG, runs):
        an = r.summary["analytic"]
        sim = float(r.columns["a_m"][-1] - r.columns["a_m"][0])
        ref = impulso.post_impulse_orbit(R_EARTH + 1e6, an["dv_m_s"], math.radians(an["chi_deg"]))
        lines.append(f"{pitch},{an['chi_deg']:.4f},{sim:.6f},{ref.delta_a_m:.6f}")
        tol = 1.05 * an["dv_m_s"] * PULSE_S * abs(math.sin(math.radians(an["chi_deg"]))) + 1e-6
        assert abs(sim - ref.delta_a_m) < tol, (pitch, sim, ref.delta_a_m, tol)
    text = "\n".join(lines)
    print(text)
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "angle_sweep.csv").write_text(text + "\n")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else None)

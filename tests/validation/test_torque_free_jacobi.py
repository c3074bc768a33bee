"""Torque-free triaxial body against its Jacobi elliptic solution (docs/validation.md;
Landau & Lifshitz, *Mechanics*, §37), through the whole product: scenario, core, time series."""

import numpy as np
from scipy.special import ellipj

from impulso import Scenario, simulate

I1, I2, I3 = 0.03, 0.05, 0.07  # kg·m², principal, I1 < I2 < I3
W1, W3 = 0.2, 0.3  # rad/s, initial body rate (W1, 0, W3): M² > 2 E I2, a spin about axis 3
RTOL = 1e-12


def jacobi_rates(t):
    energy2 = I1 * W1**2 + I3 * W3**2  # 2E
    m2 = (I1 * W1) ** 2 + (I3 * W3) ** 2  # M²
    tau = t * np.sqrt((I3 - I2) * (m2 - energy2 * I1) / (I1 * I2 * I3))
    k2 = (I2 - I1) * (energy2 * I3 - m2) / ((I3 - I2) * (m2 - energy2 * I1))
    sn, cn, dn, _ = ellipj(tau, k2)
    return np.column_stack(
        [
            np.sqrt((energy2 * I3 - m2) / (I1 * (I3 - I1))) * cn,
            np.sqrt((energy2 * I3 - m2) / (I2 * (I3 - I2))) * sn,
            np.sqrt((m2 - energy2 * I1) / (I3 * (I3 - I1))) * dn,
        ]
    )


def test_triaxial_body_follows_the_jacobi_solution():
    s = Scenario.from_dict(
        {
            "duration_s": 120.0,
            "output_step_s": 0.1,
            "spacecraft": {"mass_kg": 5.0, "inertia_kgm2": [I1, I2, I3]},
            "firings": [],
            "attitude": {"reference": "eci", "rate_rad_s": [W1, 0.0, W3]},
            "environment": {"gravity": "point_mass", "gravity_gradient": False},
            "integrator": {"method": "dop853", "rtol": RTOL},
        }
    )
    res = simulate(s)
    ts = res.timeseries
    got = np.column_stack([ts[c].to_numpy() for c in ("wx_rad_s", "wy_rad_s", "wz_rad_s")])
    want = jacobi_rates(ts["t_s"].to_numpy())
    # Each accepted step errs by at most ~rtol·|ω|; the errors add over the run's steps.
    steps = res.summary["solver"]["steps"]
    bound = steps * RTOL * np.abs(want).max()
    err = np.abs(got - want).max()
    assert err < bound, f"max rate error {err:.3e} over {steps} steps (bound {bound:.3e})"
    # The solution really is elliptic: ωy swings through several periods.
    assert (np.diff(np.sign(got[:, 1])) != 0).sum() >= 4

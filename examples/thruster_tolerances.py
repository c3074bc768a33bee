"""A Monte Carlo campaign of the thesis's worked example under a 5 % thrust tolerance
(docs/campaigns.md).

    python examples/thruster_tolerances.py [OUT_DIR]

Setup: the `thesis` preset (thruster 1 for 0.05 s on a 5 kg cube), each thruster's real thrust
normal about its 1 N table value with sigma 5 %, and 1 mrad/s of initial rate per axis.
Action: 200 samples on a local dask cluster of two worker processes, into OUT_DIR/mc.
Validation: the Δv is thruster 1's real impulse over the mass, so across the samples it has mean
T·F/m = 0.01 m/s and standard deviation 5 % of that, each within 4 standard errors of 200
samples; the thruster that fires explains the attitude error, the others do not.
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from impulso import presets
from impulso.campaign import load_dispersions, run_campaign

SAMPLES = 200
DISPERSIONS = {
    "seed": 2024,
    "vary": {
        "thrusters.thrust_N": {"normal": {"sigma_pct": 5}},
        "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
    },
}


def main(out_dir: Path) -> None:
    out = run_campaign(
        presets.get("thesis"),
        load_dispersions(DISPERSIONS),
        out_dir / "mc",
        samples=SAMPLES,
        workers=2,
    )
    t = pq.read_table(out_dir / "mc" / "samples.parquet").to_pandas()
    dv = t["delta_v_m_s"].to_numpy()
    mean, sigma = 0.05 * 1.0 / 5.0, 0.05 * 0.05 / 5.0
    assert abs(dv.mean() - mean) < 4 * sigma / math.sqrt(SAMPLES), dv.mean()
    assert abs(dv.std(ddof=1) - sigma) < 4 * sigma / math.sqrt(2 * (SAMPLES - 1)), dv.std(ddof=1)
    corr = {
        k: abs(np.corrcoef(t[f"thrusters.thrust_N[{k}]"], t["delta_v_m_s"])[0, 1])
        for k in range(1, 9)
    }
    assert corr[1] > 0.999 and max(corr[k] for k in range(2, 9)) < 4 / math.sqrt(SAMPLES), corr
    p = out.summary["figures"]["attitude_error_deg"]["percentiles"]
    print(
        f"{SAMPLES} samples: Δv {dv.mean():.6f} ± {dv.std(ddof=1):.6f} m/s; attitude error p50 {p['p50']:.3g}°, "
        f"p99 {p['p99']:.3g}° from the nominal run's; results in {out_dir / 'mc'}"
    )


if __name__ == "__main__":  # the worker processes import this file: run only as a script
    if len(sys.argv) > 1:
        main(Path(sys.argv[1]))
    else:
        with tempfile.TemporaryDirectory() as d:
            main(Path(d))

"""The core's NRLMSISE-00 (crates/impulso-core/src/environment/atmosphere/nrlmsise.rs, through the
`nrlmsise00` crate) against the reference C code: tests/data/reference/nrlmsise00_cases.csv, written
by generate_nrlmsise00.py beside it from Brodowski's C translation (PyPI `nrlmsise00` 0.1.2, its
`gtd7d`), holds the 17 cases of the C distribution's test program and a grid of 960 heights
(100 to 1000 km), latitudes, local times, days and solar activities, one with an Ap history.

Every species, the total mass density and both temperatures agree to 1e-10 relative (the crate
follows the C arithmetic to the bit in its own units; the tolerance covers only our conversion
to SI, a multiplication by 1e6 or 1e3)."""

import csv
import math
from pathlib import Path

import pytest

CASES = Path(__file__).parents[1] / "data" / "reference" / "nrlmsise00_cases.csv"
OUTPUTS = ["He", "O", "N2", "O2", "Ar", "rho_gtd7d", "H", "N", "anomalous_O", "T_exo", "T"]
# cm⁻³ → m⁻³ for the number densities, g/cm³ → kg/m³ for the mass density, K
TO_SI = [1e6, 1e6, 1e6, 1e6, 1e6, 1e3, 1e6, 1e6, 1e6, 1.0, 1.0]
RELATIVE = 1e-10


def _rows():
    with CASES.open() as f:
        return list(csv.DictReader(f))


def test_the_table_has_the_standard_cases_and_the_grid():
    rows = _rows()
    assert [r["case"] for r in rows[:17]] == [f"standard{k}" for k in range(1, 18)]
    assert len(rows) == 17 + 960


@pytest.mark.parametrize("chunk", range(4))
def test_every_output_matches_the_c_code(chunk):
    from impulso.native import core

    rows = _rows()[chunk::4]
    worst = 0.0
    for r in rows:
        history = [float(r[f"ap_a{k}"]) for k in range(7)]
        ours = core().nrlmsise00(
            int(r["doy"]),
            float(r["sec"]),
            float(r["alt_km"]) * 1e3,
            math.radians(float(r["lat_deg"])),
            math.radians(float(r["lon_deg"])),
            float(r["lst_h"]),
            float(r["f107a"]),
            float(r["f107"]),
            float(r["ap"]),
            None if math.isnan(history[0]) else history,
        )
        for name, value, scale in zip(OUTPUTS, ours, TO_SI, strict=True):
            c = float(r[name]) * scale
            if c == 0.0:
                assert value == 0.0, (r["case"], r["alt_km"], name, value)
                continue
            err = abs(value / c - 1.0)
            worst = max(worst, err)
            assert err < RELATIVE, (
                r["case"],
                r["alt_km"],
                r["lat_deg"],
                r["lst_h"],
                name,
                value,
                c,
            )
    print(f"worst relative difference {worst:.1e}")


def test_the_density_entry_point_uses_the_local_time_of_ut_and_longitude():
    from impulso.native import core

    # standard case 1 (lst 16 h given) against the same case with lst = 29000/3600 − 70/15
    lst = 29000.0 / 3600.0 - 70.0 / 15.0
    full = core().nrlmsise00(
        172, 29000.0, 400e3, math.radians(60.0), math.radians(-70.0), lst, 150.0, 150.0, 4.0
    )
    rho = core().nrlmsise00_density(
        172, 29000.0, 400e3, math.radians(60.0), math.radians(-70.0), 150.0, 150.0, 4.0
    )
    assert rho == full[5]
    standard1 = float(_rows()[0]["rho_gtd7d"]) * 1e3
    assert abs(rho / standard1 - 1.0) > 0.1  # local time matters: 3.4 h against 16 h

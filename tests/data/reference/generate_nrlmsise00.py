"""Writes nrlmsise00_cases.csv: NRLMSISE-00 evaluated by the reference C code (Dominik Brodowski's
translation of NRL's Fortran, as wrapped by the PyPI package `nrlmsise00` 0.1.2, its `gtd7d`),
for tests/validation/test_nrlmsise00.py.

    python -m venv /tmp/ref && /tmp/ref/bin/pip install nrlmsise00==0.1.2 numpy
    /tmp/ref/bin/python tests/data/reference/generate_nrlmsise00.py

Rows: the 17 cases of the C distribution's test program (nrlmsise-00_test.c: doy 172, 29000 s,
400 km, 60° N, 70° W, local time 16 h, F10.7 = F10.7a = 150, Ap = 4, each varying one input;
cases 16 and 17 with the seven-element Ap history, all 100), then a grid of heights (100 to
1000 km), latitudes, local solar times (consistent with UT and longitude), days and three levels
of solar activity, the third with an Ap history. Outputs in the model's units (cm⁻³, g/cm³, K),
written with repr (17 significant digits, read back exactly).
"""

import csv
from pathlib import Path

from nrlmsise00._nrlmsise00 import gtd7d

OUT = Path(__file__).with_name("nrlmsise00_cases.csv")
INPUTS = ["case", "doy", "sec", "alt_km", "lat_deg", "lon_deg", "lst_h", "f107a", "f107", "ap"] + [
    f"ap_a{k}" for k in range(7)
]
OUTPUTS = ["He", "O", "N2", "O2", "Ar", "rho_gtd7d", "H", "N", "anomalous_O", "T_exo", "T"]
NO_HISTORY = [float("nan")] * 7


def standard_cases():
    base = dict(
        doy=172,
        sec=29000.0,
        alt_km=400.0,
        lat_deg=60.0,
        lon_deg=-70.0,
        lst_h=16.0,
        f107a=150.0,
        f107=150.0,
        ap=4.0,
    )
    changes = [
        {},
        {"doy": 81},
        {"sec": 75000.0, "alt_km": 1000.0},
        {"alt_km": 100.0},
        {"lat_deg": 0.0},
        {"lon_deg": 0.0},
        {"lst_h": 4.0},
        {"f107a": 70.0},
        {"f107": 180.0},
        {"ap": 40.0},
        {"alt_km": 0.0},
        {"alt_km": 10.0},
        {"alt_km": 30.0},
        {"alt_km": 50.0},
        {"alt_km": 70.0},
        {},
        {"alt_km": 100.0},
    ]
    for k, change in enumerate(changes):
        history = [100.0] * 7 if k >= 15 else NO_HISTORY
        yield {**base, **change, "case": f"standard{k + 1}"}, history


def grid():
    activities = [
        (70.0, 65.0, 4.0, NO_HISTORY),
        (150.0, 160.0, 15.0, NO_HISTORY),
        (240.0, 250.0, 60.0, [60.0, 80.0, 120.0, 90.0, 50.0, 40.0, 25.0]),
    ]
    for doy, sec in [(1, 43200.0), (172, 10800.0)]:
        for alt in [100.0, 120.0, 150.0, 200.0, 300.0, 400.0, 500.0, 600.0, 800.0, 1000.0]:
            for lat in [-70.0, 0.0, 35.0, 80.0]:
                for lst in [0.0, 6.0, 12.0, 18.0]:
                    lon = ((lst - sec / 3600.0) * 15.0 + 180.0) % 360.0 - 180.0
                    for f107a, f107, ap, history in activities:
                        yield (
                            dict(
                                case="grid",
                                doy=doy,
                                sec=sec,
                                alt_km=alt,
                                lat_deg=lat,
                                lon_deg=lon,
                                lst_h=sec / 3600.0 + lon / 15.0,
                                f107a=f107a,
                                f107=f107,
                                ap=ap,
                            ),
                            history,
                        )


def main():
    with OUT.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(INPUTS + OUTPUTS)
        for case, history in [*standard_cases(), *grid()]:
            flags = [0] + [1] * 23  # the C test program's: cgs units, every variation on
            ap_a = [case["ap"]] * 7  # read only with switch 9 at -1
            if history[0] == history[0]:  # not NaN
                flags[9], ap_a = -1, history
            d, t = gtd7d(
                0,
                case["doy"],
                case["sec"],
                case["alt_km"],
                case["lat_deg"],
                case["lon_deg"],
                case["lst_h"],
                case["f107a"],
                case["f107"],
                case["ap"],
                ap_a=ap_a,
                flags=flags,
            )
            w.writerow(
                [case[k] for k in INPUTS[:10]]
                + [repr(x) for x in history]
                + [repr(x) for x in [*d, *t]]
            )


if __name__ == "__main__":
    main()

"""GCRF → ITRF: the core's tables against ERFA's full IAU 2006/2000A series and against Vallado's
published example; the EOP files; TEME → GCRF (docs/models.md, "Time and Earth orientation")."""

from __future__ import annotations

import json
import math
from datetime import datetime, timezone
from pathlib import Path

import erfa
import numpy as np
import pytest

from impulso.analysis.validation import VALLADO_EPOCH as VALLADO_EPOCH_PARTS
from impulso.analysis.validation import VALLADO_R_GCRF_KM, VALLADO_R_ITRF_KM, vallado_eop
from impulso.environment import earth_orientation as eo
from impulso.environment.eop import Eop, read_eop
from impulso.environment.teme import gcrf_from_teme
from impulso.native import core

DATA = Path(__file__).parents[1] / "data" / "eop"
MAS = math.radians(1 / 3.6e6)
DAY = 86400.0


def core_dcm(spec: dict, duration: float, t: float) -> np.ndarray:
    return np.array(core().dcm_itrf_from_gcrf(json.dumps(spec), duration, t))


def lagrange8(t_first: float, step: float, values: np.ndarray, t: float) -> float:
    """The core's interpolation (environment/lagrange.rs), written again."""
    x = (t - t_first) / step
    first = int(min(max(math.floor(x) - 3, 0), len(values) - 8))
    u = x - first
    total = 0.0
    for a in range(8):
        w = 1.0
        for b in range(8):
            if a != b:
                w *= (u - b) / (a - b)
        total += w * values[first + a]
    return total


def worst_against_erfa(epoch: datetime, duration: float, eop: Eop | None, samples: int) -> float:
    """The largest element difference between the core's matrix and ERFA's c2t06a over the run."""
    spec = eo.tabulate(epoch, duration, eop)
    diffs = [
        np.abs(core_dcm(spec, duration, t) - eo.erfa_dcm_itrf_from_gcrf(epoch, t, eop)).max()
        for t in np.linspace(0.0, duration, samples)
    ]
    return float(max(diffs))


@pytest.mark.parametrize("year", [1950, 2004, 2026, 2150])
def test_tables_reproduce_the_cip_series_to_1e_3_mas(year):
    # 30 days at 0.5-day nodes; the brief for the tables is 1e-3 mas (5e-12 rad).
    epoch = datetime(year, 3, 1, tzinfo=timezone.utc)
    duration = 30 * DAY
    spec = eo.tabulate(epoch, duration, None)
    t = np.linspace(0.0, duration, 2001)
    exact = eo.orientation_at(epoch, t, None)
    for name in ("x", "y", "s"):
        got = np.array(
            [lagrange8(spec["t_first"], spec["step"], np.array(spec[name]), tt) for tt in t]
        )
        err_mas = np.max(np.abs(got - exact[name])) / MAS
        assert err_mas < 1e-4, f"{name}: {err_mas:.2e} mas"


@pytest.mark.parametrize(
    "epoch",
    [
        datetime(1980, 1, 1),
        datetime(2004, 4, 6, 7, 51, 28),
        datetime(2026, 6, 1),
        datetime(2100, 1, 1),
    ],
)
def test_core_matches_erfa_c2t06a(epoch):
    worst = worst_against_erfa(epoch.replace(tzinfo=timezone.utc), 10 * DAY, None, 41)
    # 1e-9 rad would be 6 mm at 6400 km. Measured: 7e-14 rad.
    assert worst < 1e-12, worst


def test_core_matches_erfa_c2t06a_with_an_eop_file():
    eop = read_eop(DATA / "finals2000A-2004-04.txt")
    worst = worst_against_erfa(datetime(2004, 4, 6, tzinfo=timezone.utc), 3 * DAY, eop, 37)
    # The core interpolates the EOP resampled at its nodes; ERFA here gets the IERS 4-point
    # interpolation at each instant. What separates them is well under the EOP's own 1e-9 rad
    # (0.2 mas, 10 µs of UT1) accuracy.
    assert worst < 1e-10, worst


# Vallado's Example 3-14 (impulso.analysis.validation has his instant, EOP and positions).
VALLADO_EPOCH = datetime(*VALLADO_EPOCH_PARTS, tzinfo=timezone.utc)
VALLADO_DUT1 = -0.4399619
R_ITRF_KM, R_GCRF_KM = list(VALLADO_R_ITRF_KM), list(VALLADO_R_GCRF_KM)
V_ITRF_KM_S = [-3.225636520, -2.872451450, 5.531924446]
V_GCRF_KM_S = [
    -4.743220161,
    0.790536495,
    5.533755724,
]  # Table 3-6, the digits of the CIO-based column
R_TEME_KM = [5094.18016210, 6127.64465950, 6380.34453270]  # AIAA 2006-6753, appendix C
V_TEME_KM_S = [-4.746131487, 0.785818041, 5.531931288]


def test_vallado_itrf_to_gcrf():
    spec = eo.tabulate(VALLADO_EPOCH, 60.0, vallado_eop())
    r, v = core().state_gcrf_from_itrf(
        json.dumps(spec), 60.0, 0.0, [x * 1e3 for x in R_ITRF_KM], [x * 1e3 for x in V_ITRF_KM_S]
    )
    # He prints the mm. impulso leaves out the celestial pole offsets dX, dY (−0.205, −0.136 mas:
    # 8 mm here) that his example adds; measured 9 mm and 0.01 mm/s.
    assert np.linalg.norm(np.array(r) - np.array(R_GCRF_KM) * 1e3) < 0.02
    assert np.linalg.norm(np.array(v) - np.array(V_GCRF_KM_S) * 1e3) < 1e-4
    # And back: his GCRF position through the core's matrix is his ITRF one.
    r_itrf = core_dcm(spec, 60.0, 0.0) @ (np.array(R_GCRF_KM) * 1e3)
    assert np.linalg.norm(r_itrf - np.array(R_ITRF_KM) * 1e3) < 0.02


def test_vallado_teme_to_gcrf():
    r, v = gcrf_from_teme(
        np.array(R_TEME_KM) * 1e3, np.array(V_TEME_KM_S) * 1e3, VALLADO_EPOCH, vallado_eop()
    )
    assert np.linalg.norm(r - np.array(R_GCRF_KM) * 1e3) < 0.02
    assert np.linalg.norm(v - np.array(V_GCRF_KM_S) * 1e3) < 1e-4


def test_teme_route_agrees_with_the_equinox_based_one():
    # TEME → true of date by the two sidereal times, then ERFA's equinox-based bias-precession-
    # nutation matrix: the other road to GCRF (zero EOP: polar motion drops out of TEME → GCRF).
    epoch = datetime(2026, 3, 20, 12, tzinfo=timezone.utc)
    r_teme, v_teme = np.array([6.7e6, 1.2e6, -0.4e6]), np.array([-1.1e3, 6.1e3, 4.3e3])
    r, v = gcrf_from_teme(r_teme, v_teme, epoch, None)
    tt1, tt2, ut11, ut12, _, _ = eo.erfa_instant(epoch, 0.0, None)
    angle = erfa.gmst82(ut11, ut12) - erfa.gst06a(ut11, ut12, tt1, tt2)
    c, s = math.cos(angle), math.sin(angle)
    r3 = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    npb = erfa.pnm06a(tt1, tt2)
    assert np.linalg.norm(npb.T @ r3 @ r_teme - r) < 1e-4
    assert np.linalg.norm(npb.T @ r3 @ v_teme - v) < 1e-6


def test_finals_and_c04_agree():
    a, b = read_eop(DATA / "finals2000A-2004-04.txt"), read_eop(DATA / "eopc04-2004-04.txt")
    at = np.array([53101.327])
    (ua, xa, ya), (ub, xb, yb) = a.at(at), b.at(at)
    # Two analyses of the same Earth: 0.1 ms of UT1 and 1 mas of pole at most apart.
    assert abs(ua[0] - ub[0]) < 1e-4 and abs(xa[0] - xb[0]) < MAS and abs(ya[0] - yb[0]) < MAS
    # And both near Vallado's values for the instant.
    assert abs(ua[0] - (VALLADO_DUT1 - 32.0)) < 1e-3


def test_ut1_is_continuous_across_a_leap_second():
    eop = read_eop(DATA / "finals2000A-2016-12.txt")
    assert (
        eop.ut1_minus_utc_s[eop.mjd == 57754.0][0] - eop.ut1_minus_utc_s[eop.mjd == 57753.0][0]
        > 0.99
    )
    epoch = datetime(2016, 12, 31, 12, tzinfo=timezone.utc)
    duration = DAY
    spec = eo.tabulate(epoch, duration, eop)
    steps = np.diff(spec["ut1_minus_tt"])
    assert np.max(np.abs(steps)) < 1e-3  # UT1 − TT moves by the LOD, about 1 ms a day, no 1 s step
    # 12 h after the epoch the run has crossed 23:59:60: one more second of run than of UTC.
    m = core_dcm(spec, duration, 43201.0)
    assert np.abs(m - eo.erfa_dcm_itrf_from_gcrf(epoch, 43201.0, eop)).max() < 1e-10
    after = datetime(2017, 1, 1, tzinfo=timezone.utc)
    assert np.abs(m - eo.erfa_dcm_itrf_from_gcrf(after, 0.0, eop)).max() < 1e-10


def test_without_eop_ut1_is_utc_at_the_epoch():
    epoch = datetime(2026, 1, 1, tzinfo=timezone.utc)
    spec = eo.tabulate(epoch, 100.0, None)
    assert spec["ut1_minus_tt"][0] == pytest.approx(-(37 + 32.184), abs=1e-9)
    assert spec["xp"] == [0.0] * len(spec["xp"]) and spec["yp"] == [0.0] * len(spec["yp"])

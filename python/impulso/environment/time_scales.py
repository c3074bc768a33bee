"""UTC, TAI, TT and UT1 (docs/models.md, "Time scales").

Leap seconds and the other astronomy come from pyerfa (ERFA, the open copy of the IAU's SOFA
library): the scenario's epoch is UTC; the core's clock is SI seconds since it (TT and TAI tick
with it, UTC skips at a leap second). Dates are two-part Julian dates `(d1, d2)`, as in ERFA,
so that no precision is lost to the two million days before them.
"""

from __future__ import annotations

import math
import warnings
from datetime import datetime, timezone

import numpy as np

DAY_S = 86400.0
J2000_JD = 2451545.0
MJD_ZERO = 2400000.5
TT_MINUS_TAI_S = 32.184


def _erfa():
    import erfa  # at call time: the scenario layer imports without it

    return erfa


def quiet(fn, *args):
    """An ERFA call with its 'dubious year' warning silenced: before 1960 UTC is taken as TAI
    less 0 s, and after the leap-second table's last entry TAI − UTC stays at its last value
    (docs/models.md says so)."""
    erfa = _erfa()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", erfa.ErfaWarning)
        return fn(*args)


def utc_jd(epoch: datetime) -> tuple[float, float]:
    """The UTC quasi-Julian date of an aware datetime, ERFA's two parts."""
    e = epoch.astimezone(timezone.utc)
    sec = e.second + e.microsecond * 1e-6
    d1, d2 = quiet(_erfa().dtf2d, "UTC", e.year, e.month, e.day, e.hour, e.minute, sec)
    return float(d1), float(d2)


def tt_from_utc(utc1, utc2):
    erfa = _erfa()
    tai1, tai2 = quiet(erfa.utctai, utc1, utc2)
    return erfa.taitt(tai1, tai2)


def utc_from_tt(tt1, tt2):
    erfa = _erfa()
    tai1, tai2 = erfa.tttai(tt1, tt2)
    return quiet(erfa.taiutc, tai1, tai2)


def tt_minus_utc_s(utc1, utc2):
    """TT − UTC, s, at the given UTC (32.184 s plus the leap seconds, TAI − UTC)."""
    tt1, tt2 = tt_from_utc(utc1, utc2)
    return ((np.asarray(tt1) - utc1) + (np.asarray(tt2) - utc2)) * DAY_S


def days_since_j2000(d1: float, d2: float) -> tuple[float, float]:
    """A two-part Julian date as (whole days since J2000.0, fraction 0..1), exactly."""
    a = d1 - J2000_JD  # exact: d1 is a whole or half day
    whole = math.floor(a)
    frac = (a - whole) + d2
    carry = math.floor(frac)
    return float(whole + carry), float(frac - carry)


def mjd(d1, d2):
    return (np.asarray(d1) - MJD_ZERO) + d2


def mjd_utc(epoch: datetime) -> float:
    """The UTC modified Julian date of an aware datetime (the atmosphere's clock)."""
    return float(mjd(*utc_jd(epoch)))


def decimal_year(epoch: datetime) -> float:
    """The year and its elapsed fraction, as geomagnetic models count time (UTC)."""
    e = epoch.astimezone(timezone.utc)
    start = datetime(e.year, 1, 1, tzinfo=timezone.utc)
    end = datetime(e.year + 1, 1, 1, tzinfo=timezone.utc)
    return e.year + (e - start).total_seconds() / (end - start).total_seconds()

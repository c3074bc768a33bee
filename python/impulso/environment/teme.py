"""TEME, the frame SGP4 states are in, to GCRF (docs/models.md, "Initial orbit from a TLE").

The route of Vallado, Crawford, Hujsak and Kelso, "Revisiting Spacetrack Report #3" (AIAA
2006-6753, appendix C): TEME → PEF by the Greenwich mean sidereal time of 1982 (ERFA's
`gmst82`, of UT1), PEF → ITRF by polar motion, then ITRF → GCRF by the IAU 2006/2000A chain the
core uses (ERFA's `c2i06a`, `era00`, `pom00`), with the velocity carried through the Earth's
rotation at the rate of UT1.
"""

from __future__ import annotations

from datetime import datetime

import numpy as np

from impulso.environment.earth_orientation import erfa_instant
from impulso.environment.eop import Eop

# The Earth rotation angle's rate, rad per UT1 second (IERS Conventions 2010 eq. 5.15).
ERA_RATE = 2 * np.pi * 1.00273781191135448 / 86400.0


def _r3(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def _omega(epoch: datetime, t: float, eop: Eop | None) -> float:
    """The rotation rate of the Earth, ERA_RATE scaled by UT1's rate (the length of day)."""
    h = 3600.0
    a = erfa_instant(epoch, t - h, eop)
    b = erfa_instant(epoch, t + h, eop)
    dut1 = ((b[2] - a[2]) + (b[3] - a[3])) * 86400.0 - 2 * h  # UT1 elapsed minus TT elapsed
    return ERA_RATE * (1.0 + dut1 / (2 * h))


def gcrf_from_teme(r_teme, v_teme, epoch: datetime, eop: Eop | None, t: float = 0.0):
    """(r_gcrf, v_gcrf), m and m/s, of a TEME state at run time `t` after `epoch`."""
    import erfa

    tt1, tt2, ut11, ut12, xp, yp = erfa_instant(epoch, t, eop)
    omega = np.array([0.0, 0.0, _omega(epoch, t, eop)])
    r_teme, v_teme = np.asarray(r_teme, float), np.asarray(v_teme, float)
    # TEME → PEF: the mean sidereal angle of 1982; the velocity relative to the turning Earth.
    gmst = _r3(erfa.gmst82(ut11, ut12))
    r_pef = gmst @ r_teme
    v_pef = gmst @ v_teme - np.cross(omega, r_pef)
    # PEF → ITRF: polar motion (s′ included, as in the core's W).
    w = erfa.pom00(xp, yp, erfa.sp00(tt1, tt2))
    r_itrf, v_itrf = w @ r_pef, w @ v_pef
    # ITRF → TIRS → CIRS → GCRS.
    r_tirs, v_tirs = w.T @ r_itrf, w.T @ v_itrf
    era_t = _r3(erfa.era00(ut11, ut12)).T
    r_cirs = era_t @ r_tirs
    v_cirs = era_t @ (v_tirs + np.cross(omega, r_tirs))
    c2i = erfa.c2i06a(tt1, tt2)
    return c2i.T @ r_cirs, c2i.T @ v_cirs

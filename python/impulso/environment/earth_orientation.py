"""The Earth's orientation over a run, tabulated for the core (docs/models.md, "Time and Earth
orientation"; crates/impulso-core/src/environment/earth_orientation.rs evaluates it).

IAU 2006/2000A, CIO based (IERS Conventions 2010, chapter 5): pyerfa's `xys06a` gives the CIP's
X, Y and the CIO locator s at nodes half a day apart; the core interpolates them with 8-point
Lagrange polynomials (1e-5 mas from the series, measured over 1950-2150 by
tests/validation/test_earth_orientation.py). UT1 − TT and polar motion come at the same nodes from the
EOP file when the scenario names one; without one UT1 = UTC at the epoch (then UT1 keeps TAI's
rate) and the pole is at the CIP (xp = yp = 0).
"""

from __future__ import annotations

import math
from datetime import datetime

import numpy as np

from impulso.environment.eop import Eop
from impulso.environment.time_scales import (
    DAY_S,
    J2000_JD,
    TT_MINUS_TAI_S,
    days_since_j2000,
    mjd,
    tt_from_utc,
    tt_minus_utc_s,
    utc_from_tt,
    utc_jd,
)

NODE_STEP_S = 43200.0
POINTS = 8  # the core's stencil (environment/lagrange.rs)


def tt0_days(epoch: datetime) -> tuple[float, float]:
    """TT at the epoch: whole days since J2000.0 TT and the fraction."""
    tt1, tt2 = tt_from_utc(*utc_jd(epoch))
    return days_since_j2000(float(tt1), float(tt2))


def node_times(duration_s: float) -> np.ndarray:
    """Run times of the nodes: the stencil's half either side of [0, duration]."""
    half = POINTS // 2
    n = math.ceil(duration_s / NODE_STEP_S) + 2 * half + 1
    return (np.arange(n) - half) * NODE_STEP_S


def eop_span_mjd(epoch: datetime, duration_s: float) -> tuple[float, float]:
    """The UTC MJDs the nodes reach, whose EOP the file must hold."""
    t = node_times(duration_s)
    u1, u2 = utc_jd(epoch)
    return float(mjd(u1, u2) + t[0] / DAY_S), float(mjd(u1, u2) + t[-1] / DAY_S)


def orientation_at(epoch: datetime, t: np.ndarray, eop: Eop | None) -> dict[str, np.ndarray]:
    """X, Y, s (rad), UT1 − TT (s), xp, yp (rad) at run times `t` (s since the epoch)."""
    import erfa

    whole, frac = tt0_days(epoch)
    tt1 = np.full(t.shape, J2000_JD + whole)
    tt2 = frac + t / DAY_S
    x, y, s = erfa.xys06a(tt1, tt2)
    if eop is None:
        # UT1 − TAI held at its value at the epoch, where UT1 = UTC.
        u1, u2 = utc_jd(epoch)
        ut1_minus_tt = np.full(t.shape, -float(tt_minus_utc_s(u1, u2)))
        xp = yp = np.zeros(t.shape)
    else:
        utc1, utc2 = utc_from_tt(tt1, tt2)
        ut1_minus_tai, xp, yp = eop.at(mjd(utc1, utc2))
        ut1_minus_tt = ut1_minus_tai - TT_MINUS_TAI_S
    return {"x": x, "y": y, "s": s, "ut1_minus_tt": ut1_minus_tt, "xp": xp, "yp": yp}


# Tables already made, by (epoch, duration, EOP values): the series costs about 0.1 ms a node, and
# a campaign or a page of edits compiles the same epoch and span again and again.
_TABLES: dict[tuple, dict] = {}
_MAX_TABLES = 64


def tabulate(epoch: datetime, duration_s: float, eop: Eop | None) -> dict:
    """The `earth_orientation` of the resolved problem (crates/impulso-core/src/spec/, schema/problem.schema.json)."""
    key = (epoch, float(duration_s), None if eop is None else eop.digest)
    table = _TABLES.get(key)
    if table is None:
        t = node_times(duration_s)
        cols = orientation_at(epoch, t, eop)
        table = {
            "tt0_days": list(tt0_days(epoch)),
            "t_first": float(t[0]),
            "step": NODE_STEP_S,
            **{k: [float(v) for v in cols[k]] for k in ("x", "y", "s", "ut1_minus_tt", "xp", "yp")},
        }
        if len(_TABLES) >= _MAX_TABLES:
            _TABLES.clear()
        _TABLES[key] = table
    # A copy: the caller owns its problem.
    return {k: list(v) if isinstance(v, list) else v for k, v in table.items()}


def erfa_dcm_itrf_from_gcrf(epoch: datetime, t: float, eop: Eop | None) -> np.ndarray:
    """ERFA's own GCRF → ITRF (`c2t06a`, the full series, no table) at run time `t`: the
    reference the core is checked against, and what the TLE conversion uses."""
    import erfa

    tt1, tt2, ut11, ut12, xp, yp = erfa_instant(epoch, t, eop)
    return erfa.c2t06a(tt1, tt2, ut11, ut12, xp, yp)


def erfa_instant(
    epoch: datetime, t: float, eop: Eop | None
) -> tuple[float, float, float, float, float, float]:
    """ERFA's arguments at run time `t`: TT and UT1 as two-part Julian dates, xp and yp (rad)."""
    c = orientation_at(epoch, np.array([float(t)]), eop)
    whole, frac = tt0_days(epoch)
    tt1, tt2 = J2000_JD + whole, frac + t / DAY_S
    return (
        tt1,
        tt2,
        tt1,
        tt2 + float(c["ut1_minus_tt"][0]) / DAY_S,
        float(c["xp"][0]),
        float(c["yp"][0]),
    )

"""UTC epochs of a run's times, right across leap seconds, and back (CCSDS ASCII time code A).

The run's clock `t_s` counts SI seconds from `orbit.epoch` (UTC): TAI runs with it, UTC does not
(docs/models.md, "Time and Earth orientation"). So an epoch is found in TAI, TAI(epoch) + t, and
only then turned into UTC by ERFA's leap-second table (`taiutc`, `d2dtf`), which writes the
inserted second as 23:59:60 as UTC itself does. Adding t to the UTC epoch as a calendar would put
every sample after a leap second one second late.

Format: the ASCII time code A of CCSDS 301.0-B-4 (Time Code Formats), `YYYY-MM-DDThh:mm:ss.dddddd`,
which OEM and AEM use: microseconds, 7.5 mm along a LEO track.
"""

from __future__ import annotations

import re
from datetime import datetime, timedelta

import numpy as np

from impulso.environment.time_scales import DAY_S, quiet, utc_jd

DIGITS = 6  # decimals of the second


def _erfa():
    import erfa

    return erfa


def tai_jd(epoch: datetime) -> tuple[float, float]:
    """TAI at a UTC epoch, ERFA's two-part Julian date."""
    t1, t2 = quiet(_erfa().utctai, *utc_jd(epoch))
    return float(t1), float(t2)


def utc_strings(epoch: datetime, t_s, digits: int = DIGITS) -> list[str]:
    """The UTC calendar epochs (time code A) of run times `t_s` (s after the UTC `epoch`)."""
    erfa = _erfa()
    t = np.atleast_1d(np.asarray(t_s, dtype=float))
    tai1, tai2 = tai_jd(epoch)
    days = np.floor(
        t / DAY_S
    )  # whole days into the first part, exactly: the fraction keeps its digits
    u1, u2 = quiet(erfa.taiutc, tai1 + days, tai2 + (t - days * DAY_S) / DAY_S)
    y, mo, d, hmsf = quiet(erfa.d2dtf, "UTC", digits, u1, u2)
    return [
        f"{y[k]:04d}-{mo[k]:02d}-{d[k]:02d}T{hmsf['h'][k]:02d}:{hmsf['m'][k]:02d}:{hmsf['s'][k]:02d}"
        + (f".{hmsf['f'][k]:0{digits}d}" if digits > 0 else "")
        for k in range(len(t))
    ]


_CALENDAR = re.compile(r"^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2}(?:\.\d*)?)Z?$")
_ORDINAL = re.compile(r"^(\d{4})-(\d{3})T(\d{2}):(\d{2}):(\d{2}(?:\.\d*)?)Z?$")


def parse(text: str) -> tuple[int, int, int, int, int, float]:
    """(year, month, day, hour, minute, second) of a CCSDS time code A or B (day of year);
    ValueError if it is neither. A second of 60 is kept: it is a leap second in UTC."""
    m = _CALENDAR.match(text)
    if m:
        y, mo, d, h, mi = (int(g) for g in m.groups()[:5])
        s = float(m.group(6))
    else:
        m = _ORDINAL.match(text)
        if not m:
            raise ValueError(
                f"{text!r} is not a CCSDS epoch (YYYY-MM-DDThh:mm:ss[.d…] or YYYY-DDDThh:mm:ss[.d…])"
            )
        y, doy, h, mi = (int(g) for g in m.groups()[:4])
        s = float(m.group(5))
        last = 366 if (y % 4 == 0 and (y % 100 != 0 or y % 400 == 0)) else 365
        if not 1 <= doy <= last:
            raise ValueError(f"{text!r}: day of year {doy} is not in 1..{last}")
        date = datetime(y, 1, 1) + timedelta(days=doy - 1)
        mo, d = date.month, date.day
    if not (1 <= mo <= 12 and 1 <= d <= 31 and h <= 23 and mi <= 59 and s < 61):
        raise ValueError(f"{text!r}: a field is out of range")
    return y, mo, d, h, mi, s


# TAI minus each scale, s (for the scales counted in SI seconds without leap seconds).
_TAI_MINUS = {"TAI": 0.0, "TT": -32.184, "GPS": 19.0}
SCALES = ("UTC", *_TAI_MINUS)


def _leap_day(y: int, mo: int, d: int) -> bool:
    """Whether UTC day y-mo-d ends with an inserted second (ERFA's TAI − UTC steps up after it)."""
    erfa = _erfa()
    nxt = datetime(y, mo, d) + timedelta(days=1)
    return float(quiet(erfa.dat, nxt.year, nxt.month, nxt.day, 0.0)) > float(
        quiet(erfa.dat, y, mo, d, 0.0)
    )


def tai_jd_of(text: str, time_system: str) -> tuple[float, float]:
    """TAI two-part date of an epoch of `time_system` (UTC, TAI, TT or GPS); ValueError naming
    the epoch that is not a date (e.g. 23:59:60 where no leap second was)."""
    erfa = _erfa()
    scale = time_system.upper()
    if scale not in SCALES:
        raise ValueError(f"TIME_SYSTEM {time_system} is not one of {', '.join(SCALES)}")
    y, mo, d, h, mi, s = parse(text)
    if s >= 60.0 and not (scale == "UTC" and h == 23 and mi == 59 and _leap_day(y, mo, d)):
        raise ValueError(
            f"{text!r} is not a {scale} date: second 60 exists only in a UTC leap second"
        )
    try:
        # dtf2d checks a 60th second against the leap-second table (UTC only).
        d1, d2 = quiet(erfa.dtf2d, "UTC" if scale == "UTC" else "TAI", y, mo, d, h, mi, s)
    except erfa.ErfaError as exc:
        raise ValueError(f"{text!r} is not a {scale} date: {exc}") from None
    if scale == "UTC":
        d1, d2 = quiet(erfa.utctai, d1, d2)
        return float(d1), float(d2)
    return float(d1), float(d2) + _TAI_MINUS[scale] / DAY_S


def tai_seconds(
    texts: list[str], time_system: str, origin: tuple[float, float] | None = None
) -> np.ndarray:
    """SI seconds from the TAI two-part date `origin` (default: the first epoch's) to each epoch."""
    jds = [tai_jd_of(t, time_system) for t in texts]
    o1, o2 = origin if origin is not None else jds[0]
    return np.array([((d1 - o1) + (d2 - o2)) * DAY_S for d1, d2 in jds])

"""Space weather for NRLMSISE-00 from CelesTrak's CSSI file (`SpaceWeather-All-v1.2.txt`,
`SW-All.txt`; the format: https://celestrak.org/SpaceData/SpaceWx-format.php, Vallado & Kelso,
"Earth orientation parameter and space weather data for flight operations", AAS 13-518).

The file's OBSERVED and DAILY_PREDICTED sections hold one line a day, in the fixed columns of
`FORMAT(I4,I3,I3,I5,I3,8I3,I4,8I4,I4,F4.1,I2,I4,F6.1,I2,5F6.1)`: the date, the eight 3-hourly
Kp and ap, the daily Ap, ..., the F10.7 flux adjusted to 1 au and observed, each with its 81-day
centred and last-81-day averages. NRLMSISE-00 reads the observed flux (at the Earth's distance),
so we keep the observed daily F10.7, its centred 81-day average, the daily Ap and the eight
3-hourly ap: the arrays of the core's `space_weather.table` (crates/impulso-core/src/
environment/space_weather.rs). The monthly sections have no daily values and are not read.
"""

from __future__ import annotations

import math
import os
import stat
from dataclasses import dataclass
from datetime import date, timedelta
from functools import lru_cache
from pathlib import Path

import numpy as np

from impulso.environment.time_scales import mjd_utc
from impulso.errors import ImpulsoError

# SpaceWeather-All-v1.2.txt, 1957 to 2026 with a century of monthly predictions, is 3.5 MB.
MAX_BYTES = 16 * 1024 * 1024
MJD_OF_1858_11_17 = date(1858, 11, 17)
# The core's rule: a table reaches 3 days before the run (the previous day's flux, 57 h of Ap history).
DAYS_BEFORE = 3
MAX_AP = 400.0
MAX_F107 = 1000.0
# (name, first column, last column + 1) of the fields we read, 0-based, from the FORMAT line
_DATE = [("year", 0, 4), ("month", 4, 7), ("day", 7, 10)]
_AP = [(f"Ap{k + 1}", 46 + 4 * k, 50 + 4 * k) for k in range(8)]
_FIELDS = [*_DATE, *_AP, ("Avg Ap", 78, 82), ("F10.7 Obs", 112, 118), ("F10.7 Obs Ctr81", 118, 124)]
_DAILY_SECTIONS = ("OBSERVED", "DAILY_PREDICTED")


class SpaceWeatherError(ImpulsoError, ValueError):
    """What is wrong with a space-weather file, in words: the file, the line and the rule."""


@dataclass(frozen=True, eq=False)
class SpaceWeather:
    """Daily values from `first_mjd` (consecutive days, 0 h UTC): observed F10.7 and its centred
    81-day average (sfu), daily Ap and the eight 3-hourly ap."""

    source: str
    first_mjd: int
    f107: np.ndarray
    f107a: np.ndarray
    ap: np.ndarray
    ap_3h: np.ndarray  # (days, 8)
    # The first day of the DAILY_PREDICTED section, if the file has one.
    first_predicted_mjd: int | None = None

    @property
    def last_mjd(self) -> int:
        return self.first_mjd + len(self.ap) - 1

    def covers(self, mjd_from: float, mjd_to: float) -> bool:
        return (
            self.first_mjd <= math.floor(mjd_from) - DAYS_BEFORE
            and math.floor(mjd_to) <= self.last_mjd
        )

    def table_spec(self, mjd_from: float, mjd_to: float) -> dict:
        """The core's `space_weather` spec for a run from `mjd_from` to `mjd_to` (UTC MJD): the
        days it reads, from 3 days before its start."""
        if not (math.isfinite(mjd_from) and math.isfinite(mjd_to) and mjd_from <= mjd_to):
            raise SpaceWeatherError(
                f"{self.source}: the run's span MJD {mjd_from} to {mjd_to} is not an interval"
            )
        if not self.covers(mjd_from, mjd_to):
            first, last = math.floor(mjd_from) - DAYS_BEFORE, math.floor(mjd_to)
            raise SpaceWeatherError(
                f"{self.source}: covers {_iso(self.first_mjd)} to {_iso(self.last_mjd)} (MJD {self.first_mjd} to {self.last_mjd}); "
                f"the run needs {_iso(first)} to {_iso(last)} (from {DAYS_BEFORE} days before its start, for the previous "
                "day's F10.7 and the 57 hours of Ap history)"
            )
        a = math.floor(mjd_from) - DAYS_BEFORE - self.first_mjd
        b = math.floor(mjd_to) - self.first_mjd + 1
        return {
            "table": {
                "first_mjd": float(self.first_mjd + a),
                "f107": self.f107[a:b].tolist(),
                "f107a": self.f107a[a:b].tolist(),
                "ap": self.ap[a:b].tolist(),
                "ap_3h": self.ap_3h[a:b].tolist(),
            }
        }


def _iso(mjd: int) -> str:
    return (MJD_OF_1858_11_17 + timedelta(days=int(mjd))).isoformat()


def _mjd(year: int, month: int, day: int) -> int:
    return (date(year, month, day) - MJD_OF_1858_11_17).days


def parse_space_weather(text: str, source: str = "<text>") -> SpaceWeather:
    """The daily values of a CSSI space-weather file's text; `source` names it in the errors."""

    def fail(n: int | None, rule: str) -> SpaceWeatherError:
        return SpaceWeatherError(f"{source}: line {n}: {rule}" if n else f"{source}: {rule}")

    lines = text.splitlines()
    if not lines or lines[0].split()[:2] != ["DATATYPE", "CssiSpaceWeather"]:
        raise fail(
            1,
            "is not a CSSI space-weather file (its first line must be 'DATATYPE CssiSpaceWeather'; "
            "CelesTrak's SpaceWeather-All-v1.2.txt or SW-All.txt)",
        )
    rows: list[list[float]] = []
    section: str | None = None
    declared: dict[str, int] = {}
    counted: dict[str, int] = {}
    first_predicted: int | None = None
    last_mjd: int | None = None
    for n, line in enumerate(lines, start=1):
        words = line.split()
        if not words or line.startswith("#"):
            continue
        if words[0].startswith("NUM_") and words[0].endswith("_POINTS") and len(words) == 2:
            try:
                declared[words[0][4:-7]] = int(words[1])
            except ValueError:
                raise fail(
                    n, f"{words[0]} must be followed by a whole number (got {words[1]!r})"
                ) from None
            continue
        if words[0] == "BEGIN" and len(words) == 2:
            if section is not None:
                raise fail(
                    n, f"BEGIN {words[1]} inside the section {section} (no END {section} before it)"
                )
            section, counted[words[1]] = words[1], 0
            continue
        if words[0] == "END" and len(words) == 2:
            if words[1] != section:
                raise fail(n, f"END {words[1]} without BEGIN {words[1]}")
            section = None
            continue
        if section is None:
            continue  # the header's keywords (VERSION, UPDATED, ...)
        counted[section] += 1
        if section not in _DAILY_SECTIONS:
            continue
        if len(line.rstrip()) < 124:
            raise fail(
                n,
                f"is {len(line.rstrip())} characters long; a daily line of the CSSI format has 130 "
                "(FORMAT(I4,I3,I3,I5,I3,8I3,I4,8I4,I4,F4.1,I2,I4,F6.1,I2,5F6.1)), observed F10.7 in columns 113-124",
            )
        values = []
        for name, a, b in _FIELDS:
            field = line[a:b].strip()
            try:
                values.append(float(field))
            except ValueError:
                raise fail(
                    n, f"{name} (columns {a + 1}-{b}) must be a number (got {field!r})"
                ) from None
        year, month, day = (int(v) for v in values[:3])
        try:
            mjd = _mjd(year, month, day)
        except ValueError:
            raise fail(n, f"{year:04d}-{month:02d}-{day:02d} is not a date") from None
        if last_mjd is not None and mjd != last_mjd + 1:
            raise fail(
                n, f"the days must follow one another: {_iso(last_mjd)} is followed by {_iso(mjd)}"
            )
        last_mjd = mjd
        if section == "DAILY_PREDICTED" and first_predicted is None:
            first_predicted = mjd
        ap3, ap_daily, f107, f107a = values[3:11], values[11], values[12], values[13]
        for name, v in zip([name for name, _, _ in _AP], ap3, strict=True):
            if not 0.0 <= v <= MAX_AP:
                raise fail(n, f"{name} is {v:g}; ap is between 0 and {MAX_AP:g}")
        if not 0.0 <= ap_daily <= MAX_AP:
            raise fail(n, f"the daily Ap is {ap_daily:g}; it is between 0 and {MAX_AP:g}")
        for name, v in (
            ("the observed F10.7", f107),
            ("the observed F10.7's centred 81-day average", f107a),
        ):
            if not 0.0 < v <= MAX_F107:
                raise fail(
                    n, f"{name} is {v:g} sfu; it must be greater than 0 and at most {MAX_F107:g}"
                )
        rows.append([mjd, f107, f107a, ap_daily, *ap3])
    if section is not None:
        raise fail(None, f"ends inside the section {section} (no END {section})")
    for name, count in counted.items():
        if name in declared and declared[name] != count:
            raise fail(
                None,
                f"NUM_{name}_POINTS says {declared[name]} lines; the section {name} has {count}",
            )
    if not rows:
        raise fail(None, "has no OBSERVED or DAILY_PREDICTED lines")
    arr = np.array(rows, dtype=float)
    return SpaceWeather(
        source=source,
        first_mjd=int(arr[0, 0]),
        f107=arr[:, 1].copy(),
        f107a=arr[:, 2].copy(),
        ap=arr[:, 3].copy(),
        ap_3h=arr[:, 4:12].copy(),
        first_predicted_mjd=first_predicted,
    )


@lru_cache(maxsize=4)
def _read_cached(path: str, mtime_ns: int, size: int) -> SpaceWeather:
    text = Path(path).read_bytes()[:MAX_BYTES].decode("utf-8-sig", errors="strict")
    return parse_space_weather(text, path)


def read_space_weather(path: str | os.PathLike) -> SpaceWeather:
    """The space weather of a CSSI file, parsed once per version of the file (its time and size)."""
    p = Path(path)
    try:
        st = p.stat()
        if not stat.S_ISREG(st.st_mode):
            raise SpaceWeatherError(f"{p}: is not a file")
        if st.st_size > MAX_BYTES:
            raise SpaceWeatherError(
                f"{p}: is {st.st_size:,} bytes; a space-weather file is at most {MAX_BYTES:,} (SpaceWeather-All-v1.2.txt is 3.5 MB)"
            )
        return _read_cached(str(p.resolve()), st.st_mtime_ns, st.st_size)
    except FileNotFoundError:
        raise SpaceWeatherError(f"{p}: no such file") from None
    except UnicodeDecodeError:
        raise SpaceWeatherError(
            f"{p}: is not a text file (a CSSI space-weather file is plain ASCII)"
        ) from None
    except OSError as e:
        raise SpaceWeatherError(f"{p}: cannot be read ({e.strerror})") from None


def run_span_mjd(epoch, duration_s: float) -> tuple[float, float]:
    """The UTC MJD span of a run (leap seconds within it move the end by at most a few seconds)."""
    start = mjd_utc(epoch)
    return start, start + duration_s / 86400.0


def compile_space_weather(weather, epoch, duration_s: float) -> dict:
    """The core's `space_weather` for a scenario's constants or file over the run."""
    if hasattr(weather, "file"):
        lo, hi = run_span_mjd(epoch, duration_s)
        return weather.table().table_spec(lo, hi)
    return {"constant": {"f107": weather.f107, "f107a": weather.f107a, "ap": weather.ap}}

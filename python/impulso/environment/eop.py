"""IERS Earth orientation parameters: UT1 − UTC and polar motion from a file the scenario names
(`environment.eop`; docs/scenario.md, "Earth orientation").

Three layouts, told apart by their first line: the IERS Rapid Service's fixed-width `finals2000A`
(`finals2000A.all`, `.data`, `.daily`; the Bulletin A columns, predictions included), the IERS
`EOP 20 C04` series (`eopc04.1962-now`, whitespace-separated, `#` comments), and the IERS data
centre's semicolon-separated CSV of either (`finals.all.csv`, `eopc04_...csv`: a header line
`MJD;Year;Month;Day;Type;x_pole;...;UT1-UTC;...`, the columns found by their names). Daily values at 0 h UTC, interpolated as
the IERS does, by 4-point Lagrange polynomials; UT1 − UTC is interpolated as UT1 − TAI, which has
no step at a leap second.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from impulso.environment.time_scales import quiet

# A finals2000A.all from 1973 to a year ahead is 3.8 MB and the C04 series from 1962 5.2 MB.
MAX_EOP_BYTES = 16 * 1024 * 1024
ARCSEC = math.pi / (180.0 * 3600.0)
# |UT1 − UTC| is kept below 0.9 s by the leap seconds; polar motion stays within 1″.
MAX_UT1_MINUS_UTC_S = 1.0
MAX_POLE_ARCSEC = 2.0
# Days of data either side of an instant that the 4-point interpolation reads.
BEFORE_DAYS, AFTER_DAYS = 1, 2


class EopError(ValueError):
    """What is wrong with an EOP file, in words (the scenario names the field)."""


@dataclass(frozen=True, eq=False)
class Eop:
    """Daily values at 0 h UTC: `mjd` (consecutive days), UT1 − UTC (s), xp and yp (arcsec)."""

    source: str
    mjd: np.ndarray
    ut1_minus_utc_s: np.ndarray
    xp_arcsec: np.ndarray
    yp_arcsec: np.ndarray
    # The first day whose UT1 − UTC is a prediction (finals2000A's flag P), if any.
    first_predicted_mjd: float | None = None

    @cached_property
    def digest(self) -> str:
        """A fingerprint of the values (two tables with the same digest give the same orientation)."""
        import hashlib

        h = hashlib.sha256()
        for col in (self.mjd, self.ut1_minus_utc_s, self.xp_arcsec, self.yp_arcsec):
            h.update(np.ascontiguousarray(col, dtype=float).tobytes())
        return h.hexdigest()

    @cached_property
    def ut1_minus_tai_s(self) -> np.ndarray:
        """UT1 − TAI at the days, s: UT1 − UTC less the leap seconds of each day."""
        return self.ut1_minus_utc_s - _tai_minus_utc(self.mjd)

    def first_last(self) -> tuple[float, float]:
        return float(self.mjd[0]), float(self.mjd[-1])

    def covers(self, mjd_from: float, mjd_to: float) -> bool:
        return (
            self.mjd[0] <= math.floor(mjd_from) - BEFORE_DAYS
            and math.floor(mjd_to) + AFTER_DAYS <= self.mjd[-1]
        )

    def at(self, mjd_utc: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(UT1 − TAI in s, xp in rad, yp in rad) at UTC MJDs inside the table (`covers`)."""
        x = np.asarray(mjd_utc, dtype=float)
        k = np.floor(x - self.mjd[0]).astype(int) - BEFORE_DAYS  # first node of each stencil
        u = x - self.mjd[k]
        out = []
        for col in (self.ut1_minus_tai_s, self.xp_arcsec * ARCSEC, self.yp_arcsec * ARCSEC):
            total = np.zeros_like(x)
            for a in range(4):
                w = np.ones_like(x)
                for b in range(4):
                    if a != b:
                        w *= (u - b) / (a - b)
                total += w * col[k + a]
            out.append(total)
        return out[0], out[1], out[2]


def _tai_minus_utc(mjd: np.ndarray) -> np.ndarray:
    import erfa

    y, m, d, _ = erfa.jd2cal(2400000.5, np.asarray(mjd, dtype=float))
    return quiet(erfa.dat, y, m, d, np.zeros_like(mjd, dtype=float))


def _field(line: str, start: int, end: int) -> float | None:
    """Columns start..end (1-based, inclusive) as a float; None when blank."""
    text = line[start - 1 : end].strip()
    return float(text) if text else None


def _parse_finals(lines: list[str]) -> tuple[list, list, list, list, float | None]:
    mjd, dut1, xp, yp = [], [], [], []
    predicted = None
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            day = _field(line, 8, 15)
            x, y, u = _field(line, 19, 27), _field(line, 38, 46), _field(line, 59, 68)
        except ValueError:
            raise EopError(
                f"line {n} is not in the finals2000A format (columns 8-15 MJD, 19-27 and 38-46 "
                "polar motion, 59-68 UT1-UTC)"
            ) from None
        if day is None:
            raise EopError(f"line {n} has no MJD in columns 8-15 (finals2000A format)")
        if x is None or y is None or u is None:
            break  # the days beyond the predictions: the values end here
        if predicted is None and line[57:58] == "P":
            predicted = day
        _append((mjd, dut1, xp, yp), (day, u, x, y))
    return mjd, dut1, xp, yp, predicted


def _append(columns: tuple[list, ...], values: tuple[float, ...]) -> None:
    for column, value in zip(columns, values):
        column.append(value)


def _parse_c04(lines: list[str]) -> tuple[list, list, list, list, None]:
    mjd, dut1, xp, yp = [], [], [], []
    for n, line in enumerate(lines, 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        parts = line.split()
        try:
            if len(parts) < 8:
                raise ValueError
            day, x, y, u = float(parts[4]), float(parts[5]), float(parts[6]), float(parts[7])
        except ValueError:
            raise EopError(
                f"line {n} is not in the EOP 20 C04 format (year, month, day, hour, MJD, x, y, "
                "UT1-UTC, ... separated by spaces)"
            ) from None
        _append((mjd, dut1, xp, yp), (day, u, x, y))
    return mjd, dut1, xp, yp, None  # a C04 series holds no predictions


CSV_COLUMNS = ("MJD", "x_pole", "y_pole", "UT1-UTC")


def _parse_csv(lines: list[str]) -> tuple[list, list, list, list, float | None]:
    header = lines[0].lstrip("\ufeff").strip().split(";")
    missing = [c for c in CSV_COLUMNS if c not in header]
    if missing:
        raise EopError(
            f"its CSV header has no {', '.join(missing)} column (the IERS layout: MJD;Year;...;x_pole;...)"
        )
    k_mjd, k_x, k_y, k_u = (header.index(c) for c in CSV_COLUMNS)
    k_type = k_u - 1 if header[k_u - 1] == "Type" else None  # final or prediction, for UT1
    mjd, dut1, xp, yp = [], [], [], []
    predicted = None
    for n, line in enumerate(lines[1:], 2):
        if not line.strip():
            continue
        f = line.strip().split(";")
        if len(f) <= max(k_mjd, k_x, k_y, k_u) or "" in (f[k_x], f[k_y], f[k_u]):
            break  # the dated rows beyond the predictions carry no values
        try:
            day, x, y, u = float(f[k_mjd]), float(f[k_x]), float(f[k_y]), float(f[k_u])
        except ValueError:
            raise EopError(f"line {n}: MJD, x_pole, y_pole and UT1-UTC must be numbers") from None
        if predicted is None and k_type is not None and f[k_type] == "prediction":
            predicted = day
        _append((mjd, dut1, xp, yp), (day, u, x, y))
    return mjd, dut1, xp, yp, predicted


def parse_eop(text: str, source: str = "EOP file") -> Eop:
    lines = text.splitlines()
    first = next((ln for ln in lines if ln.strip() and not ln.lstrip().startswith("#")), None)
    if first is None:
        raise EopError("has no data lines")
    # A CSV starts with its header; a C04 line with a four-digit year; a finals2000A line with a
    # two-digit one, then month and day in fixed columns.
    if first.lstrip("\ufeff").startswith("MJD;"):
        parse = _parse_csv
        lines = lines[lines.index(first) :]
    else:
        c04 = first.split()[0].isdigit() and len(first.split()[0]) == 4
        parse = _parse_c04 if c04 else _parse_finals
    mjd, dut1, xp, yp, predicted = parse(lines)
    if len(mjd) < 4:
        raise EopError(f"has {len(mjd)} days of values; at least 4 are needed to interpolate")
    arr = [np.array(v, dtype=float) for v in (mjd, dut1, xp, yp)]
    steps = np.diff(arr[0])
    bad = np.flatnonzero(steps != 1.0)
    if bad.size:
        k = int(bad[0])
        raise EopError(
            f"the days must follow one another: MJD {arr[0][k]:.2f} is followed by {arr[0][k + 1]:.2f}"
        )
    if not np.all(np.isfinite(np.concatenate(arr))):
        raise EopError("has a value that is not a finite number")
    worst = int(np.argmax(np.abs(arr[1])))
    if abs(arr[1][worst]) > MAX_UT1_MINUS_UTC_S:
        raise EopError(
            f"UT1-UTC is {arr[1][worst]:g} s at MJD {arr[0][worst]:.2f}; the leap seconds keep it "
            f"within ±0.9 s: check the file"
        )
    for name, col in (("x", arr[2]), ("y", arr[3])):
        worst = int(np.argmax(np.abs(col)))
        if abs(col[worst]) > MAX_POLE_ARCSEC:
            raise EopError(
                f"polar motion {name} is {col[worst]:g}″ at MJD {arr[0][worst]:.2f}; it stays within "
                f"±{MAX_POLE_ARCSEC:g}″: check the file (arcseconds expected)"
            )
    return Eop(source, *arr, first_predicted_mjd=predicted)


@lru_cache(maxsize=8)
def _read_cached(path: str, mtime_ns: int, size: int) -> Eop:
    text = Path(path).read_bytes()[:MAX_EOP_BYTES].decode("utf-8-sig", errors="strict")
    return parse_eop(text, path)


def read_eop(path: str | os.PathLike) -> Eop:
    """The EOP of a file, parsed once per version of the file (its time and size)."""
    p = Path(path)
    try:
        st = p.stat()
    except FileNotFoundError:
        raise EopError("no such file") from None
    except OSError as e:
        raise EopError(f"cannot be read ({e.strerror})") from None
    if not p.is_file():
        raise EopError("is not a file")
    if st.st_size > MAX_EOP_BYTES:
        raise EopError(
            f"is {st.st_size:,} bytes; an EOP file is at most {MAX_EOP_BYTES:,} (finals2000A.all is 3.8 MB)"
        )
    try:
        return _read_cached(str(p.resolve()), st.st_mtime_ns, st.st_size)
    except UnicodeDecodeError:
        raise EopError("is not a text file (an IERS EOP file is plain ASCII)") from None
    except OSError as e:
        raise EopError(f"cannot be read ({e.strerror})") from None

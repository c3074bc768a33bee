"""Two-line element sets (docs/scenario.md, "Initial orbit from a TLE"): checked line by line
with the rule each breaks named, then propagated by SGP4 (the `sgp4` package, WGS72 constants as
the element sets are fitted with) to the scenario's epoch. The TEME state this gives is turned
into GCRF when the scenario is compiled (`impulso.environment.teme`).
"""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

from impulso.constants import R_EARTH
from impulso.scenario.issues import Rule

LINE_LENGTH = 69
# SGP4's error codes (Vallado et al. 2006, sgp4unit): what each means for the user.
SGP4_ERRORS = {
    1: "its mean eccentricity left 0 <= e < 1 at the epoch",
    2: "its mean motion went negative at the epoch",
    3: "its perturbed eccentricity left 0 <= e <= 1 at the epoch",
    4: "its semi-latus rectum went negative at the epoch",
    5: "its perigee is below the Earth's surface at the epoch",
    6: "the satellite has decayed by the epoch",
}


def checksum(line: str) -> int:
    """The TLE checksum: the digits' sum, each minus sign counting 1, modulo 10."""
    return sum(int(c) if c.isdigit() else (1 if c == "-" else 0) for c in line[:68]) % 10


def check_lines(lines: list[str]) -> tuple[str, str]:
    """The two lines, trailing spaces removed, or a Rule naming the line and the column."""
    if len(lines) != 2:
        raise Rule(f"must be the two lines of a TLE (got {len(lines)})", code="tle_lines")
    out = []
    for k, (raw, number) in enumerate(zip(lines, "12")):
        line = raw.rstrip()
        if len(line) != LINE_LENGTH:
            raise Rule(
                f"must be {LINE_LENGTH} characters long (got {len(line)})",
                k,
                code="tle_length",
                params={"length": LINE_LENGTH},
            )
        if line[0] != number or line[1] != " ":
            raise Rule(
                f"must start with the line number {number} and a space",
                k,
                code="tle_line_number",
                params={"number": number},
            )
        if not line[68].isdigit():
            raise Rule("must end with its checksum digit (column 69)", k, code="tle_checksum")
        if int(line[68]) != checksum(line):
            raise Rule(
                f"checksum is {line[68]} but the line's digits give {checksum(line)}: a corrupted line",
                k,
                code="tle_checksum",
            )
        out.append(line)
    if out[0][2:7] != out[1][2:7]:
        raise Rule(
            f"the two lines are of different satellites ({out[0][2:7].strip()} and {out[1][2:7].strip()})",
            1,
            code="tle_satellites",
        )
    _number(out[1], 9, 16, "inclination", 1, lo=0.0, hi=180.0)
    _number(
        "0." + out[1][26:33].replace(" ", "0"),
        1,
        9,
        "eccentricity (columns 27-33)",
        1,
        lo=0.0,
        hi=0.9999999,
    )
    _number(out[1], 53, 63, "mean motion (revolutions per day)", 1, lo=0.0, hi=20.0, strict_lo=True)
    _number(out[0], 19, 32, "epoch (columns 19-32)", 0, lo=0.0, hi=99367.0)
    return out[0], out[1]


def _number(
    line: str,
    start: int,
    end: int,
    what: str,
    k: int,
    lo: float,
    hi: float,
    strict_lo: bool = False,
) -> float:
    try:
        x = float(line[start - 1 : end])
    except ValueError:
        raise Rule(f"{what} is not a number", k, code="not_a_number") from None
    if not (lo < x if strict_lo else lo <= x) or x > hi:
        raise Rule(f"{what} {x:g} is outside {lo:g}..{hi:g}", k, code="tle_range")
    return x


def satrec(line1: str, line2: str):
    from sgp4.api import WGS72, Satrec

    return Satrec.twoline2rv(line1, line2, WGS72)


def epoch_of(line1: str, line2: str) -> datetime:
    """The element set's epoch (UTC), to the microsecond."""
    sat = satrec(line1, line2)
    days = (sat.jdsatepoch - 2440587.5) + sat.jdsatepochF  # since 1970-01-01
    return datetime(1970, 1, 1, tzinfo=timezone.utc) + timedelta(microseconds=round(days * 86400e6))


def teme_at(line1: str, line2: str, epoch: datetime) -> tuple[list[float], list[float]]:
    """SGP4's TEME position and velocity (m, m/s) at `epoch`, or a Rule saying why there is none."""
    from sgp4.api import jday

    e = epoch.astimezone(timezone.utc)
    jd, fr = jday(e.year, e.month, e.day, e.hour, e.minute, e.second + e.microsecond * 1e-6)
    code, r_km, v_km_s = satrec(line1, line2).sgp4(jd, fr)
    if code != 0:
        raise Rule(
            f"SGP4 cannot propagate it to orbit.epoch {e.isoformat()}: {SGP4_ERRORS.get(code, f'error {code}')}",
            code="sgp4_failed",
        )
    r = [x * 1e3 for x in r_km]
    if sum(x * x for x in r) ** 0.5 <= R_EARTH:
        raise Rule(
            f"SGP4 puts it inside the Earth at orbit.epoch {e.isoformat()} (|r| below {R_EARTH:.0f} m)",
            code="below_surface",
        )
    return r, [x * 1e3 for x in v_km_s]

"""CCSDS Orbit Ephemeris Message, KVN (CCSDS 502.0-B-3, "Orbit Data Messages", 2023, chapter 5).

What we write: one segment, CENTER_NAME = EARTH, REF_FRAME = GCRF (the run's inertial frame:
docs/conventions.md, "Frames"; the GCRF is the geocentric ICRF, 23 mas of frame bias from
EME2000), TIME_SYSTEM = UTC with epochs right across leap seconds (exports.utc), and per row
`epoch x y z x_dot y_dot z_dot` in km and km/s: mm and µm/s printed.

`read_oem` reads ours and the standard's own examples (annex G): header, one or more metadata and
data blocks, optional accelerations and covariance blocks; strictly, a malformed line raises
kvn.MessageError naming it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import TextIO

import numpy as np

from impulso.results.exports import kvn, utc
from impulso.results.exports.kvn import MessageError

VERSION = "3.0"
POSITION_DECIMALS = 6  # km: 1 mm
VELOCITY_DECIMALS = 9  # km/s: 1 µm/s
# Hermite interpolation uses the velocities we give; degree 5 (three samples) is what the
# smooth stretches between firings support at the output steps runs use.
INTERPOLATION = ("HERMITE", 5)

META_KEYS = (
    "OBJECT_NAME",
    "OBJECT_ID",
    "CENTER_NAME",
    "REF_FRAME",
    "REF_FRAME_EPOCH",
    "TIME_SYSTEM",
    "START_TIME",
    "USEABLE_START_TIME",
    "USEABLE_STOP_TIME",
    "STOP_TIME",
    "INTERPOLATION",
    "INTERPOLATION_DEGREE",
)
META_REQUIRED = (
    "OBJECT_NAME",
    "OBJECT_ID",
    "CENTER_NAME",
    "REF_FRAME",
    "TIME_SYSTEM",
    "START_TIME",
    "STOP_TIME",
)


def object_id(scenario) -> str:
    """The international designator (COSPAR, YYYY-NNNP) from a TLE's line 1, else UNKNOWN."""
    tle = getattr(scenario.orbit, "tle", None)
    if tle:
        d = tle[0][9:17].strip()
        if len(d) >= 5 and d[:5].isdigit():
            yy = int(d[:2])
            return f"{1900 + yy if yy >= 57 else 2000 + yy}-{d[2:5]}{d[5:]}"
    return "UNKNOWN"


def write_oem(result, stream: TextIO, *, created: datetime | None = None) -> None:
    """The run's GCRF trajectory as an OEM (KVN) on `stream`."""
    c = result.columns
    s = result.scenario
    epochs = utc.utc_strings(s.orbit.epoch, c["t_s"])
    r_km = np.column_stack([c["x_m"], c["y_m"], c["z_m"]]) / 1000.0
    v_km_s = np.column_stack([c["vx_m_s"], c["vy_m_s"], c["vz_m_s"]]) / 1000.0
    head = kvn.header_lines("CCSDS_OEM_VERS", VERSION, created)
    meta = kvn.keyword_lines(
        [
            ("OBJECT_NAME", kvn.value_text(s.name)),
            ("OBJECT_ID", object_id(s)),
            ("CENTER_NAME", "EARTH"),
            ("REF_FRAME", "GCRF"),
            ("TIME_SYSTEM", "UTC"),
            ("START_TIME", epochs[0]),
            ("STOP_TIME", epochs[-1]),
            ("INTERPOLATION", INTERPOLATION[0]),
            ("INTERPOLATION_DEGREE", str(INTERPOLATION[1])),
        ]
    )
    stream.write("\n".join(head + ["META_START", *meta, "META_STOP", ""]) + "\n")
    stream.write(
        "\n".join(
            kvn.comment_lines(
                "impulso run: position (km) and velocity (km/s) in the GCRF; epochs UTC, SI seconds of the run added in TAI."
            )
        )
        + "\n"
    )
    p, q = POSITION_DECIMALS, VELOCITY_DECIMALS
    for k, e in enumerate(epochs):
        x, y, z = r_km[k]
        vx, vy, vz = v_km_s[k]
        stream.write(f"{e} {x:.{p}f} {y:.{p}f} {z:.{p}f} {vx:.{q}f} {vy:.{q}f} {vz:.{q}f}\n")


# ---------------------------------------------------------------------------------- reading


@dataclass
class OemSegment:
    metadata: dict[str, str]
    epochs: list[str]
    states: np.ndarray  # (n, 6) km, km/s, or (n, 9) with accelerations, km/s²
    comments: list[str] = field(default_factory=list)
    covariances: list[dict] = field(default_factory=list)  # {"epoch", "ref_frame", "matrix" (6x6)}

    def elapsed_s(self, since: datetime | None = None) -> np.ndarray:
        """SI seconds of each epoch after `since` (a UTC datetime; default: the first epoch)."""
        return utc.tai_seconds(
            self.epochs, self.metadata["TIME_SYSTEM"], utc.tai_jd(since) if since else None
        )


Oem = kvn.Message  # version, header, comments, segments (OemSegment)


def read_oem(source: str | Path) -> Oem:
    """An OEM in KVN from a path or its text; MessageError (a ValueError) naming the line if it is malformed."""
    name, it, message, line = kvn.open_message(source, "CCSDS_OEM_VERS", ("1.0", "2.0", "3.0"))
    while line is not None:
        if line.text != "META_START":
            raise MessageError(name, line.number, f"META_START expected, found {line.text[:40]!r}")
        segment, line = _segment(name, it, line)
        message.segments.append(segment)
    return message


def _segment(name: str, it, start: kvn.Line) -> tuple[OemSegment, kvn.Line | None]:
    meta, comments, line = kvn.read_metadata(name, it, start, META_KEYS, "OEM")
    kvn.require(name, meta, META_REQUIRED, line.number, "the metadata")
    if "INTERPOLATION_DEGREE" in meta and not meta["INTERPOLATION_DEGREE"].isdigit():
        raise MessageError(
            name,
            line.number,
            f"INTERPOLATION_DEGREE {meta['INTERPOLATION_DEGREE']!r} is not a whole number",
        )
    epochs: list[str] = []
    numbers: list[int] = []
    rows: list[list[float]] = []
    covariances: list[dict] = []
    nxt = None
    for line in it:
        if line.text == "META_START":
            nxt = line
            break
        if line.key == "COMMENT":
            if rows:
                raise MessageError(
                    name, line.number, "a COMMENT may open the data, not stand between its lines"
                )
            comments.append(line.value)
            continue
        if line.text == "COVARIANCE_START":
            covariances, nxt = _covariances(name, it, line)
            break
        if line.key is not None:
            raise MessageError(name, line.number, f"{line.key} outside a metadata block")
        epoch, values = kvn.numbers(name, line, (6, 9), "an ephemeris line")
        kvn.check_epoch(name, line, epoch)
        if rows and len(values) != len(rows[0]):
            raise MessageError(
                name, line.number, "every line of a block has accelerations or none has"
            )
        epochs.append(epoch)
        numbers.append(line.number)
        rows.append(values)
    if not rows:
        raise MessageError(name, start.number, "a metadata block without ephemeris lines")
    segment = OemSegment(meta, epochs, np.array(rows), comments, covariances)
    kvn.check_order(name, numbers, meta["TIME_SYSTEM"], epochs)
    return segment, nxt


def _covariances(name: str, it, start: kvn.Line) -> tuple[list[dict], kvn.Line | None]:
    out: list[dict] = []
    current: dict | None = None
    for line in it:
        if line.text == "COVARIANCE_STOP":
            break
        if line.key == "COMMENT":
            continue
        if line.key == "EPOCH":
            kvn.check_epoch(name, line, line.value)
            current = {"epoch": line.value, "ref_frame": None, "rows": [], "line": line.number}
            out.append(current)
        elif line.key == "COV_REF_FRAME" and current is not None and not current["rows"]:
            current["ref_frame"] = line.value
        elif line.key is None and current is not None:
            k = len(current["rows"])
            fields = line.text.split()
            if k >= 6 or len(fields) != k + 1:
                raise MessageError(
                    name,
                    line.number,
                    f"covariance row {k + 1} must hold {k + 1} numbers (lower triangle)",
                )
            try:
                current["rows"].append([float(f) for f in fields])
            except ValueError:
                raise MessageError(
                    name, line.number, "a covariance value is not a number"
                ) from None
        else:
            raise MessageError(
                name, line.number, f"{line.text[:40]!r} does not belong in a covariance block"
            )
    else:
        raise MessageError(name, start.number, "COVARIANCE_START without COVARIANCE_STOP")
    for c in out:
        if len(c["rows"]) != 6:
            raise MessageError(name, c["line"], "a covariance matrix needs 6 rows")
        m = np.zeros((6, 6))
        for i, row in enumerate(c.pop("rows")):
            m[i, : i + 1] = row
        c["matrix"] = m + np.tril(m, -1).T
        c.pop("line")
    return out, next(it, None)

"""CCSDS Attitude Ephemeris Message, KVN (CCSDS 504.0-B-2, "Attitude Data Messages", 2023,
chapter 4).

The quaternion, exactly. impulso's `q = (qw, qx, qy, qz)` is scalar first, Hamilton, and turns
body vectors into the GCRF: `v_gcrf = q ⊗ v_b ⊗ q*`, i.e. its rotation matrix R(q) is
C_gcrf←b (docs/conventions.md, "Attitude"). The ADM's quaternion of a segment whose REF_FRAME_A
is the GCRF and REF_FRAME_B the body is the rotation from A to B: its matrix (504.0-B-2 annex,
the quaternion's direction cosine matrix) is
    M = [[q1²−q2²−q3²+qc², 2(q1q2+q3qc), 2(q1q3−q2qc)],
         [2(q1q2−q3qc), −q1²+q2²−q3²+qc², 2(q2q3+q1qc)],
         [2(q1q3+q2qc), 2(q2q3−q1qc), −q1²−q2²+q3²+qc²]]
and maps coordinates in A to coordinates in B: M = C_b←gcrf = R(q)ᵀ. That M is R(q)ᵀ for the
same four numbers, so the ADM's (Q1, Q2, Q3, QC) are our (qx, qy, qz, qw) unchanged, only
reordered: a body turned +90° about z has q = (cos 45°, 0, 0, sin 45°) here and
Q1 Q2 Q3 QC = 0 0 0.7071 0.7071 there (tests/unit/test_exports.py checks it against M).

Version 2.0 of the AEM fixes the scalar last in data lines (QUATERNION_TYPE is gone) and the
direction from REF_FRAME_A to REF_FRAME_B (ATTITUDE_DIR is gone): we write 2.0 and say it in a
COMMENT. `read_aem` also reads version 1.0, where QUATERNION_TYPE = FIRST|LAST and
ATTITUDE_DIR = A2B|B2A say the same things, and `AemSegment.quaternions_a_to_b()` undoes them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import TextIO

import numpy as np

from impulso.results.exports import kvn, utc
from impulso.results.exports.kvn import MessageError
from impulso.results.exports.oem import object_id

VERSION = "2.0"
DECIMALS = 10  # quaternion components: 1e-10 rad of attitude

META_KEYS = (
    "OBJECT_NAME",
    "OBJECT_ID",
    "CENTER_NAME",
    "REF_FRAME_A",
    "REF_FRAME_B",
    "ATTITUDE_DIR",
    "TIME_SYSTEM",
    "START_TIME",
    "USEABLE_START_TIME",
    "USEABLE_STOP_TIME",
    "STOP_TIME",
    "ATTITUDE_TYPE",
    "QUATERNION_TYPE",
    "EULER_ROT_SEQ",
    "RATE_FRAME",
    "ANGVEL_FRAME",
    "INTERPOLATION_METHOD",
    "INTERPOLATION_DEGREE",
)
META_REQUIRED = (
    "OBJECT_NAME",
    "OBJECT_ID",
    "REF_FRAME_A",
    "REF_FRAME_B",
    "TIME_SYSTEM",
    "START_TIME",
    "STOP_TIME",
    "ATTITUDE_TYPE",
)
# Values per data line by ATTITUDE_TYPE (504.0-B-2's AEM data types; version 1.0's RATE names too).
COLUMNS = {
    "QUATERNION": 4, "QUATERNION/DERIVATIVE": 8, "QUATERNION/ANGVEL": 7, "QUATERNION/RATE": 7,
    "EULER_ANGLE": 3, "EULER_ANGLE/DERIVATIVE": 6, "EULER_ANGLE/ANGVEL": 6, "EULER_ANGLE/RATE": 6,
    "SPIN": 4, "SPIN/NUTATION": 7, "SPIN/NUTATION_MOM": 7,
}  # fmt: skip

COMMENT = (
    "Quaternions Q1 Q2 Q3 QC (scalar last, AEM 2.0) rotate from REF_FRAME_A = GCRF to REF_FRAME_B = SC_BODY_1 "
    "(the body axes of docs/conventions.md); epochs UTC."
)


def write_aem(result, stream: TextIO, *, created: datetime | None = None) -> None:
    """The run's attitude as an AEM (KVN) on `stream`."""
    c = result.columns
    s = result.scenario
    epochs = utc.utc_strings(s.orbit.epoch, c["t_s"])
    # (Q1, Q2, Q3, QC) = (qx, qy, qz, qw): see the module's docstring.
    q = np.column_stack([c["qx"], c["qy"], c["qz"], c["qw"]])
    head = kvn.header_lines("CCSDS_AEM_VERS", VERSION, created)
    meta = kvn.keyword_lines(
        [
            ("OBJECT_NAME", kvn.value_text(s.name)),
            ("OBJECT_ID", object_id(s)),
            ("CENTER_NAME", "EARTH"),
            ("REF_FRAME_A", "GCRF"),
            ("REF_FRAME_B", "SC_BODY_1"),
            ("TIME_SYSTEM", "UTC"),
            ("START_TIME", epochs[0]),
            ("STOP_TIME", epochs[-1]),
            ("ATTITUDE_TYPE", "QUATERNION"),
        ]
    )
    stream.write(
        "\n".join(
            head + ["META_START", *kvn.comment_lines(COMMENT), *meta, "META_STOP", "", "DATA_START"]
        )
        + "\n"
    )
    d = DECIMALS
    for k, e in enumerate(epochs):
        q1, q2, q3, qc = q[k]
        stream.write(f"{e} {q1:.{d}f} {q2:.{d}f} {q3:.{d}f} {qc:.{d}f}\n")
    stream.write("DATA_STOP\n")


# ---------------------------------------------------------------------------------- reading


@dataclass
class AemSegment:
    version: str
    metadata: dict[str, str]
    epochs: list[str]
    data: np.ndarray  # (n, COLUMNS[ATTITUDE_TYPE]) as written
    comments: list[str] = field(default_factory=list)

    def elapsed_s(self, since: datetime | None = None) -> np.ndarray:
        """SI seconds of each epoch after `since` (a UTC datetime; default: the first epoch)."""
        return utc.tai_seconds(
            self.epochs, self.metadata["TIME_SYSTEM"], utc.tai_jd(since) if since else None
        )

    def quaternions_a_to_b(self) -> np.ndarray:
        """(n, 4) Q1 Q2 Q3 QC, the rotation from REF_FRAME_A to REF_FRAME_B (the 2.0 meaning),
        whatever the version: a 1.0 QUATERNION_TYPE = FIRST is reordered, ATTITUDE_DIR = B2A
        conjugated (the inverse rotation)."""
        kind = self.metadata["ATTITUDE_TYPE"]
        if not kind.startswith("QUATERNION"):
            raise ValueError(f"ATTITUDE_TYPE {kind} holds no quaternion")
        q = self.data[:, :4].copy()
        if self.metadata.get("QUATERNION_TYPE") == "FIRST":
            q = q[:, [1, 2, 3, 0]]
        if self.metadata.get("ATTITUDE_DIR") == "B2A":
            q[:, :3] *= -1.0
        return q


Aem = kvn.Message  # version, header, comments, segments (AemSegment)


def read_aem(source: str | Path) -> Aem:
    """An AEM in KVN (1.0 or 2.0) from a path or its text; MessageError naming the line if malformed."""
    name, it, message, line = kvn.open_message(source, "CCSDS_AEM_VERS", ("1.0", "2.0"))
    version = message.version
    while line is not None:
        if line.text != "META_START":
            raise MessageError(name, line.number, f"META_START expected, found {line.text[:40]!r}")
        message.segments.append(_segment(name, version, it, line))
        line = next(it, None)
    return message


def _segment(name: str, version: str, it, start: kvn.Line) -> AemSegment:
    meta, comments, line = kvn.read_metadata(name, it, start, META_KEYS, "AEM")
    required = META_REQUIRED + (("ATTITUDE_DIR",) if version.startswith("1") else ())
    kvn.require(name, meta, required, line.number, "the metadata")
    kind = meta["ATTITUDE_TYPE"].upper()
    if kind not in COLUMNS:
        raise MessageError(
            name,
            line.number,
            f"ATTITUDE_TYPE {meta['ATTITUDE_TYPE']} is not one of {', '.join(COLUMNS)}",
        )
    if (
        version.startswith("1")
        and kind.startswith("QUATERNION")
        and meta.get("QUATERNION_TYPE") not in ("FIRST", "LAST")
    ):
        raise MessageError(
            name, line.number, "a 1.0 quaternion segment needs QUATERNION_TYPE = FIRST or LAST"
        )
    if meta.get("ATTITUDE_DIR", "A2B") not in ("A2B", "B2A"):
        raise MessageError(
            name, line.number, f"ATTITUDE_DIR {meta['ATTITUDE_DIR']} is not A2B or B2A"
        )
    opening = next(it, None)
    if opening is None or opening.text != "DATA_START":
        raise MessageError(
            name, opening.number if opening else line.number, "DATA_START expected after META_STOP"
        )
    epochs: list[str] = []
    numbers: list[int] = []
    rows: list[list[float]] = []
    for line in it:
        if line.text == "DATA_STOP":
            break
        if line.text == "META_START":
            raise MessageError(name, line.number, "DATA_STOP expected before the next META_START")
        if line.key == "COMMENT":
            if rows:
                raise MessageError(
                    name, line.number, "a COMMENT may open the data, not stand between its lines"
                )
            comments.append(line.value)
            continue
        if line.key is not None:
            raise MessageError(name, line.number, f"{line.key} inside DATA_START … DATA_STOP")
        epoch, values = kvn.numbers(name, line, (COLUMNS[kind],), f"an {kind} line")
        kvn.check_epoch(name, line, epoch)
        epochs.append(epoch)
        numbers.append(line.number)
        rows.append(values)
    else:
        raise MessageError(name, opening.number, "DATA_START without DATA_STOP")
    if not rows:
        raise MessageError(name, opening.number, "a data block without attitude lines")
    kvn.check_order(name, numbers, meta["TIME_SYSTEM"], epochs)
    return AemSegment(version, meta, epochs, np.array(rows), comments)

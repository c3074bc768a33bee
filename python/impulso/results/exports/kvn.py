"""Keyword = value notation, what OEM and AEM share (the KVN syntax chapters of CCSDS 502.0-B-3
and 504.0-B-2): writing header and metadata lines, and a strict line reader whose every error
names the line."""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from impulso.results.exports import utc
from impulso.results.exports.utc import parse

MAX_LINE = 254  # KVN lines are at most 254 characters (both standards' KVN syntax)
ORIGINATOR = "impulso"


class MessageError(ValueError):
    """A CCSDS message that does not follow the standard: `line` is 1-based (0: the whole file)."""

    def __init__(self, source: str, line: int, why: str):
        super().__init__(f"{source}: line {line}: {why}" if line else f"{source}: {why}")
        self.source, self.line, self.why = source, line, why


def value_text(text: str, limit: int = 80) -> str:
    """A free-text value KVN can carry: printable ASCII, no '=', one line, bounded."""
    clean = "".join(c if " " <= c <= "~" and c != "=" else "_" for c in str(text)).strip()
    return clean[:limit] or "UNKNOWN"


def creation_date(when: datetime | None = None) -> str:
    return (
        (when or datetime.now(timezone.utc)).astimezone(timezone.utc).strftime("%Y-%m-%dT%H:%M:%S")
    )


def header_lines(version_key: str, version: str, created: datetime | None) -> list[str]:
    return [
        f"{version_key} = {version}",
        f"CREATION_DATE = {creation_date(created)}",
        f"ORIGINATOR = {ORIGINATOR}",
        "",
    ]


def keyword_lines(pairs: list[tuple[str, str]]) -> list[str]:
    width = max(len(k) for k, _ in pairs)
    return [f"{k:<{width}} = {v}" for k, v in pairs]


def comment_lines(text: str) -> list[str]:
    return [f"COMMENT {line}"[:MAX_LINE] for line in text.splitlines()]


@dataclass
class Message:
    """A whole OEM or AEM: version, header keywords and comments, and its segments."""

    version: str
    header: dict
    comments: list
    segments: list


@dataclass
class Line:
    number: int
    text: str  # stripped
    key: str | None = None  # for KEY = VALUE lines
    value: str = ""


_KEY = re.compile(r"^([A-Z][A-Z0-9_]*)\s*=\s*(.*?)\s*$")
_UNITS = re.compile(r"\s*\[[^\]]*\]$")  # a value may end with its units, "[km]"


def source_text(source: str | Path) -> tuple[str, str]:
    """(name, text) of a path or of the message's text itself."""
    if isinstance(source, Path) or (
        isinstance(source, str) and "\n" not in source and len(source) < 4096
    ):
        p = Path(source)
        return str(p), p.read_text(encoding="utf-8")
    return "message", str(source)


def lines(name: str, text: str) -> Iterator[Line]:
    """The non-blank lines, each classified: COMMENT, KEY = VALUE, or other (data, block markers)."""
    for number, raw in enumerate(text.splitlines(), start=1):
        s = raw.strip()
        if not s:
            continue
        if len(raw.rstrip("\r\n")) > MAX_LINE:
            raise MessageError(name, number, f"longer than {MAX_LINE} characters")
        if s == "COMMENT" or s.startswith("COMMENT "):
            yield Line(number, s, "COMMENT", s[7:].strip())
            continue
        m = _KEY.match(s)
        if m:
            yield Line(number, s, m.group(1), _UNITS.sub("", m.group(2)))
        else:
            yield Line(number, s)


def numbers(name: str, line: Line, count: tuple[int, ...], what: str) -> tuple[str, list[float]]:
    """(epoch, values) of a data line `epoch v1 v2 ...` with one of `count` values."""
    fields = line.text.split()
    if len(fields) - 1 not in count:
        want = " or ".join(str(c) for c in count)
        raise MessageError(
            name,
            line.number,
            f"{what}: an epoch and {want} numbers expected, found {len(fields) - 1} after the epoch",
        )
    try:
        return fields[0], [float(f) for f in fields[1:]]
    except ValueError:
        bad = next(f for f in fields[1:] if not _is_number(f))
        raise MessageError(name, line.number, f"{what}: {bad!r} is not a number") from None


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def require(name: str, block: dict[str, str], keys: tuple[str, ...], line: int, where: str) -> None:
    missing = [k for k in keys if k not in block]
    if missing:
        raise MessageError(name, line, f"{where} lacks the mandatory {', '.join(missing)}")


def open_message(
    source: str | Path, version_key: str, versions: tuple[str, ...]
) -> tuple[str, Iterator[Line], Message, Line | None]:
    """(name, the lines after the header, the message without segments yet, the first such line)."""
    name, text = source_text(source)
    it = lines(name, text)
    version, header, comments, line = read_header(name, it, version_key, HEADER_KEYS)
    if version not in versions:
        raise MessageError(name, 1, f"{version_key} {version} is not {' or '.join(versions)}")
    return name, it, Message(version, header, comments, []), line


HEADER_KEYS = ("CLASSIFICATION", "CREATION_DATE", "ORIGINATOR", "MESSAGE_ID")


def read_header(
    name: str, it: Iterator[Line], version_key: str, allowed: tuple[str, ...]
) -> tuple[str, dict[str, str], list[str], Line | None]:
    """The header: (version, keywords, comments, the first line after it)."""
    first = next(it, None)
    if first is None or first.key != version_key:
        raise MessageError(
            name,
            first.number if first else 0,
            f"the message must start with {version_key} = <version>",
        )
    header: dict[str, str] = {}
    comments: list[str] = []
    for line in it:
        if line.key == "COMMENT":
            comments.append(line.value)
        elif line.key in allowed:
            if line.key in header:
                raise MessageError(name, line.number, f"{line.key} appears twice in the header")
            header[line.key] = line.value
        else:
            require(name, header, ("CREATION_DATE", "ORIGINATOR"), line.number, "the header")
            return first.value, header, comments, line
    raise MessageError(name, 0, "the message ends after its header")


def read_metadata(
    name: str, it: Iterator[Line], start: Line, allowed: tuple[str, ...], kind: str
) -> tuple[dict[str, str], list[str], Line]:
    """A META_START … META_STOP block: (keywords, comments, the META_STOP line); its times checked."""
    meta: dict[str, str] = {}
    comments: list[str] = []
    for line in it:
        if line.text == "META_STOP":
            break
        if line.key == "COMMENT":
            comments.append(line.value)
        elif line.key in allowed:
            if line.key in meta:
                raise MessageError(name, line.number, f"{line.key} appears twice in the metadata")
            meta[line.key] = line.value
        else:
            raise MessageError(
                name, line.number, f"{line.text[:40]!r} is not an {kind} metadata keyword"
            )
    else:
        raise MessageError(name, start.number, "META_START without META_STOP")
    for key in ("START_TIME", "STOP_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME"):
        if key in meta:
            check_epoch(name, line, meta[key])
    return meta, comments, line


def check_epoch(name: str, line: Line, text: str) -> None:
    try:
        parse(text)
    except ValueError as exc:
        raise MessageError(name, line.number, str(exc)) from None


def check_order(name: str, numbers: list[int], system: str, epochs: list[str]) -> None:
    """Epochs must increase within a block (OEM and AEM alike); `numbers` are their lines."""
    import numpy as np

    if system.upper() not in utc.SCALES:
        return  # a scale we do not convert (TDB, UT1, ...): the order is not checked
    jds = []
    for number, text in zip(numbers, epochs):
        try:
            jds.append(utc.tai_jd_of(text, system))
        except ValueError as exc:
            raise MessageError(name, number, str(exc)) from None
    t = np.array([((d1 - jds[0][0]) + (d2 - jds[0][1])) * 86400.0 for d1, d2 in jds])
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 1
        raise MessageError(
            name, numbers[k], f"epochs must increase: {epochs[k]} follows {epochs[k - 1]}"
        )

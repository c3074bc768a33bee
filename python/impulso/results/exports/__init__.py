"""A run's results in the formats other tools read: CCSDS OEM and AEM (KVN) and CZML (docs/exports.md).

export(result, "oem", "run.oem")      # or Result.export("oem", "run.oem")
read_oem("run.oem").segments[0].states
"""

from __future__ import annotations

import re
from pathlib import Path

from impulso.results.exports.aem import read_aem, write_aem
from impulso.results.exports.kvn import MessageError
from impulso.results.exports.oem import read_oem, write_oem

FORMATS = ("oem", "aem", "czml")

__all__ = ["FORMATS", "MessageError", "export", "file_name", "read_aem", "read_oem", "writer"]


def file_name(name: str, fmt: str) -> str:
    """`<name>.<fmt>` with the name reduced to letters, digits, '.', '_' and '-' (a scenario's
    name may hold a slash or a space)."""
    return f"{re.sub(r'[^A-Za-z0-9._-]+', '-', name).strip('-._') or 'run'}.{fmt}"


def writer(fmt: str):
    """The function `(result, stream)` that writes `fmt`; ValueError naming the formats."""
    from impulso.results.exports.czml import write_czml  # czml imports this package

    writers = {"oem": write_oem, "aem": write_aem, "czml": write_czml}
    if fmt not in writers:
        raise ValueError(f"unknown export format {fmt!r}: one of {', '.join(FORMATS)}")
    return writers[fmt]


def export(result, fmt: str, path: str | Path) -> Path:
    """Write `result` as `fmt` (oem, aem or czml) to `path`, whole or not at all (a temporary
    name beside it, renamed once complete); return the path."""
    write = writer(fmt)
    p = Path(path)
    tmp = p.with_name(f".{p.name}.tmp")
    try:
        with open(tmp, "w", encoding="utf-8", newline="\n") as f:
            write(result, f)
        tmp.replace(p)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return p

"""What `impulso --version` prints: the package, the compiled core and the git revision.

The core's version is the crate's (`impulso._core.__version__`) and its build is the compiled
module's file and time, which tell a stale `make build` apart from a fresh one; the git revision
is known only when the package runs from a checkout (an editable install, `make build`).
"""

from __future__ import annotations

import subprocess
from datetime import datetime, timezone
from pathlib import Path


def core_build() -> str:
    """'0.1.0 (_core.abi3.so, built 2026-12-15 15:40 UTC)', or why the core is missing."""
    try:
        from impulso import _core
    except ImportError as e:
        return f"not built ({e})"
    where = Path(getattr(_core, "__file__", "") or "")
    built = ""
    if where.is_file():
        t = datetime.fromtimestamp(where.stat().st_mtime, timezone.utc)
        built = f" ({where.name}, built {t:%Y-%m-%d %H:%M} UTC)"
    return f"{getattr(_core, '__version__', 'unknown')}{built}"


def git_revision() -> str | None:
    """The checkout's commit (short, '+dirty' with uncommitted changes), or None outside one."""
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(
            ["git", "rev-parse", "--short=12", "HEAD"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=5,
        )
        if rev.returncode != 0:
            return None
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=5,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return rev.stdout.strip() + ("+dirty" if dirty.returncode == 0 and dirty.stdout.strip() else "")


def version_lines() -> list[str]:
    import impulso

    lines = [f"impulso {impulso.__version__}", f"core {core_build()}"]
    rev = git_revision()
    if rev:
        lines.append(f"git {rev}")
    return lines

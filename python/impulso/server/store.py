"""The run store: one SQLite file plus one result folder per run, under a data directory.

```
DATA_DIR/impulso.sqlite3      runs: id, name, status, progress, error, scenario (JSON), times
DATA_DIR/runs/<id>/           timeseries.parquet, summary.json (written when the run is done)
DATA_DIR/space-reserve        1 MiB given up when a delete meets a full disk (Store.delete)
```
Runs survive a restart. A run that was running when the process that owned it died cannot be
resumed (its work is gone): `Store.recover()` marks it failed with a reason, so it is never lost
silently; a run that was still queued is handed back to be submitted again. Run ids are 32 lowercase hex digits; every path this module hands out
is checked to lie inside the data directory, so a crafted id cannot reach other files.

The store holds no physics and knows nothing of HTTP: the server and the command line share it.
"""

from __future__ import annotations

import errno
import json
import math
import os
import re
import shutil
import sqlite3
import threading
import time
import uuid
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

STATUSES = ("queued", "running", "done", "failed", "cancelled")
ACTIVE = ("queued", "running")
TERMINAL = ("done", "failed", "cancelled")
RESULT_FILES = ("timeseries.parquet", "timeseries.csv", "summary.json", "report.png")

INTERRUPTED_REASON = "interrupted: the server stopped while this run was {status}; submit it again"

_ID = re.compile(r"^[0-9a-f]{32}$")

TMP_DIR_PREFIX = "report-tmp-"  # folders where a report is drawn; a killed server can leave one

# deleted to let a delete through when the disk is full (Store.delete); recreated at start-up
RESERVE_FILE = "space-reserve"
RESERVE_BYTES = 1 << 20

DISK_FULL_REASON = (
    "the disk of the data directory is full: delete runs or free space, then try again"
)


def is_disk_full(exc: BaseException) -> bool:
    """An OSError for no space (ENOSPC) or quota (EDQUOT), or SQLite's "database or disk is full"."""
    if isinstance(exc, OSError):
        return exc.errno in (errno.ENOSPC, getattr(errno, "EDQUOT", errno.ENOSPC))
    if isinstance(exc, sqlite3.Error):
        return getattr(
            exc, "sqlite_errorcode", None
        ) == sqlite3.SQLITE_FULL or "disk is full" in str(exc)
    return False


_SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    id          TEXT PRIMARY KEY,
    name        TEXT NOT NULL,
    status      TEXT NOT NULL CHECK (status IN ('queued','running','done','failed','cancelled')),
    progress    REAL NOT NULL DEFAULT 0,
    error       TEXT,
    scenario    TEXT NOT NULL,
    model       TEXT,
    group_id    TEXT,
    created_at  REAL NOT NULL,
    started_at  REAL,
    finished_at REAL
);
CREATE INDEX IF NOT EXISTS runs_created ON runs (created_at DESC);
"""


def default_data_dir() -> Path:
    """The user's data directory for impulso: `$IMPULSO_DATA_DIR`, else `$XDG_DATA_HOME/impulso`,
    else `~/.local/share/impulso` (on Windows `%LOCALAPPDATA%\\impulso`)."""
    if os.environ.get("IMPULSO_DATA_DIR"):
        return Path(os.environ["IMPULSO_DATA_DIR"]).expanduser()
    if os.name == "nt" and os.environ.get("LOCALAPPDATA"):
        return Path(os.environ["LOCALAPPDATA"]) / "impulso"
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base).expanduser() / "impulso"


def is_run_id(value: str) -> bool:
    return bool(_ID.match(value or ""))


@dataclass
class Recovery:
    """What Store.recover found: runs marked failed, runs still queued, partial files removed."""

    failed: list[str]
    queued: list[RunRecord]
    removed: int


@dataclass
class RunRecord:
    id: str
    name: str
    status: str
    progress: float
    error: str | None
    scenario: dict[str, Any]
    model: str | None
    group_id: str | None
    created_at: float
    started_at: float | None
    finished_at: float | None

    def to_dict(self, *, with_scenario: bool = True) -> dict[str, Any]:
        d = asdict(self)
        if not with_scenario:
            d.pop("scenario")
        return d


class Store:
    """Thread-safe: one connection, one lock (the writes are tiny; the work is elsewhere)."""

    def __init__(self, data_dir: str | os.PathLike[str] | None = None):
        self.data_dir = Path(data_dir).expanduser() if data_dir else default_data_dir()
        self.data_dir.mkdir(parents=True, exist_ok=True)
        self.data_dir = self.data_dir.resolve()
        self.runs_dir = self.data_dir / "runs"
        self.runs_dir.mkdir(exist_ok=True)
        self.db_path = self.data_dir / "impulso.sqlite3"
        self.reserve_path = self.data_dir / RESERVE_FILE
        self._lock = threading.Lock()
        self._db = sqlite3.connect(self.db_path, check_same_thread=False, isolation_level=None)
        self._db.row_factory = sqlite3.Row
        with self._lock:
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(_SCHEMA)
        self._ensure_reserve()

    def close(self) -> None:
        with self._lock:
            self._db.close()

    # -- runs --------------------------------------------------------------------------------

    def create(
        self,
        scenario: dict[str, Any],
        *,
        name: str | None = None,
        model: str | None = None,
        group_id: str | None = None,
    ) -> RunRecord:
        run_id = uuid.uuid4().hex
        rec = RunRecord(
            id=run_id,
            name=(name or scenario.get("name") or "run").strip()[:200] or "run",
            status="queued",
            progress=0.0,
            error=None,
            scenario=scenario,
            model=model,
            group_id=group_id,
            created_at=time.time(),
            started_at=None,
            finished_at=None,
        )
        with self._lock:
            self._db.execute(
                "INSERT INTO runs (id, name, status, progress, error, scenario, model, group_id, created_at)"
                " VALUES (?,?,?,?,?,?,?,?,?)",
                (
                    rec.id,
                    rec.name,
                    rec.status,
                    0.0,
                    None,
                    json.dumps(scenario),
                    model,
                    group_id,
                    rec.created_at,
                ),
            )
        return rec

    def get(self, run_id: str) -> RunRecord | None:
        if not is_run_id(run_id):
            return None
        with self._lock:
            row = self._db.execute("SELECT * FROM runs WHERE id = ?", (run_id,)).fetchone()
        return _record(row) if row else None

    def list(self, *, limit: int = 200, offset: int = 0) -> list[RunRecord]:
        with self._lock:
            rows = self._db.execute(
                "SELECT * FROM runs ORDER BY created_at DESC LIMIT ? OFFSET ?", (limit, offset)
            ).fetchall()
        return [_record(r) for r in rows]

    def count(self, statuses: tuple[str, ...] = STATUSES) -> int:
        marks = ",".join("?" * len(statuses))
        with self._lock:
            return self._db.execute(
                f"SELECT COUNT(*) FROM runs WHERE status IN ({marks})", statuses
            ).fetchone()[0]

    def set_status(
        self, run_id: str, status: str, *, progress: float | None = None, error: str | None = None
    ) -> None:
        if status not in STATUSES:
            raise ValueError(f"unknown status {status!r}")
        now = time.time()
        sets, args = ["status = ?"], [status]
        if progress is not None:
            sets.append("progress = ?")
            args.append(float(progress))
        if error is not None or status in TERMINAL:
            sets.append("error = ?")
            args.append(error)
        if status == "running":
            sets.append("started_at = COALESCE(started_at, ?)")
            args.append(now)
        if status in TERMINAL:
            sets.append("finished_at = ?")
            args.append(now)
        with self._lock:
            self._db.execute(f"UPDATE runs SET {', '.join(sets)} WHERE id = ?", (*args, run_id))

    def set_progress(self, run_id: str, progress: float) -> None:
        with self._lock:
            self._db.execute("UPDATE runs SET progress = ? WHERE id = ?", (float(progress), run_id))

    def rename(self, run_id: str, name: str) -> RunRecord | None:
        name = name.strip()[:200]
        if not name:
            raise ValueError("name: must not be empty")
        with self._lock:
            cur = self._db.execute("UPDATE runs SET name = ? WHERE id = ?", (name, run_id))
        return self.get(run_id) if cur.rowcount else None

    def delete(self, run_id: str) -> bool:
        """Files first, then the row: on a full disk the files free space for SQLite's journal;
        if it is still full, the reserve file goes and the delete is tried once more."""
        if not is_run_id(run_id):
            return False
        folder = self.runs_dir / run_id
        if folder.is_dir():
            shutil.rmtree(folder, ignore_errors=True)
        try:
            return self._delete_row(run_id)
        except sqlite3.Error as exc:
            if not is_disk_full(exc) or not self._release_reserve():
                raise
            return self._delete_row(run_id)

    def _delete_row(self, run_id: str) -> bool:
        with self._lock:
            cur = self._db.execute("DELETE FROM runs WHERE id = ?", (run_id,))
        return bool(cur.rowcount)

    def _ensure_reserve(self) -> None:
        """A small file kept so that a delete can free space on a full disk (see delete)."""
        if self.reserve_path.is_file():
            return
        try:
            with open(self.reserve_path, "wb") as f:
                f.write(b"\0" * RESERVE_BYTES)
        except OSError:  # no space now: the next start tries again
            self.reserve_path.unlink(missing_ok=True)

    def _release_reserve(self) -> bool:
        try:
            self.reserve_path.unlink()
            return True
        except OSError:
            return False

    def recover(self) -> Recovery:
        """What a previous process left, put right; call once at start-up, before any worker runs.
        A run it left running is marked failed with the reason (its work is lost); a run it left
        queued stays queued, returned for the caller to submit again (its scenario is stored);
        half-written files (`*.tmp`, report folders) are removed."""
        with self._lock:
            rows = self._db.execute("SELECT id FROM runs WHERE status = 'running'").fetchall()
            now = time.time()
            for row in rows:
                self._db.execute(
                    "UPDATE runs SET status = 'failed', error = ?, finished_at = ? WHERE id = ?",
                    (INTERRUPTED_REASON.format(status="running"), now, row["id"]),
                )
            queued = self._db.execute(
                "SELECT * FROM runs WHERE status = 'queued' ORDER BY created_at"
            ).fetchall()
        return Recovery(
            failed=[r["id"] for r in rows],
            queued=[_record(r) for r in queued],
            removed=self._remove_partial_files(),
        )

    def _remove_partial_files(self) -> int:
        removed = 0
        for tmp in self.runs_dir.glob("*/*.tmp"):
            tmp.unlink(missing_ok=True)
            removed += 1
        for folder in self.data_dir.glob(TMP_DIR_PREFIX + "*"):
            shutil.rmtree(folder, ignore_errors=True)
            removed += 1
        return removed

    # -- result files -------------------------------------------------------------------------

    def run_dir(self, run_id: str, *, create: bool = False) -> Path:
        if not is_run_id(run_id):
            raise KeyError(run_id)
        folder = (self.runs_dir / run_id).resolve()
        if folder.parent != self.runs_dir:  # belt and braces: the id regex already forbids this
            raise KeyError(run_id)
        if create:
            folder.mkdir(parents=True, exist_ok=True)
        return folder

    def result_file(self, run_id: str, filename: str) -> Path | None:
        """The path of one of a run's result files, or None if it does not exist. Only the names
        in RESULT_FILES are served, and the resolved path must stay inside the run's folder."""
        if filename not in RESULT_FILES:
            return None
        try:
            folder = self.run_dir(run_id)
        except KeyError:
            return None
        path = (folder / filename).resolve()
        if path.parent != folder or not path.is_file():
            return None
        return path

    def write_json(self, run_id: str, filename: str, payload: Any) -> Path:
        path = self.run_dir(run_id, create=True) / filename
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_text(
            json.dumps(clean_json(payload), indent=1, allow_nan=False, default=_json_default)
        )
        tmp.replace(path)
        return path

    def iter_files(self, run_id: str) -> Iterator[Path]:
        try:
            folder = self.run_dir(run_id)
        except KeyError:
            return
        for name in RESULT_FILES:
            p = folder / name
            if p.is_file():
                yield p


def clean_json(value: Any) -> Any:
    """A copy that strict JSON accepts: NaN and infinities become null, numpy values lists."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): clean_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean_json(v) for v in value]
    if hasattr(value, "tolist"):
        return clean_json(value.tolist())
    return value


def _json_default(value: Any) -> Any:
    try:  # numpy scalars and arrays
        return value.tolist()
    except AttributeError:
        return str(value)


def _record(row: sqlite3.Row) -> RunRecord:
    return RunRecord(
        id=row["id"],
        name=row["name"],
        status=row["status"],
        progress=row["progress"],
        error=row["error"],
        scenario=json.loads(row["scenario"]),
        model=row["model"],
        group_id=row["group_id"],
        created_at=row["created_at"],
        started_at=row["started_at"],
        finished_at=row["finished_at"],
    )

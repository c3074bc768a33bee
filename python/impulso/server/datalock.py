"""One server per data directory: an exclusive lock on `DATA_DIR/impulso.lock`, held for the
server's life (fcntl.flock: the kernel drops it when the process dies, however it dies).

A second server on the same directory would mark the first one's running runs failed at its
start-up and could delete files under it; it refuses instead, before touching anything.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import IO

try:
    import fcntl
except ImportError:  # pragma: no cover - not on Windows: no lock there
    fcntl = None  # type: ignore[assignment]

LOCK_FILE = "impulso.lock"


class DataDirLocked(Exception):
    """Another process holds the data directory's lock."""

    def __init__(self, data_dir: Path, holder: str):
        who = f" (process {holder})" if holder else ""
        super().__init__(
            f"the data directory {data_dir} is in use by another impulso server{who}; "
            "stop that server, or give this one another --data-dir"
        )
        self.data_dir = data_dir


class DataDirLock:
    def __init__(self, data_dir: str | os.PathLike[str]):
        self.data_dir = Path(data_dir).expanduser()
        self.path = self.data_dir / LOCK_FILE
        self._file: IO[str] | None = None

    def acquire(self) -> DataDirLock:
        """Take the lock or raise DataDirLocked; the file then holds this process's id."""
        if self._file is not None:
            return self
        self.data_dir.mkdir(parents=True, exist_ok=True)
        # Held open while the lock is: release() closes it.
        f = open(self.path, "a+", encoding="utf-8")  # noqa: SIM115
        if fcntl is not None:
            try:
                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                f.seek(0)
                holder = f.read().strip()[:20]
                f.close()
                raise DataDirLocked(self.data_dir.resolve(), holder) from None
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()}\n")
        f.flush()
        self._file = f
        return self

    def release(self) -> None:
        if self._file is not None:
            self._file.close()  # closing the descriptor drops the flock
            self._file = None

    def __enter__(self) -> DataDirLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()

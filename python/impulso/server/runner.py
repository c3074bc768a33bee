"""The worker pool: runs execute off the request thread, a bounded number at a time.

The core releases the GIL while it propagates, so a thread pool is enough to run several
scenarios at once. Each active run has a `LiveRun` (status, progress, cancel token, listeners);
the SQLite store is written at each status change and, at most a few times a second, with the
progress, so that a restart finds the last known state. Listeners are asyncio events of the
server-sent-event streams, set from the worker threads with `call_soon_threadsafe`.
"""

from __future__ import annotations

import asyncio
import logging
import threading
import time
import traceback
from collections import OrderedDict
from collections.abc import Callable
from concurrent import futures
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

from impulso.server.store import DISK_FULL_REASON, INTERRUPTED_REASON, TERMINAL, Store, is_disk_full

log = logging.getLogger("impulso.server")

PERSIST_EVERY_S = 0.5
RESULT_CACHE_SIZE = 16
RESULT_CACHE_BYTES = 64 << 20


class Busy(Exception):
    """Too many runs queued or running: the caller answers 429."""

    def __init__(self, active: int, limit: int):
        super().__init__(
            f"{active} runs are queued or running; the limit is {limit}: wait for one to finish"
        )
        self.active, self.limit = active, limit


@dataclass
class LiveRun:
    id: str
    status: str = "queued"
    progress: float = 0.0
    error: str | None = None
    token: Any = None
    future: Future | None = None
    stopping: bool = False  # cancelled by a server shutdown, not by the user
    version: int = 0
    listeners: set[tuple[asyncio.AbstractEventLoop, asyncio.Event]] = field(default_factory=set)
    last_persist: float = 0.0

    def snapshot(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "status": self.status,
            "progress": self.progress,
            "error": self.error,
        }


@dataclass
class CachedResult:
    timeseries: Any  # pyarrow.Table
    summary: dict[str, Any]
    result: Any = None  # the impulso.Result, while this process has it


def _default_simulate() -> Callable[..., Any]:
    from impulso.simulate import simulate

    return simulate


def _new_token() -> Any:
    from impulso._core import CancelToken

    return CancelToken()


class RunManager:
    def __init__(self, store: Store, *, workers: int, max_active: int):
        self.store = store
        self.workers = workers
        self.max_active = max_active
        self._pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="impulso-run")
        self._lock = threading.Lock()
        self._live: dict[str, LiveRun] = {}
        self._results: OrderedDict[str, CachedResult] = OrderedDict()
        self._closed = False

    def warm_up(self) -> None:
        """Import the engine and run one tiny scenario in the background, so that the first
        user's run does not pay for loading pyarrow, numpy paths and the compiled core."""

        def warm() -> None:
            try:
                import pyarrow.parquet  # noqa: F401

                from impulso.presets import get

                scenario = get("thesis").model_copy(
                    update={"duration_s": 0.1, "output_step_s": 0.05, "firings": []}
                )
                result = _default_simulate()(scenario)
                _ = result.timeseries, result.summary
            except Exception:  # only an optimisation: a real run will report any problem
                log.debug("warm-up failed", exc_info=True)

        self._pool.submit(warm)

    # -- submission ----------------------------------------------------------------------------

    def active_count(self) -> int:
        with self._lock:
            return sum(1 for r in self._live.values() if r.status not in TERMINAL)

    def reserve(self, n: int = 1) -> None:
        """Raise Busy unless n more runs fit under the limit (checked again in submit)."""
        active = self.active_count()
        if active + n > self.max_active:
            raise Busy(active, self.max_active)

    def submit(self, run_id: str, scenario: Any) -> LiveRun:
        with self._lock:
            if self._closed:
                raise RuntimeError("the server is shutting down")
            active = sum(1 for r in self._live.values() if r.status not in TERMINAL)
            if active >= self.max_active:
                raise Busy(active, self.max_active)
            live = LiveRun(id=run_id, token=_new_token())
            self._live[run_id] = live
        live.future = self._pool.submit(self._execute, live, scenario)
        return live

    # -- state ---------------------------------------------------------------------------------

    def live(self, run_id: str) -> LiveRun | None:
        with self._lock:
            return self._live.get(run_id)

    def cancel(self, run_id: str) -> bool:
        """Ask a queued or running run to stop. True if it was active."""
        live = self.live(run_id)
        if live is None or live.status in TERMINAL:
            return False
        live.token.cancel()
        if live.future is not None and live.future.cancel():  # never started: finish it here
            self._finish(live, "cancelled")  # no error: the status says what happened
        return True

    def wait(self, run_id: str, timeout: float | None = None) -> None:
        live = self.live(run_id)
        # futures.wait never raises what the run raised (a panic is a BaseException); a future
        # cancelled before it started counts as done only once a worker reaches it: skip it
        if live is not None and live.future is not None and not live.future.cancelled():
            futures.wait([live.future], timeout=timeout)

    def forget(self, run_id: str) -> None:
        with self._lock:
            self._live.pop(run_id, None)
            self._results.pop(run_id, None)

    def result(self, run_id: str) -> CachedResult | None:
        with self._lock:
            cached = self._results.get(run_id)
            if cached is not None:
                self._results.move_to_end(run_id)
            return cached

    def cache_result(self, run_id: str, cached: CachedResult) -> None:
        """Keep the latest results in memory, at most RESULT_CACHE_SIZE of them and
        RESULT_CACHE_BYTES of tables (a big run is read back from its files instead)."""
        size = getattr(cached.timeseries, "nbytes", 0)
        with self._lock:
            if size > RESULT_CACHE_BYTES:
                return
            self._results[run_id] = cached
            self._results.move_to_end(run_id)
            while (
                len(self._results) > RESULT_CACHE_SIZE or self._cached_bytes() > RESULT_CACHE_BYTES
            ):
                self._results.popitem(last=False)

    def _cached_bytes(self) -> int:
        return sum(getattr(c.timeseries, "nbytes", 0) for c in self._results.values())

    # -- listeners (server-sent events) --------------------------------------------------------

    def listen(self, run_id: str, loop: asyncio.AbstractEventLoop, event: asyncio.Event) -> bool:
        with self._lock:
            live = self._live.get(run_id)
            if live is None:
                return False
            live.listeners.add((loop, event))
            return True

    def unlisten(self, run_id: str, loop: asyncio.AbstractEventLoop, event: asyncio.Event) -> None:
        with self._lock:
            live = self._live.get(run_id)
            if live is not None:
                live.listeners.discard((loop, event))

    def _notify(self, live: LiveRun) -> None:
        with self._lock:
            live.version += 1
            listeners = list(live.listeners)
        for loop, event in listeners:
            try:
                loop.call_soon_threadsafe(event.set)
            except RuntimeError:  # that loop is closed: its stream is gone
                pass

    # -- the work ------------------------------------------------------------------------------

    def _execute(self, live: LiveRun, scenario: Any) -> None:
        """Whatever the run raises, it ends in a terminal state, so its slot is freed."""
        try:
            self._run(live, scenario)
        except BaseException as exc:
            log.error("run %s failed:\n%s", live.id, traceback.format_exc())
            self._finish(
                live, "failed", error=f"internal error: {type(exc).__name__}: {_message(exc)}"
            )
            # in a worker thread these come from code, not from a signal; the pool keeps them
            # on the future, so re-raising stops nothing but keeps their meaning
            if isinstance(exc, (KeyboardInterrupt, SystemExit)):
                raise

    def _run(self, live: LiveRun, scenario: Any) -> None:
        from impulso import errors

        live.status = "running"
        self.store.set_status(live.id, "running", progress=0.0)
        self._notify(live)

        def progress(fraction: float) -> None:
            f = min(1.0, max(live.progress, float(fraction)))
            if f == live.progress:
                return
            live.progress = f
            now = time.monotonic()
            if now - live.last_persist >= PERSIST_EVERY_S:
                live.last_persist = now
                self.store.set_progress(live.id, f)
            self._notify(live)

        try:
            result = _default_simulate()(scenario, progress=progress, cancel=live.token)
            self._save(live.id, result)
        except errors.CancelledError:
            if live.stopping:
                self._finish(live, "failed", error=INTERRUPTED_REASON.format(status="running"))
            else:
                self._finish(live, "cancelled")
        except (
            errors.ImpulsoError
        ) as exc:  # bad input the API could not foresee, divergence, reentry
            self._finish(live, "failed", error=_message(exc))
        except ValueError as exc:  # pydantic.ValidationError is a ValueError
            self._finish(live, "failed", error=_message(exc))
        except OSError as exc:
            if not is_disk_full(exc):
                raise
            self._finish(
                live, "failed", error=f"the results could not be saved: {DISK_FULL_REASON} ({exc})"
            )
        else:
            self._finish(live, "done", progress=1.0)

    def _save(self, run_id: str, result: Any) -> None:
        import pyarrow.parquet as pq

        folder = self.store.run_dir(run_id, create=True)
        table = result.timeseries
        tmp = folder / "timeseries.parquet.tmp"
        pq.write_table(table, tmp)
        tmp.replace(folder / "timeseries.parquet")
        summary = dict(result.summary)
        self.store.write_json(run_id, "summary.json", summary)
        self.cache_result(run_id, CachedResult(timeseries=table, summary=summary, result=result))

    def _finish(
        self, live: LiveRun, status: str, *, progress: float | None = None, error: str | None = None
    ) -> None:
        with self._lock:
            if live.status in TERMINAL:
                return
            live.status = status
            if progress is not None:
                live.progress = progress
            live.error = error
        try:
            self.store.set_status(live.id, status, progress=live.progress, error=error)
        except Exception:  # a full disk, say: the live state (and so the slot) is already right
            log.error("could not record run %s as %s:\n%s", live.id, status, traceback.format_exc())
        self._notify(live)

    # -- shutdown ------------------------------------------------------------------------------

    def shutdown(self, *, wait: bool = True) -> None:
        """Stop taking runs, cancel the running ones (they end as failed: interrupted), wait.
        Queued runs stay queued in the store: the next server submits them again."""
        with self._lock:
            self._closed = True
            active = [r for r in self._live.values() if r.status not in TERMINAL]
        for live in active:
            live.stopping = True
            if live.future is not None and live.future.cancel():
                continue  # never started: left queued
            live.token.cancel()
        self._pool.shutdown(wait=wait, cancel_futures=True)


def _message(exc: BaseException) -> str:
    text = str(exc).strip()
    return text or type(exc).__name__

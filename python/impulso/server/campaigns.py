"""The campaign manager: Monte Carlo campaigns (impulso.campaign) run by the server, one at a time.

A campaign runs `run_campaign` in a thread of its own (dask's client waits there, never on the
event loop), on a LocalCluster sized as `impulso mc`'s, made when the campaign starts and closed
when it ends, or on the scheduler the server was started with (`impulso serve --scheduler`).
Each campaign is a folder under the data directory, `campaigns/ID/`: `campaign.record.json` (the
request and the state, rewritten at each change, at most a few times a second with the
progress) and `results/` (run_campaign's output directory: chunks, samples.parquet,
summary.json, mc_report.png). No database: a campaign is its folder.

Cancel sets an event that run_campaign polls every 50 ms: the cluster's futures are cancelled
and the cluster (a local one) closed before the status says cancelled. A server that stops
(or is killed) mid-campaign leaves a record saying running: the next server marks it failed,
with its saved chunks kept in `results/`: POST /api/campaigns/{id}/resume (or `impulso mc --resume`)
runs the rest.
"""

from __future__ import annotations

import asyncio
import json
import logging
import threading
import time
import traceback
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from impulso.campaign.address import check_scheduler_address

log = logging.getLogger("impulso.server")

RECORD = "campaign.record.json"
RESULTS = "results"
TERMINAL = ("done", "failed", "cancelled")
PERSIST_EVERY_S = 0.5
INTERRUPTED = (
    "interrupted: the server stopped while this campaign was {status}; its saved chunks are kept in {dir}: "
    "resume it (POST /api/campaigns/{{id}}/resume, or `impulso mc ... --out {dir} --resume`)"
)


class CampaignBusy(Exception):
    """A campaign is queued or running already: the caller answers 409."""

    def __init__(self, active: str):
        super().__init__(
            f"campaign {active} is running; this server runs one campaign at a time: wait for it or cancel it"
        )
        self.active = active


@dataclass
class Campaign:
    id: str
    name: str
    request: dict[str, Any]  # {scenario, dispersions, samples, seed}: what POST /api/campaigns took
    total: int
    status: str = "queued"
    done: int = 0
    error: str | None = None
    created_at: float = field(default_factory=time.time)
    started_at: float | None = None
    finished_at: float | None = None
    samples_per_s: float | None = None
    # What the user waited, measured by the server: each run from its submission (POST or resume)
    # to its end; `elapsed_s` sums the runs that ended, `submitted_at` starts the current one.
    submitted_at: float | None = None
    elapsed_s: float = 0.0
    runs: int = 0  # 1, plus one per resume
    # where a running campaign is: "starting" (the cluster), "sampling", "writing" (the summary
    # and the report, once every sample is saved); None when queued or ended
    stage: str | None = None
    cluster: str = "local"  # "local" or the scheduler's address
    version: int = 0
    cancel: threading.Event = field(default_factory=threading.Event, repr=False)
    thread: threading.Thread | None = field(default=None, repr=False)
    listeners: set[tuple[asyncio.AbstractEventLoop, asyncio.Event]] = field(
        default_factory=set, repr=False
    )
    last_persist: float = 0.0

    def waited_s(self) -> float:
        """The time from submission to the end, summed over the runs (a resume adds its own run,
        not the pause before it); up to now while one is queued or running."""
        if self.status in TERMINAL or self.submitted_at is None:
            return self.elapsed_s
        return self.elapsed_s + max(0.0, time.time() - self.submitted_at)

    def info(self) -> dict[str, Any]:
        """What GET /api/campaigns/{id} answers (models.CampaignInfo)."""
        return {
            "id": self.id,
            "name": self.name,
            "status": self.status,
            "done": self.done,
            "total": self.total,
            "samples_per_s": self.samples_per_s,
            "error": self.error,
            "created_at": self.created_at,
            "started_at": self.started_at,
            "finished_at": self.finished_at,
            "cluster": self.cluster,
            "samples": self.request.get("samples"),
            "seed": self.request.get("seed"),
            "elapsed_s": self.waited_s(),
            "runs": self.runs,
            "stage": self.stage,
        }

    def record(self) -> dict[str, Any]:
        return {
            **self.info(),
            "elapsed_s": self.elapsed_s,
            "submitted_at": self.submitted_at,
            "format": 1,
            "request": self.request,
        }


def _from_record(d: dict[str, Any]) -> Campaign:
    keys = (
        "id",
        "name",
        "request",
        "total",
        "status",
        "done",
        "error",
        "created_at",
        "started_at",
        "finished_at",
        "samples_per_s",
        "cluster",
        "submitted_at",
        "elapsed_s",
        "runs",
    )
    return Campaign(**{k: d[k] for k in keys if k in d})


class CampaignManager:
    """The campaigns of one data directory; at most one queued or running."""

    def __init__(
        self,
        data_dir: Path,
        *,
        scheduler: str | None = None,
        workers: int = 0,
        connect_timeout_s: float = 10.0,
        run: Callable[..., Any] | None = None,
    ):
        self.root = Path(data_dir) / "campaigns"
        self.root.mkdir(parents=True, exist_ok=True)
        self.scheduler = scheduler
        self.workers = workers
        self.connect_timeout_s = connect_timeout_s
        self._run = run  # run_campaign, replaceable by the tests
        self._lock = threading.Lock()
        self._campaigns: dict[str, Campaign] = {}
        self._closed = False
        self.recovered = self._recover()

    # -- records -----------------------------------------------------------------------------

    def folder(self, cid: str) -> Path:
        return self.root / cid

    def results_dir(self, cid: str) -> Path:
        return self.folder(cid) / RESULTS

    def _recover(self) -> list[str]:
        """Load every campaign folder; those a previous server left queued or running end failed."""
        failed = []
        for path in sorted(self.root.glob(f"*/{RECORD}")):
            try:
                c = _from_record(json.loads(path.read_text(encoding="utf-8")))
            except (OSError, ValueError, TypeError, KeyError) as exc:
                log.warning("campaign record %s cannot be read (%s): skipped", path, exc)
                continue
            if c.status not in TERMINAL:
                c.error = INTERRUPTED.format(status=c.status, dir=self.results_dir(c.id))
                c.status = "failed"
                # The record's count is its last progress report's; the chunks on disk are the truth.
                saved = _saved_samples(self.results_dir(c.id))
                if saved is not None:
                    c.done = saved
                c.finished_at = time.time()
                self._persist(c)
                failed.append(c.id)
            self._campaigns[c.id] = c
        if failed:
            log.warning("previous server: %d campaign(s) marked failed (interrupted)", len(failed))
        return failed

    def _persist(self, c: Campaign) -> None:
        folder = self.folder(c.id)
        folder.mkdir(parents=True, exist_ok=True)
        tmp = folder / f".{RECORD}.tmp"
        tmp.write_text(json.dumps(c.record(), indent=1, allow_nan=False), encoding="utf-8")
        tmp.replace(folder / RECORD)

    def get(self, cid: str) -> Campaign | None:
        with self._lock:
            return self._campaigns.get(cid)

    def list(self) -> list[Campaign]:
        with self._lock:
            return sorted(self._campaigns.values(), key=lambda c: c.created_at, reverse=True)

    def active(self) -> Campaign | None:
        with self._lock:
            return next((c for c in self._campaigns.values() if c.status not in TERMINAL), None)

    # -- submission --------------------------------------------------------------------------

    def submit(
        self,
        name: str,
        request: dict[str, Any],
        total: int,
        scenario: Any,
        dispersions: Any,
        *,
        submitted_at: float | None = None,
    ) -> Campaign:
        """Start a campaign (validated by the caller) in a thread of its own; CampaignBusy when
        one is active. `submitted_at`: when the request arrived (its validation is waited for too)."""
        c = Campaign(
            id=uuid.uuid4().hex,
            name=name,
            request=request,
            total=total,
            cluster=self.scheduler or "local",
        )
        return self._start(c, scenario, dispersions, new=True, submitted_at=submitted_at)

    def resume(
        self, cid: str, scenario: Any, dispersions: Any, *, submitted_at: float | None = None
    ) -> Campaign:
        """Run a failed or cancelled campaign on: only its chunks not saved (run_campaign's resume)."""
        c = self.get(cid)
        if c is None or c.status not in ("failed", "cancelled"):
            raise ValueError(
                f"campaign {cid} is {c.status if c else 'missing'}: only a failed or cancelled one resumes"
            )
        return self._start(c, scenario, dispersions, new=False, submitted_at=submitted_at)

    def _start(
        self,
        c: Campaign,
        scenario: Any,
        dispersions: Any,
        *,
        new: bool,
        submitted_at: float | None = None,
    ) -> Campaign:
        with self._lock:
            if self._closed:
                raise RuntimeError("the server is shutting down")
            active = next((x for x in self._campaigns.values() if x.status not in TERMINAL), None)
            if active is not None:
                raise CampaignBusy(active.id)
            previous = (c.status, c.error, c.finished_at, c.submitted_at, c.runs)
            c.status, c.error, c.finished_at, c.cancel = "queued", None, None, threading.Event()
            c.submitted_at, c.runs, c.stage = submitted_at or time.time(), c.runs + 1, None
            c.cluster = self.scheduler or "local"
            self._campaigns[c.id] = c
        try:
            self._persist(c)
        except BaseException:
            with self._lock:
                if new:
                    self._campaigns.pop(c.id, None)
                else:
                    c.status, c.error, c.finished_at, c.submitted_at, c.runs = previous
            raise
        resume = not new and (self.results_dir(c.id) / "campaign.json").is_file()
        c.thread = threading.Thread(
            target=self._execute,
            args=(c, scenario, dispersions, resume),
            name=f"impulso-campaign-{c.id[:8]}",
            daemon=True,
        )
        c.thread.start()
        return c

    def cancel(self, cid: str, *, wait_s: float = 30.0) -> bool:
        """Ask an active campaign to stop and wait (up to wait_s) until its cluster is released."""
        c = self.get(cid)
        if c is None or c.status in TERMINAL:
            return False
        c.cancel.set()
        if c.thread is not None:
            c.thread.join(wait_s)
        return True

    # -- listeners (server-sent events) ------------------------------------------------------

    def listen(self, cid: str, loop: asyncio.AbstractEventLoop, event: asyncio.Event) -> bool:
        with self._lock:
            c = self._campaigns.get(cid)
            if c is None:
                return False
            c.listeners.add((loop, event))
            return True

    def unlisten(self, cid: str, loop: asyncio.AbstractEventLoop, event: asyncio.Event) -> None:
        with self._lock:
            c = self._campaigns.get(cid)
            if c is not None:
                c.listeners.discard((loop, event))

    def _notify(self, c: Campaign) -> None:
        with self._lock:
            c.version += 1
            listeners = list(c.listeners)
        for loop, event in listeners:
            try:
                loop.call_soon_threadsafe(event.set)
            except RuntimeError:  # that loop is closed: its stream is gone
                pass

    # -- the work ----------------------------------------------------------------------------

    def _execute(self, c: Campaign, scenario: Any, dispersions: Any, resume: bool = False) -> None:
        """Whatever happens, the campaign ends in a terminal state and its cluster is closed."""
        from impulso.errors import ImpulsoError

        c.status, c.started_at, c.stage = "running", time.time(), "starting"
        self._save_state(c, force=True)
        connected = threading.Event()  # the first progress report comes once the cluster answers
        saved = [0]  # on resume: the samples on disk already, not counted in the rate

        def progress(done: int, total: int) -> None:
            if not connected.is_set():
                saved[0] = done
                connected.set()
            self._progress(c, done, saved[0])

        try:
            if c.cancel.is_set():
                raise KeyboardInterrupt
            run = self._run
            if run is None:
                from impulso.campaign.runner import run_campaign as run

            req = c.request
            # run_campaign makes the LocalCluster (or connects to the scheduler) and closes it at the end
            outcome = run(
                scenario,
                dispersions,
                self.results_dir(c.id),
                samples=req.get("samples"),
                seed=req.get("seed"),
                scheduler=self.scheduler,
                workers=None if self.scheduler else (self.workers or None),
                cancel=c.cancel,
                progress=progress,
                connect_timeout_s=self.connect_timeout_s,
                resume=resume,
            )
            c.samples_per_s = outcome.summary.get("samples_per_s")
            self._finish(c, "done")
        except KeyboardInterrupt:  # our cancel (signals reach only the main thread)
            self._finish(
                c,
                "failed" if self._closed else "cancelled",
                error=INTERRUPTED.format(status="running", dir=self.results_dir(c.id))
                if self._closed
                else None,
            )
        except (
            ImpulsoError,
            ValueError,
        ) as exc:  # a chunk that failed on the cluster, a dispersion rule
            self._finish(c, "failed", error=_message(exc))
        except OSError as exc:  # the scheduler unreachable, the cluster gone (CommClosedError is one), a full disk
            if self.scheduler and not connected.is_set():
                self._finish(
                    c,
                    "failed",
                    error=(
                        f"the scheduler {self.scheduler} (impulso serve --scheduler) cannot be reached within "
                        f"{self.connect_timeout_s:g} s ({type(exc).__name__}: {_message(exc)}); is it running, and is its port open?"
                    ),
                )
            else:
                self._finish(c, "failed", error=f"{type(exc).__name__}: {_message(exc)}")
        except BaseException as exc:
            log.error("campaign %s failed:\n%s", c.id, traceback.format_exc())
            self._finish(
                c, "failed", error=f"internal error: {type(exc).__name__}: {_message(exc)}"
            )

    def _progress(self, c: Campaign, done: int, saved: int = 0) -> None:
        c.done = done
        # every sample saved: what is left is the summary and the report (seconds of drawing)
        c.stage = "writing" if done >= c.total else "sampling"
        if c.started_at is not None:
            c.samples_per_s = (done - saved) / max(1e-9, time.time() - c.started_at)
        self._save_state(c)

    def _save_state(self, c: Campaign, *, force: bool = False) -> None:
        now = time.monotonic()
        if force or now - c.last_persist >= PERSIST_EVERY_S:
            c.last_persist = now
            try:
                self._persist(c)
            except OSError:  # a full disk: the live state is still right
                log.error("could not record campaign %s:\n%s", c.id, traceback.format_exc())
        self._notify(c)

    def _finish(self, c: Campaign, status: str, *, error: str | None = None) -> None:
        with self._lock:
            c.status, c.error, c.finished_at, c.stage = status, error, time.time(), None
            if c.submitted_at is not None:
                c.elapsed_s += max(0.0, c.finished_at - c.submitted_at)
        self._save_state(c, force=True)

    # -- shutdown ----------------------------------------------------------------------------

    def shutdown(self, *, wait: bool = True) -> None:
        """Stop taking campaigns; a running one is cancelled and ends failed (interrupted)."""
        with self._lock:
            self._closed = True
            active = [c for c in self._campaigns.values() if c.status not in TERMINAL]
        for c in active:
            c.cancel.set()
            if wait and c.thread is not None:
                c.thread.join(60)


def _message(exc: BaseException) -> str:
    text = str(exc).strip()
    return text or type(exc).__name__


__all__ = ["Campaign", "CampaignBusy", "CampaignManager", "check_scheduler_address"]


def _saved_samples(results: Path) -> int | None:
    try:
        from impulso.campaign.runner import saved_samples
    except ImportError:  # no dask: the record's count is all there is
        return None
    return saved_samples(results)

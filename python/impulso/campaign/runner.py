"""`run_campaign`: the chunks of a campaign on dask.distributed, saved as they finish, then
assembled into samples.parquet, summary.json and mc_report.png (docs/campaigns.md).

The output directory holds the campaign's identity (`campaign.json`) and one Parquet file per
finished chunk (`chunks/`), each written under a temporary name and renamed when complete. So:
- a worker that dies takes only its running chunks with it, and the scheduler runs them again
  (a chunk is a pure function of its range): nothing lost, nothing twice;
- an interrupted campaign resumes with `resume=True`, running only the chunks not on disk;
- the final files are assembled from the chunk files, checked to hold every sample exactly once.
"""

from __future__ import annotations

import json
import math
import os
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from impulso.campaign.chunk import TOKENS, CampaignSpec, run_chunk, schema
from impulso.campaign.dispersions import Dispersions, Target
from impulso.campaign.errors import CampaignDirError, ChunkError
from impulso.campaign.interrupt import deferred_interrupt
from impulso.campaign.sampling import Plan, build_plan
from impulso.campaign.summary import summarise
from impulso.errors import ImpulsoError
from impulso.native import core
from impulso.scenario import Scenario
from impulso.simulate import simulate

IDENTITY = "campaign.json"
CHUNKS = "chunks"
SAMPLES = "samples.parquet"
SUMMARY = "summary.json"
REPORT = "mc_report.png"
# Chunks per worker thread: enough that a slow or lost chunk is a small part of the work and the
# progress bar moves, few enough that the scheduler's per-task cost (about 1 ms) stays small.
CHUNKS_PER_THREAD = 4
MAX_CHUNK = 2000


@dataclass
class Outcome:
    out_dir: Path
    samples: int
    chunks: int
    computed_chunks: int  # run by this call (the others were on disk already)
    wall_time_s: float
    summary: dict


def nominal_target(scenario: Scenario) -> Target:
    """The undispersed run's final attitude relative to LVLH; its initial attitude when that
    run fails (a campaign about reentries still measures every sample from one target)."""
    s = Scenario.model_validate({**scenario.to_dict(), "output_step_s": scenario.duration_s})
    try:
        row = simulate(s).columns
    except ImpulsoError:
        a = scenario.attitude
        return Target(
            reference=a.reference, yaw_deg=a.yaw_deg, pitch_deg=a.pitch_deg, roll_deg=a.roll_deg
        )
    return Target(
        reference="lvlh",
        yaw_deg=float(row["yaw_deg"][-1]),
        pitch_deg=float(row["pitch_deg"][-1]),
        roll_deg=float(row["roll_deg"][-1]),
    )


def make_spec(scenario: Scenario, dispersions: Dispersions, plan: Plan) -> CampaignSpec:
    target = dispersions.target or nominal_target(scenario)
    return CampaignSpec(
        scenario_json=scenario.model_dump_json(),
        dispersions_json=dispersions.model_dump_json(),
        samples=plan.per_point,
        seed=plan.seed,
        target_json=target.model_dump_json(),
    )


def chunk_ranges(total: int, size: int) -> list[tuple[int, int]]:
    return [(a, min(a + size, total)) for a in range(0, total, size)]


def chunk_path(out_dir: Path, start: int, stop: int) -> Path:
    return out_dir / CHUNKS / f"{start:09d}-{stop:09d}.parquet"


def _identity(spec: CampaignSpec, total: int, chunk: int) -> dict:
    return {"format": 1, **asdict(spec), "total_samples": total, "chunk_size": chunk}


def _prepare_dir(out_dir: Path, identity: dict, resume: bool) -> dict:
    """The identity the campaign runs under: this one, or on resume the one on disk (which must
    describe the same campaign)."""
    path = out_dir / IDENTITY
    _check_dir(out_dir, resume)
    if resume:
        try:
            old = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            raise CampaignDirError(f"{path} cannot be read ({e})", "file_unreadable") from None
        for key, what in (
            ("scenario_json", "the scenario"),
            ("dispersions_json", "the dispersions"),
            ("samples", "the number of samples"),
            ("total_samples", "the number of samples"),
            ("seed", "the seed"),
            ("target_json", "the target"),
        ):
            if old.get(key) != identity[key]:
                raise CampaignDirError(
                    f"{out_dir} holds another campaign ({what} differs): resume it with the same inputs",
                    "other_campaign",
                    {"differs": what},
                )
        return old
    (out_dir / CHUNKS).mkdir(parents=True, exist_ok=True)
    _write_atomic(path, json.dumps(identity, indent=2) + "\n")
    return identity


def _check_dir(out_dir: Path, resume: bool) -> None:
    """Before any work: a new campaign needs a directory without one, a resumed one its directory."""
    if out_dir.exists() and not out_dir.is_dir():
        raise CampaignDirError(f"{out_dir} is a file, not a directory", "out_is_a_file")
    if resume and not (out_dir / IDENTITY).exists():
        raise CampaignDirError(
            f"{out_dir} holds no campaign to resume (no {IDENTITY}); run without --resume",
            "nothing_to_resume",
        )
    if not resume and ((out_dir / IDENTITY).exists() or (out_dir / CHUNKS).exists()):
        raise CampaignDirError(
            f"{out_dir} already holds a campaign: pass --resume to continue it, or choose another --out",
            "campaign_there",
        )


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


def _save_chunk(out_dir: Path, start: int, stop: int, table: pa.Table) -> None:
    path = chunk_path(out_dir, start, stop)
    tmp = path.with_name(f".{path.name}.tmp")
    pq.write_table(table, tmp, compression="zstd")
    tmp.replace(path)


def _done_chunks(out_dir: Path, ranges: list[tuple[int, int]]) -> set[tuple[int, int]]:
    for stale in (out_dir / CHUNKS).glob(".*.tmp"):  # a write the interruption cut short
        stale.unlink(missing_ok=True)
    done = set()
    for a, b in ranges:
        p = chunk_path(out_dir, a, b)
        if p.exists():
            try:
                if pq.read_metadata(p).num_rows == b - a:
                    done.add((a, b))
            except (OSError, pa.ArrowInvalid):
                p.unlink(missing_ok=True)  # a torn file (the rename makes this rare): run it again
    return done


def saved_samples(out_dir: Path) -> int | None:
    """The samples a campaign's directory holds in complete chunk files (None: no campaign
    there), reading only: what a resume would not run again, however stale the count its last
    progress report left (a server killed between two reports)."""
    try:
        identity = json.loads((Path(out_dir) / IDENTITY).read_text(encoding="utf-8"))
        total, size = int(identity["total_samples"]), int(identity["chunk_size"])
    except (OSError, ValueError, TypeError, KeyError):
        return None
    ranges = set(chunk_ranges(total, size)) if size > 0 and 0 <= total <= 10**9 else set()
    n = 0
    for path in (Path(out_dir) / CHUNKS).glob("*.parquet"):
        try:
            a, b = (int(x) for x in path.stem.split("-"))
            if (a, b) in ranges and pq.read_metadata(path).num_rows == b - a:
                n += b - a
        except (ValueError, OSError, pa.ArrowInvalid):
            continue  # not a chunk, or a torn one: a resume runs it again
    return n


def local_cluster(workers: int | None = None, threads: bool = False):
    """A LocalCluster sized to the machine. Samples that are patches (patches.py) spend most of
    their time in the core's batch, which releases the GIL: they run on one worker of `workers`
    threads inside this process, with no worker process to start. The others, Python-bound, on
    one single-threaded process per core; each process's core batch runs on one thread, so the
    processes, not threads, share out the machine."""
    import logging

    from distributed import LocalCluster

    n = workers or os.cpu_count() or 1
    if threads:
        return LocalCluster(
            n_workers=1,
            threads_per_worker=n,
            processes=False,
            dashboard_address=":0",
            silence_logs=logging.ERROR,
        )
    return LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        # A free port: the scheduler serves HTTP even without the dashboard, and 8787 may be taken.
        dashboard_address=":0",
        silence_logs=logging.ERROR,
        env={"RAYON_NUM_THREADS": "1"},
    )


def run_campaign(
    scenario: Scenario,
    dispersions: Dispersions,
    out_dir: str | Path,
    *,
    samples: int | None = None,
    seed: int | None = None,
    scheduler: str | None = None,
    workers: int | None = None,
    chunk_size: int | None = None,
    resume: bool = False,
    report: bool = True,
    progress: Callable[[int, int], None] | None = None,
    on_chunk: Callable[[int, int], None] | None = None,
    client=None,
    cancel: threading.Event | None = None,
    connect_timeout_s: float = 20.0,
) -> Outcome:
    """Run (or resume) a campaign; `progress(done, total)` counts samples, `on_chunk(start,
    stop)` follows each chunk saved (the tests interrupt and kill workers from it). `cancel`, set
    from another thread (a server's cancel), stops it as a Ctrl-C does: KeyboardInterrupt, within
    50 ms, the cluster's futures cancelled and the chunks saved kept. `connect_timeout_s`: how
    long to try the scheduler (or the local cluster's) before an OSError."""
    started = time.perf_counter()
    out_dir = Path(out_dir)
    plan = build_plan(scenario, dispersions, samples=samples, seed=seed)
    _check_dir(out_dir, resume)
    spec = make_spec(scenario, dispersions, plan)
    total = plan.samples
    # Without a cluster named, samples that are patches run on a LocalCluster of threads in this
    # process; the others, Python-bound, on a LocalCluster of processes (`local_cluster`).
    on_threads = client is None and scheduler is None and spec.patches() is not None
    from distributed import Client, as_completed

    with deferred_interrupt() as interrupted:  # from the cluster's start to its close
        if cancel is not None:
            interrupted = _Either(interrupted, cancel)
        own_cluster = own_client = None
        if client is None:
            own_cluster = None if scheduler else local_cluster(workers, threads=on_threads)
            client = own_client = Client(scheduler or own_cluster, timeout=f"{connect_timeout_s}s")
        try:
            threads = max(1, sum(client.nthreads().values()))
            size = chunk_size or max(
                1, min(MAX_CHUNK, math.ceil(total / (threads * CHUNKS_PER_THREAD)))
            )
            identity = _prepare_dir(out_dir, _identity(spec, total, size), resume)
            size = identity["chunk_size"]  # a resumed campaign keeps its chunks
            ranges = chunk_ranges(total, size)
            done = _done_chunks(out_dir, ranges)
            todo = [r for r in ranges if r not in done]
            finished = sum(b - a for a, b in done)
            if progress:
                progress(finished, total)
            # The spec is a few kB of JSON: it travels with each task, so a restarted worker has it too.
            run = f"{os.getpid()}-{time.time_ns()}"
            token = TOKENS[run] = (
                core().CancelToken()
            )  # chunks on this process's threads stop with us
            futures = {
                client.submit(run_chunk, spec, a, b, run, key=f"impulso-chunk-{run}-{a}"): (a, b)
                for a, b in todo
            }
            try:
                for future in _completed(as_completed(futures), interrupted):
                    a, b = futures[future]
                    try:
                        table = future.result()
                    except (
                        Exception
                    ) as e:  # a bug in a worker, or dask's KilledWorker: say which samples
                        raise ChunkError(
                            f"samples {a} to {b - 1} failed on the cluster ({type(e).__name__}: {e}); the {finished} samples "
                            f"saved in {out_dir} are kept: fix the cause and run again with --resume"
                        ) from e
                    _save_chunk(out_dir, a, b, table)
                    finished += b - a
                    future.release()
                    if progress:
                        progress(finished, total)
                    if on_chunk:
                        on_chunk(a, b)
            except BaseException:
                token.cancel()
                client.cancel(list(futures))
                raise
            finally:
                TOKENS.pop(run, None)
            result = assemble(
                out_dir,
                plan,
                ranges,
                report=report,
                wall_time_s=time.perf_counter() - started,
                samples_run=sum(b - a for a, b in todo),
            )
            return Outcome(
                out_dir, total, len(ranges), len(todo), time.perf_counter() - started, result
            )
        finally:
            if own_client is not None:
                own_client.close()
            if own_cluster is not None:
                own_cluster.close()


class _Either:
    """Two events seen as one by `_completed` (is_set, wait): a Ctrl-C or a cancel."""

    def __init__(self, a: threading.Event, b: threading.Event):
        self.a, self.b = a, b

    def is_set(self) -> bool:
        return self.a.is_set() or self.b.is_set()

    def wait(self, timeout: float) -> None:
        self.b.wait(timeout)  # a Ctrl-C is seen at the next is_set, at most `timeout` later


def _completed(ac, interrupted) -> Iterator:
    """The futures as they finish, polled, so that a Ctrl-C (`interrupted`) is noticed within
    50 ms and raised here rather than inside dask's waiting."""
    while not ac.is_empty():
        if interrupted.is_set():
            raise KeyboardInterrupt
        if ac.has_ready():
            yield next(ac)
        else:
            interrupted.wait(0.05)
    if interrupted.is_set():
        raise KeyboardInterrupt


def assemble(
    out_dir: Path,
    plan: Plan,
    ranges: list[tuple[int, int]],
    *,
    report: bool,
    wall_time_s: float,
    samples_run: int,
) -> dict:
    """samples.parquet, summary.json and mc_report.png from the chunk files."""
    sch = schema(plan)
    tables = [pq.read_table(chunk_path(out_dir, a, b), schema=sch) for a, b in ranges]
    table = pa.concat_tables(tables) if tables else sch.empty_table()
    samples = table.column("sample").to_numpy()
    if len(samples) != plan.samples or not (samples == range(plan.samples)).all():
        raise RuntimeError(
            f"the chunks hold {len(samples)} rows for {plan.samples} samples: a chunk is missing or doubled"
        )
    tmp = out_dir / f".{SAMPLES}.tmp"
    pq.write_table(table, tmp, compression="zstd")
    tmp.replace(out_dir / SAMPLES)
    summary = summarise(table, plan, wall_time_s=wall_time_s, samples_run=samples_run)
    _write_atomic(out_dir / SUMMARY, json.dumps(summary, indent=2, allow_nan=False) + "\n")
    if report:
        from impulso.campaign.mc_report import render_report  # matplotlib on first use

        tmp = out_dir / f".{REPORT}.tmp.png"
        render_report(table, plan, summary, tmp)
        tmp.replace(out_dir / REPORT)
    return summary

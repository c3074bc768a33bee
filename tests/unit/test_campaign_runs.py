"""Campaigns on dask: the same numbers from one process, a one-worker and a two-worker
LocalCluster (other chunk sizes) and a separate scheduler with its own worker processes; a failing
sample recorded; a worker killed mid-campaign losing and doubling nothing; an interrupted
campaign resumed without redoing its saved chunks.

Small and fast: the thesis preset (13 integrator steps a run), a few hundred samples, two
single-threaded worker processes at most."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from impulso import presets
from impulso.campaign import build_plan
from impulso.campaign.chunk import run_chunk
from impulso.campaign.dispersions import dispersions_from_data
from impulso.campaign.errors import CampaignDirError
from impulso.campaign.runner import CHUNKS, local_cluster, make_spec, run_campaign
from impulso.scenario import Scenario

pytestmark = pytest.mark.timeout(120)

DISPERSIONS = {
    "seed": 5,
    "vary": {
        "thrusters.thrust_N": {"normal": {"sigma_pct": 5}},
        "thrusters.misalignment_deg[1]": {"cone": {"half_angle_deg": 0.5}},
        "firings[*].start_s": {"jitter": {"sigma_s": 0.002}},
        "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
    },
    "collect": {"times_s": [2.5], "columns": ["wx_rad_s"]},
}
SAMPLES = 120


@pytest.fixture(scope="module")
def client():
    from distributed import Client

    cluster = local_cluster(2)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def thesis() -> Scenario:
    return presets.get("thesis")


def reference(
    dispersions: dict = DISPERSIONS, samples: int = SAMPLES, scenario: Scenario | None = None
) -> pa.Table:
    """The whole campaign in this process, in one chunk."""
    s = scenario or thesis()
    d = dispersions_from_data(dispersions)
    plan = build_plan(s, d, samples=samples)
    return run_chunk(make_spec(s, d, plan), 0, plan.samples)


def samples_of(out: Path) -> pa.Table:
    return pq.read_table(out / "samples.parquet")


def test_the_same_numbers_from_one_process_and_clusters_of_any_shape(tmp_path, client):
    one = run_campaign(
        thesis(),
        dispersions_from_data(DISPERSIONS),
        tmp_path / "one",
        samples=SAMPLES,
        workers=1,
        chunk_size=7,
        report=False,
    )
    two = run_campaign(
        thesis(),
        dispersions_from_data(DISPERSIONS),
        tmp_path / "two",
        samples=SAMPLES,
        client=client,
        chunk_size=13,
    )
    assert (one.chunks, two.chunks) == (18, 10)
    ref = reference()
    assert samples_of(tmp_path / "one").equals(ref)
    assert samples_of(tmp_path / "two").equals(ref)
    assert ref.column("status").to_pylist() == ["ok"] * SAMPLES
    summary = json.loads((tmp_path / "two" / "summary.json").read_text())
    assert summary["samples"] == SAMPLES and summary["ok"] == SAMPLES and summary["seed"] == 5
    assert (tmp_path / "two" / "mc_report.png").stat().st_size > 10_000
    # The figures are the run's: Δv is the real impulse over the mass (thruster 1's drawn thrust).
    t = ref.to_pandas()
    assert (t["delta_v_gross_m_s"] - t["thrusters.thrust_N[1]"] * 0.05 / 5.0).abs().max() < 1e-15
    # Before the firing a cube keeps its rate (no gyroscopic or gravity-gradient torque).
    assert (t["wx_rad_s@2.5s"] - t["attitude.rate_rad_s[0]"]).abs().max() < 1e-12


def test_a_separate_scheduler_and_workers_give_the_same_numbers(tmp_path):
    """A real `dask scheduler` and `dask worker` (two processes) on 127.0.0.1, started here."""
    bin_dir = Path(sys.executable).parent
    scheduler_file = tmp_path / "scheduler.json"
    env = {**os.environ, "RAYON_NUM_THREADS": "1"}
    procs = [
        subprocess.Popen(
            [
                str(bin_dir / "dask"),
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(scheduler_file),
            ],
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    try:
        for _ in range(300):
            if scheduler_file.exists() and scheduler_file.stat().st_size > 0:
                break
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        procs.append(
            subprocess.Popen(
                [
                    str(bin_dir / "dask"),
                    "worker",
                    address,
                    "--nworkers",
                    "2",
                    "--nthreads",
                    "1",
                    "--no-dashboard",
                    "--host",
                    "127.0.0.1",
                ],
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
        out = tmp_path / "remote"
        outcome = run_campaign(
            thesis(),
            dispersions_from_data(DISPERSIONS),
            out,
            samples=SAMPLES,
            scheduler=address,
            chunk_size=11,
            report=False,
        )
        assert outcome.chunks == 11
        assert samples_of(out).equals(reference())
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_a_failing_sample_is_recorded_with_its_error_and_the_rest_run(tmp_path, client):
    # From 22 km up, below the circular speed (7.89 km/s): a draw slower than about 5.84 km/s
    # falls the 22 km within the 100 s (½ (g − v²/r) t² > 22 km) and stops with ReentryError.
    s = Scenario.model_validate(
        {
            "name": "falling",
            "duration_s": 100,
            "output_step_s": 1,
            "orbit": {"state": {"r_m": [6400000.0, 0, 0], "v_m_s": [0, 4000.0, 0]}},
        }
    )
    d = {"vary": {"orbit.state.v_m_s[1]": {"uniform": {"low": 0.0, "high": 8000.0}}}, "seed": 1}
    outcome = run_campaign(
        s, dispersions_from_data(d), tmp_path / "fall", samples=40, client=client, chunk_size=9
    )
    t = samples_of(tmp_path / "fall").to_pandas()
    failed = t[t.status == "failed"]
    assert len(failed) > 0 and (failed.error.str.startswith("ReentryError: reentry at t =")).all()
    ok = t[t.status == "ok"]
    assert (failed["orbit.state.v_m_s[1]"] < 6000).all() and (
        ok["orbit.state.v_m_s[1]"] > 5600
    ).all()
    assert (
        len(ok) > 0 and ok.error.isna().all() and ok.a_m.notna().all() and failed.a_m.isna().all()
    )
    summary = outcome.summary
    assert (
        summary["failed"] == len(failed)
        and summary["ok"] == len(ok)
        and summary["invalid"] == 40 - len(failed) - len(ok)
    )
    assert {f["sample"] for f in summary["failures"]} == set(t[t.status != "ok"]["sample"])
    assert summary["failure_reasons"] == {"ReentryError": len(failed)}


def test_a_worker_killed_mid_campaign_loses_no_sample_and_doubles_none(tmp_path, client):
    pids = client.run(os.getpid)
    killed: list[int] = []

    def kill_one(start: int, stop: int) -> None:
        if not killed:  # after the first chunk is saved, while the others run
            pid = next(iter(pids.values()))
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    outcome = run_campaign(
        thesis(),
        dispersions_from_data(DISPERSIONS),
        tmp_path / "kill",
        samples=SAMPLES,
        client=client,
        chunk_size=4,
        on_chunk=kill_one,
        report=False,
    )
    assert (
        killed and killed[0] not in client.run(os.getpid).values()
    )  # it died (its nanny starts another)
    t = samples_of(tmp_path / "kill")
    assert t.column("sample").to_pylist() == list(range(SAMPLES))
    assert t.equals(reference())
    assert outcome.chunks == 30 and len(list((tmp_path / "kill" / CHUNKS).iterdir())) == 30


def test_an_interrupted_campaign_resumes_without_redoing_its_saved_chunks(tmp_path, client):
    out = tmp_path / "resume"
    saved: list[tuple[int, int]] = []

    def interrupt(start: int, stop: int) -> None:
        saved.append((start, stop))
        if len(saved) == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(
            thesis(),
            dispersions_from_data(DISPERSIONS),
            out,
            samples=SAMPLES,
            client=client,
            chunk_size=10,
            on_chunk=interrupt,
        )
    files = sorted((out / CHUNKS).glob("*.parquet"))
    assert len(files) == 3 and not (out / "samples.parquet").exists()
    stamps = {f.name: f.stat().st_mtime_ns for f in files}
    # Resuming with other inputs is refused, naming what differs; a new campaign into it too.
    with pytest.raises(CampaignDirError, match="the number of samples differs"):
        run_campaign(
            thesis(),
            dispersions_from_data(DISPERSIONS),
            out,
            samples=SAMPLES + 1,
            client=client,
            resume=True,
        )
    with pytest.raises(CampaignDirError, match="already holds a campaign"):
        run_campaign(
            thesis(), dispersions_from_data(DISPERSIONS), out, samples=SAMPLES, client=client
        )
    rerun: list[tuple[int, int]] = []
    outcome = run_campaign(
        thesis(),
        dispersions_from_data(DISPERSIONS),
        out,
        samples=SAMPLES,
        client=client,
        chunk_size=50,
        resume=True,
        on_chunk=lambda a, b: rerun.append((a, b)),
    )
    assert (
        outcome.chunks == 12 and outcome.computed_chunks == 9
    )  # the campaign's chunk size is kept
    assert not set(rerun) & set(saved[:3])
    assert {
        f.name: f.stat().st_mtime_ns for f in files
    } == stamps  # the saved chunks were not rewritten
    assert samples_of(out).equals(reference())
    assert outcome.summary["samples_run"] == 90


def test_resume_needs_a_campaign_to_resume(tmp_path, client):
    with pytest.raises(CampaignDirError, match="no campaign to resume"):
        run_campaign(
            thesis(),
            dispersions_from_data(DISPERSIONS),
            tmp_path / "none",
            samples=10,
            client=client,
            resume=True,
        )


def _broken_chunk(spec, start, stop, run=None):
    if start == 20:
        raise RuntimeError("a bug in a worker")
    return run_chunk(spec, start, stop, run)


def test_a_chunk_that_raises_stops_the_campaign_naming_its_samples_and_keeps_the_rest(
    tmp_path, monkeypatch
):
    from distributed import Client, LocalCluster

    from impulso.campaign import runner
    from impulso.campaign.errors import ChunkError

    monkeypatch.setattr(runner, "run_chunk", _broken_chunk)
    with (
        LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, dashboard_address=":0"
        ) as cluster,
        Client(cluster) as c,
        pytest.raises(
            ChunkError,
            match=r"samples 20 to 29 failed on the cluster \(RuntimeError: a bug in a worker\).*--resume",
        ),
    ):
        run_campaign(
            thesis(),
            dispersions_from_data(DISPERSIONS),
            tmp_path / "bug",
            samples=60,
            client=c,
            chunk_size=10,
        )
    saved = list((tmp_path / "bug" / CHUNKS).glob("*.parquet"))
    assert "000000020-000000030.parquet" not in {f.name for f in saved}
    assert all(pq.read_metadata(f).num_rows == 10 for f in saved)  # what was saved is whole

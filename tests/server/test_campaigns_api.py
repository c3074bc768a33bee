"""Campaigns through the HTTP API (docs/campaigns.md, "From the web app and the API"): a small
campaign of the thesis preset end to end on a one-worker LocalCluster, its results; cancel
freeing the cluster; 422s naming the body's field; 409 while one runs; a sample's scenario equal
to `impulso mc --sample K`'s; a restart marking a running campaign failed; a real scheduler and
worker (subprocesses on 127.0.0.1) giving the same numbers as the local cluster, and an
unreachable one failing the campaign, not the server."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import yaml
from serverkit import free_port, make_client

from impulso.scenario import Scenario

pytestmark = pytest.mark.timeout(240)

TERMINAL = ("done", "failed", "cancelled")
SAMPLES = 20
DISPERSIONS: dict[str, Any] = {
    "vary": {
        "thrusters.thrust_N": {"normal": {"sigma_pct": 5}},
        "firings[*].start_s": {"jitter": {"sigma_s": 0.002}},
        "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
        "spacecraft.mass_kg": {"uniform": {"low": 4.8, "high": 5.2}},
    },
}
BIN = Path(sys.executable).parent


def thesis(client) -> dict[str, Any]:
    r = client.get("/api/presets/thesis")
    assert r.status_code == 200, r.text
    return r.json()


def body(client, **over: Any) -> dict[str, Any]:
    return {
        "scenario": thesis(client),
        "dispersions": DISPERSIONS,
        "samples": SAMPLES,
        "seed": 7,
        **over,
    }


def start(client, payload: dict[str, Any]) -> str:
    r = client.post("/api/campaigns", json=payload)
    assert r.status_code == 202, r.text
    return r.json()["id"]


def wait(
    client, cid: str, pred=lambda c: c["status"] in TERMINAL, timeout: float = 180.0
) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    while True:
        c = client.get(f"/api/campaigns/{cid}").json()
        if pred(c):
            return c
        assert time.monotonic() < deadline, f"campaign {cid} never got there: {c}"
        time.sleep(0.05)


@pytest.fixture
def one_worker(data_dir):
    with make_client(data_dir, campaign_workers=1) as c:
        yield c


def test_a_small_campaign_end_to_end(one_worker, data_dir):
    c = one_worker
    cid = start(c, body(c))
    events = []
    with c.stream("GET", f"/api/campaigns/{cid}/events") as r:  # progress as the runs stream it
        assert r.status_code == 200
        for line in r.iter_lines():
            if line.startswith("data:"):
                events.append(json.loads(line[5:]))
    assert events[-1]["status"] == "done" and events[-1]["done"] == events[-1]["total"] == SAMPLES
    done = [e["done"] for e in events]
    assert done == sorted(done) and len(set(done)) > 1  # four chunks of five: it moved

    info = wait(c, cid)
    assert info["status"] == "done", info
    assert (
        info["done"] == info["total"] == SAMPLES
        and info["samples_per_s"] > 0
        and info["error"] is None
    )
    assert [x["id"] for x in c.get("/api/campaigns").json()] == [cid]
    assert (
        c.get(f"/api/campaigns/{cid}").json()["dispersions"]["vary"].keys()
        == DISPERSIONS["vary"].keys()
    )

    summary = c.get(f"/api/campaigns/{cid}/summary").json()
    assert summary["samples"] == SAMPLES and summary["ok"] == SAMPLES and summary["seed"] == 7
    # the files are run_campaign's own, under the data directory
    table = pq.read_table(data_dir / "campaigns" / cid / "results" / "samples.parquet")
    assert summary["figures"]["attitude_error_deg"]["mean"] == pytest.approx(
        float(pa.compute.mean(table.column("attitude_error_deg")).as_py()), rel=1e-12
    )

    r = c.get(
        f"/api/campaigns/{cid}/samples",
        params={"columns": "sample,attitude_error_deg,thrusters.thrust_N[1]"},
    )
    assert r.status_code == 200, r.text
    cols = r.json()
    assert (
        cols["columns"] == ["sample", "attitude_error_deg", "thrusters.thrust_N[1]"]
        and cols["rows"] == SAMPLES
    )
    assert cols["data"]["sample"] == list(range(SAMPLES))
    assert cols["data"]["attitude_error_deg"] == table.column("attitude_error_deg").to_pylist()
    everything = c.get(f"/api/campaigns/{cid}/samples").json()
    assert (
        everything["columns"] == table.column_names
        and everything["data"]["status"] == ["ok"] * SAMPLES
    )
    r = c.get(f"/api/campaigns/{cid}/samples", params={"columns": "sample,nope"})
    assert (
        r.status_code == 422
        and r.json()["detail"][0]["field"] == "columns"
        and "nope" in r.json()["detail"][0]["msg"]
    )
    r = c.get(f"/api/campaigns/{cid}/samples", params={"format": "parquet"})
    assert r.status_code == 200 and r.headers["content-type"] == "application/vnd.apache.parquet"
    assert pa.ipc  # the download is the file itself
    import io

    assert pq.read_table(io.BytesIO(r.content)).equals(table)
    r = c.get(f"/api/campaigns/{cid}/report.png")
    assert (
        r.status_code == 200
        and r.headers["content-type"] == "image/png"
        and r.content[:8] == b"\x89PNG\r\n\x1a\n"
    )
    assert c.get("/api/campaigns/nope").status_code == 404


def test_a_sample_scenario_and_the_numbers_are_impulso_mcs(one_worker, tmp_path):
    c = one_worker
    cid = start(c, body(c))  # the scenario exists from the start: no need to wait for the results
    scen_file, disp_file = tmp_path / "thesis.yaml", tmp_path / "dispersions.yaml"
    scen_file.write_text(yaml.safe_dump(thesis(c)))
    disp_file.write_text(
        yaml.safe_dump(DISPERSIONS, sort_keys=False)
    )  # the order of vary: is the draws'
    for k in (0, 13):
        r = c.get(f"/api/campaigns/{cid}/samples/{k}/scenario")
        assert r.status_code == 200, r.text
        cli = subprocess.run(
            [
                str(BIN / "impulso"),
                "mc",
                str(scen_file),
                "--dispersions",
                str(disp_file),
                "--samples",
                str(SAMPLES),
                "--seed",
                "7",
                "--sample",
                str(k),
            ],
            capture_output=True,
            text=True,
            check=True,
        )
        want = Scenario.model_validate(yaml.safe_load(cli.stdout)).model_dump(mode="json")
        assert Scenario.model_validate(r.json()).model_dump(mode="json") == want
        assert r.json()["name"] == f"thesis-sample-{k}"
    assert (
        r.json()["spacecraft"]["mass_kg"] != thesis(c)["spacecraft"]["mass_kg"]
    )  # it is a dispersed copy
    r = c.get(f"/api/campaigns/{cid}/samples/{SAMPLES}/scenario")
    assert r.status_code == 404 and r.json()["detail"][0]["field"] == "k"
    # and the campaign's numbers are impulso mc's with the same inputs
    subprocess.run(
        [
            str(BIN / "impulso"),
            "mc",
            str(scen_file),
            "--dispersions",
            str(disp_file),
            "--samples",
            str(SAMPLES),
            "--seed",
            "7",
            "--workers",
            "1",
            "--no-report",
            "--out",
            str(tmp_path / "mc"),
        ],
        capture_output=True,
        check=True,
    )
    assert wait(c, cid)["status"] == "done"
    cli = pq.read_table(tmp_path / "mc" / "samples.parquet")
    api = c.get(f"/api/campaigns/{cid}/samples").json()
    assert api["columns"] == cli.column_names
    assert api["data"] == {
        name: [None if v != v else v for v in cli.column(name).to_pylist()]
        for name in cli.column_names
    }


def test_cancel_stops_the_futures_and_frees_the_cluster_and_one_campaign_runs_at_a_time(
    one_worker, data_dir
):
    c = one_worker
    long = body(c, samples=20_000)
    cid = start(c, long)
    r = c.post("/api/campaigns", json=body(c))
    assert r.status_code == 409, r.text
    assert r.json()["detail"][0]["type"] == "busy" and cid in r.json()["detail"][0]["msg"]
    wait(c, cid, lambda x: x["status"] == "running" and x["done"] > 0)
    t0 = time.monotonic()
    r = c.post(f"/api/campaigns/{cid}/cancel")
    assert r.status_code == 200, r.text
    assert (
        r.json()["status"] == "cancelled"
        and 0 < r.json()["done"] < 20_000
        and r.json()["error"] is None
    )
    assert time.monotonic() - t0 < 30
    # the cluster is gone (its worker processes too), the saved chunks stay, and the slot is free
    import psutil

    assert not [
        p
        for p in psutil.Process().children(recursive=True)
        if "distributed" in " ".join(p.cmdline())
    ]
    assert list((data_dir / "campaigns" / cid / "results" / "chunks").glob("*.parquet"))
    assert c.get(f"/api/campaigns/{cid}/summary").status_code == 409
    again = start(c, body(c))
    assert wait(c, again)["status"] == "done"


@pytest.mark.parametrize(
    "change, field, words",
    [
        ({"samples": 20_001}, "samples", "at most 20,000"),
        ({"samples": 0}, "samples", "at least 1"),
        ({"seed": -1}, "seed", "at least 0"),
        ({"seed": 2**63}, "seed", "less than 2**63"),
        ({"samples": "20"}, "samples", "integer"),
        (
            {"dispersions": {"vary": {"spacecraft.mas_kg": {"normal": {"sigma": 0.1}}}}},
            "dispersions.vary.spacecraft.mas_kg",
            "mas_kg",
        ),
        (
            {"dispersions": {"vary": {"firings[3].start_s": {"jitter": {"sigma_s": 0.1}}}}},
            "dispersions.vary.firings[3].start_s",
            "index 3",
        ),
        (
            {"dispersions": {"vary": {"spacecraft.mass_kg": {"normal": {"sigma": -1}}}}},
            "dispersions.vary.spacecraft.mass_kg.normal.sigma",
            "",
        ),
        ({"dispersions": {"vary": {}}}, "dispersions.vary", "nothing to vary"),
        (
            {"dispersions": {"grid": {"firings[0].end_s": [5.1, 5.2]}}, "samples": 10_001},
            "samples",
            "20,000",
        ),
        (
            {"dispersions": {"vary": {"spacecraft.mass_kg": {"uniform": {"low": -2, "high": -1}}}}},
            "dispersions.vary",
            "invalid scenario",
        ),
        ({"bogus": 1}, "bogus", "unknown field"),
    ],
)
def test_invalid_campaigns_are_422s_naming_the_field(one_worker, change, field, words):
    c = one_worker
    r = c.post("/api/campaigns", json=body(c, **change))
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert any(d["field"] == field and words in d["msg"] for d in detail), detail
    assert all(
        {"loc", "field", "msg", "type"} <= d.keys() and d["loc"][0] == "body" for d in detail
    )


def test_an_invalid_scenario_is_named_under_scenario_as_post_runs_names_it(one_worker):
    c = one_worker
    sc = thesis(c)
    sc["firings"][0]["end_s"] = 4.0
    runs = c.post("/api/runs", json=sc).json()["detail"]
    r = c.post("/api/campaigns", json=body(c, scenario=sc))
    assert r.status_code == 422
    detail = r.json()["detail"]
    assert [d["field"] for d in detail] == [f"scenario.{d['field']}" for d in runs]
    assert [d["msg"] for d in detail] == [d["msg"] for d in runs] and [
        d["code"] for d in detail
    ] == [d["code"] for d in runs]
    assert detail[0]["loc"][:2] == ["body", "scenario"]
    r = c.post("/api/campaigns", json={"dispersions": DISPERSIONS})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "scenario"
    assert c.get("/api/campaigns").json() == []


def test_a_restart_marks_a_running_campaign_failed_keeping_its_chunks(data_dir):
    folder = data_dir / "campaigns" / "c0ffee"
    folder.mkdir(parents=True)
    (folder / "campaign.record.json").write_text(
        json.dumps(
            {
                "id": "c0ffee",
                "name": "thesis",
                "request": {"scenario": {}, "dispersions": {}, "samples": 5, "seed": 0},
                "total": 5,
                "status": "running",
                "done": 2,
                "created_at": 1.0,
            }
        )
    )
    with make_client(data_dir) as c:
        info = c.get("/api/campaigns/c0ffee").json()
        assert (
            info["status"] == "failed"
            and "interrupted" in info["error"]
            and "--resume" in info["error"]
        )
        assert info["done"] == 2
    assert json.loads((folder / "campaign.record.json").read_text())["status"] == "failed"


def test_a_server_stopped_mid_campaign_records_it_interrupted(data_dir):
    with make_client(data_dir, campaign_workers=1) as c:
        cid = start(c, body(c, samples=20_000))
        wait(c, cid, lambda x: x["status"] == "running" and x["done"] > 0)
    with make_client(
        data_dir
    ) as c:  # the first server's shutdown stopped the campaign and freed its cluster
        info = c.get(f"/api/campaigns/{cid}").json()
        assert (
            info["status"] == "failed"
            and info["error"].startswith("interrupted")
            and 0 < info["done"] < 20_000
        ), info
        assert start(c, body(c, samples=2))  # and the slot is free


def test_the_rules_carry_their_codes_for_the_page(one_worker):
    c = one_worker
    detail = c.post("/api/campaigns", json=body(c, samples=20_001, seed=1.5, extra=1)).json()[
        "detail"
    ]
    by_field = {d["field"]: d for d in detail}
    assert by_field["samples"]["code"] == "less_than_equal" and by_field["samples"]["params"] == {
        "limit": 20_000
    }
    assert (
        by_field["seed"]["code"] == "not_an_integer"
        and by_field["extra"]["code"] == "unknown_field"
    )
    detail = c.post("/api/campaigns", json={"scenario": thesis(c)}).json()["detail"]
    assert [(d["field"], d["code"]) for d in detail] == [("dispersions", "required")]


def _scheduler(tmp_path: Path):
    """A `dask scheduler` and one single-threaded `dask worker` on 127.0.0.1: (address, processes)."""
    env = {**os.environ, "RAYON_NUM_THREADS": "1"}
    file = tmp_path / "scheduler.json"
    procs = [
        subprocess.Popen(
            [
                str(BIN / "dask"),
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(file),
            ],
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    deadline = time.monotonic() + 60
    while not (file.exists() and file.stat().st_size > 0):
        assert time.monotonic() < deadline and procs[0].poll() is None, (
            "the scheduler did not start"
        )
        time.sleep(0.1)
    address = json.loads(file.read_text())["address"]
    procs.append(
        subprocess.Popen(
            [
                str(BIN / "dask"),
                "worker",
                address,
                "--nworkers",
                "1",
                "--nthreads",
                "1",
                "--no-dashboard",
            ],
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    )
    from distributed import Client

    with Client(address, timeout="30s") as probe:
        probe.wait_for_workers(1, timeout=60)
    return address, procs


def test_serve_with_a_scheduler_runs_the_campaign_there_with_the_same_numbers(tmp_path):
    address, procs = _scheduler(tmp_path)
    try:
        with make_client(tmp_path / "remote", app_kwargs={"scheduler": address}) as c:
            cid = start(c, body(c))
            info = wait(c, cid)
            assert info["status"] == "done" and info["cluster"] == address, info
            remote = c.get(f"/api/campaigns/{cid}/samples").json()["data"]
            from distributed import Client

            with Client(
                address, timeout="10s"
            ) as probe:  # the server's client is gone; the cluster is not
                assert len(probe.scheduler_info()["workers"]) == 1
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(30)
    with make_client(tmp_path / "local", campaign_workers=1) as c:
        cid = start(c, body(c))
        assert wait(c, cid)["cluster"] == "local"
        local = c.get(f"/api/campaigns/{cid}/samples").json()["data"]
    assert local == remote  # every realised value and figure, bit for bit


def test_an_unreachable_scheduler_fails_the_campaign_not_the_server(tmp_path):
    address = f"tcp://127.0.0.1:{free_port()}"
    with make_client(
        tmp_path / "data", app_kwargs={"scheduler": address}, campaign_connect_timeout_s=1.0
    ) as c:
        cid = start(c, body(c))
        info = wait(c, cid, timeout=60)
        assert (
            info["status"] == "failed"
            and address in info["error"]
            and "cannot be reached" in info["error"]
        ), info
        assert c.get("/api/health").status_code == 200


@pytest.mark.parametrize(
    "address", ["localhost:8786", "tcp://", "tcp://host", "tcp://host:99999", "tcp://h:x"]
)
def test_serve_with_a_bad_scheduler_address_exits_2_naming_it(address, tmp_path):
    r = subprocess.run(
        [
            str(BIN / "impulso"),
            "serve",
            "--no-build",
            "--data-dir",
            str(tmp_path),
            "--port",
            str(free_port()),
            "--scheduler",
            address,
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2, r.stderr
    assert "--scheduler" in r.stderr and address in r.stderr


def test_without_dask_a_campaign_is_a_503_saying_what_to_install(one_worker, monkeypatch):
    from impulso.errors import MissingExtraError
    from impulso.server import campaigns_api

    def missing(extra):
        raise MissingExtraError(
            "campaigns needs 'dask', which is not installed: pip install 'impulso[campaign]'",
            extra,
            "dask",
        )

    monkeypatch.setattr(campaigns_api, "require", missing)
    r = one_worker.post("/api/campaigns", json=body(one_worker))
    assert r.status_code == 503 and "impulso[campaign]" in r.json()["detail"][0]["msg"], r.text
    assert one_worker.get("/api/campaigns").json() == []


def test_a_cancelled_campaign_resumes_to_the_numbers_of_one_never_stopped(one_worker, data_dir):
    c = one_worker
    cid = start(c, body(c, samples=600))  # four chunks of 150 on one worker
    wait(c, cid, lambda x: x["done"] > 0)
    stopped = c.post(f"/api/campaigns/{cid}/cancel").json()
    assert stopped["status"] == "cancelled" and 0 < stopped["done"] < 600, stopped
    chunk_dir = data_dir / "campaigns" / cid / "results" / "chunks"
    saved = {p.name: p.stat().st_mtime_ns for p in chunk_dir.glob("*.parquet")}
    assert c.post(f"/api/campaigns/{cid}/resume").status_code == 202
    assert c.post(f"/api/campaigns/{cid}/resume").status_code == 409  # running: nothing to resume
    info = wait(c, cid)
    assert info["status"] == "done" and info["done"] == 600 and info["error"] is None, info
    again = c.post(f"/api/campaigns/{cid}/resume")
    assert (
        again.status_code == 409
        and "only a failed or cancelled one resumes" in again.json()["detail"][0]["msg"]
    )
    resumed = c.get(f"/api/campaigns/{cid}/samples").json()["data"]
    chunks = {p.name: p.stat().st_mtime_ns for p in chunk_dir.glob("*.parquet")}
    assert set(saved) < set(chunks) and all(
        chunks[k] == t for k, t in saved.items()
    )  # kept, not written again
    fresh = start(c, body(c, samples=600))
    assert wait(c, fresh)["status"] == "done"
    assert c.get(f"/api/campaigns/{fresh}/samples").json()["data"] == resumed

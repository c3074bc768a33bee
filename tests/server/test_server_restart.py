"""Runs survive a restart; a run that was running when the server died is marked failed."""

from __future__ import annotations

import signal
import time

import httpx
from serverkit import free_port, make_client, slow, start_server, submit, wait_for, wait_terminal

from impulso.store import Store


def test_killed_server_marks_running_run_failed(tmp_path, thesis):
    data = tmp_path / "data"
    port = _start_port = free_port()
    proc = start_server(data, port)
    base = f"http://127.0.0.1:{port}"
    try:
        done = httpx.post(f"{base}/api/runs", json=thesis).json()["id"]
        deadline = time.monotonic() + 30
        while httpx.get(f"{base}/api/runs/{done}").json()["status"] != "done":
            assert time.monotonic() < deadline
            time.sleep(0.05)
        running = httpx.post(f"{base}/api/runs", json=slow(thesis, 30.0)).json()["id"]
        while httpx.get(f"{base}/api/runs/{running}").json()["status"] != "running":
            assert time.monotonic() < deadline
            time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGKILL)  # a crash: no shutdown code runs
        proc.wait(10)
    assert _start_port == port
    proc = start_server(data, port)
    try:
        runs = {r["id"]: r for r in httpx.get(f"{base}/api/runs").json()}
        assert runs[done]["status"] == "done"
        assert runs[running]["status"] == "failed"
        assert "interrupted" in runs[running]["error"] and "server stopped" in runs[running]["error"]
        summary = httpx.get(f"{base}/api/runs/{done}/summary")
        assert summary.status_code == 200 and summary.json()["delta_v_m_s"] > 0
        ts = httpx.get(f"{base}/api/runs/{done}/timeseries", params={"columns": "t_s"}).json()
        assert ts["total_rows"] == 1001
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(10)


def test_restart_in_process(tmp_path, thesis):
    data = tmp_path / "data"
    with make_client(data) as c:
        kept = submit(c, thesis)
        wait_terminal(c, kept)
        c.patch(f"/api/runs/{kept}", json={"name": "kept"})
    with make_client(data) as c:
        run = c.get(f"/api/runs/{kept}").json()
        assert run["name"] == "kept" and run["status"] == "done"
        assert c.get(f"/api/runs/{kept}/timeseries", params={"format": "parquet"}).status_code == 200


def test_graceful_shutdown_fails_active_runs_with_reason(tmp_path, thesis):
    data = tmp_path / "data"
    with make_client(data) as c:
        run_id = submit(c, slow(thesis, 30.0))
        wait_for(c, run_id, lambda r: r["status"] == "running")
    rec = Store(data).get(run_id)
    assert rec.status == "failed" and "interrupted" in rec.error


def test_store_recover_marks_queued_and_running(tmp_path):
    store = Store(tmp_path)
    a = store.create({"name": "a"})
    b = store.create({"name": "b"})
    c = store.create({"name": "c"})
    store.set_status(b.id, "running", progress=0.3)
    store.set_status(c.id, "done", progress=1.0)
    assert sorted(Store(tmp_path).recover()) == sorted([a.id, b.id])
    again = Store(tmp_path)
    assert again.get(a.id).status == "failed" and "queued" in again.get(a.id).error
    assert again.get(b.id).status == "failed" and "running" in again.get(b.id).error
    assert again.get(c.id).status == "done" and again.get(c.id).error is None

"""Runs survive a restart; a run that was running when the server died is marked failed, one that
was queued runs when the next server starts."""

from __future__ import annotations

import signal
import sqlite3
import time

import httpx
from serverkit import free_port, make_client, slow, start_server, submit, wait_for, wait_terminal

from impulso.server.store import Store


def test_killed_server_marks_running_run_failed(tmp_path, thesis):
    data = tmp_path / "served"  # not the data_dir of the client fixture: that one is locked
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
        assert (
            "interrupted" in runs[running]["error"] and "server stopped" in runs[running]["error"]
        )
        summary = httpx.get(f"{base}/api/runs/{done}/summary")
        assert summary.status_code == 200 and summary.json()["delta_v_m_s"] > 0
        ts = httpx.get(f"{base}/api/runs/{done}/timeseries", params={"columns": "t_s"}).json()
        assert ts["total_rows"] == 1001
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(10)


def test_restart_in_process(tmp_path, thesis):
    data = tmp_path / "served"  # not the data_dir of the client fixture: that one is locked
    with make_client(data) as c:
        kept = submit(c, thesis)
        wait_terminal(c, kept)
        c.patch(f"/api/runs/{kept}", json={"name": "kept"})
    with make_client(data) as c:
        run = c.get(f"/api/runs/{kept}").json()
        assert run["name"] == "kept" and run["status"] == "done"
        assert (
            c.get(f"/api/runs/{kept}/timeseries", params={"format": "parquet"}).status_code == 200
        )


def test_graceful_shutdown_fails_active_runs_with_reason(tmp_path, thesis):
    data = tmp_path / "served"  # not the data_dir of the client fixture: that one is locked
    with make_client(data) as c:
        run_id = submit(c, slow(thesis, 30.0))
        wait_for(c, run_id, lambda r: r["status"] == "running")
    rec = Store(data).get(run_id)
    assert rec.status == "failed" and "interrupted" in rec.error


def test_store_recover_fails_running_keeps_queued_and_removes_partial_files(tmp_path):
    store = Store(tmp_path)
    a = store.create({"name": "a"})
    b = store.create({"name": "b"})
    c = store.create({"name": "c"})
    store.set_status(b.id, "running", progress=0.3)
    store.set_status(c.id, "done", progress=1.0)
    folder = store.run_dir(c.id, create=True)
    (folder / "summary.json").write_text("{}")
    (folder / "timeseries.parquet.tmp").write_bytes(b"half")
    (folder / "timeseries.csv.tmp").write_bytes(b"half")
    (tmp_path / "report-tmp-x1y2").mkdir()
    (tmp_path / "report-tmp-x1y2" / "report.png").write_bytes(b"half")
    store.close()
    recovery = Store(tmp_path).recover()
    assert (
        recovery.failed == [b.id]
        and [r.id for r in recovery.queued] == [a.id]
        and recovery.removed == 3
    )
    again = Store(tmp_path)
    assert again.get(a.id).status == "queued"
    assert again.get(b.id).status == "failed" and "running" in again.get(b.id).error
    assert again.get(c.id).status == "done" and again.get(c.id).error is None
    assert sorted(p.name for p in folder.iterdir()) == ["summary.json"]
    assert not (tmp_path / "report-tmp-x1y2").exists()


def test_queued_runs_are_submitted_again(tmp_path, thesis):
    data = tmp_path / "served"
    with make_client(data, workers=1) as c:
        first = submit(c, slow(thesis, 20.0))
        queued = [submit(c, {**thesis, "name": f"q{k}"}) for k in range(2)]
        wait_for(c, first, lambda r: r["status"] == "running")
    store = Store(data)
    assert store.get(first).status == "failed" and "interrupted" in store.get(first).error
    assert [store.get(q).status for q in queued] == ["queued", "queued"]
    bad = store.create({**thesis, "name": "too long", "duration_s": 500.0})
    store.close()
    with make_client(data, max_duration_s=100.0) as c:
        for q in queued:
            run = wait_terminal(c, q)
            assert run["status"] == "done" and run["progress"] == 1.0, run
        run = c.get(f"/api/runs/{bad.id}").json()
        assert (
            run["status"] == "failed"
            and "duration_s" in run["error"]
            and "submit it again" in run["error"]
        ), run


def test_server_starts_on_a_full_disk(tmp_path, monkeypatch):
    data = tmp_path / "served"
    store = Store(data)
    rec = store.create({"name": "left running"})
    store.set_status(rec.id, "running")
    store.close()

    def full(self):
        raise sqlite3.OperationalError("database or disk is full")

    monkeypatch.setattr(Store, "recover", full)
    with make_client(data) as c:
        assert c.get("/api/health").status_code == 200
        assert c.delete(f"/api/runs/{rec.id}").status_code == 204

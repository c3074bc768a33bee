"""Progress as server-sent events; cancel and delete mid-run."""

from __future__ import annotations

import json

from serverkit import slow, submit, wait_for, wait_terminal


def _events(client, run_id):
    events = []
    with client.stream("GET", f"/api/runs/{run_id}/events") as r:
        assert r.status_code == 200
        assert r.headers["content-type"].startswith("text/event-stream")
        name = None
        for line in r.iter_lines():
            if line.startswith("event:"):
                name = line.split(":", 1)[1].strip()
            elif line.startswith("data:"):
                events.append((name, json.loads(line.split(":", 1)[1])))
    return events


def test_progress_events_reach_done(client, thesis):
    run_id = submit(client, slow(thesis, 1.0))
    events = _events(client, run_id)
    assert all(name == "progress" for name, _ in events)
    progress = [e["progress"] for _, e in events]
    assert progress == sorted(progress), "progress never goes back"
    assert events[-1][1]["status"] == "done" and progress[-1] == 1.0
    running = [e for _, e in events if e["status"] == "running"]
    assert len(running) >= 3 and any(0 < e["progress"] < 1 for e in running), events
    # a finished run's stream says where it ended, once, and closes
    again = _events(client, run_id)
    assert [e["status"] for _, e in again] == ["done"]


def test_cancel_mid_run(client, thesis):
    run_id = submit(client, slow(thesis, 20.0))
    wait_for(client, run_id, lambda r: r["status"] == "running" and r["progress"] > 0)
    r = client.post(f"/api/runs/{run_id}/cancel")
    assert r.status_code == 200
    run = wait_terminal(client, run_id, timeout=10)
    assert run["status"] == "cancelled" and run["progress"] < 0.5
    assert run["error"] is None  # a cancel is no error: the status says it
    assert client.get(f"/api/runs/{run_id}/summary").status_code == 409
    # it stays in the history, and the pool is free for the next run
    assert client.get("/api/runs").json()[0]["status"] == "cancelled"
    nxt = submit(client, thesis)
    assert wait_terminal(client, nxt)["status"] == "done"


def test_delete_cancels_then_deletes(client, thesis):
    run_id = submit(client, slow(thesis, 20.0))
    wait_for(client, run_id, lambda r: r["status"] == "running")
    assert client.delete(f"/api/runs/{run_id}").status_code == 204
    assert client.get(f"/api/runs/{run_id}").status_code == 404
    assert client.get("/api/health").json()["active_runs"] == 0


def test_cancel_a_queued_run(tmp_path, thesis):
    from serverkit import make_client

    with make_client(tmp_path / "d", workers=1) as c:
        first = submit(c, slow(thesis, 20.0))
        queued = submit(c, thesis)
        assert c.get(f"/api/runs/{queued}").json()["status"] == "queued"
        assert c.post(f"/api/runs/{queued}/cancel").json()["status"] == "cancelled"
        assert c.get(f"/api/runs/{queued}").json()["error"] is None
        c.post(f"/api/runs/{first}/cancel")
        assert wait_terminal(c, first)["status"] == "cancelled"

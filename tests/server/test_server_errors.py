"""Every error answer has one shape and names the field or the reason; none leaks a traceback;
a full disk is a 507, and a run can still be deleted on it."""

from __future__ import annotations

import sqlite3

from serverkit import slow, submit, wait_terminal

from impulso.server import api, runner


def _entry(r, status):
    assert r.status_code == status, (r.status_code, r.text)
    assert r.headers["content-type"].startswith("application/json")
    detail = r.json()["detail"]
    assert isinstance(detail, list) and detail, r.text
    entry = detail[0]
    assert set(entry) >= {"loc", "field", "msg", "type"} and entry["msg"], entry
    assert "Traceback" not in r.text and 'File "' not in r.text
    return entry


def test_4xx_share_the_shape_of_422(client, thesis):
    missing = "0" * 32
    e = _entry(client.get(f"/api/runs/{missing}"), 404)
    assert e["field"] == "run_id" and e["type"] == "not_found" and missing in e["msg"]
    e = _entry(client.get("/api/presets/nope"), 404)
    assert e["field"] == "name" and "thesis" in e["msg"]
    e = _entry(client.get("/api/no-such-route"), 404)
    assert "/api/no-such-route" in e["msg"]
    e = _entry(client.put("/api/health"), 405)
    assert "PUT" in e["msg"]
    e = _entry(client.get("/api/runs", params={"limit": "many"}), 422)
    assert e["field"] == "limit"
    run_id = submit(client, slow(thesis, 1.0))
    r = client.get(f"/api/runs/{run_id}/summary")
    if r.status_code == 409:  # not done yet
        assert _entry(r, 409)["type"] == "conflict"
    wait_terminal(client, run_id)


def test_unexpected_exception_is_a_json_500(client, monkeypatch):
    def broken() -> str:
        raise RuntimeError("version table unreadable")

    monkeypatch.setattr(api, "_version", broken)
    e = _entry(client.get("/api/health"), 500)
    assert (
        e["type"] == "internal"
        and "RuntimeError" in e["msg"]
        and "version table unreadable" in e["msg"]
    )
    monkeypatch.undo()
    assert client.get("/api/health").status_code == 200


def test_disk_full_on_post_is_507(client, thesis, monkeypatch):
    store = client.app.state.store

    def full(*args, **kwargs):
        raise sqlite3.OperationalError("database or disk is full")

    monkeypatch.setattr(store, "create", full)
    e = _entry(client.post("/api/runs", json=thesis), 507)
    assert e["type"] == "disk_full" and "full" in e["msg"] and "delete" in e["msg"]
    _entry(client.post("/api/compare", json=thesis), 507)
    assert client.get("/api/health").json()["active_runs"] == 0
    monkeypatch.undo()
    assert wait_terminal(client, submit(client, thesis))["status"] == "done"


def test_disk_full_while_saving_results_fails_the_run(client, thesis, monkeypatch):
    def no_space(self, run_id, result):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(runner.RunManager, "_save", no_space)
    run = wait_terminal(client, submit(client, thesis))
    assert (
        run["status"] == "failed" and "disk" in run["error"] and "No space left" in run["error"]
    ), run
    assert client.get("/api/health").json()["active_runs"] == 0


class _FullDisk:
    """The store's SQLite connection on a full disk: writes fail, reads work; a DELETE works
    once the store has given up its reserve file (which is what frees the space)."""

    def __init__(self, db, reserve):
        self._db, self._reserve = db, reserve
        self._had_reserve = reserve.exists()

    def execute(self, sql, *args):
        verb = sql.lstrip().split()[0].upper()
        freed = self._had_reserve and not self._reserve.exists()
        if verb in ("INSERT", "UPDATE") or (verb == "DELETE" and not freed):
            raise sqlite3.OperationalError("database or disk is full")
        return self._db.execute(sql, *args)

    def __getattr__(self, name):
        return getattr(self._db, name)


def test_delete_works_on_a_full_disk(client, thesis, monkeypatch):
    store = client.app.state.store
    done = submit(client, thesis)
    assert wait_terminal(client, done)["status"] == "done"
    cancelled = submit(client, slow(thesis, 20.0))
    client.post(f"/api/runs/{cancelled}/cancel")
    assert wait_terminal(client, cancelled)["status"] == "cancelled"
    folder = store.run_dir(done)
    assert folder.is_dir()

    monkeypatch.setattr(store, "_db", _FullDisk(store._db, store.reserve_path))
    _entry(client.post("/api/runs", json=thesis), 507)
    _entry(client.patch(f"/api/runs/{done}", json={"name": "renamed"}), 507)
    assert client.delete(f"/api/runs/{done}").status_code == 204
    assert not folder.exists()
    assert client.delete(f"/api/runs/{cancelled}").status_code == 204
    assert client.get(f"/api/runs/{done}").status_code == 404
    assert client.get(f"/api/runs/{cancelled}").status_code == 404
    assert client.get("/api/runs").json() == []


def test_arithmetic_error_while_validating_is_a_422(client, thesis, monkeypatch):
    # e.g. an epoch whose conversion to UTC overflows the year range: the input's fault
    from impulso.scenario import Scenario

    def overflow(cls, *args, **kwargs):
        raise OverflowError("date value out of range")

    monkeypatch.setattr(Scenario, "model_validate_json", classmethod(overflow))
    for path in ("/api/runs", "/api/scenarios/validate", "/api/compare"):
        e = _entry(client.post(path, json=thesis), 422)
        assert e["type"] == "out_of_range" and "date value out of range" in e["msg"], e
    monkeypatch.undo()
    monkeypatch.setattr(Scenario, "compile", lambda self: 1 / 0)
    e = _entry(client.post("/api/scenarios/validate", json=thesis), 422)
    assert "ZeroDivisionError" in e["msg"]


def test_compare_is_all_or_nothing(client, thesis, monkeypatch):
    store = client.app.state.store
    real = store.create
    calls = []

    def second_fails(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise sqlite3.OperationalError("database or disk is full")
        return real(*args, **kwargs)

    monkeypatch.setattr(store, "create", second_fails)
    _entry(client.post("/api/compare", json=thesis), 507)
    assert client.get("/api/runs").json() == []
    assert client.get("/api/health").json()["active_runs"] == 0

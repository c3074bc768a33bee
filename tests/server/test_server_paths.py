"""Downloads cannot leave the data directory, whatever the id or path asks for."""

from __future__ import annotations

import pytest

from impulso.server.store import Store


@pytest.mark.parametrize(
    "path",
    [
        "/api/runs/..%2F..%2Fimpulso.sqlite3/summary",
        "/api/runs/../../impulso.sqlite3",
        "/api/runs/%2e%2e/timeseries?format=parquet",
        "/api/runs/..%2Fruns/timeseries?format=csv",
        "/api/runs/%2Fetc%2Fpasswd/summary",
        "/api/runs/" + "a" * 31 + "%00/summary",
        "/../impulso.sqlite3",
        "/%2e%2e/impulso.sqlite3",
        "/runs/",
    ],
)
def test_no_escape(client, thesis, path):
    client.post("/api/runs", json=thesis)
    r = client.get(path)
    assert r.status_code in (404, 405, 422), (path, r.status_code)
    assert b"SQLite" not in r.content and b"root:" not in r.content


def test_store_paths(tmp_path):
    store = Store(tmp_path)
    rec = store.create({"name": "x"})
    assert store.result_file(rec.id, "summary.json") is None
    (store.run_dir(rec.id, create=True) / "summary.json").write_text("{}")
    assert store.result_file(rec.id, "summary.json") is not None
    for name in ("../impulso.sqlite3", "/etc/passwd", "..", "summary.json/../../impulso.sqlite3"):
        assert store.result_file(rec.id, name) is None
    for bad in ("..", "../" + rec.id, rec.id + "/..", rec.id.upper(), ""):
        assert store.result_file(bad, "summary.json") is None
        with pytest.raises(KeyError):
            store.run_dir(bad)

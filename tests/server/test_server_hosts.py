"""DNS rebinding and cross-site requests: only the server's own host names are answered, and a
state-changing request from a foreign page is refused."""

from __future__ import annotations

import pytest
from serverkit import make_client, submit, wait_terminal

from impulso.server.hosts import allowed_hosts, host_of


def _detail(r, status, field):
    assert r.status_code == status, (r.status_code, r.text)
    e = r.json()["detail"][0]
    assert e["field"] == field and e["msg"], e
    return e


def test_foreign_host_is_refused(client, thesis):
    run_id = submit(client, thesis)
    wait_terminal(client, run_id)
    evil = {"host": "evil.example.com"}
    e = _detail(client.delete(f"/api/runs/{run_id}", headers=evil), 400, "host")
    assert "--allow-host evil.example.com" in e["msg"]
    _detail(client.get("/api/runs", headers=evil), 400, "host")
    _detail(client.get("/api/health", headers={"host": "evil.example.com:8000"}), 400, "host")
    assert client.get(f"/api/runs/{run_id}").status_code == 200  # still there
    for host in (
        "localhost",
        "localhost:8000",
        "127.0.0.1:1234",
        "[::1]:8000",
        "[::1]",
        "LOCALHOST.",
    ):
        assert client.get("/api/health", headers={"host": host}).status_code == 200, host


@pytest.mark.parametrize("method", ["POST", "DELETE", "PATCH"])
def test_foreign_origin_cannot_change_state(client, thesis, method):
    run_id = submit(client, thesis)
    wait_terminal(client, run_id)
    path = "/api/runs" if method == "POST" else f"/api/runs/{run_id}"
    body = thesis if method == "POST" else ({"name": "x"} if method == "PATCH" else None)
    for origin in ("https://evil.example.com", "null", "http://127.0.0.1.evil.example.com"):
        r = client.request(method, path, json=body, headers={"origin": origin})
        e = _detail(r, 403, "origin")
        assert origin in e["msg"]
    # the page itself, and the Vite dev server's page (another port of localhost), may
    ok = client.request(method, path, json=body, headers={"origin": "http://localhost:5173"})
    assert ok.status_code in (200, 202, 204), ok.text
    # reading needs no Origin check: a browser keeps a foreign page from seeing the answer
    assert (
        client.get("/api/runs", headers={"origin": "https://evil.example.com"}).status_code == 200
    )


def test_allow_host(tmp_path, thesis):
    with make_client(tmp_path / "d", app_kwargs={"allow_hosts": ["sat.lan"]}) as c:
        assert c.get("/api/health", headers={"host": "sat.lan:8000"}).status_code == 200
        assert (
            c.post(
                "/api/runs",
                json=thesis,
                headers={"host": "sat.lan", "origin": "http://sat.lan:8000"},
            ).status_code
            == 202
        )
        assert c.get("/api/health", headers={"host": "other.lan"}).status_code == 400
    with make_client(tmp_path / "e", app_kwargs={"allow_hosts": ["*"]}) as c:
        assert c.get("/api/health", headers={"host": "anything.example"}).status_code == 200


def test_allowed_names():
    assert allowed_hosts("0.0.0.0") == {"localhost", "127.0.0.1", "::1"}
    assert "192.168.1.5" in allowed_hosts("192.168.1.5")
    assert "sat.lan" in allowed_hosts("::", ["Sat.Lan"])
    assert [host_of(h) for h in ("[::1]:80", "a.b:1", "a.b", "[fe80::1]", "")] == [
        "::1",
        "a.b",
        "a.b",
        "fe80::1",
        "",
    ]

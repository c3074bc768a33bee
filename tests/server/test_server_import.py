"""POST /api/scenarios/import: parsed off the event loop, and bounded in size, lines, depth and
alias expansion, each with its own answer."""

from __future__ import annotations

import threading
import time

import httpx
import pytest
from serverkit import make_client

from impulso import presets

YAML = {"content-type": "application/yaml"}


def _big_file(firings: int = 9900) -> bytes:
    """The thesis preset with many firings, each with a misspelt key: near the 1 MB body limit,
    seconds of YAML parsing, then a 422."""
    rows = [
        f"- {{thruster: {1 + k % 8}, start_s: {0.001 * k:.3f}, end_s: {0.001 * k + 0.0005:.4f}, "
        f"note_padding_field_x: {k}}}"
        for k in range(firings)
    ]
    text = presets.text("thesis")
    one = "firings:\n- {thruster: 1, start_s: 5.0, end_s: 5.05}\n"
    assert one in text
    return text.replace(one, "firings:\n" + "\n".join(rows) + "\n").encode()


def test_health_answers_while_big_files_are_parsed(client):
    body = _big_file()
    assert 600_000 < len(body) < 1_000_000
    results: list[tuple[int, float]] = []

    def post() -> None:
        with httpx.Client(base_url=str(client.base_url), timeout=120) as c:
            r = c.post("/api/scenarios/import", content=body, headers=YAML)
            results.append((r.status_code, time.monotonic()))

    # Eight posts (two are parsed at a time); health is asked all the while they are in flight.
    threads = [threading.Thread(target=post) for _ in range(8)]
    for t in threads:
        t.start()
    latencies, asked = [], []
    while any(t.is_alive() for t in threads):
        t0 = time.monotonic()
        assert client.get("/api/health", timeout=30).status_code == 200
        asked.append(t0)
        latencies.append(time.monotonic() - t0)
        time.sleep(0.02)
    for t in threads:
        t.join(120)
    assert [code for code, _ in results] == [422] * 8
    assert min(asked) < min(at for _, at in results), (
        "health was never asked while an import was in flight"
    )
    assert max(latencies) < 2.0, latencies  # liveness, not speed: the loop was not blocked


def test_too_many_lines(tmp_path):
    with make_client(tmp_path / "d", max_import_lines=1000) as c:
        r = c.post(
            "/api/scenarios/import", content=b"# comment\n" * 1001 + b"name: x\n", headers=YAML
        )
        assert r.status_code == 422, r.text
        assert "lines" in r.json()["detail"][0]["msg"] and "1000" in r.json()["detail"][0]["msg"]


@pytest.mark.parametrize(
    "text",
    [
        "name: x\nspacecraft: " + "[" * 5000 + "]" * 5000 + "\n",
        "name: x\nspacecraft:\n"
        + "".join(f"{'  ' * (k + 1)}k{k}:\n" for k in range(200))
        + "  " * 201
        + "v: 1\n",
        "spacecraft:\n" + "- " * 300 + "1\n",
    ],
)
def test_too_deep(client, text):
    r = client.post("/api/scenarios/import", content=text.encode(), headers=YAML)
    assert r.status_code == 422, r.text[:500]
    e = r.json()["detail"][0]
    assert e["type"] == "too_deep" and "deeper than 32" in e["msg"]


def test_aliases_that_expand_too_far(client):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]" for k in range(1, 9)]
    r = client.post(
        "/api/scenarios/import", content=("\n".join(lines) + "\n").encode(), headers=YAML
    )
    assert r.status_code == 422, r.text[:500]
    assert "aliases" in r.json()["detail"][0]["msg"]


def test_media_types_and_size(tmp_path):
    with make_client(tmp_path / "d", max_body_bytes=10_000) as c:
        for headers in (
            {"content-type": "application/x-www-form-urlencoded"},
            {"content-type": "image/png"},
            {},
        ):
            r = c.post("/api/scenarios/import", content=b"name: x\n", headers=headers)
            assert r.status_code == 415, (headers, r.text)
            assert "application/yaml" in r.json()["detail"][0]["msg"]
        for kind in (
            "application/yaml",
            "text/yaml",
            "text/plain; charset=utf-8",
            "application/json",
        ):
            r = c.post(
                "/api/scenarios/import", content=b'{"name": "x"}', headers={"content-type": kind}
            )
            assert r.status_code == 200, (kind, r.text)
        r = c.post("/api/scenarios/import", content=b"# pad\n" * 2000, headers=YAML)
        assert r.status_code == 413 and "10000 bytes" in r.json()["detail"][0]["msg"]
        r = c.post("/api/scenarios/import", content=b"name: \xff\n", headers=YAML)
        assert r.status_code == 422 and "UTF-8" in r.json()["detail"][0]["msg"]

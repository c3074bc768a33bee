"""Inputs a probe of the API found mishandled (the issue's section 7), each now a clean answer
naming the field: a Host header with text after its address, integers too long to read, a PATCH
with an unknown key, a YAML file with a string for a number, a valve ramp the run cannot
resolve, a magnetic field outside its years; and a campaign's count after a kill -9 is the
count of its samples on disk."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from serverkit import make_client, submit, wait_terminal

DIGITS = "9" * (sys.get_int_max_str_digits() + 700)


def _fields(r, status: int = 422) -> dict[str, str]:
    assert r.status_code == status, (r.status_code, r.text)
    return {e["field"]: e["msg"] for e in r.json()["detail"]}


@pytest.mark.parametrize(
    "host", ["[::1]evil.com", "[::1]:80evil.com", "localhost:80x", "127.0.0.1:8000@evil.com"]
)
def test_a_host_with_text_after_its_address_is_refused(client, host):
    assert "host" in _fields(client.get("/api/health", headers={"host": host}), 400)
    assert client.get("/api/health", headers={"host": "[::1]:8000"}).status_code == 200


def test_an_integer_too_long_to_read_is_a_422_naming_its_field(client, thesis):
    text = json.dumps(thesis).replace('"duration_s": 10.0', f'"duration_s": {DIGITS}')
    assert DIGITS in text
    headers = {"content-type": "application/json"}
    for path in ("/api/runs", "/api/scenarios/validate"):
        msg = _fields(client.post(path, content=text, headers=headers))["duration_s"]
        assert f"{len(DIGITS)} digits" in msg
    yaml_text = f"name: big\nfirings:\n- {{thruster: {DIGITS}, start_s: 1.0, end_s: 2.0}}\n"
    r = client.post(
        "/api/scenarios/import", content=yaml_text, headers={"content-type": "application/yaml"}
    )
    assert "firings[0].thruster" in _fields(r)
    campaign = f'{{"scenario": {json.dumps(thesis)}, "dispersions": {{"vary": {{}}}}, "samples": {DIGITS}}}'
    assert "samples" in _fields(client.post("/api/campaigns", content=campaign, headers=headers))


def test_a_patch_with_an_unknown_key_is_a_422_naming_it(client, thesis):
    run_id = submit(client, thesis)
    wait_terminal(client, run_id)
    assert "status" in _fields(
        client.patch(f"/api/runs/{run_id}", json={"name": "x", "status": "done"})
    )
    assert client.get(f"/api/runs/{run_id}").json()["name"] != "x"
    assert client.patch(f"/api/runs/{run_id}", json={"name": "x"}).status_code == 200


def test_a_yaml_file_is_validated_as_strictly_as_a_json_body(client):
    text = (
        "name: strict\nenvironment:\n  gravity: {field: egm2008, degree: '20', order: 0}\n"
        "model: {attitude: nonlinear}\n"
    )
    r = client.post(
        "/api/scenarios/import", content=text, headers={"content-type": "application/yaml"}
    )
    assert _fields(r) == {"environment.gravity.degree": "must be an integer"}


def test_a_ramp_the_run_cannot_resolve_and_a_field_outside_its_years_are_422s(client, thesis):
    tiny = json.loads(json.dumps(thesis))
    tiny["thrusters"]["ramp_up_s"] = 1e-15
    assert "at least" in _fields(client.post("/api/runs", json=tiny))["thrusters.ramp_up_s"]
    late = json.loads(json.dumps(thesis))
    late["orbit"]["epoch"] = "2031-01-01T00:00:00Z"
    late["environment"] = {"magnetic": {}}
    assert "IGRF-14" in _fields(client.post("/api/runs", json=late))["orbit.epoch"]


def _chunk(folder: Path, a: int, b: int) -> None:
    pq.write_table(
        pa.table({"sample": pa.array(range(a, b), pa.int64())}), folder / f"{a:09d}-{b:09d}.parquet"
    )


def test_after_a_kill_the_campaign_counts_the_samples_on_disk(data_dir):
    # A server killed at 8,000 of 20,000 samples whose last progress report said 6,000.
    folder = data_dir / "campaigns" / "c0ffee"
    chunks = folder / "results" / "chunks"
    chunks.mkdir(parents=True)
    (folder / "campaign.record.json").write_text(
        json.dumps(
            {
                "id": "c0ffee",
                "name": "thesis",
                "request": {"scenario": {}, "dispersions": {}, "samples": 20_000, "seed": 0},
                "total": 20_000,
                "status": "running",
                "done": 6000,
                "created_at": 1.0,
            }
        )
    )
    (folder / "results" / "campaign.json").write_text(
        json.dumps({"total_samples": 20_000, "chunk_size": 2000})
    )
    for a in range(0, 8000, 2000):
        _chunk(chunks, a, a + 2000)
    _chunk(chunks, 8000, 9000)  # a chunk of the wrong size is no chunk (a resume runs it again)
    (chunks / ".000010000-000012000.parquet.tmp").write_bytes(b"torn")
    with make_client(data_dir) as c:
        info = c.get("/api/campaigns/c0ffee").json()
        assert info["status"] == "failed" and info["done"] == 8000, info

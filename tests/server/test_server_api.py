"""The HTTP API of docs/web.md: status codes, shapes, results, history, rename, delete."""

from __future__ import annotations

import io
import json

import pyarrow.parquet as pq
import pytest
from serverkit import submit, wait_terminal


def test_health(client):
    r = client.get("/api/health")
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "ok" and body["workers"] >= 2 and body["max_active_runs"] >= 8


def test_presets(client):
    r = client.get("/api/presets")
    assert r.status_code == 200
    names = [p["name"] for p in r.json()]
    assert "thesis" in names
    # every preset has a short title for the menu (impulso.presets.title)
    assert all(isinstance(p["title"], str) and p["title"] for p in r.json()), r.json()
    thesis = client.get("/api/presets/thesis").json()
    # the thesis app's defaults (the thesis, section 5.2)
    assert thesis["duration_s"] == 10
    assert thesis["spacecraft"]["mass_kg"] == 5
    assert thesis["spacecraft"]["size_m"] == [0.1, 0.1, 0.1]
    assert thesis["orbit"]["circular"]["altitude_km"] == 1000
    assert client.get("/api/presets/no-such-preset").status_code == 404


def test_preset_json_is_the_body_runs_take(client):
    for name in [p["name"] for p in client.get("/api/presets").json()]:
        body = client.get(f"/api/presets/{name}").json()
        r = client.post("/api/scenarios/validate", json=body)
        assert r.status_code == 200, (name, r.text)


def test_run_thesis_single_thruster(client, thesis):
    r = client.post("/api/runs", json=thesis)
    assert r.status_code == 202
    run_id = r.json()["id"]
    run = wait_terminal(client, run_id)
    assert run["status"] == "done", run
    assert run["progress"] == 1.0 and run["error"] is None
    assert run["scenario"]["firings"] == thesis["firings"]

    summary = client.get(f"/api/runs/{run_id}/summary").json()
    a0 = 6378137.0 + 1000e3
    # docs/validation.md, thesis pulse: one along-track 0.01 m/s impulse raises a by 20.076 m
    assert summary["final"]["a_m"] - a0 == pytest.approx(20.076, abs=0.05)
    assert summary["delta_v_gross_m_s"] == pytest.approx(0.01, rel=1e-6)

    ts = client.get(f"/api/runs/{run_id}/timeseries").json()
    assert ts["rows"] == ts["total_rows"] == 1001
    for col in (
        "t_s",
        "qw",
        "roll_deg",
        "pitch_deg",
        "yaw_deg",
        "speed_m_s",
        "radius_m",
        "thrusters_on",
    ):
        assert col in ts["columns"] and len(ts["data"][col]) == 1001
    assert ts["data"]["pitch_deg"][-1] < 0 and ts["data"]["yaw_deg"][-1] < 0  # thesis §5.4.2

    thin = client.get(
        f"/api/runs/{run_id}/timeseries", params={"max_points": 100, "columns": "t_s,a_m"}
    ).json()
    assert (
        thin["columns"] == ["t_s", "a_m"]
        and thin["rows"] <= 102
        and thin["data"]["t_s"][-1] == 10.0
    )
    bad = client.get(f"/api/runs/{run_id}/timeseries", params={"columns": "t_s,nope"})
    assert bad.status_code == 422 and "nope" in bad.json()["detail"][0]["msg"]


def test_downloads(client, thesis):
    run_id = submit(client, thesis)
    assert wait_terminal(client, run_id)["status"] == "done"
    csv = client.get(f"/api/runs/{run_id}/timeseries", params={"format": "csv"})
    assert csv.status_code == 200 and csv.headers["content-type"].startswith("text/csv")
    assert "attachment" in csv.headers["content-disposition"]
    header = csv.text.splitlines()[0]
    assert header.replace('"', "").startswith("t_s,x_m,y_m,z_m")
    assert len(csv.text.splitlines()) == 1002

    pqr = client.get(f"/api/runs/{run_id}/timeseries", params={"format": "parquet"})
    assert pqr.status_code == 200
    table = pq.read_table(io.BytesIO(pqr.content))
    assert table.num_rows == 1001 and table.column_names[0] == "t_s"

    summ = client.get(f"/api/runs/{run_id}/summary", params={"download": 1})
    assert summ.status_code == 200 and "attachment" in summ.headers["content-disposition"]
    assert json.loads(summ.content)["delta_v_m_s"] > 0
    assert client.get(f"/api/runs/{run_id}/timeseries", params={"format": "xml"}).status_code == 422


def test_report_png(tmp_path, thesis):
    from serverkit import make_client

    data = tmp_path / "d"
    with make_client(data) as c:
        run_id = submit(c, thesis)
        assert wait_terminal(c, run_id)["status"] == "done"
    with make_client(data) as c:  # after a restart: drawn from the run's files
        r = c.get(f"/api/runs/{run_id}/report.png")
        assert r.status_code == 200 and r.headers["content-type"] == "image/png"
        assert r.content[:8] == b"\x89PNG\r\n\x1a\n"
        again = c.get(f"/api/runs/{run_id}/report.png")
        assert again.content == r.content  # kept in the run's folder


def test_history_rename_delete(client, thesis):
    ids = [submit(client, {**thesis, "name": f"run-{k}"}) for k in range(3)]
    for i in ids:
        wait_terminal(client, i)
    history = client.get("/api/runs").json()
    assert [r["id"] for r in history][:3] == ids[::-1]  # newest first
    assert {r["name"] for r in history} == {"run-0", "run-1", "run-2"}
    assert all("scenario" not in r or r["scenario"] for r in history)

    r = client.patch(f"/api/runs/{ids[0]}", json={"name": "first burn"})
    assert r.status_code == 200 and r.json()["name"] == "first burn"
    assert client.get(f"/api/runs/{ids[0]}").json()["name"] == "first burn"
    r = client.patch(f"/api/runs/{ids[0]}", json={"name": "   "})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "name"

    assert client.delete(f"/api/runs/{ids[1]}").status_code == 204
    assert client.get(f"/api/runs/{ids[1]}").status_code == 404
    assert client.get(f"/api/runs/{ids[1]}/summary").status_code == 404
    assert client.delete(f"/api/runs/{ids[1]}").status_code == 404
    assert len(client.get("/api/runs").json()) == 2


def test_unknown_run(client):
    missing = "0" * 32
    for path in ("", "/summary", "/timeseries", "/events"):
        assert client.get(f"/api/runs/{missing}{path}").status_code == 404
    assert client.patch(f"/api/runs/{missing}", json={"name": "x"}).status_code == 404


def test_compare_models(client, thesis):
    r = client.post("/api/compare", json=thesis)
    assert r.status_code == 202, r.text
    body = r.json()
    runs = {m: wait_terminal(client, body[m]) for m in ("nonlinear", "thesis_linear")}
    for model, run in runs.items():
        assert run["status"] == "done", run
        assert run["model"] == model and run["group_id"] == body["group_id"]
        assert run["scenario"]["model"]["attitude"] == model
    # both models agree on the orbit; they differ in attitude (docs/models.md)
    a = {m: client.get(f"/api/runs/{body[m]}/summary").json()["final"]["a_m"] for m in runs}
    assert a["nonlinear"] == pytest.approx(a["thesis_linear"], abs=1.0)


def test_yaml_round_trip(client, thesis):
    r = client.post("/api/scenarios/export", json=thesis)
    assert r.status_code == 200 and r.headers["content-type"].startswith("application/yaml")
    assert "attachment" in r.headers["content-disposition"]
    text = r.text
    assert "firings" in text and "duration_s" in text
    back = client.post(
        "/api/scenarios/import", content=text.encode(), headers={"content-type": "application/yaml"}
    )
    assert back.status_code == 200, back.text
    assert back.json()["firings"] == thesis["firings"]
    assert back.json()["spacecraft"] == thesis["spacecraft"]


def test_yaml_import_errors(client):
    r = client.post(
        "/api/scenarios/import",
        content=b"duration_s: [1, 2\n",
        headers={"content-type": "application/yaml"},
    )
    assert r.status_code == 422 and "line" in r.json()["detail"][0]["msg"]
    r = client.post(
        "/api/scenarios/import",
        content=b"duration_s: -3\n",
        headers={"content-type": "application/yaml"},
    )
    assert r.status_code == 422
    assert r.json()["detail"][0]["field"] == "duration_s"


def test_openapi_and_docs(client):
    assert client.get("/docs").status_code == 200
    spec = client.get("/openapi.json").json()
    for path in (
        "/api/health",
        "/api/presets",
        "/api/presets/{name}",
        "/api/runs",
        "/api/runs/{run_id}",
        "/api/runs/{run_id}/events",
        "/api/runs/{run_id}/summary",
        "/api/runs/{run_id}/timeseries",
    ):
        assert path in spec["paths"], path
    assert "Scenario" in spec["components"]["schemas"]


def test_committed_openapi_is_current():
    from pathlib import Path

    from impulso.server.openapi_export import render

    committed = Path(__file__).resolve().parents[2] / "schema" / "openapi.json"
    assert committed.read_text() == render(), "run: python -m impulso.server.openapi_export schema"

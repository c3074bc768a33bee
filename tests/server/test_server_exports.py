"""GET /api/runs/{id}/export/{fmt}: OEM, AEM and CZML of a done run as downloads; 404, 409, 422."""

from __future__ import annotations

import json

import numpy as np
from serverkit import make_client, slow, submit, wait_for, wait_terminal

from impulso.results.exports import read_aem, read_oem


def test_exports_of_a_done_run(client, thesis):
    run_id = submit(client, thesis)
    assert wait_terminal(client, run_id)["status"] == "done"
    x = np.asarray(
        client.get(f"/api/runs/{run_id}/timeseries", params={"columns": "x_m"}).json()["data"][
            "x_m"
        ]
    )
    r = client.get(f"/api/runs/{run_id}/export/oem")
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/plain")
    assert r.headers["content-disposition"] == 'attachment; filename="thesis.oem"'
    seg = read_oem(r.text).segments[0]
    assert seg.metadata["REF_FRAME"] == "GCRF"
    assert np.abs(seg.states[:, 0] * 1000.0 - x).max() <= 0.5e-3 + 1e-8
    r = client.get(f"/api/runs/{run_id}/export/aem")
    assert r.status_code == 200 and len(read_aem(r.text).segments[0].epochs) == len(seg.epochs)
    r = client.get(f"/api/runs/{run_id}/export/czml")
    assert r.status_code == 200 and r.headers["content-type"] == "application/json"
    assert len(json.loads(r.text)[1]["position"]["cartographicDegrees"]) == 4 * len(seg.epochs)


def test_export_after_a_restart_rebuilds_the_result(tmp_path, thesis):
    data_dir = tmp_path / "served"  # not the client fixture's data_dir: that one is locked
    with make_client(data_dir) as c:
        run_id = submit(c, thesis)
        assert wait_terminal(c, run_id)["status"] == "done"
        before = c.get(f"/api/runs/{run_id}/export/oem").text
    with make_client(data_dir) as c:  # the worker's Result is gone: rebuilt from the files
        after = c.get(f"/api/runs/{run_id}/export/oem").text
    drop = lambda t: [ln for ln in t.splitlines() if not ln.startswith("CREATION_DATE")]  # noqa: E731
    assert drop(before) == drop(after)
    assert not list(data_dir.glob("report-tmp-*"))  # the scratch folders are gone


def test_export_errors(client, thesis):
    r = client.get("/api/runs/" + "0" * 32 + "/export/oem")
    assert r.status_code == 404
    run_id = submit(client, slow(thesis, 3.0))
    wait_for(client, run_id, lambda run: run["status"] in ("queued", "running"))
    r = client.get(f"/api/runs/{run_id}/export/aem")
    assert r.status_code == 409, r.text
    assert r.json()["detail"][0]["type"] == "conflict"
    r = client.get(f"/api/runs/{run_id}/export/kml")
    assert r.status_code == 422
    assert "oem" in r.text and "czml" in r.text
    client.post(f"/api/runs/{run_id}/cancel")
    wait_terminal(client, run_id)

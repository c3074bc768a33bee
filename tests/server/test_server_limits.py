"""Limits of one server: duration, output points, body size, runs at once. Clear 422, 413 and 429."""

from __future__ import annotations

import copy

from serverkit import make_client, slow, submit, wait_terminal


def test_duration_and_points_limits(tmp_path, thesis):
    with make_client(tmp_path / "d", max_duration_s=100.0, max_output_points=5000) as c:
        long = copy.deepcopy(thesis)
        long["duration_s"] = 200.0
        long["output_step_s"] = 1.0
        r = c.post("/api/runs", json=long)
        assert r.status_code == 422
        d = {e["field"]: e["msg"] for e in r.json()["detail"]}
        assert "100 s" in d["duration_s"] and "limit" in d["duration_s"]

        dense = copy.deepcopy(thesis)
        dense["duration_s"] = 60.0
        dense["output_step_s"] = 0.001
        r = c.post("/api/runs", json=dense)
        assert r.status_code == 422
        d = {e["field"]: e["msg"] for e in r.json()["detail"]}
        assert "60,001 output rows" in d["output_step_s"] and "at most 5,000" in d["output_step_s"]
        entry = next(e for e in r.json()["detail"] if e["field"] == "output_step_s")
        # one rule, one code, whichever limit is met: the step offered fits this server's
        assert entry["code"] == "output_rows"
        assert entry["params"] == {
            "rows": 60001,
            "max_rows": 5000,
            "duration_s": 60.0,
            "output_step_s": 0.001,
            "fit_step_s": 0.02,
        }
        assert c.get("/api/runs").json() == []


def test_body_size_limit(tmp_path, thesis):
    with make_client(tmp_path / "d", max_body_bytes=2000) as c:
        big = copy.deepcopy(thesis)
        big["name"] = "x" * 100
        big["firings"] = [
            {"thruster": 1 + k % 8, "start_s": 0.01 * k, "end_s": 0.01 * k + 0.005}
            for k in range(200)
        ]
        r = c.post("/api/runs", json=big)
        assert r.status_code == 413
        detail = r.json()["detail"][0]
        assert detail["loc"] == ["body"] and "2000 bytes" in detail["msg"]
        # chunked upload without Content-Length is cut off the same way
        import json

        def chunks():
            data = json.dumps(big).encode()
            for i in range(0, len(data), 500):
                yield data[i : i + 500]

        r = c.post("/api/runs", content=chunks(), headers={"content-type": "application/json"})
        assert r.status_code == 413 and "limit" in r.json()["detail"][0]["msg"]
        assert c.post("/api/runs", json=thesis).status_code == 202


def test_too_many_runs_at_once(tmp_path, thesis):
    with make_client(tmp_path / "d", max_active_runs=2, workers=1) as c:
        ids = [submit(c, slow(thesis)), submit(c, slow(thesis))]
        r = c.post("/api/runs", json=thesis)
        assert r.status_code == 429
        assert "limit is 2" in r.json()["detail"][0]["msg"] and r.headers["retry-after"]
        assert c.post("/api/compare", json=thesis).status_code == 429
        for i in ids:
            assert c.delete(f"/api/runs/{i}").status_code == 204
        run = submit(c, thesis)
        assert wait_terminal(c, run)["status"] == "done"

"""Helpers of the HTTP tests (imported by them; fixtures are in conftest.py)."""

from __future__ import annotations

import copy
import time
from pathlib import Path
from typing import Any, Callable

from fastapi.testclient import TestClient

from impulso.server.app import create_app
from impulso.server.limits import Limits

TERMINAL = ("done", "failed", "cancelled")


def make_client(data_dir: Path, **limits: Any) -> TestClient:
    return TestClient(create_app(data_dir, limits=Limits(**limits), static_dir=data_dir / "no-static"))


def slow(scenario: dict[str, Any], seconds_of_work: float = 3.0) -> dict[str, Any]:
    """A copy of `scenario` that keeps a worker busy for about `seconds_of_work` (rk4 with a small
    fixed step over a long arc; output sparse so the files stay small)."""
    sc = copy.deepcopy(scenario)
    sc["name"] = "slow"
    # rk4 runs about 3.6 million steps a second here; the scenario allows 20 million at most
    sc["duration_s"] = min(10_000.0, 1800.0 * seconds_of_work)
    sc["output_step_s"] = 10.0
    sc["firings"] = [{"thruster": 1, "start_s": 5.0, "end_s": 5.05}]
    sc["integrator"] = {"method": "rk4", "step_s": 0.0005}
    return sc


def wait_for(client: TestClient, run_id: str, pred: Callable[[dict], bool], timeout: float = 30.0) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        r = client.get(f"/api/runs/{run_id}")
        assert r.status_code == 200, r.text
        run = r.json()
        if pred(run):
            return run
        if time.monotonic() > deadline:
            raise AssertionError(f"run {run_id} never satisfied the condition: {run}")
        time.sleep(0.02)


def wait_terminal(client: TestClient, run_id: str, timeout: float = 30.0) -> dict:
    return wait_for(client, run_id, lambda r: r["status"] in TERMINAL, timeout)


def submit(client: TestClient, scenario: dict[str, Any]) -> str:
    r = client.post("/api/runs", json=scenario)
    assert r.status_code == 202, r.text
    return r.json()["id"]

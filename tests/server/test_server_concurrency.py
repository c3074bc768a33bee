"""Eight runs at once, each with its own thrust: every result is its own and correct."""

from __future__ import annotations

import copy

import pytest
from serverkit import submit, wait_terminal


def test_eight_concurrent_runs(client, thesis):
    thrusts = [0.25 * (k + 1) for k in range(8)]
    ids = []
    for k, thrust in enumerate(thrusts):
        sc = copy.deepcopy(thesis)
        sc["name"] = f"thrust-{k}"
        sc["thrusters"]["thrust_N"] = thrust
        # long enough (about 0.5 s of rk4 each, 6 million steps) that the runs overlap in the
        # pool and the queue
        sc["duration_s"] = 3000.0
        sc["output_step_s"] = 1.0
        sc["integrator"] = {"method": "rk4", "step_s": 0.0005}
        ids.append(submit(client, sc))
    statuses = {client.get(f"/api/runs/{i}").json()["status"] for i in ids}
    assert "queued" in statuses, statuses  # more runs than workers: some wait their turn
    for k, run_id in enumerate(ids):
        run = wait_terminal(client, run_id, timeout=60)
        assert run["status"] == "done", run
        assert run["name"] == f"thrust-{k}"
        summary = client.get(f"/api/runs/{run_id}/summary").json()
        # Δv = F·Δt/m exactly (docs/validation.md, thesis pulse: 1 N for 0.05 s on 5 kg is 0.01 m/s)
        assert summary["delta_v_gross_m_s"] == pytest.approx(thrusts[k] * 0.05 / 5.0, rel=1e-6)
        assert summary["scenario"]["thrusters"]["thrust_N"] == thrusts[k]
        # Δa grows linearly with a small Δv: 20.076 m per 0.01 m/s
        da = summary["final"]["a_m"] - (6378137.0 + 1000e3)
        assert da == pytest.approx(20.076 * thrusts[k], rel=2e-3)

"""The campaign's progress as the page shows it (issue 17, item 12): the time waited measured from
submission to the end (not the summary's compute time), a resumed campaign's runs summed without
the pause between them, and the stage after the last sample (the summary and the report) said."""

from __future__ import annotations

import threading
import time
from types import SimpleNamespace

import pytest

from impulso.server.campaigns import CampaignManager

pytestmark = pytest.mark.timeout(60)
CLUSTER_S, SAMPLE_S, WRITING_S = 0.3, 0.05, 0.4


def fake_run(gate: threading.Event | None = None, seen: list | None = None):
    """run_campaign as the manager calls it: a cluster that takes CLUSTER_S to answer, samples
    saved one by one, then the summary and the report (WRITING_S); its summary's wall time is
    the samples' alone, as short as the real one's can be."""

    def run(scenario, dispersions, out_dir, *, samples, cancel, progress, resume, **_):
        done = 0
        time.sleep(CLUSTER_S)
        progress(done, samples)
        for k in range(done, samples):
            if gate is not None and k == samples // 2:
                gate.wait(10)
            if cancel.is_set():
                raise KeyboardInterrupt
            time.sleep(SAMPLE_S)
            progress(k + 1, samples)
        if seen is not None:
            seen.append("writing")
        time.sleep(WRITING_S)
        return SimpleNamespace(summary={"samples_per_s": 20.0, "wall_time_s": 0.001})

    return run


def wait_for(pred, timeout=20.0):
    deadline = time.monotonic() + timeout
    while not pred():
        assert time.monotonic() < deadline
        time.sleep(0.01)


def test_the_time_waited_runs_from_submission_and_the_writing_stage_is_said(tmp_path):
    m = CampaignManager(tmp_path, run=fake_run())
    t0 = time.time()
    c = m.submit("thesis", {"samples": 10, "seed": 0}, 10, None, None)
    stages = set()
    counts = set()
    while c.status not in ("done", "failed", "cancelled"):
        info = c.info()
        stages.add(info["stage"])
        counts.add(info["done"])
        time.sleep(0.01)
    waited = time.time() - t0
    info = c.info()
    assert info["status"] == "done", info
    assert {"starting", "sampling", "writing"} <= stages, stages
    assert len(counts) > 5, f"the count jumped: {sorted(counts)}"  # it moves as samples finish
    expected = CLUSTER_S + 10 * SAMPLE_S + WRITING_S
    assert expected <= info["elapsed_s"] <= waited + 0.05, (info["elapsed_s"], waited)
    assert info["runs"] == 1 and info["stage"] is None
    # a reopened campaign (a new server on the same data) says the same
    again = CampaignManager(tmp_path).get(c.id).info()
    assert again["elapsed_s"] == pytest.approx(info["elapsed_s"]) and again["runs"] == 1
    assert again["samples"] == 10


def test_a_resumed_campaign_counts_both_runs_not_the_pause(tmp_path):
    gate = threading.Event()
    m = CampaignManager(tmp_path, run=fake_run(gate))
    c = m.submit("thesis", {"samples": 10, "seed": 0}, 10, None, None)
    wait_for(lambda: c.done >= 5)
    c.cancel.set()  # as m.cancel does, then let the fake see it
    gate.set()
    wait_for(lambda: c.status == "cancelled")
    first = c.info()["elapsed_s"]
    assert first >= CLUSTER_S + 5 * SAMPLE_S
    time.sleep(1.0)  # the pause: not waited for by anyone
    assert c.info()["elapsed_s"] == first
    m.resume(c.id, None, None)  # (the fake has no chunks on disk: it runs every sample again)
    wait_for(lambda: c.status in ("done", "failed"))
    info = c.info()
    assert info["status"] == "done" and info["runs"] == 2
    second = info["elapsed_s"] - first
    run = CLUSTER_S + 10 * SAMPLE_S + WRITING_S
    assert run <= second < run + 0.8, second  # with the 1 s pause it would be more

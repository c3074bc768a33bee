"""A campaign whose samples are long stops soon after its cancel (the issue's 7.1: a campaign
that could not be cancelled held the server's one campaign slot): the chunks running on the
campaign's own threads hand the campaign's cancel token to the core, and raise rather than
return their samples as results."""

from __future__ import annotations

import threading
import time

import pytest

from impulso import presets
from impulso.campaign import build_plan
from impulso.campaign.chunk import TOKENS, run_chunk
from impulso.campaign.dispersions import dispersions_from_data
from impulso.campaign.runner import make_spec, run_campaign
from impulso.errors import CancelledError
from impulso.native import core

pytestmark = pytest.mark.timeout(120)

DISPERSIONS = {"seed": 3, "vary": {"thrusters.thrust_N": {"normal": {"sigma_pct": 5}}}}


def slow_base():
    """The thesis preset for 1900 s of rk4 at 0.1 ms: 19 million steps, seconds a sample."""
    d = presets.get("thesis").to_dict()
    d.update(duration_s=1900.0, output_step_s=100.0, integrator={"method": "rk4", "step_s": 0.0001})
    from impulso.scenario import Scenario

    return Scenario.from_dict(d)


def test_a_chunk_of_a_cancelled_campaign_stops_and_raises():
    s, d = slow_base(), dispersions_from_data(DISPERSIONS)
    spec = make_spec(s, d, build_plan(s, d, samples=16, seed=3))
    assert spec.patches() is not None  # the core's batch runs the chunk
    TOKENS["test-run"] = token = core().CancelToken()
    try:
        threading.Timer(0.5, token.cancel).start()
        started = time.monotonic()
        with pytest.raises(CancelledError):
            run_chunk(spec, 0, 16, "test-run")
        assert time.monotonic() - started < 2.0  # 16 samples of seconds each, stopped at 0.5 s
    finally:
        TOKENS.pop("test-run", None)


def test_a_cancelled_campaign_on_threads_returns_and_frees_its_cluster_at_once(tmp_path):
    # Chunks of 2 samples, each 3 s of work on this machine: without the token the cluster's
    # close waits for the running chunks (2.7 s after the cancel here).
    s, d = slow_base(), dispersions_from_data(DISPERSIONS)
    cancel, at = threading.Event(), {}

    def stop():
        at["t"] = time.monotonic()
        cancel.set()

    def progress(done, total):
        if not at:
            at["timer"] = threading.Timer(1.0, stop)
            at["timer"].start()

    with pytest.raises(KeyboardInterrupt):
        run_campaign(
            s,
            d,
            tmp_path / "c",
            samples=16,
            seed=3,
            workers=2,
            cancel=cancel,
            progress=progress,
            report=False,
        )
    assert time.monotonic() - at["t"] < 1.0
    assert not TOKENS
    # The work stopped with it: no chunk goes on computing on a thread of this process.
    cpu = time.process_time()
    time.sleep(1.0)
    assert time.process_time() - cpu < 0.3

"""A run that raises something other than an Exception (PyO3's PanicException is a
BaseException) ends as failed, frees its slot, and can be cancelled and deleted."""

from __future__ import annotations

import pytest
from serverkit import make_client, submit, wait_terminal

from impulso.server import runner


class Boom(BaseException):
    """What a panic in the core looks like from Python: not an Exception."""


def _raising(exc_type: type[BaseException]):
    def simulate(*args, **kwargs):
        raise exc_type("the core panicked: attempt to divide by zero")

    return lambda: simulate


def test_twenty_panics_then_a_normal_run(tmp_path, thesis, monkeypatch):
    with make_client(tmp_path / "d", max_active_runs=16, workers=2) as c:
        real = runner._default_simulate
        monkeypatch.setattr(runner, "_default_simulate", _raising(Boom))
        ids = []
        for _ in range(20):
            run_id = submit(c, thesis)
            run = wait_terminal(c, run_id, timeout=10)
            assert run["status"] == "failed" and "the core panicked" in run["error"], run
            ids.append(run_id)
        for _ in range(10):  # compare takes two slots a post
            r = c.post("/api/compare", json=thesis)
            assert r.status_code == 202, r.text
            for model in ("nonlinear", "thesis_linear"):
                assert wait_terminal(c, r.json()[model], timeout=10)["status"] == "failed"
        assert c.get("/api/health").json()["active_runs"] == 0
        r = c.post(f"/api/runs/{ids[0]}/cancel")
        assert r.status_code == 200 and r.json()["status"] == "failed"
        assert c.delete(f"/api/runs/{ids[1]}").status_code == 204
        monkeypatch.setattr(runner, "_default_simulate", real)
        assert wait_terminal(c, submit(c, thesis))["status"] == "done"


@pytest.mark.parametrize("exc_type", [KeyboardInterrupt, SystemExit])
def test_shutdown_exceptions_in_a_worker_still_free_the_slot(
    tmp_path, thesis, monkeypatch, exc_type
):
    # raised inside a worker thread they cannot stop the server (signals go to the main
    # thread); the run still ends as failed with the reason
    with make_client(tmp_path / "d", max_active_runs=1, workers=1) as c:
        real = runner._default_simulate
        monkeypatch.setattr(runner, "_default_simulate", _raising(exc_type))
        run = wait_terminal(c, submit(c, thesis), timeout=10)
        assert run["status"] == "failed" and exc_type.__name__ in run["error"], run
        monkeypatch.setattr(runner, "_default_simulate", real)
        assert wait_terminal(c, submit(c, thesis))["status"] == "done"

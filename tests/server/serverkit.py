"""Helpers of the HTTP tests (imported by them; fixtures are in conftest.py).

`make_client` serves the app with uvicorn on a free 127.0.0.1 port in a thread of this process
and talks to it with httpx: the real HTTP stack, and monkeypatching the server still works
(Starlette's TestClient is not used: it warns that it is moving to another httpx).
"""

from __future__ import annotations

import copy
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx

from impulso.server.app import create_app
from impulso.server.limits import Limits

TERMINAL = ("done", "failed", "cancelled")
START_TIMEOUT_S = 30.0


class LiveClient(httpx.Client):
    """An httpx client of an app served in a background thread; a context manager that starts
    the server (and its lifespan) on enter and stops it on exit."""

    def __init__(self, app: Any, **kwargs: Any):
        import uvicorn

        self.app = app
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._sock.bind(("127.0.0.1", 0))
        self.port = self._sock.getsockname()[1]
        config = uvicorn.Config(
            app, log_level="warning", lifespan="on", timeout_graceful_shutdown=10
        )
        self._server = uvicorn.Server(config)
        self._thread = threading.Thread(
            target=self._server.run, kwargs={"sockets": [self._sock]}, daemon=True
        )
        super().__init__(base_url=f"http://127.0.0.1:{self.port}", timeout=60.0, **kwargs)

    def __enter__(self) -> LiveClient:
        self._thread.start()
        deadline = time.monotonic() + START_TIMEOUT_S
        while not self._server.started:
            if not self._thread.is_alive() or time.monotonic() > deadline:
                raise RuntimeError("the test server did not start")
            time.sleep(0.01)
        super().__enter__()
        return self

    def __exit__(self, *exc: Any) -> None:
        super().__exit__(*exc)
        self._server.should_exit = True
        self._thread.join(30)
        self._sock.close()


def make_client(
    data_dir: Path, *, app_kwargs: dict[str, Any] | None = None, **limits: Any
) -> LiveClient:
    app = create_app(
        data_dir, limits=Limits(**limits), static_dir=data_dir / "no-static", **(app_kwargs or {})
    )
    return LiveClient(app)


def slow(scenario: dict[str, Any], seconds_of_work: float = 3.0) -> dict[str, Any]:
    """A copy of `scenario` that keeps a worker busy for about `seconds_of_work`, up to about
    10 s: a body spinning at 9 rad/s under dop853 at rtol 1e-12, about 2.7 steps a radian,
    16 µs of work a simulated second on this machine kind (the scenario's cost estimate allows
    some 700,000 s of it); output sparse so the files stay small."""
    sc = copy.deepcopy(scenario)
    sc["name"] = "slow"
    sc["duration_s"] = min(700_000.0, 60_000.0 * seconds_of_work)
    sc["output_step_s"] = 10.0
    sc["firings"] = [{"thruster": 1, "start_s": 5.0, "end_s": 5.05}]
    sc["attitude"]["rate_rad_s"] = [0.0, 0.0, 9.0]
    sc["integrator"] = {"method": "dop853", "rtol": 1e-12}
    return sc


def wait_for(
    client: httpx.Client, run_id: str, pred: Callable[[dict], bool], timeout: float = 30.0
) -> dict:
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


def wait_terminal(client: httpx.Client, run_id: str, timeout: float = 30.0) -> dict:
    return wait_for(client, run_id, lambda r: r["status"] in TERMINAL, timeout)


def submit(client: httpx.Client, scenario: dict[str, Any]) -> str:
    r = client.post("/api/runs", json=scenario)
    assert r.status_code == 202, r.text
    return r.json()["id"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def server_command(data_dir: Path, port: int, *extra: str) -> list[str]:
    return [
        sys.executable,
        "-m",
        "impulso.server",
        "--no-build",
        "--port",
        str(port),
        "--data-dir",
        str(data_dir),
        *extra,
    ]


def start_server(data_dir: Path, port: int, *extra: str) -> subprocess.Popen:
    """`python -m impulso.server` in a subprocess, once its health answers."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        server_command(data_dir, port, *extra),
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise AssertionError(f"server exited: {proc.stdout.read()}")
        try:
            if httpx.get(f"http://127.0.0.1:{port}/api/health", timeout=1).status_code == 200:
                return proc
        except httpx.HTTPError:
            time.sleep(0.1)
    proc.kill()
    raise AssertionError("server did not start")


def stop_server(proc: subprocess.Popen, sig: int = signal.SIGTERM) -> None:
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)

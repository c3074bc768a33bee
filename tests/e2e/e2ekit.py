"""What the browser tests and benchmarks share: the chromium they drive, a real server process."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

CHROMIUM = "/usr/bin/chromium"
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = ROOT / "artifacts" / "e2e"


def _static_ready() -> str | None:
    from impulso.server import frontend

    if frontend.is_built():
        return None
    if shutil.which("npm") is None:
        return "the web app is not built and npm is missing (make -C web build)"
    if not frontend.build(quiet=True):
        return "building the web app failed (make -C web build)"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    """`python -m impulso.server` on a free loopback port and a data directory of its own."""

    def __init__(self, data_dir: Path):
        self.data_dir = data_dir
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen | None = None

    def start(self) -> None:
        self.proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "impulso.server",
                "--no-build",
                "--port",
                str(self.port),
                "--data-dir",
                str(self.data_dir),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env={**os.environ, "PYTHONUNBUFFERED": "1"},
        )
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError("the server exited at start-up")
            try:
                if httpx.get(f"{self.url}/api/health", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                time.sleep(0.1)
        raise RuntimeError("the server did not start")

    def stop(self) -> None:
        if self.proc and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)

    def restart(self) -> None:
        self.stop()
        self.start()


def fill_and_leave(page, label: str, value: str) -> None:
    """Type into the field of that label and leave it, as a person does (live validation runs)."""
    field = page.get_by_label(label, exact=True)
    field.fill(value)
    field.press("Tab")


def doc_screenshot(locator, name: str) -> None:
    """A picture for docs/img, taken when it is missing or IMPULSO_UPDATE_SCREENSHOT is set, so
    that the tests leave the tree clean."""
    path = ROOT / "docs" / "img" / name
    if not path.exists() or os.environ.get("IMPULSO_UPDATE_SCREENSHOT"):
        path.parent.mkdir(parents=True, exist_ok=True)
        locator.screenshot(path=str(path))

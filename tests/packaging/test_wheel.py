"""The wheel serves the web app: `make wheel` builds the front end into it, and
`pip install impulso[server]` from that wheel, in a fresh virtualenv, runs `impulso serve` with
the page and its assets (a pip install of the source tree alone serves the API only).

Skipped, with the reason, until `make wheel` has written target/wheels/impulso-*.whl (`make test`
does). To keep CI cheap the fresh virtualenv takes its third-party packages from this one (a .pth
line) and the wheel is installed without dependencies; the wheel's own declared dependencies
are checked in its metadata.
"""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import time
import urllib.request
import zipfile
from pathlib import Path

import pytest

import impulso

ROOT = Path(__file__).parents[2]
WHEELS = sorted((ROOT / "target" / "wheels").glob(f"impulso-{impulso.__version__}-*.whl"), key=lambda p: p.stat().st_mtime)
pytestmark = pytest.mark.skipif(not WHEELS, reason="no wheel in target/wheels: run `make wheel` (make test does)")
STATIC = "impulso/server/static/"


@pytest.fixture(scope="module")
def wheel() -> Path:
    return WHEELS[-1]


def test_wheel_carries_the_front_end(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    assert STATIC + "index.html" in names, "the built front end is missing from the wheel"
    index = zipfile.ZipFile(wheel).read(STATIC + "index.html").decode()
    assets = re.findall(r'(?:src|href)="/(assets/[^"]+)"', index)
    assert assets and all(STATIC + a in names for a in assets), assets
    assert any(n.startswith("impulso/_core") for n in names)


def test_wheel_declares_the_server_extra(wheel):
    meta_name = next(n for n in zipfile.ZipFile(wheel).namelist() if n.endswith(".dist-info/METADATA"))
    meta = zipfile.ZipFile(wheel).read(meta_name).decode()
    assert "Provides-Extra: server" in meta
    for dep in ("fastapi", "uvicorn", "sse-starlette"):
        assert re.search(rf"^Requires-Dist: {dep}\b.*extra == ['\"]server['\"]", meta, re.M), dep


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url: str) -> tuple[int, str, bytes]:
    with urllib.request.urlopen(url, timeout=5) as r:
        return r.status, r.headers.get("content-type", ""), r.read()


@pytest.fixture(scope="module")
def venv(wheel, tmp_path_factory) -> Path:
    """A fresh virtualenv with the wheel installed (its dependencies seen from this one)."""
    env = tmp_path_factory.mktemp("wheel-venv") / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env)], check=True)
    py = env / "bin" / "python"
    site = subprocess.run(
        [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True, capture_output=True, text=True,
    ).stdout.strip()  # fmt: skip
    ours = subprocess.run(
        [sys.executable, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True, capture_output=True, text=True,
    ).stdout.strip()  # fmt: skip
    subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(py), "install", "-q", "--no-deps", str(wheel)],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    # Then the dependencies: a plain path line puts this venv's site-packages on sys.path after
    # the fresh one's, and its .pth files (this checkout's editable install) are not read.
    Path(site, "build-venv-deps.pth").write_text(ours + "\n")
    return env


def test_installed_package_is_the_wheels(venv):
    out = subprocess.run(
        [str(venv / "bin" / "python"), "-c", "import impulso, impulso._core; print(impulso.__file__)"],
        check=True, capture_output=True, text=True,
    ).stdout.strip()  # fmt: skip
    assert Path(out).is_relative_to(venv), out


def test_impulso_serve_from_the_wheel_serves_the_page(venv, tmp_path):
    port = _free_port()
    proc = subprocess.Popen(
        [str(venv / "bin" / "impulso"), "serve", "--host", "127.0.0.1", "--port", str(port),
         "--data-dir", str(tmp_path / "data"), "--no-build"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp_path,
    )  # fmt: skip
    try:
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 60
        while True:
            try:
                status, ctype, body = _get(base + "/")
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise AssertionError(f"impulso serve did not come up:\n{proc.stdout.read() if proc.poll() is not None else ''}")
                time.sleep(0.2)
        assert status == 200 and ctype.startswith("text/html")
        page = body.decode()
        assert "impulso" in page and "/assets/" in page, page[:300]  # the built app, not the API-only notice
        asset = re.search(r'src="(/assets/[^"]+\.js)"', page).group(1)
        status, ctype, js = _get(base + asset)
        assert status == 200 and "javascript" in ctype and len(js) > 1000
        status, _, health = _get(base + "/api/health")
        assert status == 200 and b'"ok"' in health
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()

"""The wheel carries the web app and declares its extras: `make wheel` builds the front end into
it (a pip install of the source tree alone serves the API only). test_fresh_install.py installs
it into fresh virtualenvs and runs every command from them.

Skipped, with the reason, until `make wheel` has written target/wheels/impulso-*.whl (`make test`
does).
"""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import pytest

import impulso

ROOT = Path(__file__).parents[2]
WHEELS = sorted(
    (ROOT / "target" / "wheels").glob(f"impulso-{impulso.__version__}-*.whl"),
    key=lambda p: p.stat().st_mtime,
)
pytestmark = pytest.mark.skipif(
    not WHEELS, reason="no wheel in target/wheels: run `make wheel` (make test does)"
)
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
    meta_name = next(
        n for n in zipfile.ZipFile(wheel).namelist() if n.endswith(".dist-info/METADATA")
    )
    meta = zipfile.ZipFile(wheel).read(meta_name).decode()
    assert "Provides-Extra: server" in meta
    for dep in ("fastapi", "uvicorn", "sse-starlette"):
        assert re.search(rf"^Requires-Dist: {dep}\b.*extra == ['\"]server['\"]", meta, re.M), dep

"""Fixtures for the HTTP tests: an app on a fresh data directory, the thesis scenario."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from serverkit import LiveClient, make_client


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    return tmp_path / "data"


@pytest.fixture
def client(data_dir: Path) -> Iterator[LiveClient]:
    with make_client(data_dir) as c:
        yield c


@pytest.fixture
def thesis(client: LiveClient) -> dict[str, Any]:
    """The thesis app's defaults with thruster 1 on from 5 to 5.05 s (the thesis, section 5.4.2)."""
    r = client.get("/api/presets/thesis")
    assert r.status_code == 200, r.text
    sc = r.json()
    sc["firings"] = [{"thruster": 1, "start_s": 5.0, "end_s": 5.05}]
    return sc

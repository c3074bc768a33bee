"""`make run` installs what running needs and `make test` adds the rest: the Makefile's two
lists are pyproject.toml's dependencies and extras, so that neither can drift from the other
(a package added to an extra but not to the Makefile would be missing from a fresh checkout's
tests, or weigh on `make run` when it belongs to the tests)."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]
tomllib = (
    pytest.importorskip("tomllib") if sys.version_info >= (3, 11) else pytest.importorskip("tomli")
)


def _names(requirements) -> set[str]:
    out = set()
    for r in requirements:
        name = re.match(r"[A-Za-z0-9_.-]+(\[[^\]]*\])?", r.strip().strip('"')).group(0)
        if name.startswith("impulso["):  # an extra made of other extras
            continue
        out.add(name.lower())
    return out


def _make_list(name: str) -> set[str]:
    text = (ROOT / "Makefile").read_text()
    body = re.search(rf"^{name}\s*:=\s*((?:.*\\\n)*.*)$", text, re.M).group(1)
    return _names(body.replace("\\\n", " ").split())


def test_make_run_installs_what_running_needs_and_make_test_the_rest():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    run = _names(project["dependencies"]) | _names(extras["server"]) | _names(extras["campaign"])
    rest = (
        set().union(*(_names(v) for k, v in extras.items() if k not in ("server", "campaign")))
        - run
    )
    assert _make_list("RUN_DEPS") == run | {"maturin"}
    assert _make_list("TEST_DEPS") == rest

"""Ready-made scenarios, stored as commented YAML files next to this module.

`names()` lists them (thesis experiments first), `get(name)` returns a validated Scenario,
`text(name)` the file itself with its comments (what `impulso new --preset` prints),
`title(name)` a short label for menus (the web app's preset list), `description(name)` the
file's first comment line.
"""

from __future__ import annotations

import functools
from pathlib import Path

from impulso.errors import FieldIssue, ScenarioError
from impulso.scenario import Scenario

HERE = Path(__file__).parent
ORDER = (
    "thesis",
    "thesis-single",
    "thesis-opposite",
    "thesis-collinear",
    "cubesat-1u",
    "cubesat-3u",
    "cubesat-6u",
    "cubesat-3u-control",
)
TITLES = {
    "thesis": "Thesis app example: thruster 1 for 0.05 s",
    "thesis-single": "Thesis: single thruster (1, then 2)",
    "thesis-opposite": "Thesis: opposite pair (1+6, then 2+5)",
    "thesis-collinear": "Thesis: collinear pair (1+2)",
    "cubesat-1u": "1U CubeSat, 1 mN MEMS cold gas, 500 km",
    "cubesat-3u": "3U CubeSat, 10 mN cold gas, 500 km",
    "cubesat-6u": "6U CubeSat, 25 mN cold gas, 500 km",
    "cubesat-3u-control": "3U CubeSat, closed-loop control",
}


def names() -> list[str]:
    found = {p.stem for p in HERE.glob("*.yaml")}
    return [n for n in ORDER if n in found] + sorted(found - set(ORDER))


def path(name: str) -> Path:
    p = HERE / f"{name}.yaml"
    if name not in names():
        raise ScenarioError(
            FieldIssue("preset", f"unknown preset {name!r}; one of {', '.join(names())}")
        )
    return p


def text(name: str) -> str:
    return path(name).read_text(encoding="utf-8")


def get(name: str) -> Scenario:
    """A fresh, validated copy (the caller may change it)."""
    return _parsed(name).model_copy(deep=True)


@functools.cache
def _parsed(name: str) -> Scenario:
    # Presets are package data: parsed and validated once per process, not on every call.
    return Scenario.from_yaml(text(name))


def title(name: str) -> str:
    """A short label (at most 60 characters); a preset without one in TITLES has its description."""
    path(name)  # unknown names fail here, naming the choices
    return TITLES.get(name) or description(name)


# The name the server looks up (server/api.py, GET /api/presets).
describe = title


def description(name: str) -> str:
    """The file's first comment line."""
    for line in text(name).splitlines():
        if line.startswith("#"):
            return line.lstrip("# ").strip()
    return ""


__all__ = ["describe", "description", "get", "names", "path", "text", "title"]

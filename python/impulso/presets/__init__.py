"""Ready-made scenarios, stored as commented YAML files next to this module.

`names()` lists them (thesis experiments first), `get(name)` returns a validated Scenario,
`text(name)` the file itself with its comments (what `impulso new --preset` prints).
"""

from __future__ import annotations

from pathlib import Path

from impulso.errors import FieldIssue, ScenarioError
from impulso.scenario import Scenario

HERE = Path(__file__).parent
ORDER = ("thesis", "thesis-single", "thesis-opposite", "thesis-collinear", "cubesat-1u", "cubesat-3u", "cubesat-6u")


def names() -> list[str]:
    found = {p.stem for p in HERE.glob("*.yaml")}
    return [n for n in ORDER if n in found] + sorted(found - set(ORDER))


def path(name: str) -> Path:
    p = HERE / f"{name}.yaml"
    if name not in names():
        raise ScenarioError(FieldIssue("preset", f"unknown preset {name!r}; one of {', '.join(names())}"))
    return p


def text(name: str) -> str:
    return path(name).read_text(encoding="utf-8")


def get(name: str) -> Scenario:
    return Scenario.from_yaml(text(name))


def description(name: str) -> str:
    """The file's first comment line."""
    for line in text(name).splitlines():
        if line.startswith("#"):
            return line.lstrip("# ").strip()
    return ""


__all__ = ["description", "get", "names", "path", "text"]

"""The scenario's checks that need the engine: a registry the engine fills on import.

The model's validator (`Scenario._cross_field`) runs its rules in a fixed order; three of them
need the core or the thruster layout, which live above the description (`impulso.engine`):
the EOP file's span, the cost bounds and the controller's controllability. The validator calls
them here, at their place in the order, and `impulso.engine` installs them when it is imported.
`impulso/__init__.py` imports the engine (through `simulate`) before any submodule runs, so
every entry point (`Scenario.from_dict`, the files, the command line, the API) has them.

`compile` and `warnings` are the engine's services behind `Scenario.compile()` and
`Scenario.warnings()`, installed the same way.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

# name -> the engine's callable: "eop_span" (scenario), "cost" (scenario, the firing spans),
# "controllable" (scenario), each returning None or raising the check's Rule; "compile"
# (scenario) -> the core's problem; "warnings" (scenario) -> list[FieldIssue].
_HOOKS: dict[str, Callable[..., Any]] = {}


def install(**hooks: Callable[..., Any]) -> None:
    """Register the engine's checks and services (impulso.engine does, on import)."""
    _HOOKS.update(hooks)


def run(name: str, *args: Any) -> Any:
    """Call the hook `name`; the engine not being imported is a packaging bug, not the user's."""
    try:
        hook = _HOOKS[name]
    except KeyError:
        raise RuntimeError(
            f"the scenario check {name!r} is not installed: import impulso (or impulso.engine)"
        ) from None
    return hook(*args)

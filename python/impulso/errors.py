"""The exception hierarchy users catch.

The core's exceptions are re-exported from `impulso._core` so that `except impulso.SpecError`
works whatever raised it. `ScenarioError` is ours: the scenario's own validation, one entry per
broken rule, each naming the field path (`firings[0].end_s`) and the rule.
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as _field
from typing import Any

try:
    from impulso._core import (
        CancelledError,
        ImpulsoError,
        IntegrationError,
        ReentryError,
        SpecError,
    )

    CORE_AVAILABLE = True
except ImportError:  # the compiled core is not built: scenarios still load, validate and export
    CORE_AVAILABLE = False

    class ImpulsoError(Exception):  # type: ignore[no-redef]
        """Base class of every impulso error."""

    class SpecError(ImpulsoError):  # type: ignore[no-redef]
        def __init__(self, field: str, reason: str):
            super().__init__(f"{field}: {reason}")
            self.field, self.reason = field, reason

    class IntegrationError(ImpulsoError):  # type: ignore[no-redef]
        def __init__(self, msg: str = "", t: float = float("nan")):
            super().__init__(msg)
            self.t = t

    class ReentryError(IntegrationError):  # type: ignore[no-redef]
        def __init__(
            self, msg: str = "", t: float = float("nan"), altitude_m: float = float("nan")
        ):
            super().__init__(msg, t)
            self.altitude_m = altitude_m

    class CancelledError(ImpulsoError):  # type: ignore[no-redef]
        def __init__(self, msg: str = "", t: float = float("nan")):
            super().__init__(msg)
            self.t = t


class CoreMissingError(ImpulsoError):
    """The compiled extension `impulso._core` is not importable (not built yet)."""


class MissingExtraError(ImpulsoError):
    """An optional dependency is not installed; the message says `pip install 'impulso[extra]'`."""

    def __init__(self, message: str, extra: str = "", module: str = ""):
        super().__init__(message)
        self.extra, self.module = extra, module


@dataclass(frozen=True)
class FieldIssue:
    """One broken rule: `field` is the path in the scenario (`thrusters.custom[2].direction`)."""

    field: str
    reason: str
    # A stable name of the rule and its numbers, for a client that words it in its own language
    # (docs/web.md, "Message codes"); "" when the rule has none and `reason` is all there is.
    code: str = ""
    params: dict[str, Any] = _field(default_factory=dict, compare=False, hash=False)

    def __str__(self) -> str:
        return f"{self.field}: {self.reason}" if self.field else self.reason


class ScenarioError(ImpulsoError, ValueError):
    """A scenario that breaks one or more rules. `issues` lists them all; `field` and `reason`
    are the first, for callers that report one."""

    def __init__(self, issues: list[FieldIssue] | FieldIssue):
        self.issues = [issues] if isinstance(issues, FieldIssue) else list(issues)
        if not self.issues:
            self.issues = [FieldIssue("", "invalid scenario")]
        super().__init__("\n".join(str(i) for i in self.issues))

    @property
    def field(self) -> str:
        return self.issues[0].field

    @property
    def reason(self) -> str:
        return self.issues[0].reason


__all__ = [
    "CORE_AVAILABLE",
    "CancelledError",
    "CoreMissingError",
    "FieldIssue",
    "ImpulsoError",
    "IntegrationError",
    "MissingExtraError",
    "ReentryError",
    "ScenarioError",
    "SpecError",
]

"""From pydantic's errors to `field.path: rule` messages a user can act on.

Validators raise `Rule(reason, *path)` when the broken rule belongs to a sub-field of the model
being validated (a cross-field check on `firings[2].thruster` runs on the whole scenario); the
path is appended to the location pydantic reports.
"""

from __future__ import annotations

from typing import Any

from pydantic import ValidationError

from impulso.errors import FieldIssue


class Rule(ValueError):
    """A broken rule at `path` below the model whose validator raised it."""

    def __init__(
        self, reason: str, *path: str | int, code: str = "", params: dict[str, Any] | None = None
    ):
        super().__init__(reason)
        self.reason = reason
        self.path = path
        self.code = code  # docs/web.md, "Message codes"
        self.params = params or {}


def format_path(loc: tuple[Any, ...]) -> str:
    """('firings', 0, 'end_s') -> 'firings[0].end_s'."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part:
            out += f".{part}" if out else str(part)
    return out


def _num(x: Any) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


def duration_words(seconds: float) -> str:
    """86400 -> "1 day", 2592000 -> "30 days", 5400 -> "1.5 hours": a long time as people say it."""
    for unit, size in (("day", 86400.0), ("hour", 3600.0), ("minute", 60.0)):
        if abs(seconds) >= size:
            n = round(seconds / size, 2)
            return f"{n:g} {unit}{'' if n == 1 else 's'}"
    return f"{seconds:g} s"


def _limit(x: Any, name: str) -> str:
    """A bound as the message states it: a time of an hour or more also in days or hours."""
    if name.endswith("_s") and isinstance(x, (int, float)) and abs(x) >= 3600:
        return f"{x:.15g} s ({duration_words(float(x))})"
    return _num(x)


# pydantic's error types -> (our code, our wording); docs/web.md lists the codes
_SIMPLE = {
    "missing": ("required", "is required"),
    "extra_forbidden": (
        "unknown_field",
        "unknown field (check the spelling; see schema/scenario.schema.json)",
    ),
    "finite_number": ("not_finite", "must be a finite number"),
    "float_parsing": ("not_a_number", "must be a number"),
    "float_type": ("not_a_number", "must be a number"),
    "int_parsing": ("not_an_integer", "must be an integer"),
    "int_type": ("not_an_integer", "must be an integer"),
    "int_from_float": ("not_an_integer", "must be an integer"),
    "bool_parsing": ("not_a_boolean", "must be true or false"),
    "bool_type": ("not_a_boolean", "must be true or false"),
    "string_type": ("not_a_string", "must be a string"),
    "list_type": ("not_a_list", "must be a list"),
    "tuple_type": ("not_a_list", "must be a list"),
    "dict_type": ("not_a_mapping", "must be a mapping"),
    "model_type": ("not_a_mapping", "must be a mapping"),
    "model_attributes_type": ("not_a_mapping", "must be a mapping"),
    "datetime_parsing": ("not_a_date", "must be an ISO 8601 date and time (2026-01-01T00:00:00Z)"),
    "datetime_type": ("not_a_date", "must be an ISO 8601 date and time (2026-01-01T00:00:00Z)"),
    "datetime_from_date_parsing": (
        "not_a_date",
        "must be an ISO 8601 date and time (2026-01-01T00:00:00Z)",
    ),
}
_BOUNDS = {
    "greater_than": ("greater than", "gt"),
    "greater_than_equal": ("at least", "ge"),
    "less_than": ("less than", "lt"),
    "less_than_equal": ("at most", "le"),
}


def _reason(err: dict) -> tuple[str, str, dict[str, Any]]:
    """Our (wording, code, params) for pydantic's error types; anything else keeps pydantic's
    message and has no code."""
    kind, ctx = err["type"], err.get("ctx") or {}
    if kind in _SIMPLE:
        code, reason = _SIMPLE[kind]
        return reason, code, {}
    if kind in _BOUNDS:
        words, key = _BOUNDS[kind]
        name = next((p for p in reversed(err.get("loc", ())) if isinstance(p, str)), "")
        limit = ctx[key]
        return f"must be {words} {_limit(limit, name)}", kind, {"limit": limit}
    if kind == "literal_error":
        return (
            f"must be one of {ctx.get('expected', '')}",
            "one_of",
            {"expected": str(ctx.get("expected", ""))},
        )
    if kind in ("too_short", "too_long"):
        if (
            ctx.get("min_length") == 3 or ctx.get("max_length") == 3
        ):  # every 3-vector of the scenario
            return "must be a list of 3 numbers [x, y, z]", "vector3", {}
        if kind == "too_short":
            return (
                f"must have at least {ctx['min_length']} item{'s' if ctx['min_length'] != 1 else ''}",
                "too_few_items",
                {"min": ctx["min_length"]},
            )
        return (
            f"must have at most {ctx['max_length']} items",
            "too_many_items",
            {"max": ctx["max_length"]},
        )
    if kind == "string_too_short":
        return "must not be empty", "required", {}
    if kind == "string_too_long":
        return (
            f"must be at most {ctx['max_length']} characters",
            "text_too_long",
            {"max": ctx["max_length"]},
        )
    if kind == "value_error":
        e = ctx.get("error")
        return (
            getattr(e, "reason", None) or str(e),
            getattr(e, "code", "") or "invalid",
            dict(getattr(e, "params", {}) or {}),
        )
    return err["msg"], "invalid", {}


def _clean_loc(loc: tuple[Any, ...]) -> tuple[Any, ...]:
    # Unions and tagged choices add the branch's type name to the location: not a field.
    return tuple(
        p for p in loc if not (isinstance(p, str) and ("[" in p or p.startswith("function-")))
    )


def issues_from_pydantic(err: ValidationError, prefix: tuple = ()) -> list[FieldIssue]:
    issues: list[FieldIssue] = []
    seen: set[tuple[str, str]] = set()
    for e in err.errors():
        loc = prefix + _clean_loc(tuple(e["loc"]))
        extra = getattr((e.get("ctx") or {}).get("error"), "path", ())
        reason, code, params = _reason(e)
        issue = FieldIssue(format_path(loc + tuple(extra)), reason, code, params)
        key = (issue.field, issue.reason)
        if key not in seen:
            seen.add(key)
            issues.append(issue)
    return issues

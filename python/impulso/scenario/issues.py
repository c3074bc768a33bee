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

    def __init__(self, reason: str, *path: str | int):
        super().__init__(reason)
        self.reason = reason
        self.path = path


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


def _reason(err: dict) -> str:
    """Our wording for pydantic's error types; anything else keeps pydantic's message."""
    kind, ctx = err["type"], err.get("ctx") or {}
    simple = {
        "missing": "is required",
        "extra_forbidden": "unknown field (check the spelling; see schema/scenario.schema.json)",
        "finite_number": "must be a finite number",
        "float_parsing": "must be a number",
        "float_type": "must be a number",
        "int_parsing": "must be an integer",
        "int_type": "must be an integer",
        "int_from_float": "must be an integer",
        "bool_parsing": "must be true or false",
        "bool_type": "must be true or false",
        "string_type": "must be a string",
        "list_type": "must be a list",
        "tuple_type": "must be a list",
        "dict_type": "must be a mapping",
        "model_type": "must be a mapping",
        "model_attributes_type": "must be a mapping",
        "datetime_parsing": "must be an ISO 8601 date and time (2026-01-01T00:00:00Z)",
        "datetime_type": "must be an ISO 8601 date and time (2026-01-01T00:00:00Z)",
        "datetime_from_date_parsing": "must be an ISO 8601 date and time (2026-01-01T00:00:00Z)",
    }
    if kind in simple:
        return simple[kind]
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        word = {
            "greater_than": ("greater than", "gt"),
            "greater_than_equal": ("at least", "ge"),
            "less_than": ("less than", "lt"),
            "less_than_equal": ("at most", "le"),
        }[kind]
        return f"must be {word[0]} {_num(ctx[word[1]])}"
    if kind == "literal_error":
        return f"must be one of {ctx.get('expected', '')}"
    if kind in ("too_short", "too_long"):
        if ctx.get("min_length") == 3 or ctx.get("max_length") == 3:  # every 3-vector of the scenario
            return "must be a list of 3 numbers [x, y, z]"
        if kind == "too_short":
            return f"must have at least {ctx['min_length']} item{'s' if ctx['min_length'] != 1 else ''}"
        return f"must have at most {ctx['max_length']} items"
    if kind == "string_too_short":
        return "must not be empty"
    if kind == "string_too_long":
        return f"must be at most {ctx['max_length']} characters"
    if kind == "value_error":
        e = ctx.get("error")
        return getattr(e, "reason", None) or str(e)
    return err["msg"]


def _clean_loc(loc: tuple[Any, ...]) -> tuple[Any, ...]:
    # Unions and tagged choices add the branch's type name to the location: not a field.
    return tuple(p for p in loc if not (isinstance(p, str) and ("[" in p or p.startswith("function-"))))


def issues_from_pydantic(err: ValidationError, prefix: tuple = ()) -> list[FieldIssue]:
    issues: list[FieldIssue] = []
    seen: set[tuple[str, str]] = set()
    for e in err.errors():
        loc = prefix + _clean_loc(tuple(e["loc"]))
        extra = getattr((e.get("ctx") or {}).get("error"), "path", ())
        issue = FieldIssue(format_path(loc + tuple(extra)), _reason(e))
        key = (issue.field, issue.reason)
        if key not in seen:
            seen.add(key)
            issues.append(issue)
    return issues

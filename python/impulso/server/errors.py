"""Error answers: every 422 names the field, as the scenario does (`firings[0].end_s`).

The body of a 422 is FastAPI's usual shape, each entry with one more key, `field`, the path in
the scenario as a person writes it:
`{"detail": [{"loc": ["body", "firings", 0, "end_s"], "field": "firings[0].end_s",
"msg": "must be greater than start_s", "type": "value_error"}]}`.
"""

from __future__ import annotations

import re
from typing import Any, Iterable

from fastapi import Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

# pydantic puts validator and union labels into `loc` ("function-after[...]", "tagged-union[...]");
# they are not fields a person typed
_LABEL = re.compile(r"[\[\](),\s-]")
_PATH_PART = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def field_path(loc: Iterable[Any]) -> str:
    """("body", "firings", 0, "end_s") -> "firings[0].end_s"."""
    out = ""
    parts = list(loc)
    if parts and parts[0] == "body":
        parts = parts[1:]
    for part in parts:
        if isinstance(part, int):
            out += f"[{part}]"
        elif isinstance(part, str) and part and not _LABEL.search(part):
            out += f".{part}" if out else part
    return out


def loc_from_path(path: str) -> list[Any]:
    """"firings[0].end_s" -> ["body", "firings", 0, "end_s"]."""
    loc: list[Any] = ["body"]
    for name, index in _PATH_PART.findall(path or ""):
        loc.append(int(index) if index else name)
    return loc


def issue(field: str, msg: str, type_: str = "value_error") -> dict[str, Any]:
    return {"loc": loc_from_path(field), "field": field, "msg": msg, "type": type_}


def unprocessable(issues: list[dict[str, Any]]) -> JSONResponse:
    return JSONResponse(status_code=422, content={"detail": issues})


def _clean_msg(msg: str) -> str:
    # pydantic prefixes custom errors with "Value error, "; the field already says where
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            return msg[len(prefix):]
    return msg


class _Errors:
    """Duck-types pydantic.ValidationError for impulso.scenario.issues (it only calls errors())."""

    def __init__(self, errors: list[dict[str, Any]]):
        self._errors = errors

    def errors(self) -> list[dict[str, Any]]:
        return self._errors


_LOCATIONS = ("body", "query", "path", "header", "cookie")


def from_pydantic_errors(errors: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """FastAPI's or pydantic's error dicts -> our entries. Scenario errors are worded by
    impulso.scenario.issues (the scenario's own messages, cross-field rules at their field)."""
    out: list[dict[str, Any]] = []
    body: list[dict[str, Any]] = []
    for err in errors:
        loc = tuple(err.get("loc", ()))
        if loc and loc[0] in _LOCATIONS and loc[0] != "body":
            out.append({"loc": list(loc), "field": ".".join(str(p) for p in loc[1:]),
                        "msg": _clean_msg(str(err.get("msg", "invalid value"))), "type": err.get("type", "value_error")})
            continue
        if loc and loc[0] == "body":
            loc = loc[1:]
        if err.get("type") == "json_invalid":
            out.append({"loc": ["body"], "field": "", "type": "json_invalid",
                        "msg": f"the body is not valid JSON: {(err.get('ctx') or {}).get('error', err.get('msg'))}"})
            continue
        if err.get("type") == "missing" and not loc:
            out.append({"loc": ["body"], "field": "", "type": "missing", "msg": "a JSON scenario body is required"})
            continue
        body.append({**err, "loc": loc})
    if body:
        try:
            from impulso.scenario.issues import issues_from_pydantic
        except ImportError:  # pragma: no cover - the scenario package is part of impulso
            issues_from_pydantic = None
        if issues_from_pydantic is not None:
            out.extend(issue(i.field, i.reason) for i in issues_from_pydantic(_Errors(body)))  # type: ignore[arg-type]
        else:
            seen = set()
            for err in body:
                path = field_path(err["loc"])
                msg = _clean_msg(str(err.get("msg", "invalid value")))
                if (path, msg) not in seen:
                    seen.add((path, msg))
                    out.append(issue(path, msg, err.get("type", "value_error")))
    return out


def from_scenario_error(exc: Any) -> list[dict[str, Any]]:
    """impulso.errors.ScenarioError (issues with field and reason) or SpecError (field, reason)."""
    issues = getattr(exc, "issues", None)
    if issues:
        return [issue(i.field, i.reason) for i in issues]
    return [issue(getattr(exc, "field", "") or "", getattr(exc, "reason", None) or str(exc))]


async def request_validation_handler(request: Request, exc: RequestValidationError) -> JSONResponse:
    return unprocessable(from_pydantic_errors(exc.errors()))

"""Error answers: every error names the field or the reason, in one shape.

Every 4xx and 5xx body is FastAPI's 422 shape, each entry with one more key, `field`, the path
in the scenario as a person writes it (empty when the error is about the request as a whole):
`{"detail": [{"loc": ["body", "firings", 0, "end_s"], "field": "firings[0].end_s",
"msg": "must be greater than start_s", "type": "value_error"}]}`. `type` says what kind of
error it is (`not_found`, `busy`, `limit`, `disk_full`, `internal`, ...). No traceback is ever
sent: an unexpected exception is a 500 whose message names the exception, and the trace goes to
the server's log.
"""

from __future__ import annotations

import logging
import re
import sqlite3
from collections.abc import Iterable
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from impulso.server.store import DISK_FULL_REASON, is_disk_full

log = logging.getLogger("impulso.server")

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
    """ "firings[0].end_s" -> ["body", "firings", 0, "end_s"]."""
    loc: list[Any] = ["body"]
    for name, index in _PATH_PART.findall(path or ""):
        loc.append(int(index) if index else name)
    return loc


def issue(
    field: str,
    msg: str,
    type_: str = "value_error",
    *,
    code: str = "",
    params: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """One entry of an error answer; `code` and `params` name the rule for a client that words
    it itself (docs/web.md, "Message codes"), `msg` is the English wording."""
    return {
        "loc": loc_from_path(field),
        "field": field,
        "msg": msg,
        "type": type_,
        "code": code,
        "params": params or {},
    }


def from_field_issue(i: Any, type_: str = "value_error") -> dict[str, Any]:
    """An impulso.errors.FieldIssue as an entry."""
    return issue(
        i.field, i.reason, type_, code=getattr(i, "code", ""), params=getattr(i, "params", None)
    )


def unprocessable(issues: list[dict[str, Any]]) -> JSONResponse:
    return JSONResponse(status_code=422, content={"detail": issues})


def error_body(
    msg: str, *, field: str = "", type_: str = "error", loc: list[Any] | None = None
) -> dict[str, Any]:
    return {
        "detail": [
            {
                "loc": loc if loc is not None else ([] if not field else loc_from_path(field)),
                "field": field,
                "msg": msg,
                "type": type_,
            }
        ]
    }


def problem(
    status: int,
    msg: str,
    *,
    field: str = "",
    type_: str = "error",
    loc: list[Any] | None = None,
    headers: dict[str, str] | None = None,
) -> JSONResponse:
    return JSONResponse(
        status_code=status,
        content=error_body(msg, field=field, type_=type_, loc=loc),
        headers=headers,
    )


class ApiError(Exception):
    """Raised by a handler for an answer other than 2xx: `problem(...)` with these arguments."""

    def __init__(
        self,
        status: int,
        msg: str,
        *,
        field: str = "",
        type_: str = "error",
        loc: list[Any] | None = None,
        headers: dict[str, str] | None = None,
        issues: list[dict[str, Any]] | None = None,
    ):
        super().__init__(msg)
        self.status, self.msg, self.field, self.type, self.loc, self.headers = (
            status,
            msg,
            field,
            type_,
            loc,
            headers,
        )
        self.issues = issues  # several entries (a 422 of a scenario), instead of msg and field

    def entries(self) -> list[dict[str, Any]]:
        """The entries of the answer's `detail`."""
        if self.issues:
            return self.issues
        return error_body(self.msg, field=self.field, type_=self.type, loc=self.loc)["detail"]

    def response(self) -> JSONResponse:
        return JSONResponse(
            status_code=self.status, content={"detail": self.entries()}, headers=self.headers
        )


def not_found(msg: str, field: str = "run_id") -> ApiError:
    return ApiError(404, msg, field=field, type_="not_found", loc=["path", field])


def out_of_range(exc: ArithmeticError) -> ApiError:
    """A number the scenario's own checks could not handle (a date past year 9999, say): the
    input's fault, so a 422 with the reason, not a 500."""
    return ApiError(
        422,
        f"a value is out of range ({type(exc).__name__}: {exc})",
        type_="out_of_range",
        loc=["body"],
    )


_STATUS_TYPES = {
    400: "bad_request",
    404: "not_found",
    405: "method_not_allowed",
    409: "conflict",
    413: "too_large",
    415: "unsupported_media_type",
}


def _clean_msg(msg: str) -> str:
    # pydantic prefixes custom errors with "Value error, "; the field already says where
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            return msg[len(prefix) :]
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
            out.append(
                {
                    "loc": list(loc),
                    "field": ".".join(str(p) for p in loc[1:]),
                    "msg": _clean_msg(str(err.get("msg", "invalid value"))),
                    "type": err.get("type", "value_error"),
                }
            )
            continue
        if loc and loc[0] == "body":
            loc = loc[1:]
        if err.get("type") == "json_invalid":
            out.append(
                {
                    "loc": ["body"],
                    "field": "",
                    "type": "json_invalid",
                    "msg": f"the body is not valid JSON: {(err.get('ctx') or {}).get('error', err.get('msg'))}",
                }
            )
            continue
        if err.get("type") == "missing" and not loc:
            out.append(
                {
                    "loc": ["body"],
                    "field": "",
                    "type": "missing",
                    "msg": "a JSON scenario body is required",
                }
            )
            continue
        body.append({**err, "loc": loc})
    if body:
        try:
            from impulso.scenario.issues import issues_from_pydantic
        except ImportError:  # pragma: no cover - the scenario package is part of impulso
            issues_from_pydantic = None
        if issues_from_pydantic is not None:
            out.extend(from_field_issue(i) for i in issues_from_pydantic(_Errors(body)))  # type: ignore[arg-type]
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
        return [from_field_issue(i) for i in issues]
    return [issue(getattr(exc, "field", "") or "", getattr(exc, "reason", None) or str(exc))]


async def request_validation_handler(request: Request, exc: RequestValidationError) -> JSONResponse:
    return unprocessable(from_pydantic_errors(exc.errors()))


async def api_error_handler(request: Request, exc: ApiError) -> JSONResponse:
    return exc.response()


async def http_exception_handler(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    """Starlette's own 404 (no such route), 405 and the like, in the shape of every error."""
    msg = exc.detail if isinstance(exc.detail, str) and exc.detail else f"HTTP {exc.status_code}"
    if exc.status_code == 404 and msg == "Not Found":
        msg = f"no such path: {request.url.path}"
    elif exc.status_code == 405 and msg == "Method Not Allowed":
        msg = f"{request.method} is not allowed on {request.url.path}"
    return problem(
        exc.status_code,
        msg,
        type_=_STATUS_TYPES.get(exc.status_code, "error"),
        headers=getattr(exc, "headers", None),
    )


def internal_error(exc: BaseException) -> JSONResponse:
    if is_disk_full(exc):
        return problem(507, f"{DISK_FULL_REASON} ({exc})", type_="disk_full")
    log.error("internal error", exc_info=exc)
    text = str(exc).strip()
    return problem(
        500,
        f"internal error: {type(exc).__name__}" + (f": {text}" if text else ""),
        type_="internal",
    )


async def storage_error_handler(request: Request, exc: Exception) -> JSONResponse:
    """OSError and sqlite3.Error: 507 when the disk is full, else a 500 with the reason."""
    return internal_error(exc)


class CatchAll:
    """ASGI middleware: anything else a handler raised becomes a JSON 500 naming the exception
    (Starlette's own 500 handler re-raises, and the server then drops the connection)."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def watched(message: Message) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, receive, watched)
        except Exception as exc:
            if started:  # too late for an answer: the server closes the connection
                raise
            await internal_error(exc)(scope, receive, send)


def install(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, request_validation_handler)  # type: ignore[arg-type]
    app.add_exception_handler(ApiError, api_error_handler)  # type: ignore[arg-type]
    app.add_exception_handler(StarletteHTTPException, http_exception_handler)  # type: ignore[arg-type]
    app.add_exception_handler(OSError, storage_error_handler)
    app.add_exception_handler(sqlite3.Error, storage_error_handler)
    app.add_middleware(CatchAll)  # call install() after every other add_middleware: outermost

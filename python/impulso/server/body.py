"""JSON request bodies, read and checked strictly, off the event loop.

A key given twice is an error naming its path (json.loads would keep the last one); a number
must be a JSON number (`"10"` is not 10) and a thruster an integer (`true` is not 1): the model
is validated in pydantic's strict JSON mode. Nesting too deep for the parser is a 422, not a
RecursionError, and so is an integer longer than Python converts (4300 digits). Every failure
is a 422 (415 for another media type) naming the field.
"""

from __future__ import annotations

import json
import sys
from typing import Any, TypeVar

from fastapi import Request
from pydantic import BaseModel, ValidationError
from starlette.concurrency import run_in_threadpool

from impulso.server import errors

M = TypeVar("M", bound=BaseModel)

JSON_TYPES = ("application/json",)


def media_type(request: Request) -> str:
    return request.headers.get("content-type", "").split(";", 1)[0].strip().lower()


def require_media_type(
    request: Request, allowed: tuple[str, ...], *, missing_ok: bool = False
) -> None:
    kind = media_type(request)
    if (
        (not kind and missing_ok)
        or kind in allowed
        or (kind.endswith("+json") and "application/json" in allowed)
    ):
        return
    said = f"Content-Type {kind!r}" if kind else "no Content-Type"
    raise errors.ApiError(
        415,
        f"{said}: this endpoint takes {' or '.join(allowed)}",
        field="content-type",
        loc=["header", "content-type"],
        type_="unsupported_media_type",
    )


class _Object(dict):
    """A JSON object that remembers the keys its text gave more than once."""

    twice: list[str]


def _pairs(pairs: list[tuple[str, Any]]) -> _Object:
    out = _Object()
    out.twice = []
    for key, value in pairs:
        if key in out:
            out.twice.append(key)
        out[key] = value
    return out


class _LongInteger(str):
    """The digits of an integer longer than `int()` converts (sys.get_int_max_str_digits)."""


def _integer(text: str) -> int | _LongInteger:
    try:
        return int(text)
    except ValueError:  # over the digit limit: no bound of the scenario is that far
        return _LongInteger(text)


def _first_problem(data: Any) -> tuple[str, str] | None:
    """(path, message) of the first key given twice ("firings[0].thruster") or integer too long
    to read, or None. Iterative: the depth is whatever the parser accepted."""
    stack: list[tuple[str, Any]] = [("", data)]
    while stack:
        path, value = stack.pop()
        if isinstance(value, _Object):
            if value.twice:
                key = value.twice[0]
                return (f"{path}.{key}" if path else key), f"key {key!r} is given twice"
            stack.extend(
                (f"{path}.{k}" if path else k, v) for k, v in reversed(list(value.items()))
            )
        elif isinstance(value, list):
            stack.extend((f"{path}[{i}]", v) for i, v in reversed(list(enumerate(value))))
        elif isinstance(value, _LongInteger):
            return path, (
                f"an integer of {len(value.lstrip('-'))} digits is beyond every bound (a number here has "
                f"at most {sys.get_int_max_str_digits()} digits)"
            )
    return None


def loads_unique(raw: bytes) -> Any:
    """The body as JSON, refusing duplicate keys, bad UTF-8 and runaway nesting (422)."""

    def bad(msg: str, type_: str = "json_invalid", field: str = "") -> errors.ApiError:
        return errors.ApiError(422, msg, field=field, type_=type_, loc=errors.loc_from_path(field))

    if not raw.strip():
        raise bad("a JSON body is required", "missing")
    try:
        data = json.loads(raw.decode("utf-8"), object_pairs_hook=_pairs, parse_int=_integer)
    except UnicodeDecodeError as exc:
        raise bad(f"the body is not UTF-8 text (byte {exc.start})") from None
    except json.JSONDecodeError as exc:
        raise bad(
            f"the body is not valid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        ) from None
    except RecursionError:
        raise bad("the body is nested too deeply", "too_deep") from None
    problem = _first_problem(data)
    if problem is not None:
        path, msg = problem
        raise bad(msg, "duplicate_key" if msg.startswith("key ") else "out_of_range", path)
    return data


def validate_strict(model: type[M], raw: bytes) -> M:
    """The model from the body: duplicate keys refused, then pydantic's strict JSON mode."""
    data = loads_unique(raw)
    if not isinstance(data, dict):
        raise errors.ApiError(
            422,
            f"the body must be a JSON object, not {type(data).__name__}",
            type_="model_type",
            loc=["body"],
        )
    try:
        return model.model_validate_json(raw, strict=True)
    except ValidationError as exc:
        raise errors.ApiError(
            422, "invalid body", issues=errors.from_pydantic_errors(exc.errors())
        ) from None
    except ArithmeticError as exc:  # raised inside a validator, not wrapped by pydantic
        raise errors.out_of_range(exc) from None


async def strict_body(request: Request, model: type[M]) -> M:
    require_media_type(request, JSON_TYPES, missing_ok=True)
    raw = await request.body()
    return await run_in_threadpool(validate_strict, model, raw)


def openapi_body(schema_name: str) -> dict[str, Any]:
    """openapi_extra for a route whose body a dependency reads (FastAPI cannot see it)."""
    return {
        "requestBody": {
            "required": True,
            "content": {
                "application/json": {"schema": {"$ref": f"#/components/schemas/{schema_name}"}}
            },
        }
    }

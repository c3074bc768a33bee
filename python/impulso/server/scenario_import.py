"""POST /api/scenarios/import: a scenario file (YAML or JSON text) to the JSON body of POST /api/runs.

Parsing YAML is slow (seconds for a file near the body limit), so it runs in a worker thread,
a few at a time, and the event loop stays free. Before the YAML loader (which recurses) sees
the text, a pass of libyaml's event parser (iterative, fast) bounds what it would build: too
many lines, too deep a nesting, or anchors and aliases that expand past a number of values are
a 422 naming the reason; the body size is bounded by the server's body limit (413).
"""

from __future__ import annotations

import asyncio
from typing import Any

import yaml
from fastapi import APIRouter, Request
from starlette.concurrency import run_in_threadpool

from impulso import errors as impulso_errors
from impulso.scenario import Scenario
from impulso.server import errors
from impulso.server.body import require_media_type
from impulso.server.limits import Limits
from impulso.server.models import ValidationFailure

router = APIRouter(prefix="/api")

MEDIA_TYPES = (
    "application/yaml",
    "application/x-yaml",
    "text/yaml",
    "text/x-yaml",
    "text/plain",
    "application/json",
)

_OPEN = (yaml.MappingStartEvent, yaml.SequenceStartEvent)
_CLOSE = (yaml.MappingEndEvent, yaml.SequenceEndEvent)


def _too(msg: str, type_: str = "limit") -> errors.ApiError:
    return errors.ApiError(422, msg, type_=type_, loc=["body"])


def check_structure(text: str, limits: Limits) -> None:
    """Raise a 422 if the YAML text is longer, deeper or expands to more values than the limits.
    A syntax error is left to the loader, which words it with its line."""
    lines = text.count("\n") + (0 if text.endswith("\n") else 1)
    if lines > limits.max_import_lines:
        raise _too(f"the file has {lines} lines; this server's limit is {limits.max_import_lines}")
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    sizes: list[int] = [0]  # values inside each open collection, aliases expanded
    anchors: list[str | None] = []
    anchored: dict[str, int] = {}
    total = 0
    try:
        for ev in yaml.parse(text, Loader=loader):
            if isinstance(ev, _OPEN):
                if len(anchors) >= limits.max_import_depth:
                    raise _too(
                        f"the file nests deeper than {limits.max_import_depth} levels "
                        f"(at line {ev.start_mark.line + 1})",
                        "too_deep",
                    )
                sizes.append(0)
                anchors.append(ev.anchor)
                continue
            if isinstance(ev, _CLOSE):
                n = sizes.pop() + 1
                anchor = anchors.pop()
            elif isinstance(ev, yaml.ScalarEvent):
                n, anchor = 1, ev.anchor
            elif isinstance(ev, yaml.AliasEvent):
                n, anchor = anchored.get(ev.anchor, 1), None
            else:
                continue
            if anchor:
                anchored[anchor] = n
            sizes[-1] += n
            total = sizes[0] + sum(sizes[1:])
            if total > limits.max_import_values:
                raise _too(
                    f"the file holds more than {limits.max_import_values} values (aliases expanded); "
                    "this server's limit is that many"
                )
    except yaml.YAMLError as exc:
        # libyaml's own nesting limit (it scans ahead); any other error the loader words itself
        if "nesting depth" in str(getattr(exc, "problem", "")):
            raise _too(
                f"the file nests deeper than {limits.max_import_depth} levels", "too_deep"
            ) from None


def parse(raw: bytes, limits: Limits) -> dict[str, Any]:
    """In a worker thread: bytes to the scenario's JSON, or an ApiError."""
    from impulso.scenario.io import scenario_from_text

    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise errors.ApiError(
            422, f"the file is not UTF-8 text (byte {exc.start})", type_="value_error", loc=["body"]
        ) from None
    check_structure(text, limits)
    try:
        scenario = scenario_from_text(text, source="file")
    except impulso_errors.ScenarioError as exc:
        raise errors.ApiError(422, str(exc), issues=errors.from_scenario_error(exc)) from None
    except ArithmeticError as exc:
        raise errors.out_of_range(exc) from None
    except RecursionError:  # the depth check should make this unreachable; belt and braces
        raise _too("the file nests too deeply", "too_deep") from None
    return scenario.model_dump(mode="json")


@router.post(
    "/scenarios/import",
    response_model=Scenario,
    responses={
        422: {
            "model": ValidationFailure,
            "description": "not a valid scenario file: the reason, or the field",
        },
        413: {"model": ValidationFailure, "description": "larger than the body limit"},
        415: {"model": ValidationFailure, "description": "not a YAML or JSON media type"},
    },
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {
                "application/yaml": {"schema": {"type": "string"}},
                "text/plain": {"schema": {"type": "string"}},
            },
        }
    },
)
async def import_yaml(request: Request) -> Any:
    """A scenario file (YAML or JSON text) to the JSON body POST /api/runs takes."""
    require_media_type(request, MEDIA_TYPES)
    raw = await request.body()
    limits: Limits = request.app.state.limits
    slots: asyncio.Semaphore = request.app.state.import_slots
    async with slots:
        return await run_in_threadpool(parse, raw, limits)

"""The HTTP API of docs/web.md: runs, results, presets, and what the web app needs (rename, cancel,
compare, YAML).

Handlers validate, store and hand work to the RunManager; none of them computes physics.
"""

from __future__ import annotations

import asyncio
import copy
import re
import time
import uuid
from typing import Any

from fastapi import APIRouter, Depends, Query, Request, Response
from fastapi.responses import JSONResponse
from pydantic import ValidationError
from sse_starlette.sse import EventSourceResponse

from impulso import errors as impulso_errors
from impulso.scenario import Scenario
from impulso.server import errors
from impulso.server.body import openapi_body, strict_body
from impulso.server.events import progress_events
from impulso.server.limits import Limits, check_scenario, output_points
from impulso.server.models import (
    CompareCreated,
    Health,
    PresetInfo,
    RunCreated,
    RunDetail,
    RunInfo,
    RunPatch,
    ValidationFailure,
    ValidationOk,
    ValidationReport,
)
from impulso.server.runner import Busy, RunManager
from impulso.server.store import TERMINAL, RunRecord, Store


def _presets() -> Any:
    import impulso.presets

    return impulso.presets


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("impulso")
    except Exception:
        return "0"


router = APIRouter(prefix="/api")

SSE_MIN_INTERVAL_S = 0.02
SSE_WAIT_S = 10.0

_UNPROCESSABLE = {
    422: {"model": ValidationFailure, "description": "invalid scenario: each entry names its field"}
}
_NOT_FOUND = {404: {"model": ValidationFailure, "description": "no such run"}}
_BUSY = {429: {"model": ValidationFailure, "description": "too many runs queued or running"}}
_CONFLICT = {409: {"model": ValidationFailure, "description": "the run is not done"}}


async def scenario_body(request: Request) -> Scenario:  # type: ignore[valid-type]
    """The scenario of a JSON body, strictly (impulso.server.body)."""
    return await strict_body(request, Scenario)


async def patch_body(request: Request) -> RunPatch:
    return await strict_body(request, RunPatch)


_SCENARIO_BODY = openapi_body("Scenario")


def _store(request: Request) -> Store:
    return request.app.state.store


def _manager(request: Request) -> RunManager:
    return request.app.state.manager


def _limits(request: Request) -> Limits:
    return request.app.state.limits


def scenario_json(scenario: Any) -> dict[str, Any]:
    """The scenario as the JSON body POST /api/runs takes (round-trips through Scenario)."""
    return scenario.model_dump(mode="json")


def _attitude_model(scenario: dict[str, Any]) -> str | None:
    model = scenario.get("model")
    return model.get("attitude") if isinstance(model, dict) else None


def _info(rec: RunRecord, manager: RunManager) -> dict[str, Any]:
    d = rec.to_dict(with_scenario=True)
    live = manager.live(rec.id)
    if live is not None:
        d.update(status=live.status, progress=live.progress, error=live.error)
    d["duration_s"] = rec.scenario.get("duration_s")
    return d


def _get(request: Request, run_id: str) -> RunRecord:
    rec = _store(request).get(run_id)
    if rec is None:
        raise errors.not_found(f"no run {run_id!r}")
    return rec


def _problems(scenario: Any, limits: Limits) -> list[dict[str, Any]]:
    """Checks beyond the schema: the server's limits and the scenario's own compile step."""
    issues = check_scenario(scenario, limits)
    if issues:
        return issues
    compile_ = getattr(scenario, "compile", None)
    if callable(compile_):
        try:
            compile_()
        except (impulso_errors.ScenarioError, impulso_errors.SpecError) as exc:
            return errors.from_scenario_error(exc)
        except impulso_errors.CoreMissingError:
            pass  # the run will fail with that message; the scenario itself is fine
        except ArithmeticError as exc:
            return errors.out_of_range(exc).entries()
    return []


def _prepare(scenario: Any, limits: Limits) -> JSONResponse | None:
    """A 422 with _problems, if any."""
    issues = _problems(scenario, limits)
    return errors.unprocessable(issues) if issues else None


def _core_missing(exc: ImportError) -> JSONResponse:
    return errors.problem(
        503,
        f"the compiled core is not available ({exc}); build it with `make build`",
        type_="core_missing",
    )


def _busy(exc: Busy) -> JSONResponse:
    return errors.problem(429, str(exc), type_="busy", headers={"Retry-After": "2"})


# -- service ----------------------------------------------------------------------------------


@router.get("/health", response_model=Health)
def health(request: Request) -> dict[str, Any]:
    try:
        import impulso._core  # noqa: F401

        core = True
    except ImportError:
        core = False
    manager, limits = _manager(request), _limits(request)
    return {
        "status": "ok",
        "version": _version(),
        "core": core,
        "workers": manager.workers,
        "active_runs": manager.active_count(),
        "max_active_runs": limits.max_active_runs,
    }


@router.get("/presets", response_model=list[PresetInfo])
def list_presets() -> list[dict[str, Any]]:
    presets = _presets()
    # a short label for menus (impulso.presets.title: at most 60 characters)
    return [{"name": name, "title": presets.title(name)} for name in presets.names()]


@router.get("/presets/{name}", response_model=Scenario, responses=_NOT_FOUND)
def get_preset(name: str) -> Any:
    presets = _presets()
    if name not in presets.names():
        raise errors.not_found(
            f"no preset {name!r}; presets: {', '.join(presets.names())}", field="name"
        )
    return scenario_json(presets.get(name))


# -- runs -------------------------------------------------------------------------------------


@router.post(
    "/runs",
    status_code=202,
    response_model=RunCreated,
    responses={**_UNPROCESSABLE, **_BUSY},
    openapi_extra=_SCENARIO_BODY,
)
def create_run(request: Request, scenario: Scenario = Depends(scenario_body)) -> Any:  # type: ignore[valid-type]
    limits, manager, store = _limits(request), _manager(request), _store(request)
    problem = _prepare(scenario, limits)
    if problem is not None:
        return problem
    try:
        manager.reserve(1)
    except Busy as exc:
        return _busy(exc)
    body = scenario_json(scenario)
    rec = store.create(body, model=_attitude_model(body))
    try:
        manager.submit(rec.id, scenario)
    except Busy as exc:
        store.delete(rec.id)
        return _busy(exc)
    except ImportError as exc:
        store.delete(rec.id)
        return _core_missing(exc)
    return {"id": rec.id, "warnings": _warnings(scenario)}


def _warnings(scenario: Any) -> list[dict[str, Any]]:
    """The scenario's warnings (impulso.engine.warnings): the run goes ahead, the user is told."""
    return [
        {"field": w.field, "msg": w.reason, "code": w.code, "params": w.params}
        for w in scenario.warnings()
    ]


@router.get("/runs", response_model=list[RunInfo])
def list_runs(
    request: Request, limit: int = Query(200, ge=1, le=1000), offset: int = Query(0, ge=0)
) -> Any:
    manager = _manager(request)
    return [_info(r, manager) for r in _store(request).list(limit=limit, offset=offset)]


@router.get("/runs/{run_id}", response_model=RunDetail, responses=_NOT_FOUND)
def get_run(run_id: str, request: Request) -> Any:
    return _info(_get(request, run_id), _manager(request))


@router.patch(
    "/runs/{run_id}",
    response_model=RunInfo,
    responses={**_NOT_FOUND, **_UNPROCESSABLE},
    openapi_extra=openapi_body("RunPatch"),
)
def rename_run(run_id: str, request: Request, patch: RunPatch = Depends(patch_body)) -> Any:
    _get(request, run_id)
    name = patch.name.strip()
    if not name:
        return errors.unprocessable([errors.issue("name", "must not be blank")])
    rec = _store(request).rename(run_id, name)
    if rec is None:
        raise errors.not_found(f"no run {run_id!r}")
    return _info(rec, _manager(request))


@router.post("/runs/{run_id}/cancel", response_model=RunInfo, responses=_NOT_FOUND)
def cancel_run(run_id: str, request: Request) -> Any:
    """Stop a queued or running run; it stays in the history as cancelled."""
    _get(request, run_id)
    manager = _manager(request)
    if manager.cancel(run_id):
        manager.wait(run_id, timeout=10)
    return _info(_get(request, run_id), manager)


@router.delete("/runs/{run_id}", status_code=204, responses=_NOT_FOUND)
def delete_run(run_id: str, request: Request) -> Response:
    _get(request, run_id)
    manager = _manager(request)
    if manager.cancel(run_id):
        manager.wait(run_id, timeout=10)
    _store(request).delete(run_id)
    manager.forget(run_id)
    return Response(status_code=204)


@router.get(
    "/runs/{run_id}/events",
    responses={
        200: {
            "content": {
                "text/event-stream": {"schema": {"$ref": "#/components/schemas/ProgressEvent"}}
            },
            "description": "server-sent events named `progress`, data as ProgressEvent; "
            "the stream ends after a terminal status",
        },
        **_NOT_FOUND,
    },
)
async def run_events(run_id: str, request: Request) -> EventSourceResponse:
    store, manager = _store(request), _manager(request)
    rec = store.get(run_id)
    if rec is None:
        raise errors.not_found(f"no run {run_id!r}")
    loop = asyncio.get_running_loop()
    wake = asyncio.Event()

    async def stream():
        listening = manager.listen(run_id, loop, wake)

        def read() -> tuple[dict[str, Any] | None, bool]:
            live = manager.live(run_id) if listening else None
            if live is not None:
                snap = live.snapshot()
                return snap, snap["status"] in TERMINAL
            r = store.get(run_id)  # not in this process: its last recorded state, once
            return (
                None
                if r is None
                else {"id": r.id, "status": r.status, "progress": r.progress, "error": r.error}
            ), True

        try:
            async for event in progress_events(
                read, wake, min_interval_s=SSE_MIN_INTERVAL_S, wait_s=SSE_WAIT_S
            ):
                yield event
        finally:
            if listening:
                manager.unlisten(run_id, loop, wake)

    return EventSourceResponse(stream(), ping=15, headers={"Cache-Control": "no-store"})


def _safe_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "-", name).strip("-._") or "run"


# -- compare ----------------------------------------------------------------------------------


@router.post(
    "/compare",
    status_code=202,
    response_model=CompareCreated,
    responses={**_UNPROCESSABLE, **_BUSY},
    openapi_extra=_SCENARIO_BODY,
)
def create_compare(request: Request, scenario: Scenario = Depends(scenario_body)) -> Any:  # type: ignore[valid-type]
    """Run the scenario twice, with model.attitude nonlinear and thesis_linear (docs/models.md)."""
    limits, manager, store = _limits(request), _manager(request), _store(request)
    body = scenario_json(scenario)
    variants = {}
    for model in ("nonlinear", "thesis_linear"):
        d = copy.deepcopy(body)
        d.setdefault("model", {})
        d["model"]["attitude"] = model
        try:
            variants[model] = Scenario.model_validate(d)
        except ValidationError as exc:
            return errors.unprocessable(errors.from_pydantic_errors(exc.errors()))
        problem = _prepare(variants[model], limits)
        if problem is not None:
            return problem
    try:
        manager.reserve(2)
    except Busy as exc:
        return _busy(exc)
    group = uuid.uuid4().hex
    base = body.get("name") or "run"
    ids: dict[str, str] = {}
    try:
        for model, sc in variants.items():
            ids[model] = store.create(
                scenario_json(sc), name=f"{base} · {model}", model=model, group_id=group
            ).id
            manager.submit(ids[model], sc)
    except Exception as exc:  # all or nothing: a half-made comparison is undone
        _undo(store, manager, list(ids.values()))
        if isinstance(exc, Busy):
            return _busy(exc)
        if isinstance(exc, ImportError):
            return _core_missing(exc)
        raise
    return {"group_id": group, **ids}


def _undo(store: Store, manager: RunManager, run_ids: list[str]) -> None:
    for run_id in run_ids:
        if manager.cancel(run_id):
            manager.wait(run_id, timeout=10)
        try:
            store.delete(run_id)
        except Exception:  # a full disk, say: the run stays in the history, cancelled
            pass
        manager.forget(run_id)


# -- scenarios: validate, YAML in and out -----------------------------------------------------


async def scenario_or_issues(request: Request) -> Any:
    """The scenario of a JSON body, or (with ?report=1) the 422's entries when it is invalid."""
    try:
        return await strict_body(request, Scenario)
    except errors.ApiError as exc:
        if exc.status != 422 or not _report(request):
            raise
        return exc.entries()


def _report(request: Request) -> bool:
    return request.query_params.get("report", "").lower() in ("1", "true", "yes")


@router.post(
    "/scenarios/validate",
    response_model=ValidationOk | ValidationReport,
    responses=_UNPROCESSABLE,
    openapi_extra=_SCENARIO_BODY,
)
def validate_scenario(
    request: Request,
    scenario: Any = Depends(scenario_or_issues),
    report: bool = Query(
        False,
        description="answer 200 with the issues of an invalid scenario, not a 422 "
        "(for a page that validates as the user types)",
    ),
) -> Any:
    """What POST /api/runs would say about this scenario, without running it."""
    issues = scenario if isinstance(scenario, list) else _problems(scenario, _limits(request))
    if issues:
        if report:
            return {"ok": False, "output_points": None, "warnings": [], "issues": issues}
        return errors.unprocessable(issues)
    out = {
        "ok": True,
        "output_points": output_points(
            scenario.duration_s, getattr(scenario, "output_step_s", None)
        ),
        "warnings": _warnings(scenario),
    }
    return {**out, "issues": []} if report else out


@router.post(
    "/scenarios/export",
    responses={
        200: {
            "content": {"application/yaml": {"schema": {"type": "string"}}},
            "description": "YAML",
        },
        **_UNPROCESSABLE,
    },
    openapi_extra=_SCENARIO_BODY,
)
def export_yaml(scenario: Scenario = Depends(scenario_body)) -> Response:  # type: ignore[valid-type]
    """The scenario as a YAML file (`impulso run FILE` takes it)."""
    to_yaml = getattr(scenario, "to_yaml", None)
    if callable(to_yaml):
        text = to_yaml()
    else:  # pragma: no cover - Scenario has to_yaml
        import yaml

        text = yaml.safe_dump(scenario_json(scenario), sort_keys=False, allow_unicode=True)
    text = f"# impulso scenario, exported {time.strftime('%Y-%m-%d %H:%M:%S')}\n" + text
    name = _safe_name(getattr(scenario, "name", None) or "scenario")
    return Response(
        text,
        media_type="application/yaml",
        headers={"Content-Disposition": f'attachment; filename="{name}.yaml"'},
    )

"""The campaign endpoints (docs/campaigns.md, "From the web app and the API"): start a Monte Carlo
campaign, follow it, cancel it, fetch its summary, samples, report and any sample's scenario.

Handlers validate and hand the work to the CampaignManager (server.campaigns); the validation
is `impulso mc`'s: the scenario as POST /api/runs checks it, the dispersions and the plan as the
command checks them, every issue at its field of the body (`scenario.firings[0].end_s`,
`dispersions.vary.spacecraft.mas_kg`, `samples`).
"""

from __future__ import annotations

import asyncio
import json
import math
import time
from typing import Any, Literal

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import FileResponse, JSONResponse
from pydantic import ValidationError
from sse_starlette.sse import EventSourceResponse
from starlette.concurrency import run_in_threadpool

from impulso.errors import MissingExtraError, ScenarioError
from impulso.extras import require
from impulso.scenario import Scenario
from impulso.server import errors
from impulso.server.api import _problems, _safe_name, scenario_json
from impulso.server.body import JSON_TYPES, loads_unique, openapi_body, require_media_type
from impulso.server.campaign_models import CampaignCreated, CampaignDetail, CampaignInfo
from impulso.server.campaigns import TERMINAL, Campaign, CampaignBusy, CampaignManager
from impulso.server.events import progress_events
from impulso.server.limits import Limits
from impulso.server.models import ValidationFailure
from impulso.server.timeseries import wanted_columns

router = APIRouter(prefix="/api")

SSE_MIN_INTERVAL_S = 0.05
SSE_WAIT_S = 10.0
_BODY_KEYS = ("scenario", "dispersions", "samples", "seed")
_UNPROCESSABLE = {
    422: {"model": ValidationFailure, "description": "invalid campaign: each entry names its field"}
}
_NOT_FOUND = {404: {"model": ValidationFailure, "description": "no such campaign"}}
_BUSY = {
    409: {
        "model": ValidationFailure,
        "description": "a campaign is running: one at a time per server",
    }
}
_NO_DASK = {
    503: {
        "model": ValidationFailure,
        "description": "dask is not installed: pip install 'impulso[campaign]'",
    }
}
_NOT_DONE = {409: {"model": ValidationFailure, "description": "the campaign is not done"}}


def _manager(request: Request) -> CampaignManager:
    return request.app.state.campaigns


def _get(request: Request, cid: str) -> Campaign:
    c = _manager(request).get(cid)
    if c is None:
        raise errors.not_found(f"no campaign {cid!r}", field="campaign_id")
    return c


# -- validation -------------------------------------------------------------------------------


def _under(prefix: str, entry: dict[str, Any]) -> dict[str, Any]:
    """An entry about the scenario (or the dispersions) as one about that part of the body."""
    field = entry.get("field") or ""
    loc = list(entry.get("loc") or ["body"])
    return {
        **entry,
        "field": f"{prefix}.{field}" if field else prefix,
        "loc": ["body", prefix, *loc[1:]],
    }


def _dispersion_entry(
    field: str, msg: str, code: str = "", params: dict | None = None
) -> dict[str, Any]:
    """An issue of the dispersions (`vary.firings[*].start_s`): the path keeps its dots whole in `loc`."""
    section, _, rest = field.partition(".")
    loc = ["body", "dispersions", *(p for p in (section, rest) if p)]
    return {
        "loc": loc,
        "field": f"dispersions.{field}" if field else "dispersions",
        "msg": msg,
        "type": "value_error",
        "code": code,
        "params": params or {},
    }


def _number(
    data: dict[str, Any], key: str, lo: int, hi: int, why: str, code: str, limit: int
) -> tuple[int | None, list[dict[str, Any]]]:
    """data[key]: None, or an integer with lo <= it < hi (`why`, `code` and `limit` word the upper bound)."""
    value = data.get(key)
    if value is None:
        return None, []
    if isinstance(value, bool) or not isinstance(value, int):
        return None, [errors.issue(key, "must be an integer", "int_type", code="not_an_integer")]
    if value < lo:
        return None, [
            errors.issue(
                key,
                f"must be at least {lo}",
                "value_error",
                code="greater_than_equal",
                params={"limit": lo},
            )
        ]
    if value >= hi:
        return None, [errors.issue(key, why, "limit", code=code, params={"limit": limit})]
    return value, []


def validate_campaign(raw: bytes, limits: Limits) -> dict[str, Any]:
    """The campaign of a body: {scenario, dispersions, samples, seed, plan, warnings}, or an
    ApiError 422 listing every issue found (the scenario's and the dispersions' together)."""
    from impulso.campaign import build_plan
    from impulso.campaign.dispersions import dispersions_from_data

    data = loads_unique(raw)
    if not isinstance(data, dict):
        raise errors.ApiError(
            422,
            f"the body must be a JSON object, not {type(data).__name__}",
            type_="model_type",
            loc=["body"],
        )
    issues: list[dict[str, Any]] = [
        errors.issue(
            k,
            f"unknown field; the body has {', '.join(_BODY_KEYS)}",
            "extra_forbidden",
            code="unknown_field",
        )
        for k in data
        if k not in _BODY_KEYS
    ]
    scenario = dispersions = None
    if not isinstance(data.get("scenario"), dict):
        issues.append(
            errors.issue(
                "scenario",
                "required: the base scenario, as POST /api/runs takes it",
                "missing",
                code="required",
            )
        )
    else:
        try:
            scenario = Scenario.model_validate_json(json.dumps(data["scenario"]), strict=True)
        except ValidationError as exc:
            issues += [_under("scenario", e) for e in errors.from_pydantic_errors(exc.errors())]
        except ArithmeticError as exc:
            issues.append(_under("scenario", errors.out_of_range(exc).entries()[0]))
        else:
            issues += [_under("scenario", e) for e in _problems(scenario, limits)]
    if not isinstance(data.get("dispersions"), dict):
        issues.append(
            errors.issue(
                "dispersions",
                "required: what to vary (vary:, grid:; docs/campaigns.md)",
                "missing",
                code="required",
            )
        )
    else:
        try:
            dispersions = dispersions_from_data(data["dispersions"])
        except ScenarioError as exc:
            issues += [
                _dispersion_entry(
                    i.field, i.reason, getattr(i, "code", ""), getattr(i, "params", None)
                )
                for i in exc.issues
            ]
    samples, bad = _number(
        data,
        "samples",
        1,
        limits.max_campaign_samples + 1,
        f"must be at most {limits.max_campaign_samples:,} (this server's limit)",
        "less_than_equal",
        limits.max_campaign_samples,
    )
    issues += bad
    seed, bad = _number(data, "seed", 0, 2**63, "must be less than 2**63", "less_than", 2**63)
    issues += bad
    if issues or scenario is None or dispersions is None:
        raise errors.ApiError(422, "invalid campaign", issues=issues)
    try:
        plan = build_plan(scenario, dispersions, samples=samples, seed=seed)
    except ScenarioError as exc:
        entries = [
            errors.issue("samples", i.reason)
            if i.field == "samples"
            else _dispersion_entry(i.field, i.reason)
            for i in exc.issues
        ]
        raise errors.ApiError(422, "invalid campaign", issues=entries) from None
    if plan.samples > limits.max_campaign_samples:
        raise errors.ApiError(
            422,
            "invalid campaign",
            issues=[
                errors.issue(
                    "samples",
                    f"gives {plan.samples:,} samples (grid points × samples); this server's limit is "
                    f"{limits.max_campaign_samples:,}",
                    "limit",
                    code="less_than_equal",
                    params={"limit": limits.max_campaign_samples},
                )
            ],
        )
    bad_draws, checked, reasons = plan.check_draws()
    warnings = []
    if bad_draws:
        top = max(reasons, key=reasons.get)
        if bad_draws == checked:
            raise errors.ApiError(
                422,
                "invalid campaign",
                issues=[
                    _dispersion_entry(
                        "vary", f"every sample checked is an invalid scenario, e.g. {top}"
                    )
                ],
            )
        warnings.append(
            f"{bad_draws} of the first {checked} samples ({100.0 * bad_draws / checked:.3g} %) are invalid "
            f"scenarios and will be recorded as such; the most common: {top}"
        )
    request = {
        "scenario": scenario_json(scenario),
        "dispersions": dispersions.model_dump(mode="json", exclude_none=True),
        "samples": samples,
        "seed": seed,
    }
    return {
        "scenario": scenario,
        "dispersions": dispersions,
        "plan": plan,
        "warnings": warnings,
        "request": request,
    }


# -- campaigns --------------------------------------------------------------------------------


@router.post(
    "/campaigns",
    status_code=202,
    response_model=CampaignCreated,
    responses={**_UNPROCESSABLE, **_BUSY, **_NO_DASK},
    openapi_extra=openapi_body("CampaignCreate"),
)
async def create_campaign(request: Request) -> Any:
    """Start a campaign (`impulso mc` on the server's cluster); one at a time."""
    arrived = time.time()  # the time waited counts the validation too
    require_media_type(request, JSON_TYPES, missing_ok=True)
    raw = await request.body()
    manager = _manager(request)
    active = manager.active()
    if active is not None:
        return _busy(CampaignBusy(active.id))
    try:
        require("campaign")  # dask: a 503 saying what to install, not a campaign failing inside
    except MissingExtraError as exc:
        return errors.problem(503, str(exc), type_="extra_missing")
    got = await run_in_threadpool(validate_campaign, raw, request.app.state.limits)
    try:  # a file written and a thread started: off the event loop too
        c = await run_in_threadpool(
            manager.submit,
            got["scenario"].name,
            got["request"],
            got["plan"].samples,
            got["scenario"],
            got["dispersions"],
            submitted_at=arrived,
        )
    except CampaignBusy as exc:
        return _busy(exc)
    return {"id": c.id, "total": c.total, "warnings": got["warnings"]}


def _busy(exc: CampaignBusy) -> JSONResponse:
    return errors.problem(409, str(exc), type_="busy", headers={"Retry-After": "5"})


@router.get("/campaigns", response_model=list[CampaignInfo])
def list_campaigns(request: Request) -> Any:
    return [c.info() for c in _manager(request).list()]


@router.get("/campaigns/{campaign_id}", response_model=CampaignDetail, responses=_NOT_FOUND)
def get_campaign(campaign_id: str, request: Request) -> Any:
    c = _get(request, campaign_id)
    return {**c.info(), "scenario": c.request["scenario"], "dispersions": c.request["dispersions"]}


@router.post("/campaigns/{campaign_id}/cancel", response_model=CampaignInfo, responses=_NOT_FOUND)
def cancel_campaign(campaign_id: str, request: Request) -> Any:
    """Stop a running campaign: its dask futures are cancelled and its cluster freed before this answers."""
    c = _get(request, campaign_id)
    _manager(request).cancel(campaign_id)
    return c.info()


@router.post(
    "/campaigns/{campaign_id}/resume",
    status_code=202,
    response_model=CampaignInfo,
    responses={
        **_NOT_FOUND,
        409: {
            "model": ValidationFailure,
            "description": "another campaign is running, or this one is not failed or cancelled",
        },
    },
)
async def resume_campaign(campaign_id: str, request: Request) -> Any:
    """Run a failed or cancelled campaign on: only the chunks it has not saved (`impulso mc --resume`)."""
    arrived = time.time()
    c = _get(request, campaign_id)
    got = await run_in_threadpool(
        validate_campaign, json.dumps(c.request).encode(), request.app.state.limits
    )
    try:
        c = await run_in_threadpool(
            _manager(request).resume,
            campaign_id,
            got["scenario"],
            got["dispersions"],
            submitted_at=arrived,
        )
    except CampaignBusy as exc:
        return _busy(exc)
    except ValueError as exc:
        return errors.problem(409, str(exc), type_="conflict")
    return c.info()


@router.get(
    "/campaigns/{campaign_id}/events",
    responses={
        200: {
            "content": {
                "text/event-stream": {"schema": {"$ref": "#/components/schemas/CampaignEvent"}}
            },
            "description": "server-sent events named `progress`, data as CampaignEvent; "
            "the stream ends after a terminal status",
        },
        **_NOT_FOUND,
    },
)
async def campaign_events(campaign_id: str, request: Request) -> EventSourceResponse:
    manager = _manager(request)
    _get(request, campaign_id)
    loop = asyncio.get_running_loop()
    wake = asyncio.Event()

    def read() -> tuple[dict[str, Any] | None, bool]:
        c = manager.get(campaign_id)
        if c is None:
            return None, True
        return {
            "id": c.id,
            "status": c.status,
            "done": c.done,
            "total": c.total,
            "samples_per_s": c.samples_per_s,
            "error": c.error,
        }, c.status in TERMINAL

    async def stream():
        manager.listen(campaign_id, loop, wake)
        try:
            async for event in progress_events(
                read, wake, min_interval_s=SSE_MIN_INTERVAL_S, wait_s=SSE_WAIT_S
            ):
                yield event
        finally:
            manager.unlisten(campaign_id, loop, wake)

    return EventSourceResponse(stream(), ping=15, headers={"Cache-Control": "no-store"})


# -- results ----------------------------------------------------------------------------------


def _result(request: Request, cid: str, filename: str):
    c = _get(request, cid)
    if c.status != "done":
        raise errors.ApiError(
            409, f"campaign {cid} is {c.status}: results exist once it is done", type_="conflict"
        )
    path = _manager(request).results_dir(cid) / filename
    if not path.is_file():
        raise errors.ApiError(
            404,
            f"{filename} is missing from this campaign's folder; run the campaign again",
            type_="not_found",
        )
    return c, path


@router.get("/campaigns/{campaign_id}/summary", responses={**_NOT_FOUND, **_NOT_DONE})
def campaign_summary(campaign_id: str, request: Request, download: bool = False) -> Response:
    """summary.json of a done campaign (docs/campaigns.md, "Results")."""
    c, path = _result(request, campaign_id, "summary.json")
    headers = (
        {"Content-Disposition": f'attachment; filename="{_safe_name(c.name)}-summary.json"'}
        if download
        else None
    )
    return Response(path.read_bytes(), media_type="application/json", headers=headers)


def _finite(values: list[Any]) -> list[Any]:
    return [None if isinstance(v, float) and not math.isfinite(v) else v for v in values]


def _samples_json(path, columns: str | None) -> dict[str, Any]:
    import pyarrow.parquet as pq

    wanted = wanted_columns(columns, pq.ParquetFile(path).schema_arrow.names)
    table = pq.read_table(path, columns=wanted)
    data = {name: _finite(table.column(name).to_pylist()) for name in wanted}
    return {"columns": wanted, "rows": table.num_rows, "total_rows": table.num_rows, "data": data}


@router.get(
    "/campaigns/{campaign_id}/samples",
    responses={
        200: {
            "content": {
                "application/json": {"schema": {"$ref": "#/components/schemas/CampaignSamples"}},
                "application/vnd.apache.parquet": {},
            },
            "description": "samples.parquet, as JSON columns or the file itself",
        },
        **_NOT_FOUND,
        **_NOT_DONE,
    },
)
async def campaign_samples(
    campaign_id: str,
    request: Request,
    format: Literal["json", "parquet"] = "json",
    columns: str | None = Query(None, description="json only: comma-separated column names"),
) -> Response:
    c, path = _result(request, campaign_id, "samples.parquet")
    if format == "parquet":
        return FileResponse(
            path,
            media_type="application/vnd.apache.parquet",
            filename=f"{_safe_name(c.name)}-samples.parquet",
        )
    return JSONResponse(await run_in_threadpool(_samples_json, path, columns))


@router.get(
    "/campaigns/{campaign_id}/report.png",
    responses={
        200: {
            "content": {"image/png": {}},
            "description": "mc_report.png: histograms, scatters, worst cases",
        },
        **_NOT_FOUND,
        **_NOT_DONE,
    },
)
def campaign_report(campaign_id: str, request: Request) -> Response:
    c, path = _result(request, campaign_id, "mc_report.png")
    return FileResponse(
        path, media_type="image/png", filename=f"{_safe_name(c.name)}-mc_report.png"
    )


@router.get(
    "/campaigns/{campaign_id}/samples/{k}/scenario",
    response_model=Scenario,
    responses={**_NOT_FOUND, **_UNPROCESSABLE},
)
def sample_scenario(campaign_id: str, k: int, request: Request) -> Any:
    """Sample k's realised scenario (as `impulso mc ... --sample K` prints it), to run as a normal run."""
    from impulso.campaign import build_plan
    from impulso.campaign.dispersions import dispersions_from_data

    c = _get(request, campaign_id)
    if not 0 <= k < c.total:
        raise errors.ApiError(
            404,
            f"sample {k} does not exist (the campaign has samples 0 to {c.total - 1})",
            field="k",
            loc=["path", "k"],
            type_="not_found",
        )
    base = Scenario.model_validate(c.request["scenario"])
    plan = build_plan(
        base,
        dispersions_from_data(c.request["dispersions"]),
        samples=c.request.get("samples"),
        seed=c.request.get("seed"),
    )
    try:
        _, realised = plan.scenario_of(k)
    except ScenarioError as exc:
        return errors.unprocessable(errors.from_scenario_error(exc))
    return scenario_json(realised.model_copy(update={"name": f"{base.name}-sample-{k}"}))

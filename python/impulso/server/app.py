"""The FastAPI application: `create_app(data_dir)` builds one; `serve()` runs it.

One app owns one data directory (SQLite file and result folders, impulso.server.store), locked for its
life (server.datalock), and one worker pool. On creation it marks the runs a previous process
left running as failed (with a reason) and submits the ones it left queued again
(server.recovery); on shutdown it cancels the running runs, which then end the same way, and
leaves the queued ones queued for the next server.
"""

from __future__ import annotations

import asyncio
import logging
import os
from collections.abc import Iterable
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Any

from fastapi import FastAPI
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

from impulso.server import apidocs, errors
from impulso.server.datalock import DataDirLock
from impulso.server.hosts import HostGuard, allowed_hosts
from impulso.server.limits import BodySizeLimit, Limits
from impulso.server.recovery import recover, requeue
from impulso.server.runner import RunManager
from impulso.server.store import Store, default_data_dir

log = logging.getLogger("impulso.server")

STATIC_DIR = Path(__file__).resolve().parent / "static"

_NOT_BUILT = """<!doctype html><html lang="en"><meta charset="utf-8"><title>impulso</title>
<body style="font-family:sans-serif;max-width:40em;margin:4em auto">
<h1>impulso</h1><p>The API is running (<a href="/docs">/docs</a>), but the web app is not built.
Build it with <code>make -C web build</code> (needs Node.js and npm) or start the server with
<code>impulso serve</code>, which builds it when it can.</p></body></html>"""


def create_app(
    data_dir: str | os.PathLike[str] | None = None,
    *,
    limits: Limits | None = None,
    static_dir: str | os.PathLike[str] | None = None,
    warm_up: bool = True,
    lock: DataDirLock | None = None,
    allow_hosts: Iterable[str] = (),
    bound_host: str | None = None,
    scheduler: str | None = None,
) -> FastAPI:
    """The impulso web server for `data_dir` (default: the user's data directory). Takes the
    directory's lock (or uses `lock`, already taken) and holds it until close(app); raises
    datalock.DataDirLocked if another server has it. Requests must name a loopback host, the
    bound host or one of `allow_hosts` (server.hosts). Campaigns run on a LocalCluster of their
    own, or on the dask scheduler at `scheduler` (tcp://HOST:PORT; server.campaigns)."""
    from impulso.server import api, campaigns_api, exports_api, results_api, scenario_import
    from impulso.server.campaigns import CampaignManager

    limits = limits or Limits()
    lock = lock or DataDirLock(data_dir or default_data_dir()).acquire()  # first: before any change
    try:
        store = Store(data_dir)
        recovered = recover(store)
        manager = RunManager(
            store, workers=limits.worker_count(), max_active=limits.max_active_runs
        )
        requeue(store, manager, limits, recovered)
        campaigns = CampaignManager(
            store.data_dir,
            scheduler=scheduler,
            workers=limits.campaign_workers,
            connect_timeout_s=limits.campaign_connect_timeout_s,
        )
    except BaseException:
        lock.release()
        raise
    if warm_up:
        manager.warm_up()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        yield
        close(app)

    try:
        from importlib.metadata import version

        app_version = version("impulso")
    except Exception:
        app_version = "0"
    app = FastAPI(
        title="impulso",
        version=app_version,
        summary="Orbit and attitude of small satellites actuated by micro-thrusters",
        description="Submit a scenario, follow its progress, fetch its results. "
        "Every error answer has one shape, `{detail: [{loc, field, msg, type}]}`: `field` names the "
        "scenario field it is about (e.g. `firings[0].end_s`), or is empty when `msg` is about the "
        "request as a whole.",
        lifespan=lifespan,
        docs_url=None,  # apidocs: pages whose scripts are served here, not from a CDN
        redoc_url=None,
    )
    app.state.store = store
    app.state.manager = manager
    app.state.campaigns = campaigns
    app.state.limits = limits
    app.state.recovered = recovered
    app.state.lock = lock
    app.add_middleware(BodySizeLimit, max_bytes=limits.max_body_bytes)
    app.add_middleware(HostGuard, allowed=allowed_hosts(bound_host, allow_hosts))
    errors.install(app)
    app.state.import_slots = asyncio.Semaphore(limits.max_concurrent_imports)
    app.state.download_slots = asyncio.Semaphore(limits.max_concurrent_serialisations)
    app.include_router(api.router)
    app.include_router(results_api.router)
    app.include_router(exports_api.router)
    app.include_router(scenario_import.router)
    app.include_router(campaigns_api.router)
    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]
    apidocs.install(app)

    static = Path(static_dir) if static_dir else STATIC_DIR
    if (static / "index.html").is_file():
        app.mount("/", StaticFiles(directory=static, html=True), name="web")
    else:

        @app.get("/", include_in_schema=False)
        def not_built() -> HTMLResponse:
            return HTMLResponse(_NOT_BUILT)

    return app


def close(app: FastAPI, *, wait: bool = True) -> None:
    """Stop the app's workers, close its store and release its data directory."""
    app.state.campaigns.shutdown(wait=wait)
    app.state.manager.shutdown(wait=wait)
    app.state.store.close()
    app.state.lock.release()


def _openapi(app: FastAPI) -> dict[str, Any]:
    """FastAPI's schema plus the shapes of the event stream, the JSON time series and the rename
    body, which no route declares as a model (so that the web app's generated types include them)."""
    if app.openapi_schema:
        return app.openapi_schema
    from fastapi.openapi.utils import get_openapi

    from impulso.server.campaign_models import CampaignCreate, CampaignEvent, CampaignSamples
    from impulso.server.models import ProgressEvent, RunPatch, Timeseries

    schema = get_openapi(
        title=app.title,
        version=app.version,
        summary=app.summary,
        description=app.description,
        routes=app.routes,
    )
    comps = schema.setdefault("components", {}).setdefault("schemas", {})
    for model in (
        ProgressEvent,
        RunPatch,
        Timeseries,
        CampaignCreate,
        CampaignEvent,
        CampaignSamples,
    ):
        comps[model.__name__] = model.model_json_schema(ref_template="#/components/schemas/{model}")
        for name, sub in (
            comps[model.__name__].pop("$defs", {}).items()
        ):  # nested models (Dispersions, ...)
            comps.setdefault(name, sub)
    app.openapi_schema = schema
    return schema


def app_from_env() -> Any:
    """For `uvicorn --factory impulso.server.app:app_from_env` (reads IMPULSO_DATA_DIR)."""
    return create_app(os.environ.get("IMPULSO_DATA_DIR") or None)

"""The results of a done run: summary, time series (JSON streamed, CSV, Parquet), report figure.

A result file that cannot be read is a 500 naming the file and what to do (delete the run and
run it again), never a bare 500. Memory stays bounded: JSON is streamed (server.timeseries),
CSV is written from the Parquet file batch by batch, once, and one report is drawn at a time.
"""

from __future__ import annotations

import json
import shutil
import tempfile
import threading
from typing import Any, Literal

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import FileResponse, JSONResponse, StreamingResponse
from starlette.concurrency import run_in_threadpool

from impulso.scenario import Scenario
from impulso.server import errors
from impulso.server.api import _CONFLICT, _NOT_FOUND, _get, _manager, _safe_name, _store
from impulso.server.store import TMP_DIR_PREFIX, RunRecord, clean_json
from impulso.server.timeseries import (
    Columns,
    Damaged,
    arrow_chunks,
    in_threads,
    json_chunks,
    thinning,
    wanted_columns,
)

router = APIRouter(prefix="/api")

_csv_lock = threading.Lock()  # one CSV conversion at a time: they share the .tmp name
_report_lock = threading.Lock()  # matplotlib is not thread-safe, and a report is heavy


def _damaged(exc: Damaged) -> errors.ApiError:
    return errors.ApiError(500, str(exc), type_="damaged_result")


def _missing(filename: str) -> errors.ApiError:
    return errors.ApiError(
        404,
        f"{filename} is missing from this run's folder; delete the run and run its scenario again",
        type_="not_found",
    )


def _require_done(request: Request, run_id: str) -> RunRecord:
    rec = _get(request, run_id)
    live = _manager(request).live(run_id)
    status = live.status if live is not None else rec.status
    if status != "done":
        raise errors.ApiError(
            409, f"run {run_id} is {status}: results exist once it is done", type_="conflict"
        )
    return rec


def _read_summary(request: Request, run_id: str) -> dict[str, Any]:
    cached = _manager(request).result(run_id)
    if cached is not None:
        return clean_json(cached.summary)
    path = _store(request).result_file(run_id, "summary.json")
    if path is None:
        raise _missing("summary.json")
    try:
        summary = json.loads(path.read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise _damaged(Damaged("summary.json", exc)) from None
    if not isinstance(summary, dict):
        raise _damaged(Damaged("summary.json", ValueError("not a JSON object")))
    return summary


@router.get("/runs/{run_id}/summary", responses={**_NOT_FOUND, **_CONFLICT})
def run_summary(run_id: str, request: Request, download: bool = False) -> Response:
    """summary.json of a done run (docs/web.md); `download=1` makes it an attachment."""
    rec = _require_done(request, run_id)
    headers = (
        {"Content-Disposition": f'attachment; filename="{_safe_name(rec.name)}-summary.json"'}
        if download
        else None
    )
    return JSONResponse(_read_summary(request, run_id), headers=headers)


def _columns(request: Request, run_id: str) -> Columns:
    cached = _manager(request).result(run_id)
    if cached is not None:
        return Columns(table=cached.timeseries)
    path = _store(request).result_file(run_id, "timeseries.parquet")
    if path is None:
        raise _missing("timeseries.parquet")
    return Columns(path=path)


def _csv_file(request: Request, run_id: str):
    """timeseries.csv, written from the Parquet file batch by batch on first request."""
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    store = _store(request)
    with _csv_lock:
        path = store.result_file(run_id, "timeseries.csv")
        if path is not None:
            return path
        source = store.result_file(run_id, "timeseries.parquet")
        if source is None:
            raise _missing("timeseries.parquet")
        target = store.run_dir(run_id) / "timeseries.csv"
        tmp = target.with_suffix(".csv.tmp")
        try:
            pf = pq.ParquetFile(source)
            with pacsv.CSVWriter(tmp, pf.schema_arrow) as writer:
                for batch in pf.iter_batches(batch_size=50_000):
                    writer.write_batch(batch)
        except OSError:
            tmp.unlink(missing_ok=True)
            raise  # a full disk is a 507 (errors.storage_error_handler)
        except Exception as exc:
            tmp.unlink(missing_ok=True)
            raise _damaged(Damaged("timeseries.parquet", exc)) from None
        tmp.replace(target)
        return target


@router.get(
    "/runs/{run_id}/timeseries",
    responses={
        200: {
            "content": {
                "application/json": {"schema": {"$ref": "#/components/schemas/Timeseries"}},
                "text/csv": {},
                "application/vnd.apache.parquet": {},
                "application/vnd.apache.arrow.stream": {},
            },
            "description": "the time series in the format asked for",
        },
        **_NOT_FOUND,
        **_CONFLICT,
    },
)
async def run_timeseries(
    run_id: str,
    request: Request,
    format: Literal["json", "arrow", "csv", "parquet"] = "json",
    columns: str | None = Query(None, description="json and arrow: comma-separated column names"),
    max_points: int | None = Query(
        None, ge=2, le=10_000_000, description="json and arrow: keep about this many rows"
    ),
    download: bool = False,
) -> Response:
    rec = await run_in_threadpool(_require_done, request, run_id)
    stem = _safe_name(rec.name)
    if format == "parquet":
        path = _store(request).result_file(run_id, "timeseries.parquet")
        if path is None:
            raise _missing("timeseries.parquet")
        return FileResponse(
            path, media_type="application/vnd.apache.parquet", filename=f"{stem}-timeseries.parquet"
        )
    if format == "csv":
        path = await run_in_threadpool(_csv_file, request, run_id)
        return FileResponse(path, media_type="text/csv", filename=f"{stem}-timeseries.csv")
    try:
        cols = await run_in_threadpool(_columns, request, run_id)
    except Damaged as exc:
        raise _damaged(exc) from None
    names = wanted_columns(columns, cols.names)
    index = thinning(cols.num_rows, max_points)
    chunks = (arrow_chunks if format == "arrow" else json_chunks)(cols, names, index)
    try:  # the head and the first slice before the status is sent: a damaged file is still a 500
        first = [await run_in_threadpool(next, chunks), await run_in_threadpool(next, chunks)]
    except Damaged as exc:
        raise _damaged(exc) from None
    suffix, media = (
        ("arrow", "application/vnd.apache.arrow.stream")
        if format == "arrow"
        else ("json", "application/json")
    )
    headers = (
        {"Content-Disposition": f'attachment; filename="{stem}-timeseries.{suffix}"'}
        if download
        else None
    )
    return StreamingResponse(
        in_threads(chunks, request.app.state.download_slots, first),
        media_type=media,
        headers=headers,
    )


def _rebuild_result(request: Request, rec: RunRecord) -> Any:
    """An impulso.Result from a run's files (after a restart the worker's object is gone)."""
    import pyarrow.parquet as pq

    from impulso.results.result import Result

    cached = _manager(request).result(rec.id)
    if cached is not None and cached.result is not None:
        return cached.result
    path = _store(request).result_file(rec.id, "timeseries.parquet")
    if path is None:
        raise _missing("timeseries.parquet")
    summary = _read_summary(request, rec.id)
    try:
        table = pq.read_table(path)
    except Exception as exc:
        raise _damaged(Damaged("timeseries.parquet", exc)) from None
    scenario = Scenario.model_validate(rec.scenario)
    stats = {**(summary.get("solver") or {})}
    for key in ("delta_v_m_s", "delta_v_eci_m_s", "impulse_N_s", "propellant_kg"):
        stats[key] = summary.get(key)
    columns = {name: table.column(name).to_numpy() for name in table.column_names}
    return Result(scenario, scenario.compile(), columns, stats)


@router.get(
    "/runs/{run_id}/report.png",
    responses={
        200: {
            "content": {"image/png": {}},
            "description": "the report figure (rates, angles, radius, speed)",
        },
        **_NOT_FOUND,
        **_CONFLICT,
    },
)
def run_report(run_id: str, request: Request) -> Response:
    """report.png as `impulso run` writes it, drawn on first request."""
    rec = _require_done(request, run_id)
    store = _store(request)
    with _report_lock:
        path = store.result_file(run_id, "report.png")
        if path is None:
            result = _rebuild_result(request, rec)
            with tempfile.TemporaryDirectory(dir=store.data_dir, prefix=TMP_DIR_PREFIX) as tmp:
                made = result.save(tmp, report=True).get("report")
                if made is None:
                    raise errors.ApiError(
                        404, "no report could be drawn for this run", type_="not_found"
                    )
                path = store.run_dir(run_id) / "report.png"
                shutil.move(str(made), path)
    return FileResponse(path, media_type="image/png", filename=f"{_safe_name(rec.name)}-report.png")

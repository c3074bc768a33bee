"""A done run as CCSDS OEM, AEM (KVN) or CZML: `GET /api/runs/{run_id}/export/{fmt}` (docs/exports.md).

The file is written once per request into a scratch folder of the data directory (a killed
server's leftovers are swept at start-up, store.TMP_DIR_PREFIX), sent as a download and removed;
at most `max_concurrent_serialisations` are written at a time, as for the JSON time series.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Literal

from fastapi import APIRouter, Request, Response
from fastapi.responses import FileResponse
from starlette.background import BackgroundTask
from starlette.concurrency import run_in_threadpool

from impulso.server.api import _CONFLICT, _NOT_FOUND, _store
from impulso.server.results_api import _rebuild_result, _require_done
from impulso.server.store import TMP_DIR_PREFIX

router = APIRouter(prefix="/api")

MEDIA = {
    "oem": "text/plain; charset=utf-8",
    "aem": "text/plain; charset=utf-8",
    "czml": "application/json",
}


def _write(request: Request, run_id: str, fmt: str) -> tuple[Path, Path, str]:
    from impulso.results.exports import export, file_name

    rec = _require_done(request, run_id)
    result = _rebuild_result(request, rec)
    folder = Path(tempfile.mkdtemp(dir=_store(request).data_dir, prefix=TMP_DIR_PREFIX))
    name = file_name(rec.name, fmt)
    try:
        return export(result, fmt, folder / name), folder, name
    except BaseException:
        shutil.rmtree(folder, ignore_errors=True)
        raise


@router.get(
    "/runs/{run_id}/export/{fmt}",
    responses={
        200: {
            "content": {"text/plain": {}, "application/json": {}},
            "description": "the run as a CCSDS OEM or AEM (KVN, text) or as CZML (JSON), an attachment",
        },
        **_NOT_FOUND,
        **_CONFLICT,
    },
)
async def run_export(run_id: str, fmt: Literal["oem", "aem", "czml"], request: Request) -> Response:
    """The trajectory (OEM: GCRF, km, km/s, UTC), the attitude (AEM: quaternions GCRF → body) or
    both for Cesium (CZML) of a done run."""
    await run_in_threadpool(_require_done, request, run_id)  # 404 / 409 before waiting for a slot
    async with request.app.state.download_slots:
        path, folder, name = await run_in_threadpool(_write, request, run_id, fmt)
    return FileResponse(
        path,
        media_type=MEDIA[fmt],
        filename=name,
        background=BackgroundTask(shutil.rmtree, folder, ignore_errors=True),
    )

"""/docs (Swagger UI) and /redoc from files of the package, so that they work offline.

FastAPI's pages load their scripts from a CDN: a machine without internet access got a blank
page. The scripts and styles come from the `fastapi-offline` package (a dependency of the
`server` extra), served under /docs-assets; the pages name no other server.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

ASSETS_URL = "/docs-assets"

_MISSING = """<!doctype html><html lang="en"><meta charset="utf-8"><title>impulso API</title>
<body style="font-family:sans-serif;max-width:40em;margin:4em auto"><h1>impulso API</h1>
<p>The interactive documentation needs the <code>fastapi-offline</code> package
(<code>pip install 'impulso[server]'</code>). The schema itself is at
<a href="/openapi.json">/openapi.json</a>.</p></body></html>"""


def assets_dir() -> Path | None:
    try:
        import fastapi_offline
    except ImportError:
        return None
    folder = Path(fastapi_offline.__file__).resolve().parent / "static"
    return folder if (folder / "swagger-ui-bundle.js").is_file() else None


def install(app: FastAPI) -> None:
    """Add /docs, /redoc and their assets (create the app with docs_url=None, redoc_url=None)."""
    assets = assets_dir()
    if assets is not None:
        app.mount(ASSETS_URL, StaticFiles(directory=assets), name="docs-assets")
    title = f"{app.title} API"

    @app.get("/docs", include_in_schema=False)
    def swagger() -> HTMLResponse:
        if assets is None:
            return HTMLResponse(_MISSING)
        return get_swagger_ui_html(
            openapi_url=app.openapi_url or "/openapi.json",
            title=title,
            swagger_js_url=f"{ASSETS_URL}/swagger-ui-bundle.js",
            swagger_css_url=f"{ASSETS_URL}/swagger-ui.css",
            swagger_favicon_url=f"{ASSETS_URL}/favicon.png",
            swagger_ui_parameters={"validatorUrl": None},
        )  # no badge from validator.swagger.io

    @app.get("/redoc", include_in_schema=False)
    def redoc() -> HTMLResponse:
        if assets is None:
            return HTMLResponse(_MISSING)
        return get_redoc_html(
            openapi_url=app.openapi_url or "/openapi.json",
            title=title,
            redoc_js_url=f"{ASSETS_URL}/redoc.standalone.js",
            redoc_favicon_url=f"{ASSETS_URL}/favicon.png",
            with_google_fonts=False,
        )

"""impulso's web server: the HTTP API of docs/web.md and the web app, for `impulso serve`.

`create_app(data_dir)` builds the FastAPI application; `serve(host, port, data_dir)` builds the
front end if its files are missing, prints the address and runs it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fastapi import FastAPI


def create_app(data_dir: Any = None, **kwargs: Any) -> FastAPI:
    from impulso.server.app import create_app as _create_app

    return _create_app(data_dir, **kwargs)


def serve(host: str = "127.0.0.1", port: int = 8000, data_dir: Any = None, **kwargs: Any) -> None:
    from impulso.server.serve import serve as _serve

    _serve(host=host, port=port, data_dir=data_dir, **kwargs)


__all__ = ["create_app", "serve"]

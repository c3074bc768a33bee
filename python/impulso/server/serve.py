"""`serve()`: the web app on 127.0.0.1:8000 by default (loopback: nothing outside this machine)."""

from __future__ import annotations

import os
from typing import Any

from impulso.server import frontend


def serve(
    host: str = "127.0.0.1",
    port: int = 8000,
    data_dir: str | os.PathLike[str] | None = None,
    *,
    build: bool = True,
    log_level: str = "warning",
    **app_kwargs: Any,
) -> None:
    import uvicorn

    from impulso.server.app import create_app
    from impulso.store import default_data_dir

    if build and not frontend.is_built():
        frontend.build()
    app = create_app(data_dir, **app_kwargs)
    shown = f"[{host}]" if ":" in host else host
    where = data_dir or default_data_dir()
    print(f"impulso is running at http://{shown}:{port}/  (data: {where}; Ctrl-C stops it)", flush=True)
    if host not in ("127.0.0.1", "localhost", "::1"):
        print("impulso: warning: listening beyond this machine; the server has no authentication", flush=True)
    uvicorn.run(app, host=host, port=port, log_level=log_level)

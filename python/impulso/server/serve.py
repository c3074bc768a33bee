"""`serve()`: the web app on 127.0.0.1:8000 by default (loopback: nothing outside this machine).

In this order, so that a start that cannot succeed changes nothing: lock the data directory
(another server has it: exit 1), bind the socket (address in use: exit 1), build the front end
if missing, create the app (recovery of the previous server's runs), print the address, serve.
"""

from __future__ import annotations

import os
import socket
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from impulso.server import frontend
from impulso.server.datalock import DataDirLock, DataDirLocked

EXIT_FAILURE = 1  # as the CLI's: the environment, not the input, is wrong
WILDCARDS = ("0.0.0.0", "::", "")


def _fail(msg: str) -> SystemExit:
    print(f"impulso: {msg}", file=sys.stderr, flush=True)
    return SystemExit(EXIT_FAILURE)


def bind(host: str, port: int) -> socket.socket:
    """A listening-ready TCP socket on host:port, as uvicorn would bind it."""
    infos = socket.getaddrinfo(host or None, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
    family, kind, proto, _, address = infos[0]
    sock = socket.socket(family, kind, proto)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        if family == socket.AF_INET6 and host in ("::", ""):
            sock.setsockopt(socket.IPPROTO_IPV6, socket.IPV6_V6ONLY, 0)
        sock.bind(address)
    except OSError:
        sock.close()
        raise
    sock.set_inheritable(True)
    return sock


def serve(
    host: str = "127.0.0.1",
    port: int = 8000,
    data_dir: str | os.PathLike[str] | None = None,
    *,
    build: bool = True,
    log_level: str = "warning",
    allow_hosts: Iterable[str] = (),
    **app_kwargs: Any,
) -> None:
    import uvicorn

    from impulso.server.app import create_app
    from impulso.server.store import default_data_dir

    where = Path(data_dir).expanduser() if data_dir else default_data_dir()
    try:
        lock = DataDirLock(where).acquire()
    except DataDirLocked as exc:
        raise _fail(str(exc)) from None
    except OSError as exc:
        raise _fail(f"cannot use the data directory {where}: {exc}") from None
    try:
        try:
            sock = bind(host, port)
        except OSError as exc:
            raise _fail(f"cannot listen on {host}:{port}: {exc.strerror or exc}") from None
        try:
            if build and not frontend.is_built():
                frontend.build()
            app = create_app(
                where, lock=lock, allow_hosts=allow_hosts, bound_host=host, **app_kwargs
            )
            shown = f"[{host}]" if ":" in host else host
            print(
                f"impulso is running at http://{shown}:{port}/  (data: {where}; Ctrl-C stops it)",
                flush=True,
            )
            if host not in ("127.0.0.1", "localhost", "::1"):
                print(
                    "impulso: warning: listening beyond this machine; the server has no authentication",
                    flush=True,
                )
                if host in WILDCARDS and not list(allow_hosts):
                    print(
                        "impulso: only loopback host names are answered: add --allow-host NAME for the names "
                        "this machine is reached by",
                        flush=True,
                    )
            uvicorn.Server(uvicorn.Config(app, log_level=log_level)).run(sockets=[sock])
        finally:
            sock.close()
    finally:
        lock.release()

"""Which Host and Origin a request may name: a guard against DNS rebinding and cross-site posts.

A page on evil.example.com whose name is made to resolve to 127.0.0.1 reaches a loopback server
with `Host: evil.example.com`: only the names this server is meant to be reached by are
answered (400 otherwise). These are localhost, 127.0.0.1 and [::1] (any port), the address it
was bound to unless that is a wildcard (0.0.0.0, ::), and each `--allow-host NAME` (`*`: any).
A state-changing request (POST, PUT, PATCH, DELETE) whose `Origin` names another host is
refused (403): a browser sends Origin on cross-site requests, and the page it came from is not
one this server serves. The host is compared without the port, so the Vite dev server's proxy
(a page on localhost:5173) still works.
"""

from __future__ import annotations

from collections.abc import Iterable
from urllib.parse import urlsplit

from starlette.types import ASGIApp, Receive, Scope, Send

from impulso.server import errors

LOOPBACK = ("localhost", "127.0.0.1", "::1")
WILDCARDS = ("0.0.0.0", "::", "")
STATE_CHANGING = ("POST", "PUT", "PATCH", "DELETE")


def normal(name: str) -> str:
    """'[::1]' -> '::1', 'LocalHost.' -> 'localhost'."""
    name = name.strip().lower().rstrip(".")
    return name[1:-1] if name.startswith("[") and name.endswith("]") else name


def _port(text: str) -> bool:
    """Whether `text` is a Host header's port part: empty, or ':' and digits (RFC 9110 §7.2)."""
    return text == "" or (text[0] == ":" and all("0" <= c <= "9" for c in text[1:]))


def host_of(header: str) -> str:
    """The host name of a Host header, without its port: '[::1]:8000' -> '::1'. A header that is
    not `host[:port]` ('[::1]evil.com', 'localhost:80x') is given whole, so that it matches no
    name this server answers to (and the refusal names it)."""
    header = header.strip()
    if header.startswith("["):
        end = header.find("]")
        if end > 0 and _port(header[end + 1 :]):
            return normal(header[: end + 1])
        return header.lower()
    if header.count(":") == 1:
        name, port = header.split(":")
        return normal(name) if _port(":" + port) else header.lower()
    return normal(header)


def allowed_hosts(bound_host: str | None = None, extra: Iterable[str] = ()) -> frozenset[str]:
    names = set(LOOPBACK) | {normal(n) for n in extra if n and n.strip()}
    if bound_host and normal(bound_host) not in WILDCARDS:
        names.add(normal(bound_host))
    return frozenset(names)


class HostGuard:
    """ASGI middleware: 400 for a Host not in `allowed`, 403 for a foreign Origin on a
    state-changing request. Both bodies name the header and say how to allow it."""

    def __init__(self, app: ASGIApp, allowed: frozenset[str]):
        self.app = app
        self.allowed = allowed
        self.any = "*" in allowed

    def _ok(self, name: str) -> bool:
        return self.any or name in self.allowed

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope.get("headers", [])}
        problem = self._check(headers, scope.get("method", "GET"))
        if problem is not None and scope["type"] == "http":
            await problem(scope, receive, send)
            return
        if problem is not None:  # a websocket: refuse the handshake
            await send({"type": "websocket.close", "code": 1008})
            return
        await self.app(scope, receive, send)

    def _check(self, headers: dict[str, str], method: str):
        host = host_of(headers.get("host", ""))
        if not host:
            return errors.problem(
                400,
                "the request has no Host header",
                field="host",
                loc=["header", "host"],
                type_="host_not_allowed",
            )
        if not self._ok(host):
            return errors.problem(
                400,
                f"this server does not answer to the host name {host!r}; start it with "
                f"--allow-host {host} to allow it",
                field="host",
                loc=["header", "host"],
                type_="host_not_allowed",
            )
        origin = headers.get("origin")
        if origin is not None and method in STATE_CHANGING:
            try:
                origin_host = normal(urlsplit(origin).hostname or "") if origin != "null" else ""
            except ValueError:
                origin_host = ""
            if not origin_host or not self._ok(origin_host):
                return errors.problem(
                    403,
                    f"{method} from a page at {origin!r} is refused: only pages this server "
                    "serves may change its runs",
                    field="origin",
                    loc=["header", "origin"],
                    type_="origin_not_allowed",
                )
        return None

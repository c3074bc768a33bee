"""What one server accepts: limits that keep a shared machine responsive, with clear answers.

Too long a run or too many output points: 422 naming the field. Too large a request body: 413
on `body`. Too many runs queued or running at once: 429 with `Retry-After`; a campaign while one runs: 409.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Any

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from impulso.scenario.output_rows import MAX_OUTPUT_ROWS, output_rows, too_many_rows


def _cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


@dataclass(frozen=True)
class Limits:
    max_duration_s: float = 30 * 86400.0
    # the scenario's own limit (impulso.scenario.output_rows): a server may only set it lower
    max_output_points: int = MAX_OUTPUT_ROWS
    max_body_bytes: int = 1_000_000
    max_active_runs: int = 16
    # a scenario file to import: a scenario nests about 4 deep; 10 000 firings take as many lines
    max_import_lines: int = 20_000
    max_import_depth: int = 32
    max_import_values: int = 200_000
    max_concurrent_imports: int = 2
    max_concurrent_serialisations: int = 4  # slices of JSON time series being made at once
    workers: int = 0  # 0: one per CPU, at least 2
    # campaigns (server.campaigns): samples in all (grid points × samples), the local cluster's
    # worker processes (0: one per core, as `impulso mc`), and how long to try a scheduler
    max_campaign_samples: int = 20_000
    campaign_workers: int = 0
    campaign_connect_timeout_s: float = 10.0

    def worker_count(self) -> int:
        return self.workers if self.workers > 0 else max(2, _cpus())


output_points = output_rows  # the name the API answers with (ValidationOk.output_points)

__all__ = ["BodySizeLimit", "Limits", "check_scenario", "output_points"]


def check_scenario(scenario: Any, limits: Limits) -> list[dict[str, Any]]:
    """Issues (errors.issue dicts) for a validated Scenario that exceeds the limits."""
    from impulso.server.errors import issue

    out = []
    duration = float(getattr(scenario, "duration_s", 0.0) or 0.0)
    if duration > limits.max_duration_s:
        out.append(
            issue(
                "duration_s",
                f"must be at most {limits.max_duration_s:g} s (this server's limit)",
                "limit",
                code="less_than_equal",
                params={"limit": limits.max_duration_s},
            )
        )
    step = getattr(scenario, "output_step_s", None)
    # the scenario refuses more than its own limit already; a server may set a lower one
    too_many = too_many_rows(duration, step, limits.max_output_points) if step else None
    if too_many is not None:
        out.append(
            issue(
                "output_step_s",
                too_many.reason,
                "limit",
                code=too_many.code,
                params=too_many.params,
            )
        )
    control = getattr(scenario, "control", None)
    if control is not None and control.law == "external":
        # It would hold a worker waiting on a socket: flight software meets `impulso sil` instead.
        out.append(
            issue(
                "control.law",
                "external runs with `impulso sil SCENARIO --listen tcp://HOST:PORT`, "
                "not on the server",
                "unsupported",
            )
        )
    return out


class BodySizeLimit:
    """ASGI middleware: a request body over `max_bytes` gets a 413 before anyone parses it."""

    def __init__(self, app: ASGIApp, max_bytes: int):
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] in ("GET", "HEAD", "OPTIONS", "DELETE"):
            await self.app(scope, receive, send)
            return
        length = next((v for k, v in scope.get("headers", []) if k == b"content-length"), None)
        if length is not None and length.isdigit() and int(length) > self.max_bytes:
            await self._reject(send, int(length))
            return
        received = 0
        too_big = False
        rejected = False

        async def limited_receive() -> Message:
            nonlocal received, too_big
            if too_big:
                return {"type": "http.request", "body": b"", "more_body": False}
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    too_big = True  # stop reading; whatever the app answers is replaced below
                    return {"type": "http.request", "body": b"", "more_body": False}
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal rejected
            if too_big:
                if not rejected:
                    rejected = True
                    await self._reject(send, received)
                return
            await send(message)

        await self.app(scope, limited_receive, guarded_send)

    async def _reject(self, send: Send, size: int) -> None:
        body = json.dumps(
            {
                "detail": [
                    {
                        "loc": ["body"],
                        "field": "",
                        "type": "too_large",
                        "msg": f"request body of {size} bytes is larger than this server's limit of {self.max_bytes} bytes",
                    }
                ]
            }
        ).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode()),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

"""Progress as server-sent events (runs and campaigns): a snapshot of the state each time a worker
thread wakes the stream (an asyncio.Event set with call_soon_threadsafe), at most one per
`min_interval_s`, and one every `wait_s` at the latest; a snapshot equal to the last is not sent."""

from __future__ import annotations

import asyncio
import contextlib
import json
from collections.abc import AsyncIterator, Callable
from typing import Any


async def progress_events(
    read: Callable[[], tuple[dict[str, Any] | None, bool]],
    wake: asyncio.Event,
    *,
    min_interval_s: float,
    wait_s: float,
) -> AsyncIterator[dict[str, str]]:
    """Events named `progress` of `read()`'s snapshots; `read` answers (snapshot, final): the
    stream ends after a final one, or at once on a None snapshot (the thing is gone)."""
    last = None
    while True:
        wake.clear()
        snap, final = read()
        if snap is None:
            return
        if snap != last:
            last = snap
            yield {"event": "progress", "data": json.dumps(snap)}
        if final:
            return
        await asyncio.sleep(min_interval_s)
        if not wake.is_set():
            with contextlib.suppress(asyncio.TimeoutError):
                await asyncio.wait_for(wake.wait(), wait_s)

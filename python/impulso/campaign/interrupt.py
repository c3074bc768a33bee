"""Ctrl-C during a campaign, taken as a flag rather than an exception.

A KeyboardInterrupt raised at an arbitrary point inside dask.distributed's own waiting (its
`sync` helper) can leave its callbacks half set up: distributed then logs a traceback of its own
beside our message. So, in the main thread, SIGINT only sets an event; the campaign's loop looks
at it between chunks and raises KeyboardInterrupt itself, from our code, where the cleanup is
ours. A second Ctrl-C is the usual one, for a user who does not want to wait for that.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def deferred_interrupt() -> Iterator[threading.Event]:
    """An event set by the first Ctrl-C; outside the main thread (a server's worker thread),
    where signals cannot be handled, an event never set."""
    event = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield event
        return
    previous = signal.getsignal(signal.SIGINT)

    def handler(signum, frame):
        event.set()
        signal.signal(signal.SIGINT, signal.default_int_handler)  # the second Ctrl-C acts at once

    signal.signal(signal.SIGINT, handler)
    try:
        yield event
    finally:
        signal.signal(signal.SIGINT, previous)

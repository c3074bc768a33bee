"""The local pool a campaign runs on when one process suffices: threads of this process, with the
few calls of dask's Client and as_completed that `runner.py` makes.

A sample that is a patch of the base's problem (patches.py) spends most of its time in the
core's batch, which releases the GIL and spreads over the cores itself; so threads use the
machine as worker processes would, without starting them (each imports numpy, pyarrow, pydantic
and impulso: seconds on a busy machine) nor importing dask here. A chunk is still saved as it
finishes, so an interrupted campaign resumes as before.
"""

from __future__ import annotations

import queue
from concurrent.futures import Future, ThreadPoolExecutor


class _Future:
    def __init__(self, inner: Future):
        self.inner = inner

    def result(self):
        return self.inner.result()

    def release(self) -> None:
        pass


class ThreadClient:
    def __init__(self, threads: int):
        self.threads = threads
        self.pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="impulso-chunk")

    def nthreads(self) -> dict[str, int]:
        return {"local": self.threads}

    def submit(self, fn, *args, key: str | None = None) -> _Future:
        return _Future(self.pool.submit(fn, *args))

    def cancel(self, futures: list[_Future]) -> None:
        for f in futures:
            f.inner.cancel()

    def close(self) -> None:
        # The chunks running finish (a fraction of a second); those not started never do.
        self.pool.shutdown(wait=True, cancel_futures=True)


class AsCompleted:
    """The futures in the order they finish."""

    def __init__(self, futures):
        self.left = len(futures)
        self.done: queue.SimpleQueue = queue.SimpleQueue()
        for f in futures:
            f.inner.add_done_callback(lambda _, f=f: self.done.put(f))

    def is_empty(self) -> bool:
        return self.left == 0

    def has_ready(self) -> bool:
        return not self.done.empty()

    def __next__(self) -> _Future:
        self.left -= 1
        return self.done.get()

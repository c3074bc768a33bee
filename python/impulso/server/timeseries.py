"""A run's time series as columnar JSON or Arrow IPC, streamed a slice at a time.

A 200 000-row run is about 100 MB of JSON; built whole it took hundreds of MB of Python objects
per request. Streamed, a download holds one column (read from the Parquet file alone) and one
slice of JSON text, so memory stays flat whatever the number of downloads; each slice is
serialised in a worker thread, a few at a time, so the event loop stays free. The page reads the
Arrow IPC stream (`format=arrow`): record batches of SLICE_ROWS rows of float64 columns, no text
to write or parse.
"""

from __future__ import annotations

import asyncio
import io
import json
import math
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any

import numpy as np
from starlette.concurrency import run_in_threadpool

SLICE_ROWS = 20_000


class Damaged(Exception):
    """A result file that cannot be read: the answer names the file and says what to do."""

    def __init__(self, filename: str, exc: BaseException):
        super().__init__(
            f"{filename} of this run is damaged ({type(exc).__name__}: {exc}); "
            "delete the run and run its scenario again"
        )


class Columns:
    """The columns of a run, from the cached table or read one by one from the Parquet file."""

    def __init__(self, table: Any = None, path: Path | None = None):
        self._table, self._file = table, None
        if table is None:
            import pyarrow.parquet as pq

            try:
                self._file = pq.ParquetFile(path)
            except Exception as exc:  # pyarrow raises ArrowInvalid, OSError, ...
                raise Damaged("timeseries.parquet", exc) from None
        self.names: list[str] = list(
            table.column_names if table is not None else self._file.schema_arrow.names
        )
        self.num_rows: int = table.num_rows if table is not None else self._file.metadata.num_rows

    def batches(self, names: list[str]) -> Iterator[Any]:
        """Record batches of at most SLICE_ROWS rows of the columns `names`."""
        if self._table is not None:
            yield from self._table.select(names).to_batches(max_chunksize=SLICE_ROWS)
            return
        try:
            yield from self._file.iter_batches(batch_size=SLICE_ROWS, columns=names)
        except Exception as exc:
            raise Damaged("timeseries.parquet", exc) from None

    def column(self, name: str) -> np.ndarray:
        if self._table is not None:
            return self._table.column(name).to_numpy()
        try:
            return self._file.read(columns=[name]).column(0).to_numpy()
        except Exception as exc:
            raise Damaged("timeseries.parquet", exc) from None


def wanted_columns(columns: str | None, names: list[str]) -> list[str]:
    """The columns a `?columns=a,b` query names (all of `names` without one); an unknown one is
    a 422 on `columns` listing those there are."""
    from impulso.server import errors

    if not columns:
        return list(names)
    wanted = [c.strip() for c in columns.split(",") if c.strip()]
    unknown = [c for c in wanted if c not in names]
    if unknown:
        raise errors.ApiError(
            422,
            "unknown columns",
            issues=[
                {
                    "loc": ["query", "columns"],
                    "field": "columns",
                    "type": "value_error",
                    "msg": f"unknown column(s) {', '.join(unknown)}; columns: {', '.join(names)}",
                }
            ],
        )
    return wanted


def thinning(n: int, max_points: int | None) -> np.ndarray | None:
    """Row indices keeping about max_points rows, first and last included (None: all)."""
    if not max_points or n <= max_points:
        return None
    index = np.arange(0, n, math.ceil(n / max_points))
    return index if index[-1] == n - 1 else np.append(index, n - 1)


def _values_json(values: np.ndarray) -> str:
    """'1.5,null,2' for a slice (no brackets); non-finite floats are null."""
    items = values.tolist()
    if values.dtype.kind == "f" and not np.isfinite(values).all():
        items = [v if math.isfinite(v) else None for v in items]
    return json.dumps(items, separators=(",", ":"))[1:-1]


def json_chunks(cols: Columns, names: list[str], index: np.ndarray | None) -> Iterator[bytes]:
    """The Timeseries JSON object in pieces (models.Timeseries)."""
    rows = len(index) if index is not None else cols.num_rows
    yield (
        f'{{"columns":{json.dumps(names)},"rows":{rows},"total_rows":{cols.num_rows},"data":{{'
    ).encode()
    for i, name in enumerate(names):
        values = cols.column(name)
        if index is not None:
            values = values[index]
        yield f"{',' if i else ''}{json.dumps(name)}:[".encode()
        for start in range(0, len(values), SLICE_ROWS):
            yield (
                ("," if start else "") + _values_json(values[start : start + SLICE_ROWS])
            ).encode()
        del values
        yield b"]"
    yield b"}}"


def arrow_chunks(cols: Columns, names: list[str], index: np.ndarray | None) -> Iterator[bytes]:
    """The Arrow IPC stream of the columns `names` (the rows `index`, all without one), every
    column float64 (`thrusters_on` too: the page reads numbers, exact below 2**53); the schema's
    metadata carries `total_rows`. One message per batch of SLICE_ROWS rows."""
    import pyarrow as pa

    schema = pa.schema(
        [pa.field(n, pa.float64()) for n in names], metadata={"total_rows": str(cols.num_rows)}
    )
    sink = io.BytesIO()
    writer = pa.ipc.new_stream(sink, schema)
    yield _take(sink)
    start = 0
    for batch in cols.batches(names):
        n = batch.num_rows
        if index is not None:
            local = index[(index >= start) & (index < start + n)] - start
            batch = batch.take(pa.array(local))
        start += n
        if batch.num_rows:
            arrays = [batch.column(k).cast(pa.float64()) for k in range(len(names))]
            writer.write_batch(pa.record_batch(arrays, schema=schema))
            yield _take(sink)
    writer.close()
    yield _take(sink)


def _take(sink: io.BytesIO) -> bytes:
    """What the writer wrote since the last take, and the buffer emptied."""
    data = sink.getvalue()
    sink.seek(0)
    sink.truncate(0)
    return data


async def in_threads(
    chunks: Iterator[bytes], slots: asyncio.Semaphore, first: list[bytes]
) -> AsyncIterator[bytes]:
    """`first` (already made), then the rest of `chunks`, each made in a worker thread while
    holding one of `slots` (held per slice, not per download: a slow reader blocks nobody)."""
    for chunk in first:
        yield chunk
    while True:
        async with slots:
            chunk = await run_in_threadpool(next, chunks, None)
        if chunk is None:
            return
        yield chunk

"""Result downloads: damaged files are answered with the reason, and JSON time series of a big
run stream with flat memory, however many are downloaded at once."""

from __future__ import annotations

import copy
import threading
import time
from pathlib import Path

import httpx
from serverkit import free_port, make_client, start_server, stop_server, submit, wait_terminal


def _damaged(r, filename):
    assert r.status_code == 500, (r.status_code, r.text[:300])
    e = r.json()["detail"][0]
    assert (
        e["type"] == "damaged_result" and filename in e["msg"] and "delete the run" in e["msg"]
    ), e
    assert "Traceback" not in r.text


def test_damaged_files_are_named(tmp_path, thesis):
    data = tmp_path / "d"
    with make_client(data) as c:
        run_id = submit(c, thesis)
        assert wait_terminal(c, run_id)["status"] == "done"
    folder = data / "runs" / run_id
    (folder / "timeseries.parquet").write_bytes(b"PAR1 not really parquet")
    (folder / "summary.json").write_text('{"delta_v_m_s": 0.01,')
    with make_client(data) as c:  # after a restart nothing is cached: the files are read
        _damaged(c.get(f"/api/runs/{run_id}/timeseries"), "timeseries.parquet")
        _damaged(
            c.get(f"/api/runs/{run_id}/timeseries", params={"format": "csv"}), "timeseries.parquet"
        )
        _damaged(
            c.get(f"/api/runs/{run_id}/timeseries", params={"format": "arrow"}),
            "timeseries.parquet",
        )
        _damaged(c.get(f"/api/runs/{run_id}/summary"), "summary.json")
        _damaged(c.get(f"/api/runs/{run_id}/summary", params={"download": 1}), "summary.json")
        _damaged(c.get(f"/api/runs/{run_id}/report.png"), "summary.json")
        assert not (folder / "timeseries.csv.tmp").exists()
        assert c.delete(f"/api/runs/{run_id}").status_code == 204


def test_streamed_json_matches_the_table(tmp_path, thesis):
    data = tmp_path / "d"
    with make_client(data) as c:
        run_id = submit(c, thesis)
        assert wait_terminal(c, run_id)["status"] == "done"
        cached = c.get(f"/api/runs/{run_id}/timeseries", params={"max_points": 300}).json()
    with make_client(data) as c:
        from_file = c.get(f"/api/runs/{run_id}/timeseries", params={"max_points": 300}).json()
        full = c.get(
            f"/api/runs/{run_id}/timeseries", params={"columns": "t_s,thrusters_on"}
        ).json()
    assert cached == from_file and from_file["rows"] <= 302 and from_file["total_rows"] == 1001
    assert (
        full["data"]["t_s"][:3] == [0.0, 0.01, 0.02] and len(full["data"]["thrusters_on"]) == 1001
    )


def test_arrow_stream_carries_the_json_s_numbers(tmp_path, thesis, monkeypatch):
    """format=arrow (what the page reads): the same rows and values as format=json, float64 every
    column, in batches of SLICE_ROWS (made small here so that the thinned rows span many), from
    the cached table and from the file after a restart."""
    import math

    import pyarrow as pa

    from impulso.server import timeseries

    monkeypatch.setattr(timeseries, "SLICE_ROWS", 64)
    data = tmp_path / "d"
    q = {"max_points": 300}
    with make_client(data) as c:
        run_id = submit(c, thesis)
        assert wait_terminal(c, run_id)["status"] == "done"
        cached = c.get(f"/api/runs/{run_id}/timeseries", params={**q, "format": "arrow"})
        as_json = c.get(f"/api/runs/{run_id}/timeseries", params=q).json()
    with make_client(data) as c:
        from_file = c.get(f"/api/runs/{run_id}/timeseries", params={**q, "format": "arrow"})
        two = c.get(
            f"/api/runs/{run_id}/timeseries",
            params={"format": "arrow", "columns": "t_s,thrusters_on"},
        )
    assert cached.headers["content-type"] == "application/vnd.apache.arrow.stream"
    assert cached.content == from_file.content
    reader = pa.ipc.open_stream(from_file.content)
    batches = list(reader)
    assert len(batches) > 3 and all(b.num_rows <= 64 for b in batches)
    table = pa.Table.from_batches(batches, schema=reader.schema)
    assert reader.schema.metadata[b"total_rows"] == b"1001" and table.num_rows == as_json["rows"]
    assert table.column_names == as_json["columns"]
    assert all(f.type == pa.float64() for f in table.schema)
    for name in table.column_names:
        got = [None if math.isnan(v) else v for v in table.column(name).to_pylist()]
        assert got == as_json["data"][name], name
    small = pa.ipc.open_stream(two.content).read_all()
    assert small.column_names == ["t_s", "thrusters_on"] and small.num_rows == 1001
    assert max(small.column("thrusters_on").to_pylist()) == 1.0


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise AssertionError("no VmRSS")


def test_concurrent_json_downloads_keep_memory_flat(tmp_path, thesis):
    """Six downloads at once of 200 000 rows by 8 columns: built whole, each took over 100 MB;
    streamed, the server grows by a few MB each."""
    port = free_port()
    proc = start_server(tmp_path / "d", port)
    base = f"http://127.0.0.1:{port}"
    try:
        sc = copy.deepcopy(thesis)
        sc.update(name="big", duration_s=1999.98, output_step_s=0.01)
        with httpx.Client(base_url=base, timeout=120) as c:
            run_id = submit(c, sc)
            assert wait_terminal(c, run_id, timeout=120)["status"] == "done"
        params = {"columns": "t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,qw"}

        def download(sizes: list[int]) -> None:
            with (
                httpx.Client(base_url=base, timeout=120) as c,
                c.stream("GET", f"/api/runs/{run_id}/timeseries", params=params) as r,
            ):
                assert r.status_code == 200
                sizes.append(sum(len(b) for b in r.iter_bytes()))

        first: list[int] = []
        download(first)  # warm: imports, allocator arenas
        assert first[0] > 20_000_000
        baseline = _rss_mb(proc.pid)
        sizes: list[int] = []
        threads = [threading.Thread(target=download, args=(sizes,)) for _ in range(6)]
        for t in threads:
            t.start()
        peak = baseline
        deadline = time.monotonic() + 120
        while any(t.is_alive() for t in threads) and time.monotonic() < deadline:
            peak = max(peak, _rss_mb(proc.pid))
            time.sleep(0.02)
        for t in threads:
            t.join(10)
        assert sizes == first * 6
        assert peak - baseline < 150, (
            f"the server grew by {peak - baseline:.0f} MB (from {baseline:.0f} MB)"
        )
    finally:
        stop_server(proc)

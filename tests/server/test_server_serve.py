"""`python -m impulso.server` as a process: one server per data directory, the address printed
only once bound, and a start that cannot succeed changes nothing."""

from __future__ import annotations

import socket
import subprocess

import httpx
from serverkit import free_port, server_command, slow, start_server, stop_server, submit, wait_for

from impulso.server.store import Store


def _run(data_dir, port, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        server_command(data_dir, port, *extra), capture_output=True, text=True, timeout=60
    )


def test_second_server_on_the_same_data_dir_refuses(tmp_path, thesis):
    data = tmp_path / "served"
    port = free_port()
    first = start_server(data, port)
    base = f"http://127.0.0.1:{port}"
    try:
        with httpx.Client(base_url=base, timeout=30) as c:
            running = submit(c, slow(thesis, 20.0))
            wait_for(c, running, lambda r: r["status"] == "running")
            for other_port in (
                free_port(),
                port,
            ):  # its own port, or the first one's: the lock comes first
                second = _run(data, other_port)
                assert second.returncode == 1, second
                assert (
                    str(data) in second.stderr
                    and "in use by another impulso server" in second.stderr
                ), second
                assert "running at" not in second.stdout
            assert c.get(f"/api/runs/{running}").json()["status"] == "running"
            assert Store(data).get(running).status == "running"
            assert c.delete(f"/api/runs/{running}").status_code == 204
    finally:
        stop_server(first)
    # the lock goes with the process: a new server starts
    again = start_server(data, port)
    stop_server(again)


def test_address_in_use_prints_no_address_and_recovers_nothing(tmp_path):
    data = tmp_path / "served"
    store = Store(data)
    rec = store.create({"name": "left running"})
    store.set_status(rec.id, "running")
    store.close()
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        proc = _run(data, busy.getsockname()[1])
    assert proc.returncode == 1, proc
    assert "cannot listen on 127.0.0.1:" in proc.stderr and "running at" not in proc.stdout, proc
    assert Store(data).get(rec.id).status == "running"  # recovery waits for a server that starts


def test_running_at_is_printed_once_bound(tmp_path):
    port = free_port()
    proc = start_server(tmp_path / "served", port)
    stop_server(proc)
    out = proc.stdout.read()
    assert f"impulso is running at http://127.0.0.1:{port}/" in out, out

"""A dask scheduler's address as a user types it (`impulso mc --scheduler`, `impulso serve
--scheduler`): checked before anything connects, so that a typo is a message naming the option."""

from __future__ import annotations

import re

_ADDRESS = re.compile(r"^(tcp|tls|inproc|ucx|ws|wss)://\S+$")


def check_scheduler_address(address: str) -> str | None:
    """None when `address` looks like a dask scheduler's (tcp://HOST:PORT), else why not."""
    if not _ADDRESS.match(address or ""):
        return f"must be a dask scheduler's address such as tcp://HOST:PORT (got {address!r})"
    rest = address.split("://", 1)[1]
    if address.startswith(("tcp://", "tls://")):
        host, sep, port = rest.rpartition(":")
        if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
            return f"must name a host and a port from 1 to 65535, as in tcp://10.0.0.1:8786 (got {address!r})"
    return None

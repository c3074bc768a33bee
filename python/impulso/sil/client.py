"""The flight-software side of `impulso sil`: connect, take HELLO, answer every SENSORS with a
COMMAND from the law, stop at BYE.

    from impulso.sil import run
    run("tcp://127.0.0.1:5555", lambda s: [0.0] * 8)   # a law: Sensors -> on-times, s
"""

from __future__ import annotations

import math
import socket
import time
from collections.abc import Callable
from dataclasses import dataclass

from impulso.sil import wire


@dataclass(frozen=True)
class Hello:
    period_s: float
    min_on_time_s: float
    # Per thruster: position_b (m), direction_b, thrust_N, isp_s (None: no propellant use).
    thrusters: list[dict]


@dataclass(frozen=True)
class Sensors:
    seq: int
    t_s: float
    q_eci_from_b: tuple[float, float, float, float]  # scalar first
    omega_b: tuple[float, float, float]  # rad/s
    r_eci: tuple[float, float, float]  # m
    v_eci: tuple[float, float, float]  # m/s
    b_field_b: tuple[float, float, float]  # T (NaN: not modelled)
    mass_kg: float
    mode: float  # the scenario's schedule: 0 detumble .. 4 burn; NaN before any


def _recv(sock: socket.socket, n: int) -> bytes:
    data = bytearray()
    while len(data) < n:
        chunk = sock.recv(n - len(data))
        if not chunk:
            raise ConnectionError("impulso closed the connection")
        data += chunk
    return bytes(data)


def _message(sock: socket.socket) -> tuple[int, bytes]:
    kind, length = wire.unpack_header(_recv(sock, wire.HEADER.size))
    return kind, _recv(sock, length)


def _hello(payload: bytes) -> Hello:
    n, _, period, min_on = wire.HELLO_HEAD.unpack_from(payload)
    thrusters = []
    for k in range(n):
        x = wire.THRUSTER.unpack_from(payload, wire.HELLO_HEAD.size + k * wire.THRUSTER.size)
        thrusters.append(
            {
                "position_b": x[0:3],
                "direction_b": x[3:6],
                "thrust_N": x[6],
                "isp_s": None if math.isnan(x[7]) else x[7],
            }
        )
    return Hello(period, min_on, thrusters)


def _sensors(payload: bytes) -> Sensors:
    seq, t, qw, qx, qy, qz, wx, wy, wz, rx, ry, rz, vx, vy, vz, bx, by, bz, m, mode = (
        wire.SENSORS_BODY.unpack(payload)
    )
    return Sensors(
        seq, t, (qw, qx, qy, qz), (wx, wy, wz), (rx, ry, rz), (vx, vy, vz), (bx, by, bz), m, mode
    )


def connect(address: str, retry_s: float = 10.0) -> socket.socket:
    """A connection to `tcp://HOST:PORT`, retried while impulso is still starting."""
    host, _, port = address.removeprefix("tcp://").rpartition(":")
    until = time.monotonic() + retry_s
    while True:
        try:
            sock = socket.create_connection((host, int(port)), timeout=5.0)
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            sock.settimeout(None)
            return sock
        except OSError:
            if time.monotonic() > until:
                raise
            time.sleep(0.05)


def run(
    address: str,
    law: Callable[[Sensors], list[float]],
    *,
    setup: Callable[[Hello], None] | None = None,
    retry_s: float = 10.0,
) -> int:
    """Serve `law` to the impulso at `address` until it says BYE; the periods answered.

    `law(sensors)` returns each valve's on-time for the period, s (0..period); `setup(hello)`,
    when given, is called first with the thrusters and the period."""
    sock = connect(address, retry_s)
    answered = 0
    try:
        kind, payload = _message(sock)
        if kind != wire.HELLO:
            raise wire.WireError(f"expected HELLO, got kind {kind}")
        hello = _hello(payload)
        if setup is not None:
            setup(hello)
        while True:
            kind, payload = _message(sock)
            if kind == wire.BYE:
                return answered
            if kind != wire.SENSORS:
                raise wire.WireError(f"expected SENSORS or BYE, got kind {kind}")
            s = _sensors(payload)
            on = [float(x) for x in law(s)]
            if len(on) != len(hello.thrusters):
                raise ValueError(
                    f"the law gave {len(on)} on-times for {len(hello.thrusters)} thrusters"
                )
            sock.sendall(wire.command(s.seq, on))
            answered += 1
    finally:
        sock.close()


__all__ = ["Hello", "Sensors", "connect", "run"]

"""The SIL wire format, version 1 (docs/sil.md; the core's crates/impulso-core/src/control/wire.rs).

Little-endian; every message is a header `magic u32, version u16, kind u16, length u32` and a
payload of `length` bytes."""

from __future__ import annotations

import struct

MAGIC = 0x4C495349  # "ISIL"
VERSION = 1
HELLO, SENSORS, COMMAND, BYE = 1, 2, 3, 4
HEADER = struct.Struct("<IHHI")
HELLO_HEAD = struct.Struct("<II2d")  # thrusters, reserved, period, min_on_time
THRUSTER = struct.Struct("<8d")  # position_b[3], direction_b[3], thrust, isp (NaN: none)
SENSORS_BODY = struct.Struct(
    "<Q19d"
)  # seq, t, q[4], omega_b[3], r_eci[3], v_eci[3], b_field_b[3], mass, mode
COMMAND_HEAD = struct.Struct("<QII")  # seq, thrusters, reserved
MAX_PAYLOAD = 4096


class WireError(Exception):
    """A message that breaks the format."""


def pack(kind: int, payload: bytes) -> bytes:
    return HEADER.pack(MAGIC, VERSION, kind, len(payload)) + payload


def unpack_header(data: bytes) -> tuple[int, int]:
    magic, version, kind, length = HEADER.unpack(data)
    if magic != MAGIC:
        raise WireError(f"not an impulso SIL message (magic {magic:#010x})")
    if version != VERSION:
        raise WireError(f"wire version {version}; this client speaks {VERSION}")
    if length > MAX_PAYLOAD:
        raise WireError(f"a {length}-byte payload is over the {MAX_PAYLOAD}-byte bound")
    return kind, length


def command(seq: int, on_time_s: list[float]) -> bytes:
    body = COMMAND_HEAD.pack(seq, len(on_time_s), 0) + struct.pack(
        f"<{len(on_time_s)}d", *on_time_s
    )
    return pack(COMMAND, body)

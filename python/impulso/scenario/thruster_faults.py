"""How the real thrusters differ from their table: magnitude errors, misalignments, and valves
that fail stuck off or stuck on (docs/control.md, "Real sensors and thrusters").

The propagation flies the real thrusters; a controller allocates with the table, as flight
software would, and learns of a failure only when `control.knows_failures` says so.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field

from impulso.scenario.limits import MAX_THRUSTERS
from impulso.scenario.strict import Strict

_Time = Annotated[float, Field(ge=0.0, le=30 * 86400.0, allow_inf_nan=False)]


class ThrusterError(Strict):
    thruster: int = Field(ge=1, le=MAX_THRUSTERS, description="Thruster number.")
    thrust_pct: Annotated[float, Field(ge=-100.0, le=100.0, allow_inf_nan=False)] = Field(
        0.0,
        description="Thrust magnitude error, % of the table's thrust (the propellant flow follows it).",
    )
    misalignment_deg: Annotated[float, Field(ge=0.0, le=90.0, allow_inf_nan=False)] = Field(
        0.0, description="Angle between the real and the table's direction, deg."
    )
    azimuth_deg: Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False)] = Field(
        0.0,
        description="Which way the direction tilts, deg about it, from e1 = unit(d × z_b) (or unit(d × x_b) when "
        "d is along z_b) towards d × e1.",
    )


class Failure(Strict):
    thruster: int = Field(ge=1, le=MAX_THRUSTERS, description="Thruster number.")
    stuck: Literal["off", "on"] = Field(
        description="off: never opens again; on: fires at full thrust to the end."
    )
    at_s: _Time = Field(0.0, description="From when, s.")


def tilt(direction: list[float], misalignment_deg: float, azimuth_deg: float) -> list[float]:
    """The unit direction turned by `misalignment_deg` towards the azimuth `azimuth_deg` about it."""
    d = _unit(direction)
    e1 = _unit(
        _cross(d, [0.0, 0.0, 1.0]) if abs(d[2]) < 1.0 - 1e-12 else _cross(d, [1.0, 0.0, 0.0])
    )
    e2 = _cross(d, e1)
    a, b = math.radians(misalignment_deg), math.radians(azimuth_deg)
    side = [math.cos(b) * x + math.sin(b) * y for x, y in zip(e1, e2)]
    return _unit([math.cos(a) * x + math.sin(a) * y for x, y in zip(d, side)])


def real_thrusters(table: list[dict], errors: list[ThrusterError]) -> list[dict]:
    """The core's thruster table (0-based, thruster k at k-1) as the hardware delivers it."""
    out = [dict(t) for t in table]
    for e in errors:
        t = out[e.thruster - 1]
        t["thrust"] = t["thrust"] * (1.0 + e.thrust_pct / 100.0)
        if (
            e.misalignment_deg != 0.0
        ):  # an untilted direction is the table's (a campaign's hot path)
            t["direction_b"] = tilt(t["direction_b"], e.misalignment_deg, e.azimuth_deg)
    return out


def _cross(a: list[float], b: list[float]) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _unit(v: list[float]) -> list[float]:
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]

"""What a valid scenario may still get wrong: conditions worth a word before the run.

A warning never stops a run (the scenario is valid, and a user may mean it); it names the field
and says what the run will not model. The command line prints them before running, the HTTP API
returns them with the validation and the run, and the web app shows them beside the form.
"""

from __future__ import annotations

import math

from impulso.constants import MU_EARTH, R_EARTH
from impulso.errors import FieldIssue

# Below this perigee height a small satellite comes down within hours (within minutes below
# about 120 km): the US Standard Atmosphere's density there is 1e-9 kg/m³ and rising tenfold
# every 20 km. impulso has no drag yet, so such a run keeps an orbit it would not have.
LOW_PERIGEE_M = 150e3


def scenario_warnings(s) -> list[FieldIssue]:
    """The scenario's warnings, each naming the field it concerns."""
    out: list[FieldIssue] = []
    perigee = _perigee_height(s)
    if perigee is not None and perigee < LOW_PERIGEE_M:
        field = {"circular": "orbit.circular.altitude_km", "keplerian": "orbit.keplerian", "state": "orbit.state"}[
            _orbit_kind(s)
        ]
        out.append(
            FieldIssue(
                field,
                f"the perigee is {perigee / 1e3:.0f} km high: below {LOW_PERIGEE_M / 1e3:.0f} km the atmosphere brings "
                "a small satellite down within hours (within minutes below 120 km), and this run models no drag",
            )
        )
    return out


def _orbit_kind(s) -> str:
    o = s.orbit
    return "state" if o.state is not None else "circular" if o.circular is not None else "keplerian"


def _perigee_height(s) -> float | None:
    from impulso.scenario.compile import initial_state

    r, v = initial_state(s)
    rn = math.sqrt(sum(x * x for x in r))
    v2 = sum(x * x for x in v)
    energy = 0.5 * v2 - MU_EARTH / rn
    h = (
        (r[1] * v[2] - r[2] * v[1]) ** 2 + (r[2] * v[0] - r[0] * v[2]) ** 2 + (r[0] * v[1] - r[1] * v[0]) ** 2
    ) ** 0.5
    e = math.sqrt(max(0.0, 1.0 + 2.0 * energy * h * h / (MU_EARTH * MU_EARTH)))
    outward = sum(a * b for a, b in zip(r, v)) > 0
    if h == 0 or (e >= 1 and outward):
        # A radial line, or an escape already past its periapsis: the start is the lowest point.
        return rn - R_EARTH
    return (h * h / MU_EARTH) / (1.0 + e) - R_EARTH  # p/(1 + e): the periapsis of every conic

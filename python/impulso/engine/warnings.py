"""What a valid scenario may still get wrong: conditions worth a word before the run.

A warning never stops a run (the scenario is valid, and a user may mean it); it names the field
and says what the run will not model. The command line prints them before running, the HTTP API
returns them with the validation and the run, and the web app shows them beside the form.
"""

from __future__ import annotations

import math

from impulso.constants import MU_EARTH, R_EARTH
from impulso.engine import cost
from impulso.engine.compile import initial_state
from impulso.environment.time_scales import mjd, utc_jd
from impulso.errors import FieldIssue
from impulso.native import core
from impulso.scenario.tle import epoch_of

# Below this perigee height a small satellite comes down within hours (within minutes below
# about 120 km): the US Standard Atmosphere's density there is 1e-9 kg/m³ and rising tenfold
# every 20 km. impulso has no drag yet, so such a run keeps an orbit it would not have.
LOW_PERIGEE_M = 150e3
# A TLE is a fit over a few days: propagated further than this from its epoch SGP4 is off by
# tens of kilometres in low orbit (Vallado et al. 2006, "Revisiting Spacetrack Report #3").
TLE_AGE_DAYS = 14.0


def scenario_warnings(s) -> list[FieldIssue]:
    """The scenario's warnings, each naming the field it concerns."""
    out: list[FieldIssue] = []
    perigee = _perigee_height(s)
    if perigee is not None and perigee < LOW_PERIGEE_M:
        field = {
            "circular": "orbit.circular.altitude_km",
            "keplerian": "orbit.keplerian",
            "state": "orbit.state",
            "tle": "orbit.tle",
        }[_orbit_kind(s)]
        out.append(
            FieldIssue(
                field,
                f"the perigee is {perigee / 1e3:.0f} km high: below {LOW_PERIGEE_M / 1e3:.0f} km the atmosphere brings "
                "a small satellite down within hours (within minutes below 120 km), and this run models no drag",
                "low_perigee",
                {"perigee_km": round(perigee / 1e3, 3), "limit_km": LOW_PERIGEE_M / 1e3},
            )
        )
    eop = s.environment.eop_table()
    if eop is not None and eop.first_predicted_mjd is not None:
        end = float(mjd(*utc_jd(s.orbit.epoch))) + s.duration_s / 86400.0
        if end >= eop.first_predicted_mjd - 1:  # the interpolation reads a day ahead
            out.append(
                FieldIssue(
                    "environment.eop",
                    f"the run reaches the file's predictions (from MJD {eop.first_predicted_mjd:.0f}, flag P): "
                    "UT1 − UTC and the pole there are forecasts, a few ms and mas off after weeks",
                    "eop_predictions",
                    {},
                )
            )
    out.extend(cost.warnings(s, cost.motion(s, s._check_firings())))
    if s.orbit.tle is not None:
        age_days = abs((s.orbit.epoch - epoch_of(*s.orbit.tle)).total_seconds()) / 86400.0
        if age_days > TLE_AGE_DAYS:
            out.append(
                FieldIssue(
                    "orbit.epoch",
                    f"is {age_days:.0f} days from the TLE's epoch: SGP4's error grows by kilometres a day away "
                    "from it in low orbit, so the initial state is that uncertain",
                    "tle_age",
                    {},
                )
            )
    return out


def _orbit_kind(s) -> str:
    o = s.orbit
    return next(k for k in ("state", "circular", "tle", "keplerian") if getattr(o, k) is not None)


def _perigee_height(s) -> float | None:
    r, v = initial_state(s)
    rn = math.sqrt(sum(x * x for x in r))
    try:
        el = core().state_to_elements(MU_EARTH, r, v)
    except ValueError:  # a radial line (no angular momentum): the start is all there is
        return rn - R_EARTH
    if el["kind"] != "elliptic" and sum(a * b for a, b in zip(r, v)) > 0:
        # An escape already past its periapsis: the start is the lowest point.
        return rn - R_EARTH
    return el["periapsis"] - R_EARTH

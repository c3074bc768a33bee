"""A scenario that validates runs (docs/scenario.md): random valid scenarios through `simulate`."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, event, example, given, settings
from hypothesis import strategies as st

import impulso
from impulso.errors import IntegrationError, ScenarioError

pos = st.floats(1e-3, 1e3)
size = st.lists(st.floats(0.01, 2.0), min_size=3, max_size=3)
angle = st.floats(-360, 360)


@st.composite
def scenarios(draw):
    duration = draw(st.floats(0.5, 20.0))
    firings = []
    for _ in range(draw(st.integers(0, 4))):
        start = draw(
            st.floats(0.0, duration * 0.99)
            | st.sampled_from([0.0, 1e-300, 5e-324, duration * (1 - 1e-15)])
        )
        firings.append(
            {
                "thruster": draw(st.integers(1, 8)),
                "start_s": start,
                "end_s": start + draw(st.floats(1e-3, 5.0)),
            }
        )
    orbit = draw(
        st.sampled_from(["circular", "keplerian"]).map(
            lambda kind: (
                {
                    "circular": {
                        "altitude_km": draw(st.floats(200, 40000)),
                        "inclination_deg": draw(st.floats(0, 180)),
                        "raan_deg": draw(angle),
                        "arg_latitude_deg": draw(angle),
                    }
                }
                if kind == "circular"
                else {
                    "keplerian": {
                        "a_km": draw(st.floats(8000, 40000)),
                        "e": draw(st.floats(0, 0.2)),
                        "i_deg": draw(st.floats(0, 180)),
                        "raan_deg": draw(angle),
                        "argp_deg": draw(angle),
                        "nu_deg": draw(angle),
                    }
                }
            )
        )
    )
    return {
        "name": "random",
        "duration_s": duration,
        "output_step_s": duration / draw(st.integers(1, 500)),
        "spacecraft": {"mass_kg": draw(st.floats(0.5, 50)), "size_m": draw(size)},
        "thrusters": {
            "layout": "cube8",
            "thrust_N": draw(st.floats(1e-4, 2.0)),
            "isp_s": draw(st.none() | st.floats(30, 300)),
        },
        "firings": firings,
        "orbit": orbit,
        "attitude": {
            "reference": draw(st.sampled_from(["lvlh", "eci"])),
            "yaw_deg": draw(angle),
            "pitch_deg": draw(angle),
            "roll_deg": draw(angle),
            "rate_rad_s": draw(st.lists(st.floats(-1, 1), min_size=3, max_size=3)),
        },
        "environment": {
            "gravity": draw(st.sampled_from(["point_mass", {"zonal": 2}, {"zonal": 6}])),
            "gravity_gradient": draw(st.booleans()),
        },
        "model": {"attitude": draw(st.sampled_from(["nonlinear", "thesis_linear"]))},
        "integrator": draw(
            st.sampled_from(
                [
                    {"method": "dop853"},
                    {"method": "dopri5", "rtol": 1e-8},
                    {"method": "rk4", "step_s": 0.01},
                ]
            )
        ),
    }


# Found by this test: a pulse from 1 s on a thin 1 kg body spins it up fast; dop853's first trial
# step over the pulse, the step carried from the coast, overflowed ("non-finite error estimate")
# where it is now rejected and shortened (integrators/engine.rs).
_SPUN_UP = {
    "name": "random",
    "duration_s": 3.0,
    "output_step_s": 3.0,
    "spacecraft": {"mass_kg": 1.0, "size_m": [0.03125, 1.0, 0.0625]},
    "thrusters": {"layout": "cube8", "thrust_N": 1.0, "isp_s": None},
    "firings": [{"thruster": 1, "start_s": 1.0, "end_s": 3.0}],
    "orbit": {
        "circular": {
            "altitude_km": 200.0,
            "inclination_deg": 0.0,
            "raan_deg": 0.0,
            "arg_latitude_deg": 0.0,
        }
    },
    "attitude": {
        "reference": "lvlh",
        "yaw_deg": 0.0,
        "pitch_deg": 0.0,
        "roll_deg": 0.0,
        "rate_rad_s": [0.0, 0.0, 0.0],
    },
    "environment": {"gravity": "point_mass", "gravity_gradient": False},
    "model": {"attitude": "nonlinear"},
    "integrator": {"method": "dop853"},
}


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=scenarios())
@example(data=_SPUN_UP)
def test_accepted_scenarios_run(data):
    try:
        s = impulso.Scenario.from_dict(data)
    except ScenarioError as e:
        event(f"rejected: {e.field}")
        return  # rejected up front, with a message: fine
    event("accepted")
    try:
        r = impulso.simulate(s)
    except IntegrationError as e:
        # The core's run check (docs/scenario.md, "Warnings"): an rk4 step that turns the body past
        # RK4's stability stops the run, naming the time and the rate; a bound could only warn.
        assert (
            s.integrator.method == "rk4" and "past RK4's limit" in str(e) and " rad/s" in str(e)
        ), e
        event("stopped by the run check")
        return
    assert len(r) >= 2 and math.isclose(r.columns["t_s"][-1], r.scenario.duration_s, rel_tol=1e-12)
    f = r.summary["final"]
    assert math.isfinite(f["a_m"]) and math.isfinite(f["roll_deg"])

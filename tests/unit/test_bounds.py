"""Every number of a scenario is bounded by physics (scenario/limits.py, docs/scenario.md): a value
past a bound is rejected naming the field and the reason; the edge values themselves are
accepted and run."""

from __future__ import annotations

import copy
import math

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

import impulso
from impulso import presets
from impulso.constants import MU_EARTH, R_EARTH
from impulso.errors import ScenarioError
from impulso.scenario import limits

BASE = presets.get("thesis").to_dict()
DAY = 86400.0


def scenario(**changes) -> dict:
    """The thesis scenario with top-level sections replaced or (for dicts) updated."""
    data = copy.deepcopy(BASE)
    for key, value in changes.items():
        if (
            isinstance(value, dict)
            and isinstance(data.get(key), dict)
            and not value.pop("_replace", False)
        ):
            data[key] = {**data[key], **value}
        else:
            data[key] = value
    return data


def rejected(data: dict) -> ScenarioError:
    with pytest.raises(ScenarioError) as e:
        impulso.Scenario.from_dict(data)
    return e.value


def runs(data: dict):
    r = impulso.simulate(impulso.Scenario.from_dict(data))
    assert math.isclose(r.columns["t_s"][-1], r.scenario.duration_s, rel_tol=1e-12)
    f = r.summary["final"]
    assert all(math.isfinite(f[k]) for k in ("a_m", "e", "roll_deg", "wx_rad_s", "mass_kg"))
    return r


def box(mass, size, **more):
    return {"spacecraft": {"mass_kg": mass, "size_m": size, **more, "_replace": True}}


def firing(thruster, start, end):
    return {"thruster": thruster, "start_s": start, "end_s": end}


# (case, scenario, field, words of the reason)
BAD = [
    (
        "mass 1e-308 (the core's inverse)",
        scenario(**box(1e-308, [0.1] * 3)),
        "spacecraft.mass_kg",
        "at least 0.001",
    ),
    ("mass above 100 t", scenario(**box(2e5, [1.0] * 3)), "spacecraft.mass_kg", "at most 100000"),
    (
        "size 1e-300",
        scenario(**box(5.0, [1e-300, 0.1, 0.1])),
        "spacecraft.size_m[0]",
        "at least 0.001",
    ),
    (
        "size 1e308 (inf in the problem)",
        scenario(**box(5.0, [0.1, 1e308, 0.1])),
        "spacecraft.size_m[1]",
        "at most 100",
    ),
    (
        "inertia 1e-200",
        scenario(**box(5.0, [0.1] * 3, inertia_kgm2=[1e-200] * 3)),
        "spacecraft.inertia_kgm2",
        "below 1e-10",
    ),
    (
        "inertia ill-conditioned",
        scenario(**box(5.0, [0.1] * 3, inertia_kgm2=[1e-9, 1e4, 1e4])),
        "spacecraft.inertia_kgm2",
        "inertia is ill-conditioned (condition number 1e+13",
    ),
    (
        "inertia tensor ill-conditioned",
        scenario(
            **box(
                5.0,
                [0.1] * 3,
                inertia_kgm2=[[1e4, 0, 0], [0, 5e3, 5e3 - 1e-9], [0, 5e3 - 1e-9, 5e3]],
            )
        ),
        "spacecraft.inertia_kgm2",
        "ill-conditioned",
    ),
    (
        "inertia above 1e9",
        scenario(**box(5.0, [0.1] * 3, inertia_kgm2=[2e9, 2e9, 2e9])),
        "spacecraft.inertia_kgm2",
        "at most 1e+09",
    ),
    (
        "thrust 1e308",
        scenario(thrusters={"thrust_N": 1e308}),
        "thrusters.thrust_N",
        "at most 1e+06",
    ),
    (
        "thrust 1e-300",
        scenario(thrusters={"thrust_N": 1e-300}),
        "thrusters.thrust_N",
        "at least 1e-09",
    ),
    ("isp 1e9", scenario(thrusters={"isp_s": 1e9}), "thrusters.isp_s", "at most 100000"),
    (
        "thrust / mass above 10 g",
        scenario(thrusters={"thrust_N": 600.0}),
        "firings",
        "120 m/s² (thrust / mass",
    ),
    (
        "thrust / final mass above 10 g",  # 100 N on 5 kg, but burnt down to 0.44 kg
        scenario(
            thrusters={"thrust_N": 100.0, "isp_s": 100.0},
            duration_s=60.0,
            output_step_s=0.1,
            firings=[firing(1, 0.0, 22.0), firing(2, 0.0, 22.0)],
        ),
        "firings",
        "at t = 22 s the thrusters on push the vehicle at 389.7 m/s²",
    ),
    (
        "propellant leaves less than 1 g",
        scenario(
            thrusters={"thrust_N": 1.0, "isp_s": 1.0},
            duration_s=60.0,
            output_step_s=0.1,
            firings=[firing(1, 0.0, 49.03)],
        ),
        "firings",
        "leaving less than 0.001 kg",
    ),
    (
        "firings spin the vehicle up (50 N on 1 kg for 6000 s)",
        scenario(
            **box(1.0, [0.1] * 3),
            duration_s=6000.0,
            output_step_s=1.0,
            thrusters={"thrust_N": 50.0},
            firings=[firing(1, 0.0, 6000.0)],
        ),
        "firings",
        "spin the vehicle up to",
    ),
    (
        "firings change the orbit without end",
        scenario(
            duration_s=20 * DAY,
            output_step_s=10.0,
            thrusters={"thrust_N": 250.0},
            firings=[firing(1, 0.0, 20 * DAY), firing(2, 0.0, 20 * DAY)],
        ),
        "firings",
        "give a Δv of 1.728e+08 m/s (∫ thrust / mass dt: the body never turns",
    ),
    (
        "rk4 step past its stability for the known spin-up",  # the cube spins to 42.4 rad/s by t = 5 s
        scenario(integrator={"method": "rk4", "step_s": 0.2}, firings=[firing(1, 0.0, 5.0)]),
        "integrator.step_s",
        "at t = 5 s the body turns at 42.43 rad/s",
    ),
    (
        "max_step_s gives too many steps",
        scenario(duration_s=100.0, integrator={"method": "dop853", "max_step_s": 1e-6}),
        "integrator.max_step_s",
        "steps over duration_s",
    ),
    (
        "step_s below 1 µs",
        scenario(integrator={"method": "rk4", "step_s": 1e-9}),
        "integrator.step_s",
        "at least 1e-06",
    ),
    (
        "duration below 1 ms",
        scenario(duration_s=1e-4, output_step_s=1e-5, firings=[]),
        "duration_s",
        "at least 0.001",
    ),
    ("output step below 1 µs", scenario(output_step_s=1e-300), "output_step_s", "at least 1e-06"),
    (
        "firing end 1e308",
        scenario(firings=[firing(1, 5.0, 1e308)]),
        "firings[0].end_s",
        "at most 2592000 s (30 days)",
    ),
    (
        "altitude 1e308 (inf in the problem)",
        scenario(orbit={"circular": {"altitude_km": 1e308}, "_replace": True}),
        "orbit.circular.altitude_km",
        "at most 1.49e+06",
    ),
    (
        "a_km 1e308",
        scenario(orbit={"keplerian": {"a_km": 1e308}, "_replace": True}),
        "orbit.keplerian.a_km",
        "at most",
    ),
    (
        "apoapsis beyond the Hill sphere",
        scenario(orbit={"keplerian": {"a_km": 1.4e6, "e": 0.5}, "_replace": True}),
        "orbit.keplerian",
        "Hill sphere",
    ),
    (
        "r_m beyond the Hill sphere",
        scenario(orbit={"state": {"r_m": [1e9, 1e9, 1e9], "v_m_s": [0, 100, 0]}, "_replace": True}),
        "orbit.state.r_m",
        "Hill sphere",
    ),
    (
        "r_m component 1e308",
        scenario(orbit={"state": {"r_m": [1e308, 0, 0], "v_m_s": [0, 100, 0]}, "_replace": True}),
        "orbit.state.r_m[0]",
        "at most 1.5e+09",
    ),
    (
        "v_m_s in km/s by mistake... times 1000",
        scenario(orbit={"state": {"r_m": [7e6, 0, 0], "v_m_s": [0, 7.5e6, 0]}, "_replace": True}),
        "orbit.state.v_m_s",
        "times the escape speed",
    ),
    (
        "v_m_s 1e308",
        scenario(
            orbit={"state": {"r_m": [7e6, 0, 0], "v_m_s": [0, 1e308, 1e308]}, "_replace": True}
        ),
        "orbit.state.v_m_s",
        "escape speed",
    ),
    (
        "custom thruster far away",
        scenario(
            thrusters={
                "custom": [
                    {"id": 1, "position_m": [0, 0, 1e6], "direction": [1, 0, 0], "thrust_N": 1}
                ],
                "_replace": True,
            }
        ),
        "thrusters.custom[0].position_m[2]",
        "at most 100",
    ),
    (
        "epoch 0001-01-01T00:00:00+14:00 (overflows in UTC)",
        scenario(orbit={"epoch": "0001-01-01T00:00:00+14:00"}),
        "orbit.epoch",
        "from 1900-01-01 to 2200-01-01 UTC",
    ),
    (
        "epoch 9999-12-31T23:59:59-14:00",
        scenario(orbit={"epoch": "9999-12-31T23:59:59-14:00"}),
        "orbit.epoch",
        "2200",
    ),
    (
        "epoch just before 1900 in UTC",
        scenario(orbit={"epoch": "1900-01-01T05:00:00+06:00"}),
        "orbit.epoch",
        "1899-12-31",
    ),
    (
        "epoch after 2200",
        scenario(orbit={"epoch": "2200-01-01T00:00:01Z"}),
        "orbit.epoch",
        "2200-01-01",
    ),
]


@pytest.mark.parametrize("data, field, words", [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_out_of_bounds_is_rejected_naming_the_field(data, field, words):
    e = rejected(data)
    assert e.field == field, str(e)
    assert words in e.reason, str(e)


# Edge values: each is at (or next to) a bound and must run, with finite results.
EDGES = [
    ("lightest, smallest box", scenario(**box(1e-3, [1e-3] * 3), thrusters={"thrust_N": 1e-4})),
    ("heaviest, largest box", scenario(**box(1e5, [100.0] * 3), thrusters={"thrust_N": 1e6})),
    (
        "thinnest box: condition 5e9",
        scenario(**box(1e-3, [1e-3, 1e-3, 100.0]), firings=[], duration_s=1.0),
    ),
    (
        "smallest moments",
        scenario(**box(1e-3, [1e-3] * 3, inertia_kgm2=[1e-10] * 3), firings=[], duration_s=1.0),
    ),
    (
        "condition 1e12",
        scenario(**box(5.0, [0.1] * 3, inertia_kgm2=[1e-8, 1e4, 1e4]), firings=[], duration_s=1.0),
    ),
    ("largest moments", scenario(**box(1e5, [100.0] * 3, inertia_kgm2=[1e9] * 3))),
    ("thrust 1e-9 N, Isp 1 s", scenario(thrusters={"thrust_N": 1e-9, "isp_s": 1.0})),
    ("Isp 1e5 s", scenario(thrusters={"thrust_N": 1.0, "isp_s": 1e5})),
    (
        "thrust / mass at 10 g",
        scenario(thrusters={"thrust_N": 500.0}),
    ),  # thruster 1 alone: 100 m/s²
    (
        "shortest run, finest output",
        scenario(duration_s=1e-3, output_step_s=1e-6, firings=[firing(1, 0.0, 5e-4)]),
    ),
    (
        "rk4 at 1 µs",
        scenario(duration_s=0.1, integrator={"method": "rk4", "step_s": 1e-6}, firings=[]),
    ),
    (
        "highest circular orbit",
        scenario(orbit={"circular": {"altitude_km": 1.49e6}, "_replace": True}),
    ),
    (
        "apoapsis at the Hill sphere",
        scenario(orbit={"keplerian": {"a_km": 1e6, "e": 0.5}, "_replace": True}),
    ),
    (
        "farthest state, at 3 times escape",
        scenario(
            orbit={
                "state": {
                    "r_m": [1.5e9, 0, 0],
                    "v_m_s": [0, 3 * math.sqrt(2 * MU_EARTH / 1.5e9), 0],
                },
                "_replace": True,
            }
        ),
    ),
    ("epoch 1900-01-01", scenario(orbit={"epoch": "1900-01-01T00:00:00Z"})),
    ("epoch 2200-01-01 from +14:00", scenario(orbit={"epoch": "2200-01-01T14:00:00+14:00"})),
    (
        "a spin-up just under the step estimate",  # 1 N, 5 kg, 0.1 m: 8.5 rad/s² for 4 s, then 30 s at 34 rad/s
        scenario(duration_s=34.0, output_step_s=0.1, firings=[firing(1, 0.0, 4.0)]),
    ),
    (
        "a long along-track burn of a collinear pair (no torque)",
        scenario(
            duration_s=2 * DAY,
            output_step_s=60.0,
            thrusters={"thrust_N": 1e-3},
            firings=[firing(1, 0.0, 2 * DAY), firing(2, 0.0, 2 * DAY)],
        ),
    ),
]


@pytest.mark.parametrize("data", [c[1] for c in EDGES], ids=[c[0] for c in EDGES])
def test_edge_values_are_accepted_and_run(data):
    runs(data)


def test_the_estimate_keeps_accepted_spin_ups_within_the_core_step_limit():
    """The spin-up estimate is an upper bound: the run takes fewer steps than estimated."""
    from impulso.engine import cost

    data = scenario(duration_s=34.0, output_step_s=0.1, firings=[firing(1, 0.0, 4.0)])
    s = impulso.Scenario.from_dict(data)
    m = cost.motion(s, {1: [(0.0, 4.0)]})
    # 1 N · 0.05 m on each of two axes over I = 8.33e-3 kg·m²: 8.49 rad/s² for 4 s.
    assert m.spin_peak == pytest.approx(0.05 * math.sqrt(2) / (5 / 12 * 0.02) * 4, rel=1e-12)
    c, order = cost.STEPS_PER_RAD["dop853"]
    estimate = c * 1e-10 ** (-1 / order) * (m.spin_radians + m.orbit_radians)
    steps = impulso.simulate(s).stats["steps"]
    assert steps < estimate < cost.MAX_ADAPTIVE_STEPS


def test_thesis_presets_and_examples_stay_valid():
    from pathlib import Path

    for name in presets.names():
        presets.get(name)
    for p in sorted((Path(__file__).parents[2] / "examples").glob("*.yaml")):
        impulso.Scenario.from_file(p)


def test_bounds_hold_the_box_of_every_allowed_mass_and_size():
    """The box of the extreme masses and sizes is within the moment and condition bounds, so
    the box check never rejects a box the field bounds accept."""
    lo = limits.MIN_MASS_KG / 12 * 2 * limits.MIN_SIZE_M**2
    hi = limits.MAX_MASS_KG / 12 * 2 * limits.MAX_SIZE_M**2
    thin = (limits.MIN_SIZE_M**2 + limits.MAX_SIZE_M**2) / (2 * limits.MIN_SIZE_M**2)
    assert (
        lo >= limits.MIN_MOMENT_KGM2
        and hi <= limits.MAX_MOMENT_KGM2
        and thin <= limits.MAX_INERTIA_CONDITION
    )
    assert R_EARTH / 1e3 + limits.MAX_ALTITUDE_KM <= limits.MAX_RADIUS_KM


def test_a_huge_custom_direction_is_normalised_not_zeroed():
    # sqrt(x² + y²) overflowed to inf for components near 1e308: the thruster compiled to a zero force.
    data = scenario(
        thrusters={
            "custom": [
                {
                    "id": 1,
                    "position_m": [0, 0, -0.05],
                    "direction": [1e308, 1e308, 0],
                    "thrust_N": 1.0,
                }
            ],
            "_replace": True,
        },
    )
    p = impulso.Scenario.from_dict(data).compile()
    assert p["thrusters"][0]["direction_b"] == pytest.approx(
        [math.sqrt(0.5), math.sqrt(0.5), 0.0], rel=1e-15
    )


def _log(lo: float, hi: float):
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda x: 10.0**x)


@st.composite
def anywhere(draw):
    """A scenario with every bounded number drawn over its whole range (log-uniform)."""
    duration = draw(_log(1e-3, 50.0))
    firings = []
    for _ in range(draw(st.integers(1, 3))):
        start = draw(st.floats(0.0, duration * 0.99))
        firings.append(firing(draw(st.integers(1, 8)), start, start + draw(_log(1e-6, duration))))
    return scenario(
        **box(draw(_log(1e-3, 1e5)), [draw(_log(1e-3, 100.0)) for _ in range(3)]),
        duration_s=duration,
        output_step_s=duration / draw(st.integers(1, 200)),
        thrusters={"thrust_N": draw(_log(1e-9, 1e6)), "isp_s": draw(st.none() | _log(1.0, 1e5))},
        firings=firings,
        attitude={"rate_rad_s": draw(st.lists(st.floats(-10, 10), min_size=3, max_size=3))},
        integrator=draw(
            st.sampled_from(
                [
                    {"method": "dop853"},
                    {"method": "dopri5", "rtol": 1e-8},
                    {"method": "rk4", "step_s": 1e-3},
                ]
            )
        ),
    )


@settings(
    max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)
@given(data=anywhere())
def test_accepted_scenarios_across_the_bounds_run_within_the_step_limit(data):
    """Random scenarios over the whole range of each bound: rejected naming a field, or run."""
    from impulso.engine import cost

    try:
        impulso.Scenario.from_dict(data)
    except ScenarioError as e:
        assert e.field and e.reason
        event(f"rejected: {e.field}")
        return
    event("accepted")
    r = runs(data)
    assert r.stats["steps"] <= cost.MAX_ADAPTIVE_STEPS

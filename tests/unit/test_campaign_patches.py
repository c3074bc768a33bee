"""The campaign's fast path (campaign/patches.py) against the full one, sample by sample: the same
drawn numbers as Plan.realise, accepted only when the full validation accepts, compiled to the
very problem Scenario.compile gives, and the same chunk table through the core as without it.

The dispersions include draws that break rules (bounds, a firing after the end, the step
estimate near and over its limit), so both the refusals and the fallback are exercised."""

from __future__ import annotations

import numpy as np
import pytest
from test_campaign_runs import DISPERSIONS as RUNS

from impulso import presets
from impulso.campaign import build_plan, chunk
from impulso.campaign.dispersions import dispersions_from_data
from impulso.campaign.patches import Patches
from impulso.campaign.runner import make_spec
from impulso.errors import ScenarioError
from impulso.scenario import Scenario

THESIS = presets.get("thesis")
# Broken on purpose: thrust errors past ±100 %, tilts past 90°, firings jittered before 0 and
# past the end of the run, rates past 10 rad/s.
WILD = {
    "vary": {
        "thrusters.thrust_N[1]": {"normal": {"sigma_pct": 80}},
        "thrusters.thrust_N[2]": {"uniform": {"low": -0.5, "high": 2.5}},
        "thrusters.misalignment_deg[3]": {"normal": {"sigma": 40}},
        "firings[*].start_s": {"jitter": {"sigma_s": 4}},
        "attitude.rate_rad_s[1]": {"normal": {"sigma": 6, "truncate": [-12, 12]}},
    }
}
TWO_FIRINGS = Scenario.model_validate(
    {
        **THESIS.to_dict(),
        "firings": [
            {"thruster": 1, "start_s": 5.0, "end_s": 5.05},
            {"thruster": 2, "start_s": 5.01, "end_s": 5.03},
            {"thruster": 5, "start_s": 2.0, "end_s": 2.5},
        ],
    }
)
# A month at about 10 rad/s on the thesis's cube, whose spin is known before the run: the step
# estimate (4.0 dop853 steps a radian at rtol 1e-13) is near twice the core's 50,000,000 steps,
# where a known motion is refused, so some draws are over it, some under but too close for the
# fast bound.
SPINNING = Scenario.model_validate(
    {
        "name": "spinning",
        "duration_s": 2.4e6,
        "output_step_s": 20.0,
        "thrusters": {"layout": "cube8", "thrust_N": 1.0, "isp_s": 200.0},
        "firings": [{"thruster": 1, "start_s": 5.0, "end_s": 5.01}],
        "integrator": {"method": "dop853", "rtol": 1e-13},
    }
)
CASES = [
    (THESIS, RUNS),
    (
        THESIS,
        {
            "vary": {
                "thrusters.thrust_N": {"normal": {"sigma_pct": 5}},
                "firings[*].start_s": {"jitter": {"sigma_s": 0.002}},
                "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
            }
        },
    ),  # benches/campaign.py's
    (THESIS, WILD),
    (
        TWO_FIRINGS,
        {
            "vary": {
                "firings[*].start_s": {"jitter": {"sigma_s": 0.01}},
                "thrusters.thrust_N[5]": {"normal": {"sigma": 0.1}},
            }
        },
    ),
    (
        SPINNING,
        {
            "vary": {
                "attitude.rate_rad_s": {"normal": {"mean": 5.0, "sigma": 2.5}},
                "thrusters.thrust_N": {"normal": {"sigma_pct": 20}},
            }
        },
    ),
]


def plan_of(scenario: Scenario, dispersions: dict, samples: int = 300):
    return build_plan(scenario, dispersions_from_data({"seed": 11, **dispersions}), samples=samples)


@pytest.mark.parametrize("scenario, dispersions", CASES)
def test_the_fast_path_accepts_only_what_validates_and_compiles_the_same_problem(
    scenario, dispersions
):
    plan = plan_of(scenario, dispersions)
    fast = Patches.of(plan)
    assert fast is not None
    ks = np.arange(plan.samples)
    drawn, accepted, rows = fast.realise(ks)
    names = list(plan.columns())
    refused = 0
    for k in ks.tolist():
        values, _ = plan.realise(k)
        assert drawn[k].tolist() == [values[c] for c in names]  # every number, exactly
        try:
            _, s = plan.scenario_of(k)
        except ScenarioError:
            refused += 1
            assert not accepted[k], f"sample {k} accepted, but the full validation refuses it"
            continue
        if accepted[k]:
            row = rows[np.count_nonzero(accepted[:k])]
            assert fast.problem_of(row) == s.compile()
    assert accepted.any()
    if dispersions is WILD or scenario is SPINNING:
        assert refused > 0
    if scenario is SPINNING:
        assert (
            ~accepted
        ).sum() > refused  # valid samples too near the limit for the bound: the full path's


def test_a_chunk_is_the_same_table_with_and_without_the_fast_path(monkeypatch):
    for scenario, dispersions in CASES[:4]:
        plan = plan_of(scenario, dispersions, samples=150)
        d = plan.dispersions
        spec = make_spec(scenario, d, plan)
        fast = chunk.run_chunk(spec, 0, plan.samples)
        with monkeypatch.context() as m:
            m.setattr(chunk, "_patches", lambda spec: None)
            full = chunk.run_chunk(spec, 0, plan.samples)
        assert fast.schema.equals(full.schema)
        assert fast.to_pandas().equals(
            full.to_pandas()
        )  # NaN where NaN (the invalid samples' figures)
        assert fast.column("status").to_pylist().count("ok") > 0


def test_plans_without_a_known_place_in_the_problem_take_the_full_path():
    for dispersions in (
        {"vary": {"spacecraft.mass_kg": {"uniform": {"low": 4.8, "high": 5.2}}}},
        {
            "vary": {"attitude.rate_rad_s": {"normal": {"sigma": 0.001}}},
            "grid": {"firings[0].end_s": [5.05, 5.1]},
        },
        {
            "vary": {
                "attitude.rate_rad_s": {"normal": {"sigma": 0.001}},
                "attitude.rate_rad_s[0]": {"normal": {"sigma": 0.001}},
            }
        },
    ):
        assert Patches.of(plan_of(THESIS, dispersions)) is None

"""The scenario model's checks that need the core or the thruster layout, and the engine's
services behind `Scenario.compile()`/`Scenario.warnings()`: installed into
`impulso.scenario.checks` on import, called by the model's validator at their place."""

from __future__ import annotations

from impulso.engine import cost
from impulso.engine.compile import compile_scenario
from impulso.engine.layout import layout_of, unreached_axes
from impulso.engine.warnings import scenario_warnings
from impulso.environment.earth_orientation import eop_span_mjd
from impulso.errors import CoreMissingError, ScenarioError
from impulso.scenario import checks
from impulso.scenario.issues import Rule


def eop_span(s) -> None:
    eop = s.environment.eop_table()
    if eop is None:
        return
    lo, hi = eop_span_mjd(s.orbit.epoch, s.duration_s)
    if not eop.covers(lo, hi):
        first, last = eop.first_last()
        raise Rule(
            f"holds MJD {first:.0f} to {last:.0f}; the run (orbit.epoch and duration_s) needs MJD "
            f"{lo - 1:.0f} to {hi + 2:.0f}, a few days either side for interpolation",
            "environment",
            "eop",
            code="eop_span",
        )


def cost_bounds(s, spans: dict[int, list[tuple[float, float]]]) -> None:
    """The thrust and spin bounds, then the step estimate (cost.py)."""
    cost.check(s, cost.motion(s, spans))


def controllable(s) -> None:
    """A controller needs torque both ways about every body axis (docs/layouts.md): a layout
    without it is refused before the run, naming the axes it cannot turn."""
    try:
        lay = layout_of(s)
    except CoreMissingError:
        return  # the run will say the core is missing
    except ScenarioError:
        return  # no usable thrusters: the thruster checks name it
    lost = unreached_axes(lay.tau_b)
    if lost:
        raise Rule(
            f"cannot give a torque about body {', '.join(lost)}: control needs torque both ways about every "
            "axis (impulso layout SCENARIO shows what this layout can do)",
            "thrusters",
            code="not_controllable",
            params={"axes": ", ".join(lost)},
        )


checks.install(
    eop_span=eop_span,
    cost=cost_bounds,
    controllable=controllable,
    compile=compile_scenario,
    warnings=scenario_warnings,
)

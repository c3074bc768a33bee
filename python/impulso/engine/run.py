"""A valid scenario through the core: the problem and the core's raw output (the columns, numpy
arrays over the core's memory, and the solver's statistics); `impulso.simulate` wraps them in a
`Result` (results/ sits above the engine)."""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from typing import Any

from impulso.engine.compile import compile_scenario
from impulso.native import core
from impulso.scenario.models import Scenario

ProgressFn = Callable[[float], None]


def run(
    s: Scenario, progress: ProgressFn | None = None, cancel: Any = None
) -> tuple[dict, Any, Any]:
    """(problem, columns, stats) of one run; the core's errors propagate."""
    problem = compile_scenario(s)
    columns, stats = core().propagate(json.dumps(problem), progress, cancel)
    return problem, columns, stats


def run_many(
    ss: Sequence[Scenario], progress: ProgressFn | None = None, cancel: Any = None
) -> tuple[list[dict], list]:
    """The problems and, in input order, each run's (columns, stats) or the exception it raised
    (the core runs them in parallel, in one call)."""
    problems = [compile_scenario(s) for s in ss]
    outs = core().propagate_many([json.dumps(p) for p in problems], progress, cancel)
    return problems, outs

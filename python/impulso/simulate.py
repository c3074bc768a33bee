"""`impulso.simulate`: scenario in, `Result` out.

Compiles the scenario and runs the core (`impulso.engine.run`; the core releases the GIL), wraps
the arrays (`impulso.results`). Its own room, between the analyses and the results (contract
`layers`). There is no module state, so these functions are safe to call from worker threads
(the server does), and several runs proceed in parallel.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from impulso.engine.run import run, run_many
from impulso.results.result import Comparison, Result
from impulso.scenario import Scenario, load

ProgressFn = Callable[[float], None]
ScenarioLike = Scenario | dict | str | Path


def simulate(
    scenario: ScenarioLike, *, progress: ProgressFn | None = None, cancel: Any = None
) -> Result:
    """Run one scenario (a Scenario, a dict, YAML/JSON text or a file path).

    `progress(fraction)` is called a few hundred times at most, from the calling thread;
    `cancel` is an `impulso._core.CancelToken` (`cancel.cancel()` stops the run with
    `CancelledError`)."""
    s = load(scenario)
    problem, columns, stats = run(s, progress, cancel)
    return Result(s, problem, columns, stats)


def simulate_many(
    scenarios: Iterable[ScenarioLike],
    *,
    progress: ProgressFn | None = None,
    cancel: Any = None,
    return_exceptions: bool = False,
) -> list[Result]:
    """Run several scenarios in parallel in the core (one call; results in input order).

    A run that fails raises its error, or with `return_exceptions` takes its place in the list
    (as in `asyncio.gather`), so one bad run does not hide the others."""
    ss = [load(x) for x in scenarios]
    problems, outs = run_many(ss, progress, cancel)
    results: list = []
    for s, p, out in zip(ss, problems, outs):
        if isinstance(out, BaseException):
            if not return_exceptions:
                raise out
            results.append(out)
        else:
            results.append(Result(s, p, *out))
    return results


def compare(
    scenario: ScenarioLike,
    model: str = "thesis_linear",
    *,
    progress: ProgressFn | None = None,
    cancel: Any = None,
) -> Comparison:
    """The scenario as given and with `model.attitude = model`, propagated together."""
    s = load(scenario)
    other = s.model_copy(update={"model": s.model.model_copy(update={"attitude": model})})
    other = Scenario.from_dict(other.to_dict())  # re-validate the changed copy
    ref, alt = simulate_many([s, other], progress=progress, cancel=cancel)
    return Comparison(ref, alt)

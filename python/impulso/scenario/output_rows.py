"""How many rows a run's output table has, the one limit on it, and the step that would fit.

The table is held in memory whole while a run is saved (about 200 bytes a row with 25 columns,
more with control columns: README, "Speed"), and a server runs one per worker at once, so the
limit is a memory bound: 200,000 rows, about 40 MB a run. The scenario, the command line and
the server state it in the same words (docs/scenario.md, "Bounds"); the web app offers the
fitting step as a one-click fix (docs/web.md).
"""

from __future__ import annotations

import math

from impulso.scenario.issues import Rule, duration_words

MAX_OUTPUT_ROWS = 200_000


def output_rows(duration_s: float, output_step_s: float | None) -> int:
    """Rows of the output table: both ends, every step between, and a shorter last step if any."""
    if not output_step_s or output_step_s <= 0:
        return 2
    steps = math.floor(duration_s / output_step_s + 1e-9)
    partial = duration_s - steps * output_step_s > 1e-9 * max(1.0, duration_s)
    return int(steps) + 1 + int(partial)


def fitting_step(duration_s: float, max_rows: int = MAX_OUTPUT_ROWS) -> float:
    """The smallest round output step (1, 2 or 5 times a power of ten, s) that keeps the table
    within max_rows."""
    raw = duration_s / max(1, max_rows - 2)
    exponent = math.floor(math.log10(raw)) if raw > 0 else 0
    for k in range(exponent, exponent + 3):
        for mantissa in (1, 2, 5):
            step = float(f"{mantissa}e{k}")
            if output_rows(duration_s, step) <= max_rows:
                return step
    return duration_s  # two rows: always fits


def too_many_rows(
    duration_s: float, output_step_s: float, max_rows: int = MAX_OUTPUT_ROWS
) -> Rule | None:
    """The broken rule at output_step_s (a field of the scenario) when the table would exceed
    max_rows, else None."""
    rows = output_rows(duration_s, output_step_s)
    if rows <= max_rows:
        return None
    fit = fitting_step(duration_s, max_rows)
    span = f"{duration_s:.15g} s" + (
        f" ({duration_words(duration_s)})" if duration_s >= 3600 else ""
    )
    return Rule(
        f"gives {rows:,} output rows over {span}; at most {max_rows:,}: an output step of {fit:g} s fits "
        "(or shorten duration_s)",
        "output_step_s",
        code="output_rows",
        params={
            "rows": rows,
            "max_rows": max_rows,
            "duration_s": duration_s,
            "output_step_s": output_step_s,
            "fit_step_s": fit,
        },
    )

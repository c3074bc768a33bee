"""What a run found that its scenario could not tell before it ran (docs/scenario.md, "Warnings").

A scenario's own warnings (`impulso.engine.warnings`) come before the run; these come from
the core's figures of the run itself, each naming the field to change, the time and the
numbers. Today: an rk4 step that turned the body more than a hundredth of a turn (the core
records the first one; past 2√2 rad a step it stops the run instead, with the time and the rate).
"""

from __future__ import annotations

import math
from typing import Any

from impulso.errors import FieldIssue

# The core's threshold (integrators/rk4.rs, "The turn of a step"): a hundredth of a turn a step.
TURN_WARN_RAD = 2.0 * math.pi / 100.0


def run_warnings(stats: dict[str, Any]) -> list[FieldIssue]:
    """The warnings of a run's figures (`Result.stats`)."""
    out: list[FieldIssue] = []
    fast = stats.get("fast_turn")
    if fast:
        t, rate, h = float(fast["t_s"]), float(fast["rate_rad_s"]), float(fast["step_s"])
        fit = TURN_WARN_RAD / rate
        out.append(
            FieldIssue(
                "integrator.step_s",
                f"from t = {t:.6g} s the body turns at {rate:.4g} rad/s, {rate * h:.3g} rad a step of {h:g} s: "
                f"more than a hundredth of a turn a step, where rk4's attitude error grows with the fifth power of "
                f"the turn (stopped past 2.83 rad a step); a step below {fit:.3g} s, or an adaptive method, keeps "
                "the attitude exact",
                "fast_turn",
                {
                    "t_s": t,
                    "rate_rad_s": rate,
                    "step_s": h,
                    "turn_rad": rate * h,
                    "fit_step_s": fit,
                },
            )
        )
    return out


def as_json(issues: list[FieldIssue]) -> list[dict[str, Any]]:
    """As summary.json and the API give warnings: field, msg, code, params."""
    return [{"field": w.field, "msg": w.reason, "code": w.code, "params": w.params} for w in issues]

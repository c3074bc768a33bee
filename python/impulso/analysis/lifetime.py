"""`impulso.analysis.lifetime`: a scenario propagated until it reenters (docs/environment.md, "Lifetime").

The scenario runs as written (its forces, its firings) but for up to `max_years` instead of its
`duration_s`, with rows at a chosen spacing, and ends where the altitude first falls below
`stop_altitude_km`: the core ends the run there (`end_at_reentry`) and keeps the rows so far.
Perigee and apogee heights come from each row's osculating elements; the orbits flown are the
integral of 1/period over the rows.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any

import numpy as np

from impulso.constants import MU_EARTH, R_EARTH
from impulso.engine.compile import compile_scenario
from impulso.native import core
from impulso.scenario import Scenario, load
from impulso.scenario.issues import Rule

DAY_S = 86400.0
YEAR_S = 365.25 * DAY_S
# What the table may hold: a row every 6 h over 100 years is 146,100 rows.
MAX_YEARS = 100.0
MAX_LIFETIME_ROWS = 200_000
# The Kármán line: below it drag ends an orbit within a revolution or so.
DEFAULT_STOP_KM = 100.0


class LifetimeError(ValueError):
    """A scenario or an option that cannot give a lifetime; the message names it."""


@dataclass
class Lifetime:
    scenario: Scenario
    columns: dict[str, np.ndarray]
    stats: dict[str, Any]
    stop_altitude_km: float
    max_years: float

    @property
    def reentered(self) -> bool:
        return self.stats.get("reentry_s") is not None

    @property
    def duration_s(self) -> float:
        """Time to reentry, or the time propagated if it did not reenter."""
        t = self.stats.get("reentry_s")
        return float(t) if t is not None else float(self.columns["t_s"][-1])

    @property
    def reentry_epoch(self) -> datetime | None:
        return (
            self.scenario.orbit.epoch + timedelta(seconds=self.duration_s)
            if self.reentered
            else None
        )

    def perigee_km(self) -> np.ndarray:
        a, e = self.columns["a_m"], self.columns["e"]
        return (a * (1.0 - e) - R_EARTH) / 1e3

    def apogee_km(self) -> np.ndarray:
        a, e = self.columns["a_m"], self.columns["e"]
        return (a * (1.0 + e) - R_EARTH) / 1e3

    def orbits(self) -> float:
        """Revolutions flown: ∫ dt / P with the osculating period of each row (trapezoid)."""
        t, a = self.columns["t_s"], self.columns["a_m"]
        rate = np.sqrt(MU_EARTH / np.maximum(a, R_EARTH) ** 3) / (2.0 * math.pi)
        return float(np.trapezoid(rate, t)) if len(t) > 1 else 0.0

    def summary(self) -> dict[str, Any]:
        return {
            "reentered": self.reentered,
            "lifetime_s": self.duration_s,
            "lifetime_days": self.duration_s / DAY_S,
            "reentry_epoch": self.reentry_epoch.isoformat() if self.reentry_epoch else None,
            "orbits": self.orbits(),
            "stop_altitude_km": self.stop_altitude_km,
            "initial_perigee_km": float(self.perigee_km()[0]),
            "initial_apogee_km": float(self.apogee_km()[0]),
            "final_perigee_km": float(self.perigee_km()[-1]),
            "wall_time_s": self.stats.get("wall_time_s"),
            "steps": self.stats.get("steps"),
        }

    def plot(self, path) -> None:
        """Perigee and apogee heights, and the density, against time (lifetime.png)."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        days = self.columns["t_s"] / DAY_S
        density = self.columns.get("density_kg_m3")
        fig, axes = plt.subplots(
            2 if density is not None else 1,
            1,
            sharex=True,
            figsize=(8, 6 if density is not None else 3.5),
        )
        axes = np.atleast_1d(axes)
        axes[0].plot(days, self.apogee_km(), label="apogee")
        axes[0].plot(days, self.perigee_km(), label="perigee")
        axes[0].axhline(
            self.stop_altitude_km,
            color="grey",
            lw=0.8,
            ls="--",
            label=f"stop {self.stop_altitude_km:g} km",
        )
        axes[0].set_ylabel("height, km")
        axes[0].legend(loc="upper right")
        axes[0].grid(alpha=0.3)
        title = f"{self.scenario.name}: " + (
            f"reentry after {self.duration_s / DAY_S:.1f} days ({self.reentry_epoch:%Y-%m-%d}), {self.orbits():.0f} orbits"
            if self.reentered
            else f"still in orbit after {self.duration_s / YEAR_S:.2f} years"
        )
        axes[0].set_title(title)
        if density is not None:
            axes[1].semilogy(days, density)
            axes[1].set_ylabel("density, kg/m³")
            axes[1].grid(alpha=0.3, which="both")
        axes[-1].set_xlabel("days since the epoch")
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)


def lifetime_problem(
    s: Scenario, *, max_years: float, stop_altitude_km: float, row_step_s: float
) -> dict:
    """The scenario's problem, run for up to `max_years`, ending at `stop_altitude_km`."""
    if s.environment.drag is None:
        raise LifetimeError(
            "environment.drag: a lifetime needs drag (e.g. {atmosphere: nrlmsise00})"
        )
    if not 0 < max_years <= MAX_YEARS:
        raise LifetimeError(
            f"--max-years: must be more than 0 and at most {MAX_YEARS:g} (got {max_years:g})"
        )
    if not 0 <= stop_altitude_km <= 1000:
        raise LifetimeError(f"--stop-km: must be from 0 to 1000 km (got {stop_altitude_km:g})")
    duration = max_years * YEAR_S
    if not (math.isfinite(row_step_s) and row_step_s > 0):
        raise LifetimeError(f"--row-step-h: must be more than 0 (got {row_step_s / 3600:g})")
    rows = math.ceil(duration / row_step_s) + 1
    if rows > MAX_LIFETIME_ROWS:
        least = duration / (MAX_LIFETIME_ROWS - 1)
        raise LifetimeError(
            f"--row-step-h: gives {rows:,} rows; at most {MAX_LIFETIME_ROWS:,}: {least / 3600:.3g} h or more fits"
        )
    if s.control is not None:
        raise LifetimeError(
            "control: a lifetime runs without the attitude controller (remove control)"
        )
    longer = s.model_copy(update={"duration_s": duration})
    # The scenario's own checks hold for its duration_s; the ones that depend on the span (space
    # weather, EOP) are checked again for the lifetime's by the compiler and the core.
    problem = _compile_long(longer)
    problem["output_step"] = row_step_s
    problem["min_altitude"] = stop_altitude_km * 1e3
    problem["end_at_reentry"] = True
    return problem


def _compile_long(s: Scenario) -> dict:
    try:
        return compile_scenario(s)
    except Rule as e:
        raise LifetimeError(str(e)) from None


def lifetime(
    scenario: Scenario | dict | str,
    *,
    max_years: float = 25.0,
    stop_altitude_km: float = DEFAULT_STOP_KM,
    row_step_s: float = 6 * 3600.0,
    progress: Callable[[float], None] | None = None,
    cancel: Any = None,
) -> Lifetime:
    """Propagate `scenario` until its altitude falls below `stop_altitude_km` or `max_years` pass."""
    s = load(scenario)
    problem = lifetime_problem(
        s, max_years=max_years, stop_altitude_km=stop_altitude_km, row_step_s=row_step_s
    )
    columns, stats = core().propagate(json.dumps(problem), progress, cancel)
    return Lifetime(s, columns, stats, stop_altitude_km, max_years)

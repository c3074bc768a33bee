"""The distributions a `vary:` entry draws from (docs/campaigns.md, "Distributions").

Each entry is a mapping with exactly one key: `normal` (about the base value unless `mean` is
given; `sigma` in the field's unit or `sigma_pct` of the base value; optionally `truncate: [low,
high]`), `uniform` (`low`, `high`), `cone` (a thruster's misalignment: directions uniform over a
cap of `half_angle_deg`) or `jitter` (a time shifted by a normal `sigma_s`; on a firing's start
the whole firing moves). Every draw takes the sample's own generator, so a sample's numbers do
not depend on which worker draws them or in which order.
"""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from impulso.scenario.issues import Rule

Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]

# A truncated normal is drawn by rejection: refuse a window holding less than this probability
# (the draws would take thousands of tries; a uniform says the same thing better).
MIN_TRUNCATED_MASS = 1e-3
MAX_TRIES = 100_000


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)


class Normal(_Strict):
    mean: Finite | None = Field(
        None, description="Mean, in the field's unit (default: the base scenario's value)."
    )
    sigma: Positive | None = Field(None, description="Standard deviation, in the field's unit.")
    sigma_pct: Positive | None = Field(None, description="Standard deviation, % of the base value.")
    truncate: Annotated[list[Finite], Field(min_length=2, max_length=2)] | None = Field(
        None,
        description="[low, high]: draws outside are redrawn (a truncated normal), in the field's unit.",
    )

    @model_validator(mode="after")
    def _one_sigma(self) -> Normal:
        if (self.sigma is None) == (self.sigma_pct is None):
            raise Rule("give exactly one of sigma and sigma_pct")
        if self.truncate is not None and not self.truncate[0] < self.truncate[1]:
            raise Rule("must be [low, high] with low < high", "truncate")
        return self

    def resolve(self, nominal: float) -> tuple[float, float]:
        """(mean, sigma) about the base value `nominal`."""
        mean = nominal if self.mean is None else self.mean
        if self.sigma is not None:
            return mean, self.sigma
        if nominal == 0.0:
            raise Rule(
                "is relative to a base value of 0: give sigma in the field's unit", "sigma_pct"
            )
        return mean, abs(nominal) * self.sigma_pct / 100.0


class Uniform(_Strict):
    low: Finite = Field(description="Lower bound, in the field's unit.")
    high: Finite = Field(description="Upper bound, in the field's unit.")

    @model_validator(mode="after")
    def _ordered(self) -> Uniform:
        if not self.low < self.high:
            raise Rule("must be greater than low", "high")
        return self


class Cone(_Strict):
    half_angle_deg: Annotated[float, Field(gt=0.0, le=90.0, allow_inf_nan=False)] = Field(
        description="The real direction is uniform over the cap of this half-angle about the table's, deg."
    )


class Jitter(_Strict):
    sigma_s: Positive = Field(description="Standard deviation of the time shift, s.")


class Distribution(_Strict):
    """Exactly one of normal, uniform, cone, jitter."""

    normal: Normal | None = None
    uniform: Uniform | None = None
    cone: Cone | None = None
    jitter: Jitter | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> Distribution:
        given = [k for k in ("normal", "uniform", "cone", "jitter") if getattr(self, k) is not None]
        if len(given) != 1:
            raise Rule(
                f"give exactly one of normal, uniform, cone, jitter (got {' and '.join(given) or 'none'})"
            )
        return self

    @property
    def kind(self) -> str:
        return next(
            k for k in ("normal", "uniform", "cone", "jitter") if getattr(self, k) is not None
        )


def truncated_mass(mean: float, sigma: float, low: float, high: float) -> float:
    """The probability a normal(mean, sigma) draw lands in [low, high]."""
    cdf = lambda x: 0.5 * math.erfc(-(x - mean) / (sigma * math.sqrt(2.0)))  # noqa: E731
    return cdf(high) - cdf(low)


def draw(d: Distribution, nominal: float, rng: np.random.Generator) -> float:
    """One value of a scalar field whose base value is `nominal`."""
    if d.normal is not None:
        mean, sigma = d.normal.resolve(nominal)
        if d.normal.truncate is None:
            return float(rng.normal(mean, sigma))
        low, high = d.normal.truncate
        for _ in range(MAX_TRIES):
            x = float(rng.normal(mean, sigma))
            if low <= x <= high:
                return x
        raise RuntimeError(
            "truncated normal: no draw in the window"
        )  # refused at load (MIN_TRUNCATED_MASS)
    if d.uniform is not None:
        return float(rng.uniform(d.uniform.low, d.uniform.high))
    if d.jitter is not None:
        return nominal + float(rng.normal(0.0, d.jitter.sigma_s))
    raise Rule("cone is for thrusters.misalignment_deg only")


def draw_tilt(d: Distribution, rng: np.random.Generator) -> tuple[float, float]:
    """(misalignment_deg, azimuth_deg) of one thruster's direction.

    cone: uniform over the spherical cap (cos of the angle uniform); normal: the two tilt
    components each normal(0, sigma), so the angle is Rayleigh; uniform: the angle uniform
    between the bounds. The azimuth is uniform in every case."""
    if d.cone is not None:
        c = math.cos(math.radians(d.cone.half_angle_deg))
        angle = math.degrees(math.acos(float(rng.uniform(c, 1.0))))
    elif d.normal is not None:
        sx, sy = rng.normal(0.0, d.normal.sigma, 2)
        angle = math.hypot(float(sx), float(sy))
    elif d.uniform is not None:
        angle = float(rng.uniform(d.uniform.low, d.uniform.high))
    else:
        raise Rule("jitter is for times only")
    return angle, float(rng.uniform(0.0, 360.0))

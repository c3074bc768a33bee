"""The scenario's `control:` section: closed-loop attitude control with the thrusters.

At `rate_hz` the core samples the state, turns it into a torque command with a quaternion-
feedback PD law whose natural frequency is `2π · gains.bandwidth_hz` and damping
`gains.damping`, allocates it to valve duties (least propellant, no negative thrust, pure
couples where the layout has them) and modulates them into pulses no shorter than
`thrusters.min_on_time_s` (docs/control.md). Modes run from their `at_s` to the next one's:
`detumble` (rate damping), `hold` (3-2-1 angles relative to LVLH or ECI) and `slew` (the same
target, reached by a reference turning at most `max_rate_deg_s` about one axis) and `point` (a
body axis along the velocity, nadir or an inertial direction, the roll about it left free). Hand-written
`firings` still apply on top. `law: mpc` replaces the PD law and the allocation with model predictive
control over `mpc.horizon` periods (docs/control.md, "Model predictive control").
"""

from __future__ import annotations

import math
from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, model_validator

from impulso.scenario.issues import Rule

# A sampled PD loop is refused above ωn·T = 0.5 (the core's bound; crates/.../control/mod.rs).
MAX_WN_PERIOD = 0.5
MAX_RATE_HZ = 1000.0
# The longest MPC horizon, control periods (the core's bound; crates/.../control/mpc.rs).
MAX_HORIZON = 200

_Angle = Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False)]
_Time = Annotated[float, Field(ge=0.0, le=30 * 86400.0, allow_inf_nan=False)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)


class _Mode(_Strict):
    at_s: _Time = Field(description="When the mode starts, s.")


class Detumble(_Mode):
    mode: Literal["detumble"]


class _Target(_Mode):
    """A target attitude: 3-2-1 angles relative to LVLH or ECI."""

    reference: Literal["lvlh", "eci"] = Field("lvlh", description="Frame the target angles are relative to.")
    yaw_deg: _Angle = 0.0
    pitch_deg: _Angle = 0.0
    roll_deg: _Angle = 0.0


class Hold(_Target):
    mode: Literal["hold"]


class Slew(_Target):
    mode: Literal["slew"]
    max_rate_deg_s: Annotated[float, Field(gt=0.0, le=600.0, allow_inf_nan=False)] = Field(
        1.0, description="The reference turns from the attitude at the mode's start towards the target at most this fast, deg/s."
    )


class Point(_Mode):
    mode: Literal["point"]
    axis_b: Annotated[list[Annotated[float, Field(allow_inf_nan=False)]], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [1.0, 0.0, 0.0], description="The body axis to point (body axes; normalised)."
    )
    toward: Literal["velocity", "anti_velocity", "nadir", "zenith", "inertial"] = Field(
        "velocity", description="What it points at; `inertial` takes `direction_eci`."
    )
    direction_eci: Annotated[list[Annotated[float, Field(allow_inf_nan=False)]], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [1.0, 0.0, 0.0], description="`toward: inertial`: the direction in ECI (normalised)."
    )

    @model_validator(mode="after")
    def _nonzero(self) -> "Point":
        for name in ("axis_b", "direction_eci"):
            if math.hypot(*getattr(self, name)) < 1e-9:
                raise Rule("must be a non-zero vector", name)
        return self


Mode = Annotated[Union[Detumble, Hold, Slew, Point], Field(discriminator="mode")]


class Gains(_Strict):
    bandwidth_hz: Annotated[float, Field(gt=0.0, le=100.0, allow_inf_nan=False)] = Field(
        0.05, description="The attitude loop's natural frequency, Hz (ωn = 2π · bandwidth_hz)."
    )
    damping: Annotated[float, Field(gt=0.0, le=10.0, allow_inf_nan=False)] = Field(
        0.9, description="The attitude loop's damping ratio."
    )


class Mpc(_Strict):
    """Model predictive control (`law: mpc`, docs/control.md): each period, the valve duties of
    the next `horizon` periods that minimise the predicted attitude and rate errors plus the
    propellant; the first period's are applied."""

    horizon: Annotated[int, Field(ge=1, le=MAX_HORIZON)] = Field(20, description="Control periods predicted.")
    attitude_weight_per_rad2: Annotated[float, Field(gt=0.0, le=1e12, allow_inf_nan=False)] = Field(
        1.0, description="Cost of the attitude error, per rad² per period."
    )
    rate_weight_s2_per_rad2: Annotated[float, Field(ge=0.0, le=1e12, allow_inf_nan=False)] = Field(
        0.0, description="Cost of the rate error, per (rad/s)² per period."
    )
    propellant_weight_per_g: Annotated[float, Field(ge=0.0, le=1e12, allow_inf_nan=False)] = Field(
        1.0, description="Cost of the propellant, per gram (a net force costs as much as twice the propellant of the pulse that makes it)."
    )
    terminal_weight: Annotated[float, Field(ge=0.0, le=1e6, allow_inf_nan=False)] = Field(
        1.0, description="Multiplier of the terminal cost: what finishing under the PD law of `gains` would cost."
    )


class Control(_Strict):
    """Closed-loop attitude control with the thrusters (docs/control.md)."""

    rate_hz: Annotated[float, Field(gt=0.0, le=MAX_RATE_HZ, allow_inf_nan=False)] = Field(
        10.0, description="Control rate, Hz: the law is sampled and its command held for 1/rate_hz s."
    )
    law: Literal["pd", "mpc"] = Field(
        "pd",
        description="pd: quaternion-feedback PD with gyroscopic compensation, allocated at least propellant; "
        "mpc: model predictive control over `mpc.horizon` periods (its terminal cost uses `gains`).",
    )
    gains: Gains = Field(default_factory=Gains)
    mpc: Mpc = Field(default_factory=Mpc, description="`law: mpc`: its horizon and weights.")
    modes: Annotated[list[Mode], Field(min_length=1, max_length=1000)] = Field(
        description="Modes by start time: {at_s, mode: detumble}, {at_s, mode: hold, reference, yaw_deg, "
        "pitch_deg, roll_deg}, {at_s, mode: slew, reference, yaw_deg, pitch_deg, roll_deg, max_rate_deg_s} or "
        "{at_s, mode: point, axis_b, toward, direction_eci}."
    )

    @model_validator(mode="after")
    def _consistent(self) -> "Control":
        wn_t = 2.0 * math.pi * self.gains.bandwidth_hz / self.rate_hz
        if wn_t > MAX_WN_PERIOD:
            fastest = MAX_WN_PERIOD * self.rate_hz / (2.0 * math.pi)
            raise Rule(
                f"is too fast for rate_hz = {self.rate_hz:g}: ωn/rate = {wn_t:.3g}, at most {MAX_WN_PERIOD:g} "
                f"(bandwidth_hz at most {fastest:.4g}, or a higher rate_hz)",
                "gains",
                "bandwidth_hz",
            )
        for k in range(1, len(self.modes)):
            if self.modes[k].at_s < self.modes[k - 1].at_s:
                raise Rule("must not start before the mode above it", "modes", k, "at_s")
        return self

    def period_s(self) -> float:
        return 1.0 / self.rate_hz

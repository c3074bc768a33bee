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
from typing import Annotated, Literal

from pydantic import Field, model_validator

from impulso.scenario.issues import Rule
from impulso.scenario.strict import Strict

# A sampled PD loop is refused above ωn·T = 0.5 (the core's bound; crates/.../control/mod.rs).
MAX_WN_PERIOD = 0.5
MAX_RATE_HZ = 1000.0
BURN_MAX_DV_M_S = 1000.0  # one burn's Δv
# The longest MPC horizon, control periods (the core's bound; crates/.../control/mpc.rs).
MAX_HORIZON = 200

_Angle = Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False)]
_Time = Annotated[float, Field(ge=0.0, le=30 * 86400.0, allow_inf_nan=False)]


class _Mode(Strict):
    at_s: _Time = Field(description="When the mode starts, s.")


class Detumble(_Mode):
    mode: Literal["detumble"]


class _Target(_Mode):
    """A target attitude: 3-2-1 angles relative to LVLH or ECI."""

    reference: Literal["lvlh", "eci"] = Field(
        "lvlh", description="Frame the target angles are relative to."
    )
    yaw_deg: _Angle = 0.0
    pitch_deg: _Angle = 0.0
    roll_deg: _Angle = 0.0


class Hold(_Target):
    mode: Literal["hold"]


class Slew(_Target):
    mode: Literal["slew"]
    max_rate_deg_s: Annotated[float, Field(gt=0.0, le=600.0, allow_inf_nan=False)] = Field(
        1.0,
        description="The reference turns from the attitude at the mode's start towards the target at most this fast, deg/s.",
    )


class _Pointing(_Mode):
    """A body axis turned to a direction, the roll about it left free."""

    axis_b: Annotated[
        list[Annotated[float, Field(allow_inf_nan=False)]], Field(min_length=3, max_length=3)
    ] = Field(
        default_factory=lambda: [1.0, 0.0, 0.0],
        description="The body axis to point (body axes; normalised).",
    )
    toward: Literal["velocity", "anti_velocity", "nadir", "zenith", "inertial", "sun"] = Field(
        "velocity",
        description="What it points at; `inertial` takes `direction_eci`; `sun` the Sun seen from the "
        "vehicle at orbit.epoch plus the run's time (an analytic ephemeris good to an arcminute).",
    )
    direction_eci: Annotated[
        list[Annotated[float, Field(allow_inf_nan=False)]], Field(min_length=3, max_length=3)
    ] = Field(
        default_factory=lambda: [1.0, 0.0, 0.0],
        description="`toward: inertial`: the direction in ECI (normalised).",
    )

    @model_validator(mode="after")
    def _nonzero(self) -> _Pointing:
        for name in ("axis_b", "direction_eci"):
            if math.hypot(*getattr(self, name)) < 1e-9:
                raise Rule("must be a non-zero vector", name, code="zero_vector")
        return self


class Point(_Pointing):
    mode: Literal["point"]


class Burn(_Pointing):
    """Point `axis_b` (the way the thrusters can push) at the direction, then push along it."""

    mode: Literal["burn"]
    dv_m_s: Annotated[float, Field(gt=0.0, le=BURN_MAX_DV_M_S, allow_inf_nan=False)] = Field(
        description="The Δv to give along axis_b, m/s (counted with the table's thrust and the current mass)."
    )
    align_deg: Annotated[float, Field(gt=0.0, lt=180.0, allow_inf_nan=False)] = Field(
        5.0,
        description="The burn pushes only while axis_b is within this angle of the direction, deg.",
    )


Mode = Annotated[Detumble | Hold | Slew | Point | Burn, Field(discriminator="mode")]


_Vec3 = Annotated[
    list[Annotated[float, Field(allow_inf_nan=False)]], Field(min_length=3, max_length=3)
]
_PerAxis = Annotated[
    list[Annotated[float, Field(gt=0.0, le=1e6, allow_inf_nan=False)]],
    Field(min_length=3, max_length=3),
]


class Gains(Strict):
    """A bandwidth and damping (the same closed loop on every axis, whatever the inertia), or
    explicit gains per body axis."""

    bandwidth_hz: Annotated[float, Field(gt=0.0, le=100.0, allow_inf_nan=False)] = Field(
        0.05, description="The attitude loop's natural frequency, Hz (ωn = 2π · bandwidth_hz)."
    )
    damping: Annotated[float, Field(gt=0.0, le=10.0, allow_inf_nan=False)] = Field(
        0.9, description="The attitude loop's damping ratio."
    )
    kp_N_m_per_rad: _PerAxis | None = Field(
        None,
        description="Explicit proportional gains about body x, y, z, N·m/rad (with kd_N_m_s_per_rad; "
        "in place of bandwidth_hz and damping).",
    )
    kd_N_m_s_per_rad: _PerAxis | None = Field(
        None, description="Explicit derivative gains about body x, y, z, N·m·s/rad."
    )

    @model_validator(mode="after")
    def _one_form(self) -> Gains:
        explicit = (self.kp_N_m_per_rad is not None, self.kd_N_m_s_per_rad is not None)
        if explicit[0] != explicit[1]:
            raise Rule(
                "explicit gains need both kp_N_m_per_rad and kd_N_m_s_per_rad",
                "kd_N_m_s_per_rad" if explicit[0] else "kp_N_m_per_rad",
                code="gains_both",
            )
        if explicit[0]:
            for name in ("bandwidth_hz", "damping"):
                if name in self.model_fields_set:
                    raise Rule(
                        "give either bandwidth_hz and damping or explicit gains, not both",
                        name,
                        code="gains_either",
                    )
        return self

    def explicit(self) -> bool:
        return self.kp_N_m_per_rad is not None


class Remainder(Strict):
    kind: Literal["remainder"]


class Pwpf(Strict):
    """Pulse-width pulse-frequency modulation: a first-order filter ahead of a Schmitt trigger."""

    kind: Literal["pwpf"]
    km: Annotated[float, Field(gt=0.0, le=100.0, allow_inf_nan=False)] = Field(
        4.5, description="Filter gain."
    )
    tau_s: Annotated[float, Field(gt=0.0, le=1000.0, allow_inf_nan=False)] = Field(
        0.4, description="Filter time constant, s."
    )
    u_on: Annotated[float, Field(gt=0.0, allow_inf_nan=False)] = Field(
        0.45, description="The valve opens at this filter level."
    )
    u_off: Annotated[float, Field(ge=0.0, allow_inf_nan=False)] = Field(
        0.15, description="And closes at this one."
    )

    @model_validator(mode="after")
    def _levels(self) -> Pwpf:
        if not self.u_off < self.u_on:
            raise Rule(
                "must be below u_on (the trigger's hysteresis)",
                "u_off",
                code="below_field",
                params={"other": "u_on"},
            )
        if not self.u_on < self.km:
            raise Rule(
                "must be below km (else the valve never opens)",
                "u_on",
                code="below_field",
                params={"other": "km"},
            )
        return self


Modulation = Annotated[Remainder | Pwpf, Field(discriminator="kind")]


class Sensors(Strict):
    """What the controller sees: the truth off by a constant bias and a white noise drawn at every tick."""

    attitude_noise_deg: Annotated[float, Field(ge=0.0, le=180.0, allow_inf_nan=False)] = Field(
        0.0, description="Attitude noise, deg, 1σ about each body axis."
    )
    attitude_bias_deg: _Vec3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Attitude bias, deg (a rotation vector, body axes).",
    )
    rate_noise_deg_s: Annotated[float, Field(ge=0.0, le=1e4, allow_inf_nan=False)] = Field(
        0.0, description="Rate noise, deg/s, 1σ per body axis."
    )
    rate_bias_deg_s: _Vec3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], description="Rate bias, deg/s, body axes."
    )
    seed: int = Field(
        0, ge=0, le=2**63 - 1, description="Seed of the noise: the same seed gives the same run."
    )


class External(Strict):
    """The `external` law: flight software over TCP decides the valves (docs/sil.md)."""

    listen: Annotated[
        str, Field(min_length=3, max_length=256, pattern=r"^(tcp://)?[^\s/]+:[0-9]{1,5}$")
    ] = Field(
        "tcp://127.0.0.1:5555",
        description="Where impulso listens for the flight software, tcp://HOST:PORT.",
    )
    realtime: bool = Field(
        False,
        description="Paced to the wall clock (late answers hold the last command) "
        "instead of waiting for every answer.",
    )
    speed: Annotated[float, Field(gt=0.0, le=1e6, allow_inf_nan=False)] = Field(
        1.0, description="realtime: simulated seconds per wall-clock second."
    )
    timeout_s: Annotated[float, Field(gt=0.0, le=1e6, allow_inf_nan=False)] = Field(
        10.0, description="Lockstep: the longest wait for an answer, s."
    )
    wait_s: Annotated[float, Field(gt=0.0, le=1e6, allow_inf_nan=False)] = Field(
        60.0, description="The longest wait for the flight software to connect, s."
    )

    def address(self) -> str:
        return self.listen.removeprefix("tcp://")


class Mpc(Strict):
    """Model predictive control (`law: mpc`, docs/control.md): each period, the valve duties of
    the next `horizon` periods that minimise the predicted attitude and rate errors plus the
    propellant; the first period's are applied."""

    horizon: Annotated[int, Field(ge=1, le=MAX_HORIZON)] = Field(
        20, description="Control periods predicted."
    )
    attitude_weight_per_rad2: Annotated[float, Field(gt=0.0, le=1e12, allow_inf_nan=False)] = Field(
        1.0, description="Cost of the attitude error, per rad² per period."
    )
    rate_weight_s2_per_rad2: Annotated[float, Field(ge=0.0, le=1e12, allow_inf_nan=False)] = Field(
        0.0, description="Cost of the rate error, per (rad/s)² per period."
    )
    propellant_weight_per_g: Annotated[float, Field(ge=0.0, le=1e12, allow_inf_nan=False)] = Field(
        1.0,
        description="Cost of the propellant, per gram (a net force costs as much as twice the propellant of the pulse that makes it).",
    )
    terminal_weight: Annotated[float, Field(ge=0.0, le=1e6, allow_inf_nan=False)] = Field(
        1.0,
        description="Multiplier of the terminal cost: what finishing under the PD law of `gains` would cost.",
    )
    max_rate_deg_s: Annotated[float, Field(gt=0.0, le=600.0, allow_inf_nan=False)] | None = Field(
        None,
        description="The most body rate the plan may reach, deg/s (its magnitude; null: no limit). A body "
        "already faster (a detumble) is not pushed faster; the pulses keep the limit to one minimum pulse.",
    )


class Control(Strict):
    """Closed-loop attitude control with the thrusters (docs/control.md)."""

    rate_hz: Annotated[float, Field(gt=0.0, le=MAX_RATE_HZ, allow_inf_nan=False)] = Field(
        10.0,
        description="Control rate, Hz: the law is sampled and its command held for 1/rate_hz s.",
    )
    law: Literal["pd", "mpc", "external"] = Field(
        "pd",
        description="pd: quaternion-feedback PD with gyroscopic compensation, allocated at least propellant; "
        "mpc: model predictive control over `mpc.horizon` periods (its terminal cost uses `gains`); external: "
        "flight software over TCP (`impulso sil`, docs/sil.md).",
    )
    external: External | None = Field(
        None, description="law: external: where and how to meet the flight software."
    )
    gains: Gains = Field(default_factory=Gains)
    mpc: Mpc = Field(default_factory=Mpc, description="`law: mpc`: its horizon and weights.")
    modulation: Modulation = Field(
        default_factory=lambda: Remainder(kind="remainder"),
        description="remainder: pulses of the asked length, none shorter than min_on_time_s; pwpf: whole periods "
        "from a filter and a Schmitt trigger.",
    )
    sensors: Sensors = Field(default_factory=Sensors)
    knows_failures: bool = Field(
        False,
        description="The allocation learns of each thrusters.failures entry when it happens (it stops "
        "using the valve, and counters one stuck on); otherwise it goes on commanding it.",
    )
    modes: Annotated[list[Mode], Field(max_length=1000)] = Field(
        default_factory=list,
        description="Modes by start time: {at_s, mode: detumble}, {at_s, mode: hold, reference, yaw_deg, "
        "pitch_deg, roll_deg}, {at_s, mode: slew, reference, yaw_deg, pitch_deg, roll_deg, max_rate_deg_s} or "
        "{at_s, mode: point, axis_b, toward, direction_eci} or {at_s, mode: burn, axis_b, toward, direction_eci, "
        "dv_m_s, align_deg}.",
    )

    @model_validator(mode="after")
    def _consistent(self) -> Control:
        wn_t = 2.0 * math.pi * self.gains.bandwidth_hz / self.rate_hz
        if not self.gains.explicit() and wn_t > MAX_WN_PERIOD:
            fastest = MAX_WN_PERIOD * self.rate_hz / (2.0 * math.pi)
            raise Rule(
                f"is too fast for rate_hz = {self.rate_hz:g}: ωn/rate = {wn_t:.3g}, at most {MAX_WN_PERIOD:g} "
                f"(bandwidth_hz at most {fastest:.4g}, or a higher rate_hz)",
                "gains",
                "bandwidth_hz",
                code="control_too_fast",
            )
        if self.law == "mpc" and self.modulation.kind == "pwpf":
            raise Rule(
                "law: mpc plans pulses for the remainder modulator; PWPF would fire others",
                "modulation",
                code="mpc_modulation",
            )
        if self.law != "external" and not self.modes:
            raise Rule("must list at least one mode (or law: external)", "modes", code="no_modes")
        if self.law == "external" and self.external is None:
            self.external = External()
        for k in range(1, len(self.modes)):
            if self.modes[k].at_s < self.modes[k - 1].at_s:
                raise Rule(
                    "must not start before the mode above it", "modes", k, "at_s", code="mode_order"
                )
        return self

    def period_s(self) -> float:
        return 1.0 / self.rate_hz

    def check_explicit_gains(self, inertia_diagonal: list[float]) -> None:
        """Explicit gains close each axis as I θ̈ + Kd θ̇ + Kp θ = 0: its ωn = √(Kp/I) meets the rate's
        bound. Called by the scenario, which knows the inertia (the path is the scenario's)."""
        if not self.gains.explicit():
            return
        for k, (kp, i) in enumerate(zip(self.gains.kp_N_m_per_rad, inertia_diagonal)):
            wn_t = math.sqrt(kp / i) / self.rate_hz
            if wn_t > MAX_WN_PERIOD:
                most = (MAX_WN_PERIOD * self.rate_hz) ** 2 * i
                raise Rule(
                    f"about body {'xyz'[k]} gives ωn/rate = {wn_t:.3g} with the inertia {i:.4g} kg·m², at most "
                    f"{MAX_WN_PERIOD:g}: the loop is too fast for rate_hz = {self.rate_hz:g} (kp at most {most:.4g})",
                    "control",
                    "gains",
                    "kp_N_m_per_rad",
                    code="control_too_fast",
                )

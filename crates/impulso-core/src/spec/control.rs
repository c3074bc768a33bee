//! The closed-loop control a problem asks for (control/): its modes, its law (PD or model
//! predictive control), its modulator, its sensors and the external flight software.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::ThrusterSpec;
use crate::error::{Error, Result};

/// ωn·T above which a sampled PD loop is refused: the hold of one period then adds too much
/// phase lag (at ωn·T = 0.5 the zero-order hold alone costs 14° of margin at crossover).
pub const MAX_WN_PERIOD: f64 = 0.5;

/// The longest horizon of the model predictive control, control periods.
pub const MAX_HORIZON: usize = 200;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    Detumble,
    Hold,
    Slew,
    Point,
    Burn,
}

/// `point`: the direction a body axis is turned to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Toward {
    #[default]
    Velocity,
    AntiVelocity,
    Nadir,
    Zenith,
    /// `direction_eci`.
    Inertial,
    /// The Sun (environment/sun.rs), seen from the vehicle.
    Sun,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum TargetFrame {
    #[default]
    Lvlh,
    Eci,
}

fn identity() -> [f64; 4] {
    [1.0, 0.0, 0.0, 0.0]
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModeSpec {
    /// When the mode starts, s.
    pub start: f64,
    pub mode: ModeKind,
    /// `hold`: the frame the target is given in.
    #[serde(default)]
    pub reference: TargetFrame,
    /// `hold`, `slew`: the target attitude relative to `reference`, scalar first (the body in the target).
    #[serde(default = "identity")]
    pub q_ref_from_target: [f64; 4],
    /// `slew`: the reference turns at most this fast, rad/s.
    #[serde(default)]
    pub max_rate: f64,
    /// `point`: the body axis (body axes) and what it points at.
    #[serde(default = "body_x")]
    pub axis_b: [f64; 3],
    #[serde(default)]
    pub toward: Toward,
    /// `point` toward `inertial`: the direction in ECI.
    #[serde(default = "body_x")]
    pub direction_eci: [f64; 3],
    /// `burn`: the Δv to give along `axis_b`, m/s, once the axis is within `align` of the
    /// direction, rad.
    #[serde(default)]
    pub dv: f64,
    #[serde(default)]
    pub align: f64,
}

fn body_x() -> [f64; 3] {
    [1.0, 0.0, 0.0]
}

impl ModeSpec {
    /// A mode of `kind` from `start`, every other field at its default (as the JSON leaves them).
    pub fn new(start: f64, mode: ModeKind) -> Self {
        ModeSpec {
            start,
            mode,
            reference: TargetFrame::Lvlh,
            q_ref_from_target: identity(),
            max_rate: 0.0,
            axis_b: body_x(),
            toward: Toward::Velocity,
            direction_eci: body_x(),
            dv: 0.0,
            align: 0.0,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct ControlSpec {
    /// The control period (1 / rate), s.
    pub period: f64,
    /// The attitude loop's natural frequency ωn, rad/s, and damping ratio.
    pub natural_frequency: f64,
    pub damping: f64,
    /// A valve opens for at least this long, s (its minimum impulse bit).
    #[serde(default)]
    pub min_on_time: f64,
    pub modes: Vec<ModeSpec>,
    /// The law that turns the error into duties: PD and allocation, or model predictive control.
    #[serde(default)]
    pub law: Law,
    /// Explicit gains per body axis, N·m/rad and N·m·s/rad, in place of ωn and ζ.
    #[serde(default)]
    pub kp: Option<[f64; 3]>,
    #[serde(default)]
    pub kd: Option<[f64; 3]>,
    #[serde(default)]
    pub modulation: ModulationSpec,
    #[serde(default)]
    pub sensors: SensorSpec,
    /// The thrusters as the allocation believes them (their nominal table: the problem's
    /// `thrusters` are the real ones, errors included); None: the real ones.
    #[serde(default)]
    pub nominal_thrusters: Option<Vec<ThrusterSpec>>,
    /// The allocation learns of each failure when it happens: it stops using a valve stuck off
    /// or on, and counters a stuck-on one's torque. Otherwise it goes on commanding them.
    #[serde(default)]
    pub knows_failures: bool,
    /// The `external` law: flight software over TCP decides the valves (docs/sil.md); the
    /// modes then only name the target of the error column.
    #[serde(default)]
    pub external: Option<ExternalSpec>,
}

/// The attitude law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// Quaternion-feedback PD, allocated by linear programme (law.rs, allocation.rs).
    #[default]
    Pd,
    Mpc(MpcSpec),
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MpcSpec {
    /// Control periods predicted.
    pub horizon: usize,
    /// Weight of the attitude error, per rad², per period.
    pub attitude_weight: f64,
    /// Weight of the rate error, per (rad/s)², per period.
    pub rate_weight: f64,
    /// Weight of the propellant, per kg.
    pub propellant_weight: f64,
    /// Multiplier of the terminal cost (the PD law's cost to go).
    pub terminal_weight: f64,
    /// The most body rate (its magnitude, rad/s) the plan may reach; None: no limit.
    #[serde(default)]
    pub max_rate: Option<f64>,
}

/// The scenario's defaults (python/impulso/scenario/control.py): a gram of propellant weighs as
/// much as a radian of error held for a period.
impl Default for MpcSpec {
    fn default() -> Self {
        MpcSpec {
            horizon: 20,
            attitude_weight: 1.0,
            rate_weight: 0.0,
            propellant_weight: 1e3,
            terminal_weight: 1.0,
            max_rate: None,
        }
    }
}

impl MpcSpec {
    pub fn validate(&self) -> Result<()> {
        if !(1..=MAX_HORIZON).contains(&self.horizon) {
            return Err(Error::invalid(
                "control.mpc.horizon",
                format!("must be from 1 to {MAX_HORIZON} control periods"),
            ));
        }
        if !(self.attitude_weight.is_finite() && self.attitude_weight > 0.0) {
            return Err(Error::invalid(
                "control.mpc.attitude_weight",
                "must be positive",
            ));
        }
        for (name, w) in [
            ("rate_weight", self.rate_weight),
            ("propellant_weight", self.propellant_weight),
            ("terminal_weight", self.terminal_weight),
        ] {
            if !(w.is_finite() && w >= 0.0) {
                return Err(Error::invalid(
                    format!("control.mpc.{name}"),
                    "must be zero or positive",
                ));
            }
        }
        if let Some(w) = self.max_rate {
            if !(w.is_finite() && w > 0.0) {
                return Err(Error::invalid("control.mpc.max_rate", "must be positive"));
            }
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case", tag = "kind", deny_unknown_fields)]
pub enum ModulationSpec {
    /// The remainder trigger: pulses of the asked length, none shorter than the minimum.
    #[default]
    Remainder,
    /// PWPF: filter gain and time constant (s), trigger on and off levels (duty units).
    Pwpf {
        km: f64,
        tau: f64,
        u_on: f64,
        u_off: f64,
    },
}

impl ModulationSpec {
    pub fn validate(&self) -> Result<()> {
        if let ModulationSpec::Pwpf {
            km,
            tau,
            u_on,
            u_off,
        } = *self
        {
            let pos = |x: f64| x.is_finite() && x > 0.0;
            if !pos(km) || !pos(tau) {
                return Err(Error::invalid(
                    "control.modulation",
                    "km and tau must be positive",
                ));
            }
            if !(u_off.is_finite() && u_off >= 0.0 && u_off < u_on && u_on < km) {
                return Err(Error::invalid(
                    "control.modulation",
                    "needs 0 ≤ u_off < u_on < km",
                ));
            }
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    /// Attitude noise, rad, 1σ per body axis, and constant bias, rad (a rotation vector).
    #[serde(default)]
    pub attitude_noise: f64,
    #[serde(default)]
    pub attitude_bias: [f64; 3],
    /// Rate noise, rad/s, 1σ per body axis, and constant bias, rad/s.
    #[serde(default)]
    pub rate_noise: f64,
    #[serde(default)]
    pub rate_bias: [f64; 3],
    #[serde(default)]
    pub seed: u64,
}

impl SensorSpec {
    pub fn validate(&self) -> Result<()> {
        for (name, x) in [
            ("control.sensors.attitude_noise", self.attitude_noise),
            ("control.sensors.rate_noise", self.rate_noise),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(Error::invalid(name, "must be at least 0"));
            }
        }
        for (name, v) in [
            ("control.sensors.attitude_bias", self.attitude_bias),
            ("control.sensors.rate_bias", self.rate_bias),
        ] {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(Error::invalid(name, "must be finite"));
            }
        }
        Ok(())
    }

    pub(crate) fn is_perfect(&self) -> bool {
        *self
            == SensorSpec {
                seed: self.seed,
                ..SensorSpec::default()
            }
    }
}

fn one() -> f64 {
    1.0
}
fn ten() -> f64 {
    10.0
}
fn sixty() -> f64 {
    60.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExternalSpec {
    /// `host:port` to listen on.
    pub listen: String,
    /// Paced to the wall clock instead of waiting for every answer.
    #[serde(default)]
    pub realtime: bool,
    /// Real time: simulated seconds per wall-clock second.
    #[serde(default = "one")]
    pub speed: f64,
    /// Lockstep: the longest wait for an answer, s.
    #[serde(default = "ten")]
    pub timeout: f64,
    /// The longest wait for the flight software to connect, s.
    #[serde(default = "sixty")]
    pub wait: f64,
}

impl ExternalSpec {
    pub fn validate(&self) -> Result<()> {
        for (name, x) in [
            ("speed", self.speed),
            ("timeout", self.timeout),
            ("wait", self.wait),
        ] {
            if !(x.is_finite() && x > 0.0 && x <= 1e6) {
                return Err(Error::invalid(
                    format!("control.external.{name}"),
                    "must be a positive number of at most 1e6",
                ));
            }
        }
        if self.listen.is_empty() || self.listen.len() > 256 {
            return Err(Error::invalid(
                "control.external.listen",
                "must be host:port",
            ));
        }
        Ok(())
    }
}

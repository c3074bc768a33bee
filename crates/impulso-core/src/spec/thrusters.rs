//! The thrusters, the hand-written firings, the valves' failures and their ramps
//! (actuators: thrusters.rs, failures.rs, ramps.rs).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ThrusterSpec {
    /// Nozzle position in body axes, m.
    pub position_b: [f64; 3],
    /// Unit vector of the force on the vehicle, body axes.
    pub direction_b: [f64; 3],
    /// Thrust magnitude, N.
    pub thrust: f64,
    /// Specific impulse, s (None: no propellant use).
    #[serde(default)]
    pub isp: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FiringSpec {
    /// Index into `thrusters` (0-based).
    pub thruster: usize,
    pub start: f64,
    pub end: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Stuck {
    Off,
    On,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FailureSpec {
    /// Index into `thrusters` (0-based).
    pub thruster: usize,
    /// From when, s.
    pub at: f64,
    pub stuck: Stuck,
}

/// The failures on a table of `thrusters`: each names a thruster once, from a time of at least 0.
pub fn validate_failures(failures: &[FailureSpec], thrusters: usize) -> Result<()> {
    let mut seen = 0u64;
    for (k, f) in failures.iter().enumerate() {
        if f.thruster >= thrusters {
            return Err(Error::invalid(
                format!("failures[{k}].thruster"),
                format!("no thruster {} (there are {thrusters})", f.thruster),
            ));
        }
        if seen & (1 << f.thruster) != 0 {
            return Err(Error::invalid(
                format!("failures[{k}].thruster"),
                "fails twice",
            ));
        }
        seen |= 1 << f.thruster;
        if !(f.at.is_finite() && f.at >= 0.0) {
            return Err(Error::invalid(
                format!("failures[{k}].at"),
                "must be a time of at least 0",
            ));
        }
    }
    Ok(())
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct ValveSpec {
    /// Time from closed to full thrust, s (0: at once).
    #[serde(default)]
    pub ramp_up: f64,
    /// Time from full thrust to closed, s.
    #[serde(default)]
    pub ramp_down: f64,
}

/// The shortest ramp a run of `duration` s resolves: twice the width below which a stretch is
/// merged away at its last time (8 ε max(t, 1 s)), so that a whole ramp is always a stretch.
pub fn shortest_ramp(duration: f64) -> f64 {
    16.0 * f64::EPSILON * duration.abs().max(1.0)
}

impl ValveSpec {
    /// The ramps of a run of `duration` s: from 0 to 10 s, and 0 or at least [`shortest_ramp`].
    pub fn validate(&self, duration: f64) -> Result<()> {
        let shortest = shortest_ramp(duration);
        for (name, x) in [
            ("valves.ramp_up", self.ramp_up),
            ("valves.ramp_down", self.ramp_down),
        ] {
            if !(x.is_finite() && (0.0..=10.0).contains(&x)) {
                return Err(Error::invalid(name, "must be from 0 to 10 s"));
            }
            if x > 0.0 && x < shortest {
                return Err(Error::invalid(
                    name,
                    format!(
                        "{x:e} s is shorter than a run of {duration} s resolves ({shortest:.3e} s, \
                         16 ε × duration): give 0 (instant) or at least that"
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn is_instant(&self) -> bool {
        self.ramp_up == 0.0 && self.ramp_down == 0.0
    }
}

//! The resolved numeric problem: what the Python layer compiles a scenario into, and all the
//! engine needs. SI units throughout; frames in the names. Serialised as JSON across the binding.
//!
//! Every type of the engine's input lives here, by part: the vehicle (`vehicle`), its thrusters,
//! failures and valves (`thrusters`), the control (`control`), the environment
//! (`environment`), the integrator (`integrator`); `validate` holds the engine's own checks.
//! No other module of the core reads serde.

pub mod control;
pub mod environment;
pub mod integrator;
pub mod thrusters;
mod validate;
pub mod vehicle;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
pub use control::*;
pub use environment::*;
pub use integrator::*;
pub use thrusters::*;
pub(crate) use validate::finite_all;
pub use vehicle::*;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Problem {
    pub duration: f64,
    pub output_step: f64,
    #[serde(default)]
    pub body: CentralBody,
    /// 0 or 1: point mass; 2..=6: zonal terms up to that degree.
    #[serde(default)]
    pub zonal_degree: usize,
    #[serde(default)]
    pub gravity_gradient: bool,
    /// Initial (wet) mass, kg.
    pub mass: f64,
    /// Inertia tensor about the centre of mass at `mass`, body axes, kg·m².
    pub inertia_b: [[f64; 3]; 3],
    /// Uniform density: the inertia scales with the mass as propellant is used.
    #[serde(default = "yes")]
    pub inertia_scales_with_mass: bool,
    /// Centre of mass in body axes, m.
    #[serde(default)]
    pub com_b: [f64; 3],
    #[serde(default)]
    pub thrusters: Vec<ThrusterSpec>,
    #[serde(default)]
    pub firings: Vec<FiringSpec>,
    pub r_eci: [f64; 3],
    pub v_eci: [f64; 3],
    /// Scalar-first unit quaternion rotating body vectors into ECI.
    pub q_eci_from_b: [f64; 4],
    /// Body rate relative to ECI, body axes, rad/s.
    #[serde(default)]
    pub omega_b: [f64; 3],
    pub model: AttitudeModel,
    pub integrator: IntegratorSpec,
    /// The run stops with `Reentry` below this altitude, m.
    #[serde(default)]
    pub min_altitude: f64,
    /// Closed-loop attitude control with the thrusters (on top of `firings`).
    #[serde(default)]
    pub control: Option<ControlSpec>,
    /// Valves stuck off or on from a given time (on hand-written firings and control alike).
    #[serde(default)]
    pub failures: Vec<FailureSpec>,
    /// Valve opening and closing ramps (instant by default).
    #[serde(default)]
    pub valves: ValveSpec,
    /// The Earth's orientation over the run (GCRF → ITRF); without it the geodetic columns are NaN.
    #[serde(default)]
    pub earth_orientation: Option<EarthOrientationSpec>,
    /// When given, rows at these times only (ascending, within 0..=duration) and always one at
    /// `duration`, instead of every `output_step`: a campaign wants the figures, not the series.
    #[serde(default)]
    pub output_times: Option<Vec<f64>>,
    /// The real environment (gravity field, third bodies, drag, SRP, magnetic field).
    #[serde(default)]
    pub environment: Option<EnvironmentSpec>,
    /// Below `min_altitude`, end the run there with the rows so far (a lifetime), instead of
    /// failing with `Reentry`. Not with `control`.
    #[serde(default)]
    pub end_at_reentry: bool,
}

/// The most output rows a problem may ask for (4 GB of table).
pub const MAX_OUTPUT_ROWS: usize = 20_000_000;

fn yes() -> bool {
    true
}

impl Problem {
    pub fn from_json(text: &str) -> Result<Self> {
        serde_json::from_str(text).map_err(|e| Error::invalid("problem", e.to_string()))
    }
}

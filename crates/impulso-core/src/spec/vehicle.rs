//! The vehicle's model: which attitude dynamics a run integrates. Its mass, inertia and centre
//! of mass are [`super::Problem`]'s own fields.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AttitudeModel {
    /// Coupled nonlinear rigid body with quaternion kinematics (docs/models.md, "The reference model").
    Nonlinear,
    /// The thesis's linearised Euler-angle model, as published (docs/models.md, "The thesis's model").
    ThesisLinear,
    /// The orbit alone (docs/environment.md, "Orbit only"): the attitude is held at its initial
    /// value, the rates stay zero, thrust acts along the thrusters' directions rotated by it.
    None,
}

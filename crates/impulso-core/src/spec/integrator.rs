//! The integrator a run uses: its method, its step or tolerance, its bounds.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    Rk4,
    Dopri5,
    Dop853,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSpec {
    pub method: Method,
    /// Fixed step for rk4 (required); first-step guess for the adaptive methods (optional).
    #[serde(default)]
    pub step: Option<f64>,
    /// Relative tolerance of the adaptive methods.
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Largest step of the adaptive methods (None: unbounded).
    #[serde(default)]
    pub max_step: Option<f64>,
    /// A run that needs more accepted steps than this has diverged.
    #[serde(default = "default_max_steps")]
    pub max_steps: u64,
}

fn default_rtol() -> f64 {
    1e-10
}
fn default_max_steps() -> u64 {
    50_000_000
}

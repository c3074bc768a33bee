//! One structured error type for the whole core.

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The resolved problem breaks a rule; `field` is its path in the problem.
    #[error("{field}: {reason}")]
    InvalidSpec { field: String, reason: String },
    /// The integrator could not go on (non-finite state, step underflow, runaway step count).
    #[error("integration failed at t = {t} s: {reason}")]
    IntegrationFailed { t: f64, reason: String },
    /// The vehicle went below the minimum altitude (the surface by default).
    #[error("reentry at t = {t} s: altitude {altitude} m is below the surface")]
    Reentry { t: f64, altitude: f64 },
    /// The caller's cancel flag was raised.
    #[error("cancelled at t = {t} s")]
    Cancelled { t: f64 },
}

impl Error {
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidSpec { field: field.into(), reason: reason.into() }
    }
}

pub type Result<T> = std::result::Result<T, Error>;

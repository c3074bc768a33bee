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
    /// A defect of impulso's own (a panic caught at the boundary): never the user's input.
    #[error("internal error: {reason} (a defect of impulso: please report it with the scenario)")]
    Internal { reason: String },
}

impl Error {
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidSpec {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;

/// Runs `f`, turning a panic into [`Error::Internal`]: the core returns its errors, but a
/// defect must still not take the caller (a server, a campaign worker) down with it.
pub fn catch_panic<T>(f: impl FnOnce() -> Result<T>) -> Result<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(result) => result,
        Err(payload) => {
            let reason = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".into());
            Err(Error::Internal { reason })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_an_internal_error() {
        let r: Result<()> = catch_panic(|| panic!("boom"));
        assert!(matches!(r, Err(Error::Internal { reason }) if reason == "boom"));
        assert_eq!(catch_panic(|| Ok(3)), Ok(3));
    }
}

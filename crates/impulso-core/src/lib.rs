//! impulso-core: coupled orbit and attitude propagation of thruster-actuated small satellites.
//!
//! Numbers in, numbers out: a fully resolved [`spec::Problem`] goes in, sampled time series
//! come out. No Python here; the bindings live in `impulso-py`.

// The input checks write `!(x > 0.0)`, `!(x <= bound)` on purpose: the negation rejects NaN
// along with the out-of-range values, where `x <= 0.0` would let a NaN through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod actuators;
pub mod attitude;
pub mod batch;
pub mod constants;
pub mod control;
pub mod dynamics;
pub mod elements;
pub mod environment;
pub mod error;
pub mod frames;
pub mod integrators;
pub mod linprog;
pub mod mean_elements;
pub mod output;
pub mod propagate;
pub mod spec;

// The modules' paths before they moved into actuators/, dynamics/ and environment/, for the
// bindings, the tests and the benches (the core's own code names the new paths).
pub use actuators::{failures, ramps, thrusters};
pub use dynamics::{coupled, gravity, inertia, model, thesis_linear, torques};
pub use environment::perturbations;

pub use error::{Error, Result};
pub use propagate::{propagate, Control, Output};
pub use spec::Problem;

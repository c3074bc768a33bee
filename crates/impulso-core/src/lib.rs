//! impulso-core: coupled orbit and attitude propagation of thruster-actuated small satellites.
//!
//! Numbers in, numbers out: a fully resolved [`spec::Problem`] goes in, sampled time series
//! come out. No Python here; the bindings live in `impulso-py`.

// The input checks write `!(x > 0.0)`, `!(x <= bound)` on purpose: the negation rejects NaN
// along with the out-of-range values, where `x <= 0.0` would let a NaN through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod attitude;
pub mod batch;
pub mod constants;
pub mod control;
pub mod coupled;
pub mod dynamics;
pub mod elements;
pub mod environment;
pub mod error;
pub mod failures;
pub mod frames;
pub mod gravity;
pub mod inertia;
pub mod integrators;
pub mod linprog;
pub mod mean_elements;
pub mod model;
pub mod output;
pub mod perturbations;
pub mod propagate;
pub mod ramps;
pub mod spec;
pub mod thesis_linear;
pub mod thrusters;
pub mod torques;

pub use error::{Error, Result};
pub use propagate::{propagate, Control, Output};
pub use spec::Problem;

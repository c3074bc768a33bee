//! One test binary: validation of the core against closed forms (docs/validation.md, "Closed-form cases") and the
//! thesis's documented behaviour (docs/conventions.md, "Thrusters"; docs/validation.md, "The thesis's numbers").

mod allocation;
mod atmosphere;
mod attitude;
mod closed_forms;
mod common;
mod control;
mod control_realism;
mod earth_orientation;
mod elements;
mod gravity_field;
mod integrators;
mod magnetic;
mod mean_elements;
mod mpc;
mod propagation;
mod run_checks;
mod surfaces;
mod thesis;
mod thesis_linear;

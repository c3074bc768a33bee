//! One test binary: validation of the core against closed forms (PHYSICS.md §9) and the
//! thesis's documented behaviour (PHYSICS.md §5, §8).

mod attitude;
mod closed_forms;
mod common;
mod elements;
mod integrators;
mod propagation;
mod thesis;
mod thesis_linear;

//! `impulso._core.Allocator`: the core's thruster allocation, for flight software written in
//! Python (the SIL client's mirror of the built-in law uses it: impulso.sil.laws).

use impulso_core::control::allocation;
use nalgebra::Vector3;
use pyo3::prelude::*;

use crate::errors::to_py;

#[pyclass(module = "impulso._core")]
pub struct Allocator {
    inner: allocation::Allocator,
}

#[pymethods]
impl Allocator {
    /// Each thruster's torque (N·m) and force (N) at full thrust, body axes, and the cost of a
    /// unit of its duty (its propellant flow, or its thrust without an Isp).
    #[new]
    fn new(torques_b: Vec<[f64; 3]>, forces_b: Vec<[f64; 3]>, cost: Vec<f64>) -> PyResult<Self> {
        if torques_b.len() != forces_b.len() || torques_b.len() != cost.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "torques_b, forces_b and cost must have one entry per thruster",
            ));
        }
        let t: Vec<Vector3<f64>> = torques_b.into_iter().map(Vector3::from).collect();
        let f: Vec<Vector3<f64>> = forces_b.into_iter().map(Vector3::from).collect();
        Ok(Allocator {
            inner: allocation::Allocator::new(&t, &f, &cost).map_err(to_py)?,
        })
    }

    /// Duties in [0, 1] for the torque `tau_b` (N·m) and the net force `f_b` (N, 0 by default).
    #[pyo3(signature = (tau_b, f_b = [0.0, 0.0, 0.0]))]
    fn solve(&mut self, tau_b: [f64; 3], f_b: [f64; 3]) -> PyResult<Vec<f64>> {
        Ok(self
            .inner
            .solve_with_force(&Vector3::from(tau_b), &Vector3::from(f_b))
            .map_err(to_py)?
            .to_vec())
    }
}

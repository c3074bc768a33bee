//! What a dynamics model gives the propagator besides its right-hand side.

use nalgebra::Vector3;

use crate::actuators::thrusters::Loads;
use crate::integrators::OdeSystem;
use crate::output::Sample;
use crate::spec::Problem;

pub trait Model<const N: usize>: OdeSystem<N> {
    fn initial_state(&self, p: &Problem) -> [f64; N];
    /// Typical magnitude of each state component: absolute tolerance = rtol × scale.
    fn scales(&self, p: &Problem) -> [f64; N];
    /// The firing thrusters' loads for the coming segment.
    fn set_loads(&mut self, loads: Loads);
    fn sample(&self, y: &[f64; N]) -> Sample;
    /// `(∫ a_thrust dt in ECI, ∫ |a_thrust| dt)`, m/s.
    fn delta_v(&self, y: &[f64; N]) -> (Vector3<f64>, f64);
}

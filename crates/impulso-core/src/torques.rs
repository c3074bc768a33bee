//! External torques on the rigid body.

use nalgebra::{Matrix3, Vector3};

/// Gravity-gradient torque, N·m, body axes: `τ = 3μ/|r|⁵ · r_b × (I r_b)`, exact to first
/// order in body size over orbit radius (Hughes, *Spacecraft Attitude Dynamics*, §8.1).
#[inline]
pub fn torque_gravity_gradient(mu: f64, r_b: &Vector3<f64>, inertia_b: &Matrix3<f64>) -> Vector3<f64> {
    let r2 = r_b.norm_squared();
    let k = 3.0 * mu / (r2 * r2 * r2.sqrt());
    k * r_b.cross(&(inertia_b * r_b))
}

/// The same with 1/|r| given: `3μ/|r|⁵ · r_b × (I r_b)`.
#[inline]
pub fn torque_gravity_gradient_with(mu: f64, r_b: &Vector3<f64>, inertia_b: &Matrix3<f64>, inv_r: f64) -> Vector3<f64> {
    let inv_r2 = inv_r * inv_r;
    (3.0 * mu * inv_r2 * inv_r2 * inv_r) * r_b.cross(&(inertia_b * r_b))
}

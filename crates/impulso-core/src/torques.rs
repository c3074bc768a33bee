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

/// The same from `I r_b` and 1/|r|, which the caller has at hand: `3μ/|r|⁵ · r_b × (I r_b)`.
#[inline]
pub fn torque_gravity_gradient_of(mu: f64, r_b: &Vector3<f64>, inertia_r_b: &Vector3<f64>, inv_r: f64) -> Vector3<f64> {
    let inv_r2 = inv_r * inv_r;
    (3.0 * mu * inv_r2 * inv_r2 * inv_r) * r_b.cross(inertia_r_b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_forms_agree() {
        let r_b = Vector3::new(6.9e6, -1.2e6, 0.4e6);
        let i = Matrix3::new(0.05, 0.001, 0.0, 0.001, 0.04, 0.002, 0.0, 0.002, 0.02);
        let a = torque_gravity_gradient(3.986004418e14, &r_b, &i);
        let b = torque_gravity_gradient_of(3.986004418e14, &r_b, &(i * r_b), 1.0 / r_b.norm());
        assert!((a - b).norm() < 1e-15 * a.norm().max(1e-30) + 1e-22, "{a} vs {b}");
    }
}

//! External torques on the rigid body, in their reference form. The propagator evaluates the
//! same torque inside Euler's equation, specialised per inertia shape (`inertia`); the tests
//! check the two against each other.

use nalgebra::{Matrix3, Vector3};

/// Gravity-gradient torque, N·m, body axes: `τ = 3μ/|r|⁵ · r_b × (I r_b)`, exact to first
/// order in body size over orbit radius (Hughes, *Spacecraft Attitude Dynamics*, §8.1).
#[inline]
pub fn torque_gravity_gradient(
    mu: f64,
    r_b: &Vector3<f64>,
    inertia_b: &Matrix3<f64>,
) -> Vector3<f64> {
    let r2 = r_b.norm_squared();
    let k = 3.0 * mu / (r2 * r2 * r2.sqrt());
    k * r_b.cross(&(inertia_b * r_b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::inertia::{Full, Inertia};

    /// Euler's equation's gravity-gradient term is `I⁻¹ τ_gg` for a full tensor.
    #[test]
    fn the_propagators_term_is_the_reference_torque() {
        let mu: f64 = 3.986004418e14;
        let r_b: Vector3<f64> = Vector3::new(6.9e6, -1.2e6, 0.4e6);
        let i = Matrix3::new(0.05, 0.001, 0.0, 0.001, 0.04, 0.002, 0.0, 0.002, 0.02);
        let full = Full::new(i).unwrap();
        let g = 3.0 * mu / r_b.norm().powi(5);
        let w = Vector3::zeros();
        let got = full.euler::<true>(&w, &r_b, g);
        let expected = i.try_inverse().unwrap() * torque_gravity_gradient(mu, &r_b, &i);
        assert!(
            (got - expected).norm() < 1e-13 * expected.norm(),
            "{got} vs {expected}"
        );
    }
}

//! The attitude law: quaternion-feedback PD with gyroscopic compensation, sampled at the control
//! rate and held for a period (zero-order hold).
//!
//! With the attitude error `q_e = q_target⁻¹ ⊗ q` (the body relative to the target) and its
//! small-angle rotation vector `θ = 2 sign(q_e,w) q_e,v`, the commanded torque is
//!
//! ```text
//! τ = −I (ωn² θ + 2 ζ ωn δω) + ω × (I ω),     δω = ω − ω_target
//! ```
//! so that each axis closes as `θ̈ + 2ζωn θ̇ + ωn² θ = 0` whatever the inertia (Wie,
//! *Space Vehicle Dynamics and Control*, §7.3; the sign of `q_e,w` takes the short way round).
//! Rate damping (detumble) is the same without the attitude term: `τ = −2ζωn I ω`. Explicit
//! gains per body axis replace `I ωn²` and `2 I ζ ωn` by `Kp` and `Kd`: `τ = −(Kp θ + Kd δω) + ω × (I ω)`.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// What the law works towards in the current mode.
#[derive(Debug, Clone, Copy)]
pub enum Goal {
    /// Null the body rate.
    Detumble,
    /// Hold `q_eci_from_target`, which turns at `omega_target_eci` (the LVLH rate, or zero).
    Hold {
        q_eci_from_target: UnitQuaternion<f64>,
        omega_target_eci: Vector3<f64>,
    },
}

#[derive(Debug, Clone, Copy)]
pub enum Gains {
    /// Natural frequency ωn, rad/s, and damping ratio: the same closed loop on every axis.
    Bandwidth {
        natural_frequency: f64,
        damping: f64,
    },
    /// Per body axis: N·m/rad and N·m·s/rad.
    Explicit { kp: Vector3<f64>, kd: Vector3<f64> },
}

impl Gains {
    /// The proportional and derivative torques for an attitude error `theta` and a rate error `d_omega`.
    fn pd(
        &self,
        inertia_b: &Matrix3<f64>,
        theta: &Vector3<f64>,
        d_omega: &Vector3<f64>,
    ) -> Vector3<f64> {
        match *self {
            Gains::Bandwidth {
                natural_frequency: wn,
                damping: zeta,
            } => inertia_b * (wn * wn * theta + 2.0 * zeta * wn * d_omega),
            Gains::Explicit { kp, kd } => kp.component_mul(theta) + kd.component_mul(d_omega),
        }
    }
}

/// The error to the goal: the rotation vector θ of the body relative to the target, rad, and the
/// rate error δω, rad/s, both in body axes; with no attitude target (detumble) θ = 0 and δω = ω.
pub fn error_state(
    goal: &Goal,
    q_eci_from_b: &UnitQuaternion<f64>,
    omega_b: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    match goal {
        Goal::Detumble => (Vector3::zeros(), *omega_b),
        Goal::Hold {
            q_eci_from_target,
            omega_target_eci,
        } => {
            let q_e = q_eci_from_target.inverse() * q_eci_from_b;
            let sign = if q_e.w < 0.0 { -1.0 } else { 1.0 };
            let omega_target_b = q_eci_from_b.inverse_transform_vector(omega_target_eci);
            (2.0 * sign * q_e.imag(), omega_b - omega_target_b)
        }
    }
}

/// The commanded torque (body axes, N·m) and the attitude error (rad; 0 while detumbling).
pub fn command(
    goal: &Goal,
    gains: &Gains,
    inertia_b: &Matrix3<f64>,
    q_eci_from_b: &UnitQuaternion<f64>,
    omega_b: &Vector3<f64>,
) -> (Vector3<f64>, f64) {
    let (theta, d_omega) = error_state(goal, q_eci_from_b, omega_b);
    match goal {
        Goal::Detumble => (-gains.pd(inertia_b, &Vector3::zeros(), &d_omega), 0.0),
        Goal::Hold {
            q_eci_from_target, ..
        } => {
            let tau =
                -gains.pd(inertia_b, &theta, &d_omega) + omega_b.cross(&(inertia_b * omega_b));
            (tau, (q_eci_from_target.inverse() * q_eci_from_b).angle())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_error_is_pushed_back_about_its_own_axis() {
        let i = Matrix3::from_diagonal(&Vector3::new(0.04, 0.04, 0.007));
        let g = Gains::Bandwidth {
            natural_frequency: 0.3,
            damping: 0.8,
        };
        let target = UnitQuaternion::identity();
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.01);
        let goal = Goal::Hold {
            q_eci_from_target: target,
            omega_target_eci: Vector3::zeros(),
        };
        let (tau, err) = command(&goal, &g, &i, &q, &Vector3::zeros());
        assert!((err - 0.01).abs() < 1e-12);
        // −Iz ωn² θ about z, to first order in θ.
        assert!(
            (tau.z + 0.007 * 0.09 * 0.01).abs() < 1e-9
                && tau.x.abs() < 1e-15
                && tau.y.abs() < 1e-15,
            "{tau}"
        );
        // The long way round is never taken: 350° is −10°.
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 350f64.to_radians());
        let (tau, _) = command(&goal, &g, &i, &q, &Vector3::zeros());
        assert!(tau.z > 0.0, "{tau}");
    }

    /// Explicit gains equal to the bandwidth's `I ωn²` and `2 I ζ ωn` give the same command.
    #[test]
    fn explicit_gains_match_the_bandwidth_form() {
        let i = Matrix3::from_diagonal(&Vector3::new(0.04, 0.05, 0.007));
        let (wn, zeta) = (0.3, 0.8);
        let bw = Gains::Bandwidth {
            natural_frequency: wn,
            damping: zeta,
        };
        let d = i.diagonal();
        let ex = Gains::Explicit {
            kp: d * wn * wn,
            kd: d * 2.0 * zeta * wn,
        };
        let goal = Goal::Hold {
            q_eci_from_target: UnitQuaternion::identity(),
            omega_target_eci: Vector3::new(0.0, 0.001, 0.0),
        };
        let q = UnitQuaternion::from_euler_angles(0.02, -0.01, 0.03);
        let w = Vector3::new(0.003, -0.002, 0.001);
        let (a, _) = command(&goal, &bw, &i, &q, &w);
        let (b, _) = command(&goal, &ex, &i, &q, &w);
        assert!((a - b).norm() < 1e-15, "{a} vs {b}");
        let (a, _) = command(&Goal::Detumble, &bw, &i, &q, &w);
        let (b, _) = command(&Goal::Detumble, &ex, &i, &q, &w);
        assert!((a - b).norm() < 1e-15, "{a} vs {b}");
    }
}

//! The thesis's model as published (docs/models.md, "The thesis's model"), and where it departs from the reference.

use impulso_core::integrators::OdeSystem;
use impulso_core::spec::AttitudeModel;
use impulso_core::thesis_linear::{ThesisLinear, N};
use impulso_core::thrusters::Loads;
use nalgebra::Vector3;

use crate::common::*;

#[test]
fn thesis_linear_right_hand_side_is_eqs_4_6_to_4_8() {
    let mut p = thesis(&[]);
    p.inertia_b = diag(0.02, 0.03, 0.045);
    p.model = AttitudeModel::ThesisLinear;
    let mut m = ThesisLinear::new(&p).unwrap();
    let tau = Vector3::new(0.01, -0.02, 0.03);
    m.loads = Loads {
        force_b: Vector3::zeros(),
        torque_b: tau,
        mdot: 0.0,
        thrust_sum: 0.0,
    };
    let mut y = [0.0; N];
    y[0..3].copy_from_slice(&p.r_eci);
    y[3..6].copy_from_slice(&p.v_eci);
    let (phi, theta, psi, dphi, dtheta, dpsi) = (0.1, -0.2, 0.3, 0.05, -0.07, 0.11);
    y[6..12].copy_from_slice(&[phi, theta, psi, dphi, dtheta, dpsi]);
    y[12] = p.mass;
    let mut dy = [0.0; N];
    m.rhs(0.0, &y, &mut dy);
    let (ix, iy, iz) = (0.02, 0.03, 0.045);
    let r = Vector3::from(p.r_eci).norm();
    let g = 3.0 * impulso_core::constants::MU_EARTH / (2.0 * r * r * r);
    assert!((dy[9] - (g * (iz - iy) * phi + (iy - iz) * dtheta * dpsi + tau.x) / ix).abs() < 1e-15);
    assert!(
        (dy[10] - (g * (iz - ix) * theta + (iz - ix) * dphi * dpsi + tau.y) / iy).abs() < 1e-15
    );
    assert!((dy[11] - ((ix - iy) * dphi * dtheta + tau.z) / iz).abs() < 1e-15);
    assert_eq!(&dy[6..9], &[dphi, dtheta, dpsi]);
}

#[test]
fn thesis_linear_agrees_on_rates_and_differs_in_roll() {
    // Thruster 1: both models give −0.3 rad/s in pitch and yaw rate. The linear model keeps
    // roll at zero, while a real rotation about two axes at once moves the 3-2-1 roll angle
    // (the thesis saw ~3° of roll error against Spacecraft Dynamics, its section 4.5.2; deviation 1 in docs/models.md).
    let mut p = thesis(&[(1, 2.0, 2.05), (2, 3.0, 3.05)]);
    let reference = run(&p);
    p.model = AttitudeModel::ThesisLinear;
    let linear = run(&p);
    for name in ["wy_rad_s", "wz_rad_s"] {
        assert!((at(&linear.table, name, 2.5) + 0.3).abs() < 1e-9);
        assert!((at(&reference.table, name, 2.5) + 0.3).abs() < 1e-9);
    }
    assert!(last(&linear.table, "roll_deg").abs() < 1e-12);
    let roll_ref = last(&reference.table, "roll_deg");
    assert!(
        roll_ref.abs() > 0.5 && roll_ref.abs() < 10.0,
        "reference roll {roll_ref}°"
    );
    // Pitch and yaw of the linear model are the integrated rates: −0.3 rad ≈ −17.19°.
    assert!((last(&linear.table, "pitch_deg") + 0.3f64.to_degrees()).abs() < 1e-6);
    assert!((last(&linear.table, "yaw_deg") + 0.3f64.to_degrees()).abs() < 1e-6);
}

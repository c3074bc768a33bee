//! 3-2-1 Euler angles, DCMs and quaternions (docs/conventions.md, "Attitude").

use impulso_core::attitude::*;
use impulso_core::frames::dcm_lvlh_from_eci;
use nalgebra::{Matrix3, Vector3};

fn max_abs(m: Matrix3<f64>) -> f64 {
    m.abs().max()
}

#[test]
fn attitude_euler_round_trip_away_from_gimbal_lock() {
    for &(yaw, pitch, roll) in &[
        (0.3, -0.4, 1.2),
        (-3.0, 1.4, -2.9),
        (2.0, -1.5, 0.1),
        (0.0, 0.0, 0.0),
    ] {
        let c = dcm_from_euler321(yaw, pitch, roll);
        let (y2, p2, r2) = euler321_from_dcm(&c);
        assert!(
            (y2 - yaw).abs() < 1e-12 && (p2 - pitch).abs() < 1e-12 && (r2 - roll).abs() < 1e-12
        );
    }
}

#[test]
fn attitude_matrix_is_thesis_eq_3_17() {
    // C = R1(φ) R2(θ) R3(ψ): check the (0, 2) and (1, 2) entries written out by hand.
    let (y, p, r) = (0.7f64, 0.2f64, -0.4f64);
    let c = dcm_from_euler321(y, p, r);
    assert!((c[(0, 2)] + p.sin()).abs() < 1e-15);
    assert!((c[(1, 2)] - r.sin() * p.cos()).abs() < 1e-15);
    assert!((c[(0, 0)] - p.cos() * y.cos()).abs() < 1e-15);
}

#[test]
fn attitude_gimbal_lock_is_finite_and_continuous() {
    // Through pitch = ±90° exactly and at 1e-9 from it: finite angles that rebuild the DCM.
    for &pitch in &[
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        std::f64::consts::FRAC_PI_2 - 1e-9,
    ] {
        for &(yaw, roll) in &[(0.4, 0.3), (-2.0, 1.0), (0.0, 0.0)] {
            let c = dcm_from_euler321(yaw, pitch, roll);
            let (y2, p2, r2) = euler321_from_dcm(&c);
            assert!(y2.is_finite() && p2.is_finite() && r2.is_finite());
            assert!(
                max_abs(dcm_from_euler321(y2, p2, r2) - c) < 1e-8,
                "pitch {pitch}: {y2} {p2} {r2}"
            );
        }
    }
    // A smooth motion through the singularity gives a smooth DCM rebuilt from the angles.
    let mut prev: Option<Matrix3<f64>> = None;
    for k in 0..=2000 {
        let pitch = 1.55 + k as f64 * (0.04 / 2000.0);
        let c = dcm_from_euler321(
            0.5 + 0.1 * pitch,
            pitch.min(std::f64::consts::FRAC_PI_2),
            0.2,
        );
        let (y2, p2, r2) = euler321_from_dcm(&c);
        let rebuilt = dcm_from_euler321(y2, p2, r2);
        assert!(max_abs(rebuilt - c) < 1e-6);
        if let Some(p) = prev {
            assert!(max_abs(rebuilt - p) < 1e-3, "jump at step {k}");
        }
        prev = Some(rebuilt);
    }
}

#[test]
fn attitude_quaternion_and_dcm_agree() {
    let c = dcm_from_euler321(0.3, 0.5, -1.1);
    let q = quat_from_dcm(&c);
    assert!(max_abs(q.to_rotation_matrix().into_inner() - c) < 1e-14);
    let arr = quat_to_array(&q);
    assert!(max_abs(rotation_from_quat_raw(arr[0], arr[1], arr[2], arr[3]) - c) < 1e-14);
    // Scaling a quaternion does not change its rotation.
    assert!(
        max_abs(rotation_from_quat_raw(2.0 * arr[0], 2.0 * arr[1], 2.0 * arr[2], 2.0 * arr[3]) - c)
            < 1e-14
    );
}

#[test]
fn attitude_quaternion_kinematics_is_half_q_times_omega() {
    // Spin about body z at 0.1 rad/s for 1 s by Euler steps: the quaternion turns 0.1 rad.
    let mut q = [1.0, 0.0, 0.0, 0.0];
    let w = Vector3::new(0.0, 0.0, 0.1);
    let n = 100_000;
    for _ in 0..n {
        let d = quat_rate(q, &w);
        for k in 0..4 {
            q[k] += d[k] / n as f64;
        }
    }
    let angle = 2.0 * q[3].atan2(q[0]);
    assert!((angle - 0.1).abs() < 1e-6, "{angle}");
}

#[test]
fn attitude_lvlh_axes() {
    let r = Vector3::new(7e6, 0.0, 0.0);
    let v = Vector3::new(0.0, 7.5e3, 0.0);
    let c = dcm_lvlh_from_eci(&r, &v);
    // x along the velocity, y opposite the angular momentum (−z), z toward Earth (−x).
    assert!(max_abs(c - Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0)) < 1e-15);
}

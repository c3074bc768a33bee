//! Attitude math: 3-2-1 Euler angles, direction cosine matrices and quaternions
//! (docs/conventions.md, "Attitude"). A DCM `dcm_b_from_r` maps reference-frame components to body components;
//! a quaternion `q_eci_from_b` rotates body vectors into ECI (scalar first, Hamilton product).

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

/// Frame rotation about x: `R1(φ)`.
pub fn r1(phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// Frame rotation about y: `R2(θ)`.
pub fn r2(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// Frame rotation about z: `R3(ψ)`.
pub fn r3(psi: f64) -> Matrix3<f64> {
    let (s, c) = psi.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// `C_body←R = R1(roll) R2(pitch) R3(yaw)`: yaw first, then pitch, then roll.
pub fn dcm_from_euler321(yaw: f64, pitch: f64, roll: f64) -> Matrix3<f64> {
    r1(roll) * r2(pitch) * r3(yaw)
}

/// Below this cos(pitch) the attitude is treated as gimbal lock: roll is reported as 0 and
/// the rotation about the (common) yaw/roll axis is folded into yaw. 1e-7 rad from ±90°, where
/// the regular formulas still hold to ~1e-9 rad but lose digits fast.
const GIMBAL_COS: f64 = 1e-7;

/// 3-2-1 angles `(yaw, pitch, roll)` of `C_body←R`; finite everywhere, pitch in [-π/2, π/2].
pub fn euler321_from_dcm(c: &Matrix3<f64>) -> (f64, f64, f64) {
    // atan2 form of pitch keeps full precision near ±90° where asin does not.
    let cos_pitch = (c[(1, 2)] * c[(1, 2)] + c[(2, 2)] * c[(2, 2)]).sqrt();
    let pitch = (-c[(0, 2)]).atan2(cos_pitch);
    if cos_pitch < GIMBAL_COS {
        // C10 = -sin(ψ∓φ), C11 = cos(ψ∓φ) at θ = ±90°.
        let yaw = (-c[(1, 0)]).atan2(c[(1, 1)]);
        return (yaw, pitch, 0.0);
    }
    let yaw = c[(0, 1)].atan2(c[(0, 0)]);
    let roll = c[(1, 2)].atan2(c[(2, 2)]);
    (yaw, pitch, roll)
}

/// The quaternion whose rotation matrix is `dcm` (a proper rotation).
pub fn quat_from_dcm(dcm: &Matrix3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*dcm))
}

/// `[w, x, y, z]` of a unit quaternion.
pub fn quat_to_array(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// Unit quaternion from `[w, x, y, z]` (normalised).
pub fn quat_from_array(q: &[f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// Rotation matrix of a scalar-first quaternion `(w, x, y, z)` of any norm: the matrix of
/// `v ↦ q ⊗ v ⊗ q*` divided by |q|², so a slightly denormalised state still gives a rotation.
#[inline]
pub fn rotation_from_quat_raw(w: f64, x: f64, y: f64, z: f64) -> Matrix3<f64> {
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    let (xx, yy, zz) = (x * x * s, y * y * s, z * z * s);
    let (xy, xz, yz) = (x * y * s, x * z * s, y * z * s);
    let (wx, wy, wz) = (w * x * s, w * y * s, w * z * s);
    Matrix3::new(
        1.0 - yy - zz,
        xy - wz,
        xz + wy,
        xy + wz,
        1.0 - xx - zz,
        yz - wx,
        xz - wy,
        yz + wx,
        1.0 - xx - yy,
    )
}

/// `q̇ = ½ q ⊗ (0, ω)`, ω the body rate in body axes; returns `[ẇ, ẋ, ẏ, ż]`.
#[inline]
pub fn quat_rate(q: [f64; 4], omega_b: &Vector3<f64>) -> [f64; 4] {
    let [w, x, y, z] = q;
    let (p, r, s) = (omega_b.x, omega_b.y, omega_b.z);
    [
        0.5 * (-x * p - y * r - z * s),
        0.5 * (w * p + y * s - z * r),
        0.5 * (w * r - x * s + z * p),
        0.5 * (w * s + x * r - y * p),
    ]
}

/// `C_eci←bᵀ v` for the unit quaternion `(w, qv)`: `v − 2w (qv × v) + 2 qv × (qv × v)`.
#[inline(always)]
pub fn to_body(w: f64, qv: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let t = qv.cross(v);
    let u = qv.cross(&t);
    v + 2.0 * (u - w * t)
}

/// `C_eci←b v`: `v + 2w (qv × v) + 2 qv × (qv × v)`.
#[inline(always)]
pub fn to_eci(w: f64, qv: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let t = qv.cross(v);
    let u = qv.cross(&t);
    v + 2.0 * (u + w * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raw_rotation_of_a_scaled_quaternion_is_the_same_rotation() {
        let q = UnitQuaternion::from_euler_angles(1.1, 0.2, -2.3);
        let m = q.to_rotation_matrix().into_inner();
        for scale in [1.0 + 4e-5, 1.0 - 4e-5, 1.0 + 2e-4, 0.5] {
            let r = rotation_from_quat_raw(q.w * scale, q.i * scale, q.j * scale, q.k * scale);
            assert!(
                (r - m).abs().max() < 1e-15,
                "scale {scale}: {}",
                (r - m).abs().max()
            );
        }
    }

    #[test]
    fn raw_rotation_matches_nalgebra() {
        let q = UnitQuaternion::from_euler_angles(0.3, -0.7, 1.9);
        let m = rotation_from_quat_raw(q.w, q.i, q.j, q.k);
        assert!((m - q.to_rotation_matrix().into_inner()).abs().max() < 1e-15);
    }
}

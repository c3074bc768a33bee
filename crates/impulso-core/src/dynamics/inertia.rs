//! The rigid body's inertia as Euler's equation uses it, chosen once per run: principal body
//! axes (the common case, three multiplications a term) or a full tensor.
//!
//! With a uniform density the inertia is `k·I0` at mass `m` (`k = m/m0`); Euler's equation
//! divided by `k`, `I0 ω̇ = τ_ext/k + τ_gg(I0) − ω × (I0 ω)`, then needs only `I0`: the
//! gravity-gradient and gyroscopic terms are both linear in the inertia, so `k` cancels from
//! them and a coasting body's rates do not depend on its mass at all.

use nalgebra::{Matrix3, Vector3};

use crate::error::{Error, Result};

pub trait Inertia: Copy {
    /// `I0⁻¹ (g · r_b × (I0 r_b) − ω × (I0 ω))`: the angular acceleration of the torque-free
    /// body plus, when `GG`, the gravity-gradient torque `3μ/|r|⁵ · r_b × (I r_b)` with
    /// `g = 3μ/|r|⁵` (Hughes, *Spacecraft Attitude Dynamics*, §8.1).
    fn euler<const GG: bool>(&self, w: &Vector3<f64>, r_b: &Vector3<f64>, g: f64) -> Vector3<f64>;
    /// `I0⁻¹ v`.
    fn solve(&self, v: &Vector3<f64>) -> Vector3<f64>;
}

/// Principal moments along the body axes, as the three ratios Euler's equation needs.
#[derive(Debug, Clone, Copy)]
pub struct Diagonal {
    /// `((Iz − Iy)/Ix, (Ix − Iz)/Iy, (Iy − Ix)/Iz)`.
    pub(crate) ratio: [f64; 3],
    pub(crate) inv: [f64; 3],
}

impl Diagonal {
    pub fn new(moments: [f64; 3]) -> Result<Self> {
        let [ix, iy, iz] = moments;
        let inv = [1.0 / ix, 1.0 / iy, 1.0 / iz];
        if !inv.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(Error::invalid(
                "inertia_b",
                "principal moments must be positive and their inverses finite",
            ));
        }
        Ok(Diagonal {
            ratio: [(iz - iy) * inv[0], (ix - iz) * inv[1], (iy - ix) * inv[2]],
            inv,
        })
    }
}

impl Inertia for Diagonal {
    #[inline(always)]
    fn euler<const GG: bool>(&self, w: &Vector3<f64>, r_b: &Vector3<f64>, g: f64) -> Vector3<f64> {
        // (r × I r)_x = (Iz − Iy) ry rz and (ω × I ω)_x = (Iz − Iy) ωy ωz: one ratio a row.
        let [cx, cy, cz] = self.ratio;
        if GG {
            Vector3::new(
                cx * (g * r_b.y * r_b.z - w.y * w.z),
                cy * (g * r_b.x * r_b.z - w.x * w.z),
                cz * (g * r_b.x * r_b.y - w.x * w.y),
            )
        } else {
            Vector3::new(-cx * w.y * w.z, -cy * w.x * w.z, -cz * w.x * w.y)
        }
    }

    #[inline(always)]
    fn solve(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(self.inv[0] * v.x, self.inv[1] * v.y, self.inv[2] * v.z)
    }
}

/// A full symmetric tensor (products of inertia present).
#[derive(Debug, Clone, Copy)]
pub struct Full {
    inertia: Matrix3<f64>,
    inv: Matrix3<f64>,
}

impl Full {
    pub fn new(inertia: Matrix3<f64>) -> Result<Self> {
        match inertia.try_inverse() {
            Some(inv) if inv.iter().all(|v| v.is_finite()) => Ok(Full { inertia, inv }),
            _ => Err(Error::invalid(
                "inertia_b",
                "is singular: its inverse is not finite",
            )),
        }
    }
}

impl Inertia for Full {
    #[inline(always)]
    fn euler<const GG: bool>(&self, w: &Vector3<f64>, r_b: &Vector3<f64>, g: f64) -> Vector3<f64> {
        let mut torque = -w.cross(&(self.inertia * w));
        if GG {
            torque += g * r_b.cross(&(self.inertia * r_b));
        }
        self.inv * torque
    }

    #[inline(always)]
    fn solve(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.inv * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The diagonal shortcut is Euler's equation written out for a diagonal tensor.
    #[test]
    fn diagonal_matches_the_full_tensor() {
        let m = [0.0418, 0.0363, 0.0067];
        let d = Diagonal::new(m).unwrap();
        let f = Full::new(Matrix3::from_diagonal(&Vector3::from(m))).unwrap();
        let (w, r_b, g) = (
            Vector3::new(0.3, -1.2, 2.1),
            Vector3::new(6.1e6, -2.2e6, 1.4e6),
            4.1e-35,
        );
        let (a, b) = (d.euler::<true>(&w, &r_b, g), f.euler::<true>(&w, &r_b, g));
        assert!((a - b).norm() < 1e-14 * b.norm(), "{a} vs {b}");
        let (a, b) = (d.euler::<false>(&w, &r_b, g), f.euler::<false>(&w, &r_b, g));
        assert!((a - b).norm() < 1e-14 * b.norm(), "{a} vs {b}");
    }

    #[test]
    fn a_singular_tensor_is_an_error_not_a_panic() {
        assert!(Full::new(Matrix3::from_diagonal_element(1e-200)).is_err());
        assert!(Diagonal::new([1e-320, 1.0, 1.0]).is_err());
    }
}

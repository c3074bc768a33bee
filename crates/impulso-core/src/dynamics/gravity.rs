//! Gravitational acceleration: point mass and zonal harmonics J2..J6.
//!
//! With `s = z/r` and the potential energy per unit mass
//! `Φ = −μ/r + Σₙ μ Jₙ Rⁿ Pₙ(s) / rⁿ⁺¹`, the acceleration `a = −∇Φ` is
//! `a = −μ r̂/r² − Σₙ μ Jₙ Rⁿ / rⁿ⁺² · [Pₙ'(s)(ẑ − s r̂) − (n+1) Pₙ(s) r̂]`
//! (Vallado, *Fundamentals of Astrodynamics*, §8.6.1). The Legendre polynomials and their
//! derivatives come from Bonnet's recursion, which has no singularity at the poles.

use nalgebra::Vector3;

/// Two-body acceleration, m/s².
#[inline]
pub fn accel_point_mass(mu: f64, r: &Vector3<f64>) -> Vector3<f64> {
    let inv_r = 1.0 / r.norm();
    -mu * inv_r * inv_r * inv_r * r
}

/// 1/(n+1) for the recursion from degree n to n + 1 (n = 1..5): no division in the loop.
const INV_NEXT: [f64; 5] = [1.0 / 2.0, 1.0 / 3.0, 1.0 / 4.0, 1.0 / 5.0, 1.0 / 6.0];

/// Zonal-harmonic acceleration of degrees 2..=degree (excluding the point mass), m/s².
/// `j[0]` is J2; `inv_r` is 1/|r|, which the caller has at hand.
#[inline]
pub fn accel_zonal_with(
    mu: f64,
    radius: f64,
    j: &[f64; 5],
    degree: usize,
    r: &Vector3<f64>,
    inv_r: f64,
) -> Vector3<f64> {
    let r_hat = r * inv_r;
    let s = r_hat.z;
    // P_{n-1}, P_n and their derivatives, starting at n = 1.
    let (mut p_prev, mut p) = (1.0, s);
    let (mut dp_prev, mut dp) = (0.0, 1.0);
    let ratio = radius * inv_r;
    let mut ratio_n = ratio; // (R/r)^n
    let mut radial = 0.0;
    let mut polar = 0.0;
    for n in 1..degree.min(6) {
        // Advance to degree n + 1 (Bonnet; and P'_{n+1} = P'_{n-1} + (2n+1) P_n).
        let nf = n as f64;
        let p_next = ((2.0 * nf + 1.0) * s * p - nf * p_prev) * INV_NEXT[n - 1];
        let dp_next = dp_prev + (2.0 * nf + 1.0) * p;
        p_prev = p;
        p = p_next;
        dp_prev = dp;
        dp = dp_next;
        ratio_n *= ratio;
        let jn = j[n - 1];
        radial += jn * ratio_n * (-dp * s - (nf + 2.0) * p);
        polar += jn * ratio_n * dp;
    }
    let k = -mu * inv_r * inv_r;
    k * (radial * r_hat + polar * Vector3::z())
}

/// Zonal-harmonic acceleration of degrees 2..=degree, m/s² (`j[0]` is J2, up to J6).
pub fn accel_zonal(
    mu: f64,
    radius: f64,
    j: &[f64],
    degree: usize,
    r: &Vector3<f64>,
) -> Vector3<f64> {
    let mut jj = [0.0; 5];
    for (d, s) in jj.iter_mut().zip(j) {
        *d = *s;
    }
    accel_zonal_with(mu, radius, &jj, degree, r, 1.0 / r.norm())
}

/// Total gravity: point mass plus zonal terms when `degree ≥ 2`; `inv_r` = 1/|r|.
#[inline]
pub fn accel_gravity_with(
    mu: f64,
    radius: f64,
    j: &[f64; 5],
    degree: usize,
    r: &Vector3<f64>,
    inv_r: f64,
) -> Vector3<f64> {
    let a = -mu * inv_r * inv_r * inv_r * r;
    if degree >= 2 {
        a + accel_zonal_with(mu, radius, j, degree, r, inv_r)
    } else {
        a
    }
}

/// A gravity field as the propagator's right-hand side uses it, chosen once per run so that the
/// stepper calls a specialised, inlined acceleration (no branch on the degree, no loop for J2).
/// `inv_r` and `inv_r2` are 1/|r| and 1/|r|², which the caller has at hand.
pub trait Gravity: Copy {
    fn accel(&self, r: &Vector3<f64>, inv_r: f64, inv_r2: f64) -> Vector3<f64>;
}

/// The point mass: `a = −μ r/|r|³`.
#[derive(Debug, Clone, Copy)]
pub struct PointMass {
    pub mu: f64,
}

impl Gravity for PointMass {
    #[inline(always)]
    fn accel(&self, r: &Vector3<f64>, inv_r: f64, inv_r2: f64) -> Vector3<f64> {
        (-self.mu * inv_r * inv_r2) * r
    }
}

/// Point mass and J2 in closed form (Vallado eq. 8-30):
/// `a = −μ r/|r|³ + k (x (1 − 5s²), y (1 − 5s²), z (3 − 5s²))`, `k = −3/2 J2 μ R² / |r|⁵`, `s = z/|r|`.
#[derive(Debug, Clone, Copy)]
pub struct J2 {
    pub mu: f64,
    /// `−3/2 J2 μ R²`, m⁵/s².
    pub c2: f64,
}

impl J2 {
    pub fn new(mu: f64, radius: f64, j2: f64) -> Self {
        J2 {
            mu,
            c2: -1.5 * j2 * mu * radius * radius,
        }
    }
}

impl Gravity for J2 {
    #[inline(always)]
    fn accel(&self, r: &Vector3<f64>, inv_r: f64, inv_r2: f64) -> Vector3<f64> {
        let inv_r3 = inv_r * inv_r2;
        let k = self.c2 * inv_r2 * inv_r3;
        let s2 = r.z * r.z * inv_r2;
        // x and y share one factor; z's differs by 2k.
        let fxy = k * (1.0 - 5.0 * s2) - self.mu * inv_r3;
        Vector3::new(fxy * r.x, fxy * r.y, (fxy + 2.0 * k) * r.z)
    }
}

/// Point mass and zonal terms J2..J`degree` (degree 2..=6) through the Legendre recursion.
#[derive(Debug, Clone, Copy)]
pub struct Zonal {
    pub mu: f64,
    pub radius: f64,
    pub j: [f64; 5],
    pub degree: usize,
}

impl Gravity for Zonal {
    #[inline(always)]
    fn accel(&self, r: &Vector3<f64>, inv_r: f64, _inv_r2: f64) -> Vector3<f64> {
        accel_gravity_with(self.mu, self.radius, &self.j, self.degree, r, inv_r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::{J_EARTH, MU_EARTH, R_EARTH};

    /// The closed-form J2 acceleration (Vallado eq. 8-30).
    #[test]
    fn j2_matches_closed_form() {
        let r: Vector3<f64> = Vector3::new(4.1e6, -3.3e6, 4.4e6);
        let rn = r.norm();
        let k = -1.5 * J_EARTH[0] * MU_EARTH * R_EARTH * R_EARTH / rn.powi(5);
        let z2 = (r.z / rn).powi(2);
        let expect = Vector3::new(
            k * r.x * (1.0 - 5.0 * z2),
            k * r.y * (1.0 - 5.0 * z2),
            k * r.z * (3.0 - 5.0 * z2),
        );
        let got = accel_zonal(MU_EARTH, R_EARTH, &J_EARTH, 2, &r);
        assert!(
            (got - expect).norm() < 1e-12 * expect.norm(),
            "{got} vs {expect}"
        );
    }

    /// The specialised fields agree with the general recursion to rounding.
    #[test]
    fn specialised_fields_match_the_recursion() {
        let r: Vector3<f64> = Vector3::new(-2.7e6, 5.1e6, 3.3e6);
        let (inv_r, inv_r2) = (1.0 / r.norm(), 1.0 / r.norm_squared());
        let j2 = J2::new(MU_EARTH, R_EARTH, J_EARTH[0]).accel(&r, inv_r, inv_r2);
        let rec = Zonal {
            mu: MU_EARTH,
            radius: R_EARTH,
            j: J_EARTH,
            degree: 2,
        }
        .accel(&r, inv_r, inv_r2);
        assert!((j2 - rec).norm() < 1e-14 * rec.norm(), "{j2} vs {rec}");
        let pm = PointMass { mu: MU_EARTH }.accel(&r, inv_r, inv_r2);
        let rec0 = Zonal {
            mu: MU_EARTH,
            radius: R_EARTH,
            j: J_EARTH,
            degree: 0,
        }
        .accel(&r, inv_r, inv_r2);
        assert!((pm - rec0).norm() < 1e-15 * rec0.norm(), "{pm} vs {rec0}");
    }

    /// Every degree is the gradient of its potential term (central differences).
    #[test]
    fn zonal_is_gradient_of_potential() {
        let phi = |r: &Vector3<f64>, deg: usize| -> f64 {
            let rn = r.norm();
            let s = r.z / rn;
            let p = [
                1.0,
                s,
                0.5 * (3.0 * s * s - 1.0),
                0.5 * (5.0 * s.powi(3) - 3.0 * s),
                (35.0 * s.powi(4) - 30.0 * s * s + 3.0) / 8.0,
                (63.0 * s.powi(5) - 70.0 * s.powi(3) + 15.0 * s) / 8.0,
                (231.0 * s.powi(6) - 315.0 * s.powi(4) + 105.0 * s * s - 5.0) / 16.0,
            ];
            (2..=deg)
                .map(|n| {
                    MU_EARTH * J_EARTH[n - 2] * R_EARTH.powi(n as i32) * p[n]
                        / rn.powi(n as i32 + 1)
                })
                .sum()
        };
        let r: Vector3<f64> = Vector3::new(3.9e6, 2.1e6, -5.2e6);
        for deg in 2..=6 {
            let a = accel_zonal(MU_EARTH, R_EARTH, &J_EARTH, deg, &r);
            let h = 10.0;
            let mut num = Vector3::zeros();
            for k in 0..3 {
                let mut dp = r;
                let mut dm = r;
                dp[k] += h;
                dm[k] -= h;
                num[k] = -(phi(&dp, deg) - phi(&dm, deg)) / (2.0 * h);
            }
            assert!(
                (a - num).norm() < 1e-7 * a.norm(),
                "degree {deg}: {a} vs {num}"
            );
        }
    }
}

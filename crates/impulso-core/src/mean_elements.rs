//! The mean semi-major axis of a state, by averaging: the osculating `a` of the unforced motion
//! in the zonal field (point mass and J2..Jn) from that state, averaged over two revolutions of
//! the argument of latitude with a triangular window.
//!
//! Under zonal gravity the osculating `a` swings by kilometres twice a revolution (J2's
//! short-period terms, in `2u`), while the mean `a` of Brouwer's theory has no secular or
//! long-period change at all (Brouwer 1959, *Solution of the problem of artificial satellite
//! theory without drag*, AJ 64): a burn changes the mean by metres. A first-order theory
//! (Kozai's term) leaves residuals of order J2² a, about 8 m in low orbit. Averaging the motion
//! itself leaves none of that order: over whole revolutions of `u` every term in `k u` vanishes,
//! and the triangular window (a box of one revolution convolved with itself) takes the terms of
//! nearby frequencies (the anomalistic period's, in `k M`, which differ from `u`'s by a part in
//! a thousand) down to the square of that difference. What it keeps is the orbit-averaged `a`,
//! which under zonal gravity alone holds to millimetres over days (tests/validation/
//! mean_elements.rs).
//!
//! Two passes of fixed-step RK4 at 2048 steps a revolution (its error in `a` over a revolution is
//! about (2π/2048)⁴ ≈ 1e-10 of it): the first finds two revolutions of `u`, the second spans them
//! with the step that puts the window's ends and corner on the grid, where the trapezoid rule is
//! exact for the kink. About 16 000 steps, a few milliseconds.

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;

use crate::dynamics::gravity::accel_gravity_with;
use crate::elements::{self, Conic};

/// Steps a revolution of each pass.
const STEPS_PER_REV: usize = 2048;
/// Revolutions of the argument of latitude the window spans.
const REVS: f64 = 2.0;

#[derive(Clone, Copy)]
struct Field {
    mu: f64,
    radius: f64,
    j: [f64; 5],
    degree: usize,
}

impl Field {
    fn accel(&self, r: &Vector3<f64>) -> Vector3<f64> {
        accel_gravity_with(
            self.mu,
            self.radius,
            &self.j,
            self.degree,
            r,
            1.0 / r.norm(),
        )
    }

    fn rk4(&self, r: &Vector3<f64>, v: &Vector3<f64>, h: f64) -> (Vector3<f64>, Vector3<f64>) {
        let a1 = self.accel(r);
        let (r2, v2) = (r + 0.5 * h * v, v + 0.5 * h * a1);
        let a2 = self.accel(&r2);
        let (r3, v3) = (r + 0.5 * h * v2, v + 0.5 * h * a2);
        let a3 = self.accel(&r3);
        let (r4, v4) = (r + h * v3, v + h * a3);
        let a4 = self.accel(&r4);
        (
            r + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4),
            v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
        )
    }

    /// Osculating `a` and argument of latitude; None once the motion is not an ellipse above
    /// the surface.
    fn a_and_u(&self, r: &Vector3<f64>, v: &Vector3<f64>) -> Option<(f64, f64)> {
        let el = elements::from_state(self.mu, r, v);
        (el.conic == Conic::Elliptic && r.norm() > self.radius).then_some((el.a, el.arg_latitude))
    }
}

/// The change of an angle from `from` to `to`, in (−π, π].
fn turn(from: f64, to: f64) -> f64 {
    let d = (to - from).rem_euclid(TAU);
    if d > PI {
        d - TAU
    } else {
        d
    }
}

/// The mean semi-major axis (module docstring), m: `j` holds J2.. (up to J6), `degree` the
/// highest used (0 or 1: the point mass, where the osculating `a` is already constant). NaN when
/// the state is no ellipse, or the averaged motion meets the surface.
pub fn mean_semi_major_axis(
    mu: f64,
    radius: f64,
    j: &[f64],
    degree: usize,
    r: &Vector3<f64>,
    v: &Vector3<f64>,
) -> f64 {
    let mut jj = [0.0; 5];
    for (d, s) in jj.iter_mut().zip(j) {
        *d = *s;
    }
    let field = Field {
        mu,
        radius,
        j: jj,
        degree: degree.min(6),
    };
    let Some((a0, u0)) = field.a_and_u(r, v) else {
        return f64::NAN;
    };
    if !(a0.is_finite() && mu > 0.0) || r.iter().chain(v.iter()).any(|x| !x.is_finite()) {
        return f64::NAN;
    }
    if degree < 2 {
        return a0;
    }
    // Pass 1: the time of REVS revolutions of u.
    let h = TAU * (a0 * a0 * a0 / mu).sqrt() / STEPS_PER_REV as f64;
    let (mut rk, mut vk, mut u, mut swept, mut t) = (*r, *v, u0, 0.0, 0.0);
    let target = REVS * TAU;
    let span = loop {
        let (r1, v1) = field.rk4(&rk, &vk, h);
        let Some((_, u1)) = field.a_and_u(&r1, &v1) else {
            return f64::NAN;
        };
        let d = turn(u, u1);
        if swept + d >= target {
            break t + h * (target - swept) / d; // u is linear in t to h² within a step
        }
        if t > 4.0 * REVS * h * STEPS_PER_REV as f64 {
            return f64::NAN; // u does not advance: not an orbit this averages
        }
        (rk, vk, u, swept, t) = (r1, v1, u1, swept + d, t + h);
    };
    // Pass 2: the window on its own grid, ends and corner at grid points.
    let n = 2 * STEPS_PER_REV;
    let h = span / n as f64;
    let half = n / 2;
    let (mut rk, mut vk) = (*r, *v);
    let mut sum = 0.0; // Σ w_k a_k with the trapezoid's end weights (w = 0 there anyway)
    for k in 1..n {
        (rk, vk) = field.rk4(&rk, &vk, h);
        let Some((a, _)) = field.a_and_u(&rk, &vk) else {
            return f64::NAN;
        };
        let w = if k <= half { k as f64 } else { (n - k) as f64 } / half as f64;
        sum += w * a;
    }
    // ∫ w dt = span / 2, and the trapezoid sum is h Σ w_k a_k.
    sum * h / (0.5 * span)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::{J_EARTH, MU_EARTH, R_EARTH};

    fn circular(alt: f64, inc: f64) -> (Vector3<f64>, Vector3<f64>) {
        elements::to_state(MU_EARTH, R_EARTH + alt, 0.0, inc, 0.3, 0.0, 0.7).unwrap()
    }

    #[test]
    fn the_point_mass_mean_is_the_osculating_a() {
        let (r, v) = circular(500e3, 0.9);
        let a = elements::from_state(MU_EARTH, &r, &v).a;
        assert_eq!(
            mean_semi_major_axis(MU_EARTH, R_EARTH, &J_EARTH, 0, &r, &v),
            a
        );
    }

    #[test]
    fn a_state_that_is_no_ellipse_has_no_mean() {
        let r = Vector3::new(R_EARTH + 500e3, 0.0, 0.0);
        let v = Vector3::new(0.0, 20e3, 0.0); // beyond escape
        assert!(mean_semi_major_axis(MU_EARTH, R_EARTH, &J_EARTH, 2, &r, &v).is_nan());
        let v = Vector3::new(0.0, 1e3, 0.0); // falls into the Earth within the window
        assert!(mean_semi_major_axis(MU_EARTH, R_EARTH, &J_EARTH, 2, &r, &v).is_nan());
        let nan = Vector3::new(f64::NAN, 0.0, 0.0);
        assert!(mean_semi_major_axis(MU_EARTH, R_EARTH, &J_EARTH, 2, &nan, &v).is_nan());
    }

    #[test]
    fn the_mean_differs_from_the_osculating_a_by_the_short_period_swing() {
        // At u = 0.7 rad, 500 km and 51.6°: Kozai's first-order term, within J2² a.
        let (r, v) = circular(500e3, 51.6f64.to_radians());
        let el = elements::from_state(MU_EARTH, &r, &v);
        let mean = mean_semi_major_axis(MU_EARTH, R_EARTH, &J_EARTH, 2, &r, &v);
        let s2 = el.i.sin().powi(2);
        let ar3 = (el.a / r.norm()).powi(3);
        let eta3 = (1.0 - el.e * el.e).powf(-1.5);
        let kozai = J_EARTH[0] * R_EARTH * R_EARTH / el.a
            * ((1.0 - 1.5 * s2) * (ar3 - eta3) + 1.5 * s2 * ar3 * (2.0 * el.arg_latitude).cos());
        let j2sq_a = J_EARTH[0] * J_EARTH[0] * el.a;
        assert!(
            ((el.a - mean) - kozai).abs() < 2.0 * j2sq_a,
            "osculating − mean {} m, Kozai {kozai} m",
            el.a - mean
        );
    }
}

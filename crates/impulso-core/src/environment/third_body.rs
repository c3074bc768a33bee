//! The perturbing acceleration of a third body (the Sun, the Moon) on a satellite, relative to
//! the Earth: a = μ [(s − r)/|s − r|³ − s/|s|³], with s the body's and r the satellite's
//! geocentric positions. Written so, the two terms nearly cancel when r ≪ s (for the Sun on a
//! low orbit they agree to 5 digits, and 5 of f64's 16 are lost); Battin's form (*An
//! Introduction to the Mathematics and Methods of Astrodynamics*, 1999, §8.4; Montenbruck & Gill
//! §3.3.1 discuss the same cancellation) takes it out:
//!
//!   a = −μ/|s − r|³ [r + f(q) s],  q = r·(r − 2s)/(s·s),  f(q) = q (3 + 3q + q²)/(1 + (1 + q)^{3/2}),
//!
//! f(q) being (1 + q)^{3/2} − 1 without its subtraction.

use nalgebra::Vector3;

/// The Sun's gravitational parameter, m³/s² (DE440, Park et al. 2021, AJ 161:105; TDB-compatible).
pub const GM_SUN: f64 = 1.327_124_400_412_794e20;
/// The Moon's gravitational parameter, m³/s² (DE440).
pub const GM_MOON: f64 = 4.902_800_118e12;

/// The acceleration, m/s², of a body of gravitational parameter `mu_body` at `r_body` on a
/// satellite at `r_sat` relative to the Earth (geocentric positions, m, the same frame).
pub fn third_body_accel(mu_body: f64, r_sat: &Vector3<f64>, r_body: &Vector3<f64>) -> Vector3<f64> {
    let d = r_body - r_sat;
    let d2 = d.norm_squared();
    let q = r_sat.dot(&(r_sat - 2.0 * r_body)) / r_body.norm_squared();
    let f = q * (3.0 + q * (3.0 + q)) / (1.0 + (1.0 + q).powf(1.5));
    -(mu_body / (d2 * d2.sqrt())) * (r_sat + r_body * f)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(mu: f64, r: &Vector3<f64>, s: &Vector3<f64>) -> Vector3<f64> {
        let d = s - r;
        mu * (d / d.norm().powi(3) - s / s.norm().powi(3))
    }

    const AU: f64 = 1.495_978_707e11;

    /// On the line to the body the exact acceleration is μ [1/(s − x)² − 1/s²] = μ x (2s − x) /
    /// (s² (s − x)²), a form with no subtraction of near-equal terms; it tends to the tidal 2μx/s³.
    #[test]
    fn along_the_line_the_exact_difference_and_the_tidal_limit() {
        let s = AU;
        let body = Vector3::new(s, 0.0, 0.0);
        for x in [-4.2e7, -7e6, 1.0, 7e6, 4.2e7, 3.8e8] {
            let a = third_body_accel(GM_SUN, &Vector3::new(x, 0.0, 0.0), &body);
            let exact = GM_SUN * x * (2.0 * s - x) / (s * s * (s - x) * (s - x));
            assert!(
                (a.x / exact - 1.0).abs() < 4e-16 * 8.0,
                "x = {x}: {} against {exact}",
                a.x
            );
            assert!(a.y == 0.0 && a.z == 0.0);
            let tidal = 2.0 * GM_SUN * x / (s * s * s);
            // the next term of the series is 3x/(2s) of the first
            assert!((a.x / tidal - 1.0).abs() < 2.0 * x.abs() / s, "x = {x}");
        }
        // the direct formula, for comparison, loses digits to the cancellation at a low orbit
        let x = 7e6;
        let exact = GM_SUN * x * (2.0 * s - x) / (s * s * (s - x) * (s - x));
        let d = direct(GM_SUN, &Vector3::new(x, 0.0, 0.0), &body);
        assert!(
            (d.x / exact - 1.0).abs() > 1e-13,
            "the direct formula happens to be exact here"
        );
    }

    /// Perpendicular to the line, the along-line part is μ s [(s² + r²)^(−3/2) − s⁻³]
    /// = μ/s² expm1(−3/2 ln1p(r²/s²)), and the across part −μ r/(s² + r²)^(3/2): exact without
    /// cancellation; the Moon at 384 400 km and a geostationary and a low orbit.
    #[test]
    fn across_the_line_against_a_form_without_cancellation() {
        for (mu, s) in [(GM_MOON, 3.844e8), (GM_SUN, AU)] {
            for r in [6.8e6, 4.2164e7] {
                let a =
                    third_body_accel(mu, &Vector3::new(0.0, r, 0.0), &Vector3::new(s, 0.0, 0.0));
                let eps = (r / s) * (r / s);
                let along = mu / (s * s) * (-1.5 * eps.ln_1p()).exp_m1();
                let across = -mu * r / (s * s + r * r).powf(1.5);
                assert!(
                    (a.x / along - 1.0).abs() < 1e-14,
                    "{mu} {r}: {} {along}",
                    a.x
                );
                assert!(
                    (a.y / across - 1.0).abs() < 1e-15,
                    "{mu} {r}: {} {across}",
                    a.y
                );
                // the tidal limit across the line: −μ r/s³ (and along it −(3/2) μ r²/s⁴)
                assert!((a.y / (-mu * r / (s * s * s)) - 1.0).abs() < 2.0 * eps);
            }
        }
    }

    /// Where the two terms differ by much (the satellite far out, near the body), the direct
    /// formula is accurate and the two agree to rounding.
    #[test]
    fn at_large_separation_it_agrees_with_the_direct_formula() {
        let s = Vector3::new(3.844e8, 1.0e7, -2.0e7);
        for r in [
            Vector3::new(1e8, 2e8, 3e7),
            Vector3::new(-3e8, 0.0, 1e8),
            Vector3::new(3.0e8, 0.5e7, -1.0e7),
        ] {
            let a = third_body_accel(GM_MOON, &r, &s);
            let d = direct(GM_MOON, &r, &s);
            assert!((a - d).norm() < 1e-14 * d.norm(), "{a} {d}");
        }
    }
}

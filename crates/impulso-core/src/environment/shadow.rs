//! The Earth's shadow on the vehicle: the fraction of the Sun's disc it sees.
//!
//! Conical (Montenbruck & Gill, *Satellite Orbits*, 2000, §3.4.2, eqs. 3.79–3.85): the Sun's and
//! the Earth's apparent radii a and b from the vehicle and the angle c between their centres;
//! lit for c ≥ a + b, umbra for c ≤ b − a, an annulus (the Earth inside the Sun's disc, only
//! possible far beyond the Moon) for c ≤ a − b, and in between the two discs overlap over
//! A = a² acos(x/a) + b² acos((c − x)/b) − c y, x = (c² + a² − b²)/(2c), y = √(a² − x²),
//! leaving 1 − A/(π a²) of the Sun. The overlap is taken in the plane of the sky, as in the
//! book: the Sun's disc is 0.27° across its radius, over which the sphere's curvature is
//! negligible. The Earth is a sphere of its equatorial radius (its oblateness moves the shadow's
//! edge by up to 21 km, a few seconds of an orbit's time in the penumbra).
//!
//! Cylindrical: the shadow of a sphere under parallel light, 0 or 1.

use nalgebra::Vector3;

use crate::constants::R_EARTH;

/// The Sun's radius, m (IAU 2015 Resolution B3, the nominal solar radius).
pub const R_SUN: f64 = 6.957e8;

/// The lit fraction of the Sun's disc, 0 (umbra) to 1 (lit), at `r_sat` with the Sun at `r_sun`
/// (both m, geocentric, the same frame).
pub fn shadow_conical(r_sat: &Vector3<f64>, r_sun: &Vector3<f64>) -> f64 {
    let to_sun = r_sun - r_sat;
    let d_sun = to_sun.norm();
    let d_earth = r_sat.norm();
    if d_earth <= R_EARTH {
        return 0.0;
    }
    // cos c, c the angle between the Sun's and the Earth's centres seen from the vehicle
    let cos_c = (-r_sat.dot(&to_sun) / (d_sun * d_earth)).clamp(-1.0, 1.0);
    // Away from the penumbra (all but seconds of an orbit) the answer is 0 or 1, decided on
    // cosines without the three inverse sines: c ≥ a + b ⟺ cos c ≤ cos(a + b), c ≤ b − a ⟺
    // cos c ≥ cos(b − a), both angles in [0, π].
    let (sin_a, sin_b) = (R_SUN / d_sun, R_EARTH / d_earth);
    let (cos_a, cos_b) = ((1.0 - sin_a * sin_a).sqrt(), (1.0 - sin_b * sin_b).sqrt());
    // A margin of 1e-12 leaves the cases within rounding of an edge to the angles below.
    if cos_c < cos_a * cos_b - sin_a * sin_b - 1e-12 {
        return 1.0;
    }
    if sin_b > sin_a && cos_c > cos_a * cos_b + sin_a * sin_b + 1e-12 {
        return 0.0;
    }
    let a = sin_a.asin();
    let b = sin_b.asin();
    let c = cos_c.acos();
    if c >= a + b {
        1.0
    } else if c <= b - a {
        0.0
    } else if c <= a - b {
        1.0 - (b * b) / (a * a)
    } else {
        1.0 - disc_overlap(a, b, c) / (std::f64::consts::PI * a * a)
    }
}

/// The area shared by discs of radii a and b whose centres are c apart, |a − b| < c < a + b.
///
/// The book's a² acos(x/a) + b² acos((c − x)/b) − c y is, with α and β the half-angles the
/// common chord subtends at each centre (c y = a² sin α cos α + b² sin β cos β), the sum of two
/// circular segments, (a² g(2α) + b² g(2β))/2 with g(φ) = φ − sin φ. Written so, and with g's
/// series for small φ, there is no cancellation: the Earth's segment in a low orbit is a sliver
/// of a disc 70° across, where the book's form keeps only 9 digits of the Sun's lit fraction.
pub fn disc_overlap(a: f64, b: f64, c: f64) -> f64 {
    // x: from a's centre to the chord; (c − b)(c + b) rather than c² − b², which nearly cancel
    let x = ((c - b) * (c + b) + a * a) / (2.0 * c);
    let y = ((a - x) * (a + x)).max(0.0).sqrt();
    let half_angle = |r: f64, along: f64| {
        let s = (y / r).min(1.0).asin();
        if along >= 0.0 {
            s
        } else {
            std::f64::consts::PI - s
        }
    };
    let alpha = half_angle(a, x);
    let beta = half_angle(b, c - x);
    0.5 * (a * a * segment_g(2.0 * alpha) + b * b * segment_g(2.0 * beta))
}

/// φ − sin φ, by its Taylor series below 0.5 (to φ¹⁵: the first term left out is 1e-18 of the
/// sum), where the subtraction would lose the digits.
fn segment_g(phi: f64) -> f64 {
    if phi < 0.5 {
        let p2 = phi * phi;
        let mut sum = 1.0;
        for k in [
            14.0 * 15.0,
            12.0 * 13.0,
            10.0 * 11.0,
            8.0 * 9.0,
            6.0 * 7.0,
            4.0 * 5.0,
        ] {
            sum = 1.0 - p2 / k * sum;
        }
        phi * p2 / 6.0 * sum
    } else {
        phi - phi.sin()
    }
}

/// 0 inside the cylinder of the Earth's radius behind it (away from `sun_unit`, the direction
/// to the Sun), 1 elsewhere.
pub fn shadow_cylindrical(r_sat: &Vector3<f64>, sun_unit: &Vector3<f64>) -> f64 {
    let along = r_sat.dot(sun_unit);
    if along < 0.0 && (r_sat - sun_unit * along).norm_squared() < R_EARTH * R_EARTH {
        0.0
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::surfaces::AU;

    const SUN: Vector3<f64> = Vector3::new(AU, 0.0, 0.0);

    #[test]
    fn behind_the_earth_is_dark_and_sunward_is_lit() {
        for r in [6.6e6, 7e6, 4.2e7] {
            assert_eq!(shadow_conical(&Vector3::new(-r, 0.0, 0.0), &SUN), 0.0);
            assert_eq!(shadow_conical(&Vector3::new(r, 0.0, 0.0), &SUN), 1.0);
            assert_eq!(shadow_conical(&Vector3::new(0.0, r, 0.0), &SUN), 1.0);
            assert_eq!(
                shadow_cylindrical(&Vector3::new(-r, 0.0, 0.0), &Vector3::x()),
                0.0
            );
            assert_eq!(
                shadow_cylindrical(&Vector3::new(-r, R_EARTH * 1.0001, 0.0), &Vector3::x()),
                1.0
            );
        }
        // far beyond the umbra's apex (1.38e9 m), on the axis: an annulus of 1 − b²/a²
        let r = 3e9;
        let f = shadow_conical(&Vector3::new(-r, 0.0, 0.0), &SUN);
        let (a, b) = ((R_SUN / (AU + r)).asin(), (R_EARTH / r).asin());
        assert!((f - (1.0 - b * b / (a * a))).abs() < 1e-15 && f > 0.0 && f < 1.0);
    }

    /// The cosine test that skips the inverse sines decides exactly as the angles do: over
    /// points crowding both cones' edges (within ±2 km of them) and far from them, at LEO to
    /// beyond the umbra's apex, the fraction equals the one classified on a, b and c.
    #[test]
    fn the_cosine_shortcut_classifies_as_the_angles_do() {
        let by_angles = |r: &Vector3<f64>, r_sun: &Vector3<f64>| {
            let to_sun = r_sun - r;
            let (d_sun, d_earth) = (to_sun.norm(), r.norm());
            let a = (R_SUN / d_sun).asin();
            let b = (R_EARTH / d_earth).asin();
            let c = (-r.dot(&to_sun) / (d_sun * d_earth))
                .clamp(-1.0, 1.0)
                .acos();
            if c >= a + b {
                1.0
            } else if c <= b - a {
                0.0
            } else if c <= a - b {
                1.0 - (b * b) / (a * a)
            } else {
                1.0 - disc_overlap(a, b, c) / (std::f64::consts::PI * a * a)
            }
        };
        let (mut n, mut edges) = (0, 0);
        for along in [-6.9e6, -7.2e6, -4.2e7, -1.2e9, -3e9, 2e6] {
            // the two cones' radii at this distance behind the Earth, m
            let d = AU - along;
            let umbra = R_EARTH + along.abs() * (R_EARTH - R_SUN) / d;
            let penumbra = R_EARTH + along.abs() * (R_EARTH + R_SUN) / d;
            for k in -400..=400 {
                for edge in [umbra, penumbra, 0.5 * R_EARTH, 3.0 * R_EARTH] {
                    let rho = edge + k as f64 * 5.0;
                    if rho < 0.0 {
                        continue;
                    }
                    let r = Vector3::new(along, rho * 0.6, rho * 0.8);
                    if r.norm() <= R_EARTH {
                        continue;
                    }
                    let (fast, slow) = (shadow_conical(&r, &SUN), by_angles(&r, &SUN));
                    assert!(
                        (fast - slow).abs() < 1e-12,
                        "{along} {rho}: {fast} vs {slow}"
                    );
                    n += 1;
                    edges += usize::from(slow > 0.0 && slow < 1.0);
                }
            }
        }
        assert!(
            n > 10_000 && edges > 500,
            "{n} points, {edges} in the penumbra"
        );
    }

    /// The umbra and penumbra are cones tangent to both spheres: the umbra's half-angle is
    /// asin((R☉ − R⊕)/D) with its apex R⊕/sin α behind the Earth's centre, the penumbra's
    /// asin((R☉ + R⊕)/D) with its apex R⊕/sin α sunward of it. On those surfaces a line from the
    /// vehicle grazes both limbs, so the fraction is exactly 0 and 1 there.
    #[test]
    fn the_edges_are_the_analytic_cones() {
        let d = AU;
        let alpha_u = ((R_SUN - R_EARTH) / d).asin();
        let alpha_p = ((R_SUN + R_EARTH) / d).asin();
        let apex_u = R_EARTH / alpha_u.sin();
        let apex_p = R_EARTH / alpha_p.sin();
        for x in [7e6, 1e7, 4.2e7, 3.8e8] {
            // points on the generators: the umbra's from its apex (−apex_u, 0) at angle alpha_u,
            // the penumbra's from (apex_p, 0) at alpha_p, parametrised by the axial coordinate −x
            let y_u = (apex_u - x) * alpha_u.tan();
            let y_p = (apex_p + x) * alpha_p.tan();
            let at = |y: f64| shadow_conical(&Vector3::new(-x, y, 0.0), &Vector3::new(d, 0.0, 0.0));
            let eps = 1e-6 * y_p;
            assert_eq!(at(y_u - eps), 0.0, "inside the umbra at {x}");
            assert!(
                at(y_u + eps) > 0.0 && at(y_u + eps) < 1e-5,
                "just outside the umbra at {x}: {}",
                at(y_u + eps)
            );
            assert!(
                at(y_p - eps) < 1.0 && at(y_p - eps) > 1.0 - 1e-5,
                "just inside the penumbra at {x}: {}",
                at(y_p - eps)
            );
            assert_eq!(at(y_p + eps), 1.0, "outside the penumbra at {x}");
            // and it rises monotonically and continuously across the penumbra
            let mut last = 0.0;
            for k in 0..=2000 {
                let f = at(y_u + (y_p - y_u) * k as f64 / 2000.0);
                assert!(f >= last && f - last < 5e-3, "step {k}: {last} to {f}");
                last = f;
            }
            assert!(last == 1.0 || last > 1.0 - 1e-9);
        }
    }

    #[test]
    fn the_segment_series_meets_the_closed_form() {
        for phi in [0.499_999_999f64, 0.3, 0.1] {
            let exact = phi - phi.sin();
            // at 0.5 the subtraction still keeps 13 digits; the series is checked against it there
            assert!(
                (segment_g(phi) / exact - 1.0).abs() < 1e-12 * (0.5 / phi).powi(3),
                "{phi}"
            );
        }
        assert!((segment_g(0.5) / (0.5 - 0.5f64.sin()) - 1.0).abs() < 1e-13);
        assert!(
            (segment_g(1e-3) / (1e-9 / 6.0 * (1.0 - 1e-6 / 20.0 + 1e-12 / 840.0)) - 1.0).abs()
                < 1e-15
        );
    }

    /// The overlap of two discs against a count on a grid over the smaller one.
    #[test]
    fn the_overlap_formula_against_a_numerical_integration() {
        for (a, b, c) in [
            (1.0, 1.0, 1.0),
            (1.0, 3.0, 2.5),
            (0.27, 70.0, 70.1),
            (2.0, 0.5, 1.9),
            (1.0, 1.5, 0.6),
        ] {
            let (small, big, small_at_origin) = if a <= b { (a, b, true) } else { (b, a, false) };
            let n = 1500;
            let h = 2.0 * small / n as f64;
            let mut count = 0usize;
            for i in 0..n {
                for j in 0..n {
                    let x = -small + (i as f64 + 0.5) * h;
                    let y = -small + (j as f64 + 0.5) * h;
                    if x * x + y * y <= small * small && (x - c) * (x - c) + y * y <= big * big {
                        count += 1;
                    }
                }
            }
            let numeric = count as f64 * h * h;
            let exact = if small_at_origin {
                disc_overlap(a, b, c)
            } else {
                disc_overlap(b, a, c)
            };
            // the grid's error is of its boundary cells, ~ perimeter × h
            let tolerance = 4.0 * std::f64::consts::PI * small * h;
            assert!(
                (numeric - exact).abs() < tolerance,
                "a {a} b {b} c {c}: {numeric} against {exact}"
            );
            // the same area either way round, to rounding
            assert!(
                (disc_overlap(a, b, c) / disc_overlap(b, a, c) - 1.0).abs() < 1e-13,
                "a {a} b {b} c {c}"
            );
        }
    }

    /// The lit fraction in true 3-D geometry: rays from the vehicle to points spread uniformly
    /// over the Sun's disc (its great-circle cross-section, 400 × 400), each lit unless it meets
    /// the Earth's sphere. The planar overlap of the discs differs from it by the curvature of
    /// the Earth's limb across the Sun (sagitta a²/2 against b's: at most ~1e-3 of the flux in
    /// a low orbit, less higher up) and the grid's by a few 1e-4: measured 6.2e-4 at worst.
    #[test]
    fn the_conical_fraction_against_rays_to_the_sun_s_disc() {
        let sun = Vector3::new(AU, 0.0, 0.0);
        let lit_by_rays = |r: &Vector3<f64>| {
            let (n, mut lit, mut all) = (400, 0usize, 0usize);
            for i in 0..n {
                for j in 0..n {
                    let (y, z) = (
                        -1.0 + (2 * i + 1) as f64 / n as f64,
                        -1.0 + (2 * j + 1) as f64 / n as f64,
                    );
                    if y * y + z * z > 1.0 {
                        continue;
                    }
                    all += 1;
                    let d = (sun + Vector3::new(0.0, y, z) * R_SUN - r).normalize();
                    // the ray r + s d meets the sphere |x| = R⊕ for some s > 0?
                    let b = r.dot(&d);
                    let disc = b * b - (r.norm_squared() - R_EARTH * R_EARTH);
                    if !(disc > 0.0 && -b - disc.sqrt() > 0.0) {
                        lit += 1;
                    }
                }
            }
            lit as f64 / all as f64
        };
        let mut worst = 0.0f64;
        for x in [6.9e6, 4.2e7] {
            let alpha_u = ((R_SUN - R_EARTH) / AU).asin();
            let alpha_p = ((R_SUN + R_EARTH) / AU).asin();
            let y_u = (R_EARTH / alpha_u.sin() - x) * alpha_u.tan();
            let y_p = (R_EARTH / alpha_p.sin() + x) * alpha_p.tan();
            for k in 1..10 {
                let r = Vector3::new(-x, y_u + (y_p - y_u) * k as f64 / 10.0, 0.0);
                let (ours, rays) = (shadow_conical(&r, &sun), lit_by_rays(&r));
                worst = worst.max((ours - rays).abs());
                assert!(
                    (ours - rays).abs() < 2e-3,
                    "{x} m, {k}/10 across: {ours} against {rays} by rays"
                );
            }
        }
        println!("conical against rays: worst {worst:.1e}");
        assert!(worst > 0.0);
    }
}

//! IGRF-14 (environment/magnetic.rs): B is minus the gradient of its potential, has no
//! divergence (the series is harmonic), and reduces to the dipole formula at degree 1.
//! tests/validation/test_igrf.py compares it with an independent implementation (ppigrf).

use impulso_core::environment::legendre::tri;
use impulso_core::environment::magnetic::{Igrf, MagneticField, IGRF_RADIUS};
use nalgebra::{Matrix3, Vector3};

fn points() -> Vec<Vector3<f64>> {
    let at = |r: f64, lat: f64, lon: f64| {
        let (sp, cp) = f64::to_radians(lat).sin_cos();
        let (sl, cl) = f64::to_radians(lon).sin_cos();
        Vector3::new(r * cp * cl, r * cp * sl, r * sp)
    };
    vec![
        Vector3::new(0.0, 0.0, 6.8e6),
        Vector3::new(0.0, 0.0, -6.378e6),
        at(6.9e6, 89.99999, 40.0),
        at(6.9e6, 45.0, -70.0),
        at(6.378e6, 0.0, 0.0),
        at(7.2e6, -33.0, 151.0),
        at(4.2e7, 10.0, 100.0),
    ]
}

/// ∂Bᵢ/∂xⱼ by central differences, h = 10 m (truncation (13h/r)² ≈ 4e-10 of it; B rounds at
/// ~1e-15 of |B| ≈ 5e-5 T, 3e-21 T/m after the difference).
fn jacobian(field: &MagneticField, r: &Vector3<f64>) -> Matrix3<f64> {
    let h = 10.0;
    let mut j = Matrix3::zeros();
    for k in 0..3 {
        let mut e = Vector3::zeros();
        e[k] = h;
        j.set_column(
            k,
            &((field.b_itrf(&(r + e)) - field.b_itrf(&(r - e))) / (2.0 * h)),
        );
    }
    j
}

/// div B = 0 and curl B = 0 (the Jacobian symmetric) to 1e-8 of the Jacobian, poles included,
/// in three epochs (before 2000 the model stops at degree 10; 2027 follows the secular variation).
#[test]
fn b_has_no_divergence_and_no_curl() {
    for year in [1965.0, 2020.5, 2027.25] {
        let field = Igrf::igrf14().at_year(year).unwrap();
        for r in points() {
            let j = jacobian(&field, &r);
            let scale = j.norm();
            assert!(
                j.trace().abs() < 1e-8 * scale,
                "{year} at {r}: div B = {:e} of {scale:e}",
                j.trace()
            );
            assert!(
                (j - j.transpose()).abs().max() < 1e-8 * scale,
                "{year} at {r}: curl B"
            );
        }
    }
}

/// B = −∇V by central differences of the potential: h = 10 m, V ≈ a|B| ≈ 200 T·m rounds at a
/// few ε|V|, ~2e-10 of |B| after the difference, and the truncation (13h/r)²/6 ≈ 7e-11 of it:
/// within 1e-9 of |B|.
#[test]
fn b_is_minus_the_gradient_of_the_potential() {
    let field = Igrf::igrf14().at_year(2024.0).unwrap();
    let h = 10.0;
    for r in points() {
        let b = field.b_itrf(&r);
        let mut fd = Vector3::zeros();
        for k in 0..3 {
            let mut e = Vector3::zeros();
            e[k] = h;
            fd[k] = -(field.potential(&(r + e)) - field.potential(&(r - e))) / (2.0 * h);
        }
        assert!((b - fd).norm() < 1e-9 * b.norm(), "at {r}: {b} vs {fd}");
    }
}

/// Degree 1 is the dipole `B = a³/r³ (3 (m·r̂) r̂ − m)`, m = (g₁¹, h₁¹, g₁⁰) (V = a³ m·r/r³), to
/// rounding; far out (geostationary radius, where degree n falls as (a/r)ⁿ⁺²) it is the field
/// to within 10%.
#[test]
fn degree_one_is_the_dipole() {
    let full = Igrf::igrf14().at_year(2020.0).unwrap();
    let (g10, _) = full.coefficient(1, 0);
    let (g11, h11) = full.coefficient(1, 1);
    let (mut g, mut h) = ([0.0; 3], [0.0; 3]);
    (g[tri(1, 0)], g[tri(1, 1)], h[tri(1, 1)]) = (g10, g11, h11);
    let dipole = MagneticField::from_schmidt(1, &g, &h).unwrap();
    let m = Vector3::new(g11, h11, g10) * 1e-9;
    for r in points() {
        let u = r.normalize();
        let expect = (IGRF_RADIUS / r.norm()).powi(3) * (3.0 * m.dot(&u) * u - m);
        let got = dipole.b_itrf(&r);
        assert!(
            (got - expect).norm() < 1e-14 * expect.norm(),
            "at {r}: {got} vs {expect}"
        );
    }
    let r = Vector3::new(4.2e7, 0.0, 0.0);
    let (b, bd) = (full.b_itrf(&r), dipole.b_itrf(&r));
    assert!((b - bd).norm() < 0.1 * bd.norm(), "{b} vs {bd}");
}

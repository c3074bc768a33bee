//! The spherical-harmonic gravity field (environment/gravity_field.rs) against the zonal
//! closed forms of gravity.rs, its own potential's gradient, a brute-force Legendre sum, and
//! the gravity-gradient torque of torques.rs.

use impulso_core::environment::gravity_field::{
    gradient_point_mass_j2, torque_of_gradient, GravityField,
};
use impulso_core::environment::legendre::tri;
use impulso_core::gravity::{accel_point_mass, accel_zonal, Gravity, J2};
use impulso_core::torques::torque_gravity_gradient;
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

fn at(r: f64, lat_deg: f64, lon_deg: f64) -> Vector3<f64> {
    let (sp, cp) = lat_deg.to_radians().sin_cos();
    let (sl, cl) = lon_deg.to_radians().sin_cos();
    Vector3::new(r * cp * cl, r * cp * sl, r * sp)
}

/// Points at LEO heights and at the surface, on and next to both poles, on the equator.
fn points(r: f64) -> Vec<Vector3<f64>> {
    let mut p = vec![Vector3::new(0.0, 0.0, r), Vector3::new(0.0, 0.0, -r)];
    for (lat, lon) in [
        (89.9999, 17.0),
        (-89.9999, -120.0),
        (89.0, 200.0),
        (45.0, 33.3),
        (0.0, 0.0),
        (0.0, 97.0),
        (-30.0, -75.0),
        (-67.0, 311.0),
    ] {
        p.push(at(r, lat, lon));
    }
    p
}

/// Jₙ = −√(2n+1) C̄ₙ₀ of the shipped field.
fn zonal_js(field: &GravityField) -> [f64; 5] {
    let mut j = [0.0; 5];
    for (k, jn) in j.iter_mut().enumerate() {
        let n = k + 2;
        *jn = -((2 * n + 1) as f64).sqrt() * field.coefficient(n, 0).0;
    }
    j
}

/// The order-0 truncations are gravity.rs's zonal model with Jₙ = −√(2n+1) C̄ₙ₀, to rounding
/// of the total (10 ε |a| covers the sums' few roundings; J6 alone is ~10⁻⁶ of |a|).
#[test]
fn the_zonal_truncations_are_the_zonal_model() {
    let full = GravityField::named("egm2008", 6, 0).unwrap();
    let j = zonal_js(&full);
    assert!(
        (j[0] - full.j2()).abs() < 1e-18 && (full.j2() - 1.082_626_2e-3).abs() < 1e-9,
        "{}",
        full.j2()
    );
    for n in 2..=6 {
        let field = GravityField::named("egm2008", n, 0).unwrap();
        for r in points(6.9e6).into_iter().chain(points(field.radius())) {
            let expect = accel_point_mass(field.gm(), &r)
                + accel_zonal(field.gm(), field.radius(), &j, n, &r);
            let got = field.accel(&r);
            assert!(
                (got - expect).norm() < 10.0 * f64::EPSILON * expect.norm(),
                "degree {n} at {r}: {got} vs {expect}, {:e}",
                (got - expect).norm()
            );
        }
    }
}

/// a = −∇Φ by central differences at degree and order 120, on the surface (where the highest
/// degrees count most) and at 300 km, poles included. With h = 10 m the differences' rounding
/// is a few ε|Φ|/2h ≈ 7e-10 m/s² (Φ ≈ 6e7 J/kg) and their truncation h²μ/r⁴ ≈ 2e-11 m/s²
/// (the central term; (nh/r)²/6 ≈ 6e-9 of the degree-n terms): 5e-9 m/s² bounds both, and the
/// test checks that degrees 101..120 alone are far above it.
#[test]
fn the_acceleration_is_minus_the_gradient_of_the_potential_at_degree_120() {
    let field = GravityField::named("egm2008", 120, 120).unwrap();
    let low = GravityField::named("egm2008", 100, 100).unwrap();
    let h = 10.0;
    let tol = 5e-9;
    let mut high_degrees = 0.0f64;
    for r in points(field.radius())
        .into_iter()
        .chain(points(field.radius() + 300e3))
    {
        let a = field.accel(&r);
        let mut fd = Vector3::zeros();
        for k in 0..3 {
            let mut e = Vector3::zeros();
            e[k] = h;
            fd[k] = -(field.potential(&(r + e)) - field.potential(&(r - e))) / (2.0 * h);
        }
        assert!(
            (a - fd).norm() < tol,
            "at {r}: {a} vs {fd}: {:e}",
            (a - fd).norm()
        );
        high_degrees = high_degrees.max((a - low.accel(&r)).norm());
    }
    assert!(
        high_degrees > 100.0 * tol,
        "degrees 101..120 give at most {high_degrees:e} m/s²"
    );
}

/// Φ against a direct sum of unnormalised Legendre functions, Pₙₘ(t) = (1 − t²)^{m/2} dᵐPₙ/dtᵐ
/// with Pₙ from its explicit polynomial, and trigonometric functions of the longitude, at
/// degree and order 20. The non-central parts agree to 1e-6 J/kg (the engine's Φ ≈ 6e7 J/kg
/// rounds at ~1e-8; the direct sum's cancellations at degree 20 lose ~1e-14 of ~3e4); one
/// degree-20 coefficient alone is worth ~1 J/kg.
#[test]
fn the_potential_is_the_direct_legendre_sum_at_degree_20() {
    let n_max = 20;
    let field = GravityField::named("egm2008", n_max, n_max).unwrap();
    let (c, s) = coefficients(n_max);
    let factorial = |k: usize| (1..=k).fold(1.0f64, |p, i| p * i as f64);
    let binomial = |n: usize, k: usize| factorial(n) / (factorial(k) * factorial(n - k));
    let legendre = |n: usize, m: usize, t: f64| {
        // dᵐ/dtᵐ of 2⁻ⁿ Σₖ (−1)ᵏ C(n,k) C(2n−2k,n) t^{n−2k}
        let mut d = 0.0;
        for k in 0..=n / 2 {
            let p = n - 2 * k;
            if p < m {
                continue;
            }
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            d += sign * binomial(n, k) * binomial(2 * n - 2 * k, n) * factorial(p)
                / factorial(p - m)
                * t.powi((p - m) as i32);
        }
        d / 2f64.powi(n as i32) * (1.0 - t * t).powf(m as f64 / 2.0)
    };
    for (lat, lon, r) in [
        (37.0, -122.0, 6.9e6),
        (-12.5, 140.0, 7.2e6),
        (71.0, 5.0, 6.5e6),
        (3.0, 250.0, 6.378e6),
    ] {
        let (t, lambda) = (f64::sin(f64::to_radians(lat)), f64::to_radians(lon));
        let mut sum = 0.0;
        for n in 1..=n_max {
            for m in 0..=n {
                let norm =
                    ((if m == 0 { 1.0 } else { 2.0 }) * (2 * n + 1) as f64 * factorial(n - m)
                        / factorial(n + m))
                    .sqrt();
                let (sm, cm) = (m as f64 * lambda).sin_cos();
                sum += (field.radius() / r).powi(n as i32)
                    * norm
                    * legendre(n, m, t)
                    * (c[tri(n, m)] * cm + s[tri(n, m)] * sm);
            }
        }
        let expect = -field.gm() / r * sum;
        let point = at(r, lat, lon);
        let got = field.potential(&point) + field.gm() / point.norm();
        assert!(
            (got - expect).abs() < 1e-6,
            "at {lat}°, {lon}°: {got} vs {expect}: {:e}",
            got - expect
        );
    }
}

/// The shipped coefficients through the field's public reading of them.
fn coefficients(n_max: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut c, mut s) = (
        vec![0.0; tri(n_max, n_max) + 1],
        vec![0.0; tri(n_max, n_max) + 1],
    );
    let field = GravityField::named("egm2008", n_max, n_max).unwrap();
    for n in 0..=n_max {
        for m in 0..=n {
            (c[tri(n, m)], s[tri(n, m)]) = field.coefficient(n, m);
        }
    }
    (c, s)
}

/// `accel_beyond_j2` plus gravity.rs's point mass and J2 (with the field's GM, R, J2) is the
/// whole field, to rounding of the total.
#[test]
fn beyond_j2_plus_the_closed_form_is_the_whole_field() {
    for (degree, order) in [(2, 2), (20, 20), (70, 30), (120, 120)] {
        let field = GravityField::named("egm2008", degree, order).unwrap();
        let j2 = J2::new(field.gm(), field.radius(), field.j2());
        for r in points(6.8e6).into_iter().chain(points(4.2e7)) {
            let (inv_r, inv_r2) = (1.0 / r.norm(), 1.0 / r.norm_squared());
            let got = field.accel_beyond_j2(&r) + j2.accel(&r, inv_r, inv_r2);
            let expect = field.accel(&r);
            assert!(
                (got - expect).norm() < 10.0 * f64::EPSILON * expect.norm(),
                "{degree}x{order} at {r}: {:e}",
                (got - expect).norm()
            );
        }
    }
}

/// The closed-form gradient against central differences (h = 1 m: rounding ε|a|/h ≈ 2e-15,
/// truncation h²μ/r⁵ ≈ 1e-20, both under 1e-13 1/s²; J2's share of the gradient is ~3e-9)
/// of gravity.rs's point mass + J2, about a tilted pole (the J2 model turned to it) and about z.
#[test]
fn the_gradient_is_the_derivative_of_the_point_mass_and_j2() {
    let (mu, radius, j2) = (3.986004418e14, 6378137.0, 1.08262668e-3);
    let model = J2::new(mu, radius, j2);
    for pole in [Vector3::z(), Vector3::new(0.3, -0.2, 0.9).normalize()] {
        // q turns the pole onto z, where gravity.rs's J2 lies.
        let q =
            Rotation3::rotation_between(&pole, &Vector3::z()).unwrap_or_else(Rotation3::identity);
        let accel = |r: &Vector3<f64>| {
            let rq = q * r;
            q.inverse() * model.accel(&rq, 1.0 / rq.norm(), 1.0 / rq.norm_squared())
        };
        for r in [
            Vector3::new(6.9e6, 1.0e6, -0.4e6),
            Vector3::new(-1.0e6, 2.0e6, 6.6e6),
            pole * 7.0e6,
            Vector3::new(0.1e6, 0.0, -7.1e6),
        ] {
            let g = gradient_point_mass_j2(mu, radius, j2, &pole, &r);
            let h = 1.0;
            let mut fd = Matrix3::zeros();
            for j in 0..3 {
                let mut e = Vector3::zeros();
                e[j] = h;
                fd.set_column(j, &((accel(&(r + e)) - accel(&(r - e))) / (2.0 * h)));
            }
            assert!(
                (g - fd).abs().max() < 1e-13,
                "pole {pole} at {r}:\n{g}\nvs\n{fd}"
            );
            assert!((g - g.transpose()).abs().max() < 1e-22 && g.trace().abs() < 1e-20);
        }
    }
}

/// For the point mass the torque of the gradient is torques.rs's `3μ/r⁵ r × (I r)`.
#[test]
fn the_torque_of_the_point_mass_gradient_is_the_classic_one() {
    let mu = 3.986004418e14;
    let inertia = Matrix3::new(0.05, 0.001, -0.003, 0.001, 0.04, 0.002, -0.003, 0.002, 0.02);
    let turn = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(1.0, 2.0, 3.0)), 0.7);
    let inertia_turned = turn * inertia * turn.inverse();
    for r in [
        Vector3::new(6.9e6, -1.2e6, 0.4e6),
        Vector3::new(0.0, 0.0, 7.0e6),
        Vector3::new(-3e6, 5e6, 4e6),
    ] {
        for i in [inertia, inertia_turned] {
            let g = gradient_point_mass_j2(mu, 6378137.0, 0.0, &Vector3::z(), &r);
            let got = torque_of_gradient(&g, &i);
            let expect = torque_gravity_gradient(mu, &r, &i);
            let scale = 3.0 * mu / r.norm().powi(3) * i.norm();
            assert!((got - expect).norm() < 1e-14 * scale, "{got} vs {expect}");
            assert!(expect.norm() > 1e-3 * scale, "a torque to compare");
        }
    }
}

/// The same at full relative precision: a synthetic field of coefficients of order one and no
/// central term (C̄₀₀ = 0), so that every degree and order weighs alike, to degree 120, by the
/// fourth-order central difference. With h = 30 m its truncation is (nh/r)⁴/30 ≈ 3e-15 of the
/// gradient; the potential's rounding (its random-signed terms cancel to ~1e-15 of their
/// sum) gives ≲ 5e-10 of |a| after the difference: 3e-9 of |a| catches an error of 1e-6 in the
/// functions of any one order (~1e-8 of |a|).
#[test]
fn a_field_without_central_term_is_minus_the_gradient_of_its_potential() {
    let n = 120;
    // Values in [−1, 1] of no pattern the recursions could share: sin of k times an irrational.
    let size = tri(n, n) + 1;
    let c: Vec<f64> = (0..size)
        .map(|k| {
            if k == 0 {
                0.0
            } else {
                (k as f64 * 1.618_033_988_75).sin()
            }
        })
        .collect();
    // Not Euler's number: an arbitrary multiplier that spreads the test coefficients (changing
    // it to `consts::E` would change the field the test checks).
    #[allow(clippy::approx_constant)]
    let s: Vec<f64> = (0..size)
        .map(|k| {
            if (0..=n).any(|d| tri(d, 0) == k) {
                0.0
            } else {
                (k as f64 * 2.718_281_828_46).cos()
            }
        })
        .collect();
    let field = GravityField::from_normalised(3.986004415e14, 6378136.3, n, n, &c, &s).unwrap();
    let h = 30.0;
    let mut worst = 0.0f64;
    for r in points(field.radius() * 1.02) {
        let a = field.accel(&r);
        let mut fd = Vector3::zeros();
        for k in 0..3 {
            let mut e = Vector3::zeros();
            e[k] = h;
            let u = |x: Vector3<f64>| field.potential(&x);
            fd[k] = -(8.0 * (u(r + e) - u(r - e)) - (u(r + 2.0 * e) - u(r - 2.0 * e))) / (12.0 * h);
        }
        worst = worst.max((a - fd).norm() / a.norm());
    }
    assert!(worst < 3e-9, "{worst:e} of |a|");
}

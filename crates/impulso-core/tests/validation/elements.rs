//! Orbital elements: round trips, and the degenerate cases (docs/conventions.md, "Orbital elements").

use impulso_core::constants::MU_EARTH;
use impulso_core::elements::{from_state, to_state, Conic};
use std::f64::consts::{PI, TAU};

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

#[test]
fn elements_round_trip_generic() {
    for &(a, e, i, raan, argp, nu) in &[
        (7.0e6, 0.01, 0.9, 1.0, 2.0, 3.0),
        (2.6e7, 0.7, 1.1, 4.0, 0.3, 5.9),
        (8.0e6, 0.2, 3.0, 0.1, 6.0, 0.4),
        (-2.0e7, 1.5, 0.5, 2.0, 1.0, 0.3),
    ] {
        let (r, v) = to_state(MU_EARTH, a, e, i, raan, argp, nu).unwrap();
        let el = from_state(MU_EARTH, &r, &v);
        assert!(
            ((el.a - a) / a).abs() < 1e-12 && (el.e - e).abs() < 1e-12 && (el.i - i).abs() < 1e-12
        );
        assert!(
            angle_diff(el.raan, raan) < 1e-10
                && angle_diff(el.argp, argp) < 1e-10
                && angle_diff(el.nu, nu) < 1e-10
        );
        assert_eq!(
            el.conic,
            if e < 1.0 {
                Conic::Elliptic
            } else {
                Conic::Hyperbolic
            }
        );
    }
}

#[test]
fn elements_circular_equatorial_report_true_longitude() {
    let (r, v) = to_state(MU_EARTH, 7.0e6, 0.0, 0.0, 0.0, 0.0, 1.234).unwrap();
    let el = from_state(MU_EARTH, &r, &v);
    assert!(el.circular && el.equatorial);
    assert_eq!((el.raan, el.argp), (0.0, 0.0));
    assert!(
        (el.arg_latitude - 1.234).abs() < 1e-12
            && (el.true_longitude - 1.234).abs() < 1e-12
            && (el.nu - 1.234).abs() < 1e-12
    );
    assert!((el.period - TAU * (7.0e6f64.powi(3) / MU_EARTH).sqrt()).abs() < 1e-9);
}

#[test]
fn elements_circular_inclined_report_argument_of_latitude() {
    let (r, v) = to_state(MU_EARTH, 7.0e6, 0.0, 0.9, 2.0, 0.0, 0.5).unwrap();
    let el = from_state(MU_EARTH, &r, &v);
    assert!(el.circular && !el.equatorial);
    assert!((el.raan - 2.0).abs() < 1e-12 && (el.arg_latitude - 0.5).abs() < 1e-12);
}

#[test]
fn elements_retrograde_equatorial_is_defined() {
    let (r, v) = to_state(MU_EARTH, 7.0e6, 0.1, PI, 0.0, 0.7, 0.2).unwrap();
    let el = from_state(MU_EARTH, &r, &v);
    assert!(el.equatorial && (el.i - PI).abs() < 1e-12);
    assert!(el.a.is_finite() && el.nu.is_finite() && el.argp.is_finite());
}

#[test]
fn elements_escape_is_reported_not_crashed() {
    // Parabolic speed: sqrt(2 mu / r).
    let r = nalgebra::Vector3::new(7.0e6, 0.0, 0.0);
    let v = nalgebra::Vector3::new(0.0, (2.0 * MU_EARTH / 7.0e6).sqrt(), 0.0);
    let el = from_state(MU_EARTH, &r, &v);
    assert_eq!(el.conic, Conic::Parabolic);
    assert!(el.period.is_nan() && el.apoapsis.is_infinite() && (el.periapsis - 7.0e6).abs() < 1e-3);
    let el = from_state(MU_EARTH, &r, &(v * 1.1));
    assert_eq!(el.conic, Conic::Hyperbolic);
    assert!(el.a < 0.0 && el.e > 1.0);
    assert!(to_state(MU_EARTH, 7e6, 1.0, 0.0, 0.0, 0.0, 0.0).is_err());
}

#[test]
fn elements_row_subset_matches_the_full_set() {
    use impulso_core::constants::MU_EARTH;
    use impulso_core::elements::{from_state, size_shape_tilt};
    use nalgebra::Vector3;
    for (r, v) in [
        (
            Vector3::new(7.0e6, 1.0e5, -3.0e5),
            Vector3::new(-100.0, 7.4e3, 1.2e3),
        ),
        (
            Vector3::new(-4.2e6, 5.1e6, 2.0e6),
            Vector3::new(-6.1e3, -3.0e3, 4.5e3),
        ),
        (
            Vector3::new(7.0e6, 0.0, 0.0),
            Vector3::new(0.0, 12.0e3, 0.0),
        ),
    ] {
        let full = from_state(MU_EARTH, &r, &v);
        let (a, e, i) = size_shape_tilt(MU_EARTH, &r, &v);
        assert_eq!((a, e), (full.a, full.e));
        // The same angle from an unnormalised h: equal to an ulp or two.
        assert!(
            (i - full.i).abs() <= 4.0 * f64::EPSILON * full.i.abs().max(1.0),
            "{i} vs {}",
            full.i
        );
    }
}

//! The mean semi-major axis (mean_elements.rs): the osculating a averaged over two revolutions
//! of the argument of latitude of the unforced zonal motion. Under zonal gravity alone the mean a
//! of Brouwer's theory is constant (Brouwer 1959, AJ 64): the averaged one must hold to well
//! under a metre over a day, where a first-order theory (Kozai's term) wanders by J2² a ≈ 8 m;
//! a burn moves it by the impulse's Δa, to within J2's first-order share of that.

use impulso_core::constants::{J_EARTH, MU_EARTH, R_EARTH};
use impulso_core::elements::to_state;
use impulso_core::mean_elements::mean_semi_major_axis;
use impulso_core::output::Table;
use impulso_core::spec::{FiringSpec, Problem};
use nalgebra::Vector3;

use crate::common::*;

const DAY: f64 = 86400.0;

/// An orbit of semi-major axis `a`, eccentricity `e` and inclination `i` under the zonal field
/// to `degree`, the body held along the velocity by its initial rate (no attitude to speak of).
fn zonal_orbit(
    a: f64,
    e: f64,
    i_deg: f64,
    degree: usize,
    firings: &[FiringSpec],
    duration: f64,
) -> Problem {
    let (r, v) = to_state(MU_EARTH, a, e, i_deg.to_radians(), 0.4, 1.1, 0.3).unwrap();
    let (r, v): ([f64; 3], [f64; 3]) = (r.into(), v.into());
    let mut p = thesis(&[]);
    p.thrusters = vec![central_thruster([1.0, 0.0, 0.0], 1.0, None)];
    p.firings = firings.to_vec();
    p.zonal_degree = degree;
    p.r_eci = r;
    p.v_eci = v;
    p.q_eci_from_b = q_lvlh(r, v, 0.0, 0.0, 0.0);
    let n = (MU_EARTH / Vector3::from(r).norm().powi(3)).sqrt();
    p.omega_b = [0.0, -n, 0.0];
    p.gravity_gradient = false;
    p.duration = duration;
    p.output_step = duration / 48.0;
    p.integrator = dop853(1e-12);
    p
}

fn mean_a_of_rows(t: &Table, degree: usize) -> Vec<f64> {
    (0..t.len())
        .map(|k| {
            let r = Vector3::new(col(t, "x_m")[k], col(t, "y_m")[k], col(t, "z_m")[k]);
            let v = Vector3::new(
                col(t, "vx_m_s")[k],
                col(t, "vy_m_s")[k],
                col(t, "vz_m_s")[k],
            );
            mean_semi_major_axis(MU_EARTH, R_EARTH, &J_EARTH, degree, &r, &v)
        })
        .collect()
}

fn spread(x: &[f64]) -> f64 {
    x.iter().cloned().fold(f64::MIN, f64::max) - x.iter().cloned().fold(f64::MAX, f64::min)
}

/// Over a day of J2 (and of J2..J6), on near-circular and eccentric low orbits, the mean a of
/// 49 rows holds to a millimetre, the bound of the filter's own RK4 over its window (1e-10 of a,
/// 0.7 mm; measured 0.02 to 0.13 mm), while the osculating one swings by kilometres. Kozai's
/// first-order mean, which this replaced, wandered by J2² a (metres) on such runs.
#[test]
fn closed_form_mean_semi_major_axis_holds_over_a_day_of_zonal_gravity() {
    for (a, e, i, degree) in [
        (R_EARTH + 500e3, 1e-4, 51.6, 2),
        (R_EARTH + 500e3, 1e-4, 97.4, 6),
        (R_EARTH + 800e3, 0.05, 63.4, 2),
        (R_EARTH + 400e3, 0.002, 28.5, 6),
    ] {
        let out = run(&zonal_orbit(a, e, i, degree, &[], DAY));
        let osc = col(&out.table, "a_m");
        let mean = mean_a_of_rows(&out.table, degree);
        assert!(spread(osc) > 1e3, "osculating spread {} m", spread(osc));
        eprintln!(
            "a {a:.0} m, e {e}, i {i}, J{degree}: osculating {:.0} m, mean {:.2e} m",
            spread(osc),
            spread(&mean)
        );
        assert!(mean.iter().all(|x| x.is_finite()));
        assert!(
            spread(&mean) < 1e-3,
            "a {a}, e {e}, i {i}, J{degree}: mean spread {} m",
            spread(&mean)
        );
    }
}

/// An along-track burn of Δv from a circular orbit raises the mean a by 2 a^{3/2} Δv/√μ to first
/// order in Δv; J2 changes that by a part of order J2 (a few metres here), and the burn's second
/// order in Δv is Δa·Δv/v ≈ 0.2 m: the tolerance is 3 J2 Δa. The osculating Δa is off by
/// kilometres a quarter revolution later.
#[test]
fn closed_form_mean_delta_a_matches_the_impulse_under_j2() {
    // 1 N on 5 kg for 5 s: Δv = 1 m/s.
    let burn = [FiringSpec {
        thruster: 0,
        start: 100.0,
        end: 105.0,
    }];
    let out = run(&zonal_orbit(
        R_EARTH + 500e3,
        1e-4,
        51.6,
        2,
        &burn,
        100.0 + 5700.0 / 4.0,
    ));
    let mean = mean_a_of_rows(&out.table, 2);
    let a0 = mean[0];
    let expected = 2.0 * a0.powf(1.5) * 1.0 / MU_EARTH.sqrt();
    let mean_da = mean[mean.len() - 1] - a0;
    let osc = col(&out.table, "a_m");
    let osc_da = osc[osc.len() - 1] - osc[0];
    assert!(
        (mean_da - expected).abs() < 3.0 * J_EARTH[0] * expected,
        "mean Δa {mean_da} m vs {expected} m"
    );
    assert!(
        (osc_da - expected).abs() > 1e3,
        "osculating Δa {osc_da} m is not far from {expected} m"
    );
    // Before and after the burn the mean holds: the rows before 100 s and after 105 s.
    let t = col(&out.table, "t_s");
    let before: Vec<f64> = (0..t.len())
        .filter(|&k| t[k] < 100.0)
        .map(|k| mean[k])
        .collect();
    let after: Vec<f64> = (0..t.len())
        .filter(|&k| t[k] > 105.0)
        .map(|k| mean[k])
        .collect();
    eprintln!("mean Δa {mean_da} m, expected {expected} m");
    assert!(
        spread(&before) < 1e-3 && spread(&after) < 1e-3,
        "{} {}",
        spread(&before),
        spread(&after)
    );
}

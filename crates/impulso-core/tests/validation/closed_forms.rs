//! Closed-form validation cases (docs/validation.md, "Closed-form cases").

use impulso_core::constants::{J_EARTH, MU_EARTH, R_EARTH};
use impulso_core::elements::{from_state, to_state};
use impulso_core::output::Table;
use impulso_core::spec::Problem;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use std::f64::consts::TAU;

use crate::common::*;

/// A torque-free body: no thrusters, no gravity gradient.
fn torque_free(inertia: [[f64; 3]; 3], omega_b: [f64; 3], duration: f64, rtol: f64) -> Problem {
    let mut p = thesis(&[]);
    p.thrusters.clear();
    p.gravity_gradient = false;
    p.inertia_b = inertia;
    p.omega_b = omega_b;
    p.duration = duration;
    p.output_step = 0.5;
    p.integrator = dop853(rtol);
    p
}

fn row_state(t: &Table, k: usize) -> (UnitQuaternion<f64>, Vector3<f64>) {
    let q = Quaternion::new(
        col(t, "qw")[k],
        col(t, "qx")[k],
        col(t, "qy")[k],
        col(t, "qz")[k],
    );
    let w = Vector3::new(
        col(t, "wx_rad_s")[k],
        col(t, "wy_rad_s")[k],
        col(t, "wz_rad_s")[k],
    );
    (UnitQuaternion::from_quaternion(q), w)
}

#[test]
fn closed_form_torque_free_axisymmetric_precession() {
    let (i1, i3) = (0.02, 0.035);
    let (w1, w3) = (0.05, 0.4);
    let out = run(&torque_free(diag(i1, i1, i3), [w1, 0.0, w3], 200.0, 1e-12));
    let t = &out.table;
    let lambda = (i3 - i1) / i1 * w3;
    let mut worst: f64 = 0.0;
    for (k, &time) in col(t, "t_s").iter().enumerate() {
        let (_, w) = row_state(t, k);
        let expect = Vector3::new(w1 * (lambda * time).cos(), w1 * (lambda * time).sin(), w3);
        worst = worst.max((w - expect).norm());
    }
    // rtol 1e-12 on rates of ~0.4 rad/s, over ~2000 steps: a few 1e-12·0.4·√2000.
    assert!(worst < 1e-9, "worst rate error {worst}");
}

#[test]
fn closed_form_torque_free_triaxial_conserves_energy_and_momentum() {
    let inertia = diag(0.03, 0.05, 0.07);
    // Near the intermediate axis: the motion tumbles, a hard case for the integrator.
    let out = run(&torque_free(inertia, [0.01, 0.5, 0.02], 300.0, 1e-12));
    let t = &out.table;
    let i_b = Matrix3::from(inertia);
    let (q0, w0) = row_state(t, 0);
    let energy0 = 0.5 * w0.dot(&(i_b * w0));
    let h0 = q0 * (i_b * w0);
    let mut worst_e: f64 = 0.0;
    let mut worst_h: f64 = 0.0;
    for k in 0..t.len() {
        let (q, w) = row_state(t, k);
        worst_e = worst_e.max((0.5 * w.dot(&(i_b * w)) - energy0).abs() / energy0);
        worst_h = worst_h.max((q * (i_b * w) - h0).norm() / h0.norm());
    }
    assert!(
        worst_e < 1e-9 && worst_h < 1e-9,
        "energy {worst_e:e}, momentum {worst_h:e}"
    );
    // It does tumble: the rate about y changes sign.
    assert!(col(t, "wy_rad_s").iter().any(|&w| w < 0.0));
}

/// Position on a Kepler orbit at time t from periapsis passage, by Newton on Kepler's equation.
fn kepler_position(a: f64, e: f64, i: f64, raan: f64, argp: f64, t: f64) -> Vector3<f64> {
    let n = (MU_EARTH / (a * a * a)).sqrt();
    let m = n * t;
    let mut ecc = m;
    for _ in 0..50 {
        ecc -= (ecc - e * ecc.sin() - m) / (1.0 - e * ecc.cos());
    }
    let nu =
        2.0 * ((1.0 + e).sqrt() * (ecc / 2.0).sin()).atan2((1.0 - e).sqrt() * (ecc / 2.0).cos());
    to_state(MU_EARTH, a, e, i, raan, argp, nu).unwrap().0
}

#[test]
fn closed_form_two_body_kepler_equation_and_invariants() {
    let (a, e, i, raan, argp) = (1.2e7, 0.3, 0.7, 1.1, 0.4);
    let (r, v) = to_state(MU_EARTH, a, e, i, raan, argp, 0.0).unwrap();
    let mut p = torque_free(diag(0.1, 0.1, 0.1), [0.0; 3], 0.0, 1e-12);
    p.r_eci = r.into();
    p.v_eci = v.into();
    let period = TAU * (a * a * a / MU_EARTH).sqrt();
    p.duration = period;
    p.output_step = period / 50.0;
    let out = run(&p);
    let t = &out.table;
    let el0 = from_state(MU_EARTH, &r, &v);
    let mut worst_pos: f64 = 0.0;
    let mut worst_inv: f64 = 0.0;
    for (k, &time) in col(t, "t_s").iter().enumerate() {
        let rk = Vector3::new(col(t, "x_m")[k], col(t, "y_m")[k], col(t, "z_m")[k]);
        let vk = Vector3::new(
            col(t, "vx_m_s")[k],
            col(t, "vy_m_s")[k],
            col(t, "vz_m_s")[k],
        );
        worst_pos = worst_pos.max((rk - kepler_position(a, e, i, raan, argp, time)).norm());
        let el = from_state(MU_EARTH, &rk, &vk);
        worst_inv = worst_inv
            .max(((el.energy - el0.energy) / el0.energy).abs())
            .max(((el.p - el0.p) / el0.p).abs());
    }
    // rtol 1e-12 on ~1e7 m over one orbit (and dense output between steps): ~1e-5·a·1e-12·steps.
    assert!(worst_pos < 1e-3, "worst position error {worst_pos} m");
    // Each accepted step may err by up to rtol; the invariants drift by at most steps·rtol.
    let bound = out.stats.steps as f64 * 1e-12;
    assert!(
        worst_inv < bound,
        "worst invariant drift {worst_inv:e} over {} steps",
        out.stats.steps
    );
}

/// Least-squares slope of an unwrapped angle against time.
fn slope(t: &[f64], angle: &[f64]) -> f64 {
    let mut un = angle.to_vec();
    for k in 1..un.len() {
        let mut d = un[k] - un[k - 1];
        while d > 180.0 {
            d -= 360.0;
        }
        while d < -180.0 {
            d += 360.0;
        }
        un[k] = un[k - 1] + d;
    }
    let n = t.len() as f64;
    let (mt, ma) = (t.iter().sum::<f64>() / n, un.iter().sum::<f64>() / n);
    let num: f64 = t.iter().zip(&un).map(|(x, y)| (x - mt) * (y - ma)).sum();
    let den: f64 = t.iter().map(|x| (x - mt) * (x - mt)).sum();
    num / den
}

#[test]
fn closed_form_j2_secular_drift_of_node_and_perigee() {
    let (a, e, i) = (7.2e6, 0.05, 51.6f64.to_radians());
    let (r, v) = to_state(MU_EARTH, a, e, i, 0.5, 1.0, 0.0).unwrap();
    let mut p = torque_free(diag(0.1, 0.1, 0.1), [0.0; 3], 3.0 * 86400.0, 1e-11);
    p.zonal_degree = 2;
    p.r_eci = r.into();
    p.v_eci = v.into();
    p.output_step = 60.0;
    let out = run(&p);
    let t = &out.table;
    let (mut raan, mut argp) = (Vec::new(), Vec::new());
    for k in 0..t.len() {
        let rk = Vector3::new(col(t, "x_m")[k], col(t, "y_m")[k], col(t, "z_m")[k]);
        let vk = Vector3::new(
            col(t, "vx_m_s")[k],
            col(t, "vy_m_s")[k],
            col(t, "vz_m_s")[k],
        );
        let el = from_state(MU_EARTH, &rk, &vk);
        raan.push(el.raan.to_degrees());
        argp.push(el.argp.to_degrees());
    }
    let n = (MU_EARTH / (a * a * a)).sqrt();
    let k = J_EARTH[0] * (R_EARTH / (a * (1.0 - e * e))).powi(2) * n;
    let raan_rate = (-1.5 * k * i.cos()).to_degrees();
    let argp_rate = (0.75 * k * (5.0 * i.cos().powi(2) - 1.0)).to_degrees();
    let ts = col(t, "t_s");
    let (got_raan, got_argp) = (slope(ts, &raan), slope(ts, &argp));
    // The formulas hold for mean elements to first order in J2: the osculating a differs from
    // the mean by O(J2) ~ 1e-3, and 3 days of short-period terms leave ~1% in a fitted slope.
    assert!(
        ((got_raan - raan_rate) / raan_rate).abs() < 0.01,
        "dΩ/dt {got_raan} vs {raan_rate} deg/s"
    );
    assert!(
        ((got_argp - argp_rate) / argp_rate).abs() < 0.03,
        "dω/dt {got_argp} vs {argp_rate} deg/s"
    );
}

/// A cube on a circular orbit spinning with LVLH, so that body x stays along-track.
fn along_track(altitude: f64, thrust: f64, mass: f64) -> Problem {
    let (r, v) = circular(altitude, 0.0, 0.0);
    let mut p = thesis(&[]);
    p.r_eci = r;
    p.v_eci = v;
    p.q_eci_from_b = q_lvlh(r, v, 0.0, 0.0, 0.0);
    p.omega_b = [0.0, -mean_motion(altitude), 0.0];
    p.mass = mass;
    p.gravity_gradient = false;
    p.thrusters = vec![central_thruster([1.0, 0.0, 0.0], thrust, None)];
    p
}

#[test]
fn closed_form_constant_along_track_thrust() {
    let (thrust, mass, duration) = (5e-4, 5.0, 1000.0);
    let mut p = along_track(500e3, thrust, mass);
    p.duration = duration;
    p.output_step = 10.0;
    p.firings = vec![impulso_core::spec::FiringSpec {
        thruster: 0,
        start: 0.0,
        end: duration,
    }];
    let out = run(&p);
    let a0 = R_EARTH + 500e3;
    // da/dt = 2 a^{3/2} f / √μ integrates to a^{-1/2} = a0^{-1/2} − f t / √μ.
    let f = thrust / mass;
    let a_expect = (a0.powf(-0.5) - f * duration / MU_EARTH.sqrt()).powi(-2);
    let da_expect = a_expect - a0;
    let da = last(&out.table, "a_m") - a0;
    // The osculating rate carries a relative O(e) ~ 2f/(n v) ≈ 3e-5 wobble.
    assert!(
        ((da - da_expect) / da_expect).abs() < 1e-4,
        "Δa {da} vs {da_expect}"
    );
}

#[test]
fn closed_form_impulsive_limit() {
    // The same 0.01 m/s along-track, delivered ever faster, converges on the impulsive Δa.
    let altitude = THESIS_ALTITUDE;
    let a0 = R_EARTH + altitude;
    let v0 = (MU_EARTH / a0).sqrt();
    let vf = v0 + 0.01;
    let da_impulsive = -MU_EARTH / (2.0 * (0.5 * vf * vf - MU_EARTH / a0)) - a0;
    let mut errors = Vec::new();
    for &burn in &[100.0, 10.0, 1.0, 0.1] {
        let mut p = along_track(altitude, 0.01 * 5.0 / burn, 5.0);
        p.duration = burn + 1.0;
        p.output_step = p.duration;
        p.firings = vec![impulso_core::spec::FiringSpec {
            thruster: 0,
            start: 0.0,
            end: burn,
        }];
        p.integrator = dop853(1e-12);
        let out = run(&p);
        errors.push((last(&out.table, "a_m") - a0 - da_impulsive).abs());
    }
    for w in errors.windows(2) {
        assert!(w[1] < w[0] || w[1] < 1e-6, "not converging: {errors:?}");
    }
    assert!(
        *errors.last().unwrap() < 2e-5 * da_impulsive,
        "{errors:?} of {da_impulsive}"
    );
}

#[test]
fn closed_form_gravity_gradient_pitch_libration() {
    let altitude = 500e3;
    let (ix, iy, iz) = (0.05, 0.04, 0.02);
    let n = mean_motion(altitude);
    let (r, v) = circular(altitude, 0.0, 0.0);
    let mut p = thesis(&[]);
    p.thrusters.clear();
    p.r_eci = r;
    p.v_eci = v;
    p.inertia_b = diag(ix, iy, iz);
    let pitch0 = 0.01;
    p.q_eci_from_b = q_lvlh(r, v, 0.0, pitch0, 0.0);
    p.omega_b = [0.0, -n, 0.0];
    let omega_p = n * (3.0 * (ix - iz) / iy).sqrt();
    let period = TAU / omega_p;
    p.duration = 3.0 * period;
    p.output_step = 1.0;
    p.integrator = dop853(1e-11);
    let out = run(&p);
    let t = &out.table;
    let (ts, pitch) = (col(t, "t_s"), col(t, "pitch_deg"));
    // Upward zero crossings, linearly interpolated.
    let mut crossings = Vec::new();
    for k in 1..ts.len() {
        if pitch[k - 1] < 0.0 && pitch[k] >= 0.0 {
            crossings.push(
                ts[k - 1] + (ts[k] - ts[k - 1]) * (-pitch[k - 1]) / (pitch[k] - pitch[k - 1]),
            );
        }
    }
    assert!(crossings.len() >= 2, "{crossings:?}");
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // Small-angle theory: τ ∝ sin 2θ, so the finite amplitude lengthens the period by θ0²/4 ≈ 2.5e-5.
    assert!(
        ((measured - period) / period).abs() < 1e-4,
        "period {measured} vs {period}"
    );
    let amplitude = pitch.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
    assert!((amplitude - pitch0.to_degrees()).abs() < 1e-3 * pitch0.to_degrees());
    // Pitch does not leak into roll or yaw.
    assert!(col(t, "roll_deg").iter().all(|x| x.abs() < 1e-8));
}

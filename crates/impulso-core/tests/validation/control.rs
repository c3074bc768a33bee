//! Closed-loop attitude control (docs/control.md): a 3U CubeSat with the cube8 thrusters of
//! 10 mN, Isp 60 s, at 10 Hz, detumbling and holding LVLH.

use impulso_core::constants::G0;
use impulso_core::control::{ControlSpec, ModeKind, ModeSpec, TargetFrame};
use impulso_core::spec::Problem;
use impulso_core::thrusters::cube8;

use crate::common::*;

pub const THRUST: f64 = 0.01;
pub const ISP: f64 = 60.0;
pub const SIZE: [f64; 3] = [0.1, 0.1, 0.34];

pub fn mode(start: f64, mode: ModeKind) -> ModeSpec {
    ModeSpec::new(start, mode)
}

pub fn cubesat_3u(omega_b: [f64; 3], duration: f64, control: ControlSpec) -> Problem {
    let (r, v) = circular(500e3, 51.6f64.to_radians(), 0.0);
    let mut p = thesis(&[]);
    p.mass = 4.0;
    p.inertia_b = box_inertia(4.0, SIZE);
    p.thrusters = cube8(SIZE, THRUST, Some(ISP));
    p.zonal_degree = 2;
    p.r_eci = r;
    p.v_eci = v;
    p.q_eci_from_b = q_lvlh(r, v, 0.0, 0.0, 0.0);
    p.omega_b = omega_b;
    p.duration = duration;
    p.output_step = 1.0;
    p.control = Some(control);
    p
}

pub fn control(min_on_time: f64, natural_frequency: f64, modes: Vec<ModeSpec>) -> ControlSpec {
    ControlSpec {
        period: 0.1,
        natural_frequency,
        damping: 0.9,
        min_on_time,
        modes,
        ..Default::default()
    }
}

fn rates_at_end(out: &impulso_core::Output) -> [f64; 3] {
    [
        last(&out.table, "wx_rad_s"),
        last(&out.table, "wy_rad_s"),
        last(&out.table, "wz_rad_s"),
    ]
}

/// With ideal valves the rate decays without a floor: from 10°/s per axis to below 0.01°/s.
#[test]
fn control_detumbles_from_ten_degrees_a_second() {
    let w0 = 10f64.to_radians();
    let out = run(&cubesat_3u(
        [w0, -w0, w0],
        60.0,
        control(0.0, 1.0, vec![mode(0.0, ModeKind::Detumble)]),
    ));
    let w = rates_at_end(&out);
    let norm = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
        .sqrt()
        .to_degrees();
    assert!(norm < 0.01, "final rate {norm} deg/s");
}

/// With a 10 ms minimum on-time the rate settles at the floor the smallest pulse allows: about
/// each axis, one minimum pulse of the weakest couple changes the rate by τ·t_min/I.
#[test]
fn control_detumble_floor_is_the_minimum_impulse_bit() {
    let t_min = 0.01;
    let w0 = 10f64.to_radians();
    let out = run(&cubesat_3u(
        [w0, -w0, w0],
        120.0,
        control(t_min, 1.0, vec![mode(0.0, ModeKind::Detumble)]),
    ));
    let (a, b, c) = (0.5 * SIZE[0], 0.5 * SIZE[1], 0.5 * SIZE[2]);
    let i = box_inertia(4.0, SIZE);
    // The weakest pure couples about x (3+4: 2bF), y (1+6: 2cF) and z (1+5: 2bF).
    let floor = [
        2.0 * b * THRUST * t_min / i[0][0],
        2.0 * c * THRUST * t_min / i[1][1],
        2.0 * b * THRUST * t_min / i[2][2],
    ];
    let _ = a;
    let w = rates_at_end(&out);
    for k in 0..3 {
        assert!(
            w[k].abs() <= 1.5 * floor[k],
            "axis {k}: {} rad/s against a pulse of {} rad/s",
            w[k],
            floor[k]
        );
    }
}

/// Propellant is the sum of on-times times the mass flow, and the impulse the sum of on-times
/// times the thrust, to rounding: every valve edge is a segment edge.
#[test]
fn control_propellant_and_impulse_are_the_pulses() {
    let w0 = 5f64.to_radians();
    let out = run(&cubesat_3u(
        [w0, 0.0, -w0],
        30.0,
        control(0.01, 1.0, vec![mode(0.0, ModeKind::Detumble)]),
    ));
    let report = out.control.as_ref().expect("a control report");
    let on: f64 = report.on_time.iter().sum();
    let mdot = THRUST / (ISP * G0);
    assert!(on > 0.0);
    // The propellant is the 4 kg mass's drop: each integration step may round the mass by an ulp
    // of 4 kg (8.9e-16 kg), far more than 1e-12 of the 0.16 mg used.
    let rounding = out.stats.steps as f64 * f64::EPSILON * 4.0;
    assert!(
        (out.propellant - on * mdot).abs() < rounding,
        "{} vs {} (rounding {rounding})",
        out.propellant,
        on * mdot
    );
    assert!(
        (out.impulse - on * THRUST).abs() < 1e-12 * out.impulse,
        "{} vs {}",
        out.impulse,
        on * THRUST
    );
    for (&n, &t) in report.pulses.iter().zip(&report.on_time) {
        assert!(
            t >= n as f64 * 0.01 * (1.0 - 1e-12),
            "{n} pulses in {t} s: one shorter than 10 ms"
        );
    }
}

/// Detumble, then hold LVLH under J2 and gravity gradient: the attitude to LVLH stays within 0.1°.
#[test]
fn control_holds_lvlh_within_a_tenth_of_a_degree() {
    let modes = vec![mode(0.0, ModeKind::Detumble), mode(20.0, ModeKind::Hold)];
    let out = run(&cubesat_3u(
        [0.02, -0.01, 0.015],
        900.0,
        control(0.01, 0.3, modes),
    ));
    let t = &out.table;
    let (ts, roll, pitch, yaw) = (
        col(t, "t_s"),
        col(t, "roll_deg"),
        col(t, "pitch_deg"),
        col(t, "yaw_deg"),
    );
    let mut worst: f64 = 0.0;
    for k in 0..ts.len() {
        if ts[k] >= 200.0 {
            worst = worst.max((roll[k] * roll[k] + pitch[k] * pitch[k] + yaw[k] * yaw[k]).sqrt());
        }
    }
    assert!(
        worst < 0.1,
        "worst attitude to LVLH after settling: {worst} deg"
    );
}

/// A 90° yaw slew relative to LVLH at 1.5°/s: the reference takes 60 s; when it stops, the body's
/// overshoot (its rate meets a reference at rest) decays as e^(−ζωn t), and within the loop's 1 %
/// settling time ln(100)/(ζωn) = 51 s (ωn = 0.1 rad/s, ζ = 0.9) the body is within 0.5° of the
/// target for good; and the slew never runs ahead of the rate limit.
#[test]
fn control_slews_at_the_rate_limit_and_settles_when_the_bandwidth_says() {
    let n = (impulso_core::constants::MU_EARTH
        / (impulso_core::constants::R_EARTH + 500e3).powi(3))
    .sqrt();
    let target = impulso_core::attitude::quat_from_dcm(
        &impulso_core::attitude::dcm_from_euler321(90f64.to_radians(), 0.0, 0.0).transpose(),
    );
    let slew = ModeSpec {
        reference: TargetFrame::Lvlh,
        q_ref_from_target: impulso_core::attitude::quat_to_array(&target),
        max_rate: 1.5f64.to_radians(),
        ..ModeSpec::new(10.0, ModeKind::Slew)
    };
    let modes = vec![mode(0.0, ModeKind::Hold), slew];
    let out = run(&cubesat_3u(
        [0.0, -n, 0.0],
        220.0,
        control(0.01, 0.1, modes),
    ));
    let t = &out.table;
    let (ts, roll, pitch, yaw) = (
        col(t, "t_s"),
        col(t, "roll_deg"),
        col(t, "pitch_deg"),
        col(t, "yaw_deg"),
    );
    let settle = 10.0 + 60.0 + 100f64.ln() / (0.9 * 0.1);
    let mut worst: f64 = 0.0;
    for k in 0..ts.len() {
        let err = (roll[k] * roll[k] + pitch[k] * pitch[k] + (yaw[k] - 90.0).powi(2)).sqrt();
        if ts[k] >= settle {
            worst = worst.max(err);
        }
        // The rate limit: the yaw cannot run ahead of the reference by more than the loop's lag.
        if ts[k] > 10.0 && ts[k] < 60.0 {
            assert!(
                yaw[k] <= 1.5 * (ts[k] - 10.0) + 1.0,
                "t = {}: yaw {} ahead of the rate limit",
                ts[k],
                yaw[k]
            );
        }
    }
    assert!(worst < 0.5, "worst error after {settle} s: {worst} deg");
}

/// Point body x at nadir, starting on LVLH (body x along track): a 90° turn, after which the
/// axis follows nadir round the orbit within 0.5° (the loop's 1 % settling time after a 90° turn
/// at the bandwidth's pace is well inside the 400 s allowed).
#[test]
fn control_points_a_body_axis_at_nadir() {
    use impulso_core::control::Toward;
    let n = (impulso_core::constants::MU_EARTH
        / (impulso_core::constants::R_EARTH + 500e3).powi(3))
    .sqrt();
    let point = ModeSpec {
        axis_b: [1.0, 0.0, 0.0],
        toward: Toward::Nadir,
        ..ModeSpec::new(0.0, ModeKind::Point)
    };
    let out = run(&cubesat_3u(
        [0.0, -n, 0.0],
        600.0,
        control(0.01, 0.1, vec![point]),
    ));
    let t = &out.table;
    let ts = col(t, "t_s");
    let mut worst: f64 = 0.0;
    for (k, &tk) in ts.iter().enumerate() {
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            col(t, "qw")[k],
            col(t, "qx")[k],
            col(t, "qy")[k],
            col(t, "qz")[k],
        ));
        let r = nalgebra::Vector3::new(col(t, "x_m")[k], col(t, "y_m")[k], col(t, "z_m")[k]);
        let x_eci = q.transform_vector(&nalgebra::Vector3::x());
        let off = x_eci.angle(&(-r)).to_degrees();
        if tk >= 400.0 {
            worst = worst.max(off);
        }
        // the error column is the same angle
        let e = t.control.as_ref().expect("control columns")[3][k];
        assert!(
            (e - off).abs() < 1e-6 * off.max(1.0) + 1e-9,
            "t = {}: error column {e} vs {off}",
            tk
        );
    }
    assert!(worst < 0.5, "body x is {worst} deg off nadir after 400 s");
}

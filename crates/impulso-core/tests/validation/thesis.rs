//! The thesis's documented behaviour (docs/conventions.md, "Thrusters") and numbers (docs/validation.md, "The thesis's numbers") with the reference model.
//!
//! Tolerances: dop853 at rtol 1e-10 on a rate state scaled by 1e-3 rad/s gives an absolute
//! rate error near 1e-13 rad/s per step over ~10² steps; 1e-9 rad/s leaves room for rounding
//! in the torque sums. A cube has equal principal moments, so between pulses its body rate is
//! constant (no gyroscopic and no gravity-gradient torque).

use impulso_core::constants::{MU_EARTH, R_EARTH};
use impulso_core::elements;
use impulso_core::thrusters::{cube8, Thruster};
use nalgebra::Vector3;

use crate::common::*;

const RATE_TOL: f64 = 1e-9;

fn rates_at(t: &impulso_core::output::Table, time: f64) -> [f64; 3] {
    [
        at(t, "wx_rad_s", time),
        at(t, "wy_rad_s", time),
        at(t, "wz_rad_s", time),
    ]
}

fn assert_rates(got: [f64; 3], expect: [f64; 3]) {
    for k in 0..3 {
        assert!(
            (got[k] - expect[k]).abs() < RATE_TOL,
            "rate {k}: got {got:?}, expected {expect:?}"
        );
    }
}

#[test]
fn thesis_cube8_table_torques() {
    // Distinct edges so that a, b and c cannot be confused.
    let (x, y, z) = (0.2, 0.4, 0.6);
    let (a, b, c, f) = (0.1, 0.2, 0.3, 2.0);
    let expect = [
        [0.0, -c * f, -b * f],
        [0.0, c * f, b * f],
        [-b * f, -a * f, 0.0],
        [-b * f, a * f, 0.0],
        [0.0, c * f, -b * f],
        [0.0, -c * f, b * f],
        [b * f, a * f, 0.0],
        [b * f, -a * f, 0.0],
    ];
    for (k, spec) in cube8([x, y, z], f, None).iter().enumerate() {
        let t = Thruster::from_spec(spec, &Vector3::zeros());
        for (i, e) in expect[k].iter().enumerate() {
            assert!(
                (t.torque_b[i] - e).abs() < 1e-15,
                "thruster {}: {}",
                k + 1,
                t.torque_b
            );
        }
    }
}

#[test]
fn thesis_numbers_of_the_initial_orbit() {
    let (r, v) = circular(THESIS_ALTITUDE, 0.0, 0.0);
    let el = elements::from_state(MU_EARTH, &r.into(), &v.into());
    assert!((Vector3::from(v).norm() - 7350.1386).abs() < 5e-5);
    assert!((mean_motion(THESIS_ALTITUDE) - 9.962052e-4).abs() < 5e-10);
    assert!((el.period - 6307.119).abs() < 5e-4);
    let i_cube = box_inertia(5.0, [0.1; 3])[0][0];
    assert!((i_cube - 8.3333e-3).abs() < 5e-8);
}

#[test]
fn thesis_thruster_1_pitches_and_yaws_negative_and_raises_the_orbit() {
    let out = run(&thesis(&[(1, 5.0, 5.05)]));
    let t = &out.table;
    // 0.05 N·m for 0.05 s on I = 8.3333e-3 kg·m²: exactly 0.3 rad/s on pitch and yaw.
    assert_rates(rates_at(t, 4.99), [0.0; 3]);
    assert_rates(rates_at(t, 5.06), [0.0, -0.3, -0.3]);
    assert_rates(rates_at(t, 10.0), [0.0, -0.3, -0.3]);
    assert!(last(t, "pitch_deg") < -10.0 && last(t, "yaw_deg") < -10.0);
    // 1 N for 0.05 s on 5 kg: 0.01 m/s, along +x body, which starts along-track.
    assert!((out.delta_v - 0.01).abs() < 1e-12);
    assert!((out.impulse - 0.05).abs() < 1e-15);
    let a0 = col(t, "a_m")[0];
    let da = last(t, "a_m") - a0;
    // docs/validation.md: +20.076 m for an along-track impulse; the body turns by ~0.0075 rad during the
    // pulse, which costs a relative 1e-5 of the along-track part.
    assert!((da - 20.076).abs() < 2e-3, "Δa = {da}");
    assert!(
        (last(t, "e") - 2.721e-6).abs() < 2e-9,
        "e = {}",
        last(t, "e")
    );
    let apo = last(t, "a_m") * (1.0 + last(t, "e")) - R_EARTH;
    assert!((apo - 1_000_040.2).abs() < 0.1, "apogee height {apo}");
    assert_eq!(
        t.thrusters_on[col(t, "t_s").iter().position(|&x| x >= 5.02).unwrap()],
        1
    );
}

#[test]
fn thesis_thruster_8_rolls_positive_and_pitches_negative() {
    let out = run(&thesis(&[(8, 5.0, 5.05)]));
    assert_rates(rates_at(&out.table, 10.0), [0.3, -0.3, 0.0]);
    assert!(last(&out.table, "roll_deg") > 10.0 && last(&out.table, "pitch_deg") < -10.0);
}

#[test]
fn thesis_opposite_pair_turns_in_pitch_only_and_the_other_pair_stops_it() {
    let out = run(&thesis(&[
        (1, 2.0, 2.05),
        (6, 2.0, 2.05),
        (2, 3.0, 3.05),
        (5, 3.0, 3.05),
    ]));
    let t = &out.table;
    assert_rates(rates_at(t, 2.5), [0.0, -0.6, 0.0]);
    assert_rates(rates_at(t, 10.0), [0.0, 0.0, 0.0]);
    // No net force: the orbit does not change.
    assert!(out.delta_v_eci.norm() < 1e-12, "Δv {}", out.delta_v_eci);
    assert!((last(t, "a_m") - col(t, "a_m")[0]).abs() < 1e-6);
    // Turned in pitch only: −0.6 rad/s for 1 s ≈ −34.4° (plus the LVLH frame's own turn).
    let pitch = last(t, "pitch_deg");
    assert!(
        (pitch - (-0.6f64.to_degrees() + mean_motion(THESIS_ALTITUDE).to_degrees() * 10.0)).abs()
            < 1e-3,
        "pitch {pitch}"
    );
    assert!(last(t, "roll_deg").abs() < 1e-9 && last(t, "yaw_deg").abs() < 1e-9);
}

#[test]
fn thesis_collinear_pair_gives_no_torque_and_twice_the_force() {
    let out = run(&thesis(&[(1, 2.0, 2.05), (2, 2.0, 2.05)]));
    let t = &out.table;
    assert_rates(rates_at(t, 10.0), [0.0; 3]);
    let dv = out.delta_v_eci;
    let v0 = Vector3::new(
        col(t, "vx_m_s")[0],
        col(t, "vy_m_s")[0],
        col(t, "vz_m_s")[0],
    );
    // Body x stays inertially fixed at its t = 0 direction, the initial velocity.
    assert!(
        (dv.norm() - 0.02).abs() < 1e-12
            && (dv.normalize().dot(&v0.normalize()) - 1.0).abs() < 1e-12
    );
    assert!(last(t, "a_m") - col(t, "a_m")[0] > 40.0);
}

#[test]
fn thesis_cube_rate_is_constant_between_pulses() {
    let out = run(&thesis(&[(3, 1.0, 1.05)]));
    let t = &out.table;
    let ts = col(t, "t_s");
    let k0 = ts.iter().position(|&x| x >= 1.1).unwrap();
    for name in ["wx_rad_s", "wy_rad_s", "wz_rad_s"] {
        let c = col(t, name);
        let spread = c[k0..]
            .iter()
            .fold(0.0f64, |m, &x| m.max((x - c[k0]).abs()));
        assert!(spread < 1e-13, "{name} drifts by {spread}");
    }
}

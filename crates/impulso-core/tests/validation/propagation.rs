//! Piecewise propagation: exact pulses at any step, sampling, propellant, failure modes.

use std::sync::atomic::AtomicBool;

use impulso_core::constants::G0;
use impulso_core::propagate::{output_times, Control};
use impulso_core::spec::Method;
use impulso_core::{propagate, Error};

use crate::common::*;

#[test]
fn propagation_a_pulse_is_exact_at_every_integrator_and_step() {
    // 0.05 s pulse, including rk4 steps much longer than the pulse and not dividing its edges.
    let cases = [
        (Method::Rk4, Some(0.01), 0.0),
        (Method::Rk4, Some(0.013), 0.0),
        (Method::Rk4, Some(1.0), 0.0),
        (Method::Rk4, Some(7.0), 0.0),
        (Method::Dopri5, None, 1e-10),
        (Method::Dopri5, Some(3.0), 1e-6),
        (Method::Dop853, None, 1e-10),
        (Method::Dop853, None, 1e-6),
    ];
    for (method, step, rtol) in cases {
        let mut p = thesis(&[(1, 5.0, 5.05)]);
        p.integrator = integrator(method, step, rtol);
        let out = run(&p);
        let t = &out.table;
        // The cube's rate change is linear in time during the pulse, which every method
        // integrates exactly: 0.3 rad/s to rounding.
        for name in ["wy_rad_s", "wz_rad_s"] {
            let w = last(t, name);
            assert!((w + 0.3).abs() < 1e-12, "{method:?} {step:?}: {name} = {w}");
        }
        assert!(
            (out.delta_v - 0.01).abs() < 1e-13,
            "{method:?} {step:?}: Δv {}",
            out.delta_v
        );
        assert!((out.impulse - 0.05).abs() < 1e-15);
    }
}

#[test]
fn propagation_output_grid_lands_on_duration() {
    assert_eq!(output_times(1.0, 0.25), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    // However short the run, its first row is at 0 and its last at the end.
    assert_eq!(output_times(1e-78, 0.25), vec![0.0, 1e-78]);
    assert_eq!(
        output_times(1.0, 0.3),
        vec![0.0, 0.3, 0.6, 0.8999999999999999, 1.0]
    );
    let ts = output_times(10.0, 0.01);
    assert_eq!(ts.len(), 1001);
    assert_eq!(*ts.last().unwrap(), 10.0);
    let out = run(&thesis(&[(1, 5.0, 5.05)]));
    assert_eq!(out.table.len(), 1001);
    // thrusters_on: bit 0 on rows with 5.0 ≤ t < 5.05.
    let ts = col(&out.table, "t_s");
    for (k, &time) in ts.iter().enumerate() {
        let on = (5.0..5.05).contains(&time);
        assert_eq!(out.table.thrusters_on[k] == 1, on, "t = {time}");
    }
}

#[test]
fn propagation_chosen_output_times_give_the_grid_rows_at_those_times() {
    // A campaign asks for a few rows; they are the full grid's rows at the same times (dense
    // output does not move the steps), and the last one is always at the end of the run.
    let full = run(&thesis(&[(1, 5.0, 5.05)]));
    let mut p = thesis(&[(1, 5.0, 5.05)]);
    p.output_times = Some(vec![0.0, 2.5, 5.02]);
    let few = run(&p);
    assert_eq!(col(&few.table, "t_s"), vec![0.0, 2.5, 5.02, 10.0]);
    assert_eq!(few.table.thrusters_on, vec![0, 0, 1, 0]);
    let ts = col(&full.table, "t_s");
    for name in ["wy_rad_s", "x_m", "yaw_deg", "a_m"] {
        let (a, b) = (col(&full.table, name), col(&few.table, name));
        for (k, t) in [0.0, 2.5, 5.02, 10.0].iter().enumerate() {
            let row = ts.iter().position(|x| (x - t).abs() < 1e-12).unwrap();
            let scale = a[row].abs().max(1e-12);
            assert!(
                (a[row] - b[k]).abs() <= 1e-12 * scale.max(1.0),
                "{name} at {t}: {} vs {}",
                a[row],
                b[k]
            );
        }
    }
    assert_eq!(few.delta_v, full.delta_v);
    for bad in [vec![1.0, 1.0], vec![-1.0], vec![11.0], vec![f64::NAN]] {
        let mut q = thesis(&[]);
        q.output_times = Some(bad.clone());
        let err = propagate(&q, &mut Control::default()).unwrap_err();
        assert!(err.to_string().contains("output_times"), "{bad:?}: {err}");
    }
}

#[test]
fn propagation_propellant_follows_isp_and_inertia_scales() {
    let mut p = thesis(&[(1, 1.0, 3.0), (6, 1.0, 3.0)]);
    for t in &mut p.thrusters {
        t.isp = Some(70.0);
    }
    let out = run(&p);
    // Two 1 N thrusters for 2 s at 70 s: 4 N·s / (70 g0).
    let expect = 4.0 / (70.0 * G0);
    assert!(
        (out.propellant - expect).abs() < 1e-12,
        "{} vs {expect}",
        out.propellant
    );
    assert!((last(&out.table, "mass_kg") - (5.0 - expect)).abs() < 1e-12);
    // Pure torque (1+6): with I ∝ m, ω̇ = τ/I grows as the mass drops; ∫ τ/I(t) dt in closed form.
    let (tau, i0, m0, mdot) = (0.1, 5.0 / 12.0 * 0.02, 5.0, 2.0 / (70.0 * G0));
    let w_expect = -(tau / i0) * (m0 / mdot) * (m0 / (m0 - 2.0 * mdot)).ln();
    let w = last(&out.table, "wy_rad_s");
    assert!((w - w_expect).abs() < 1e-9, "{w} vs {w_expect}");
}

#[test]
fn propagation_reentry_stops_the_run() {
    let mut p = thesis(&[]);
    // 150 km circular altitude with half the circular speed: falls in within minutes.
    let (r, v) = circular(150e3, 0.0, 0.0);
    p.r_eci = r;
    p.v_eci = [v[0] * 0.5, v[1] * 0.5, v[2] * 0.5];
    p.duration = 3600.0;
    p.output_step = 10.0;
    match propagate(&p, &mut Control::default()) {
        Err(Error::Reentry { t, altitude }) => assert!(t > 0.0 && t < 3600.0 && altitude < 0.0),
        other => panic!("expected reentry, got {other:?}"),
    }
}

#[test]
fn propagation_runaway_step_count_is_an_error() {
    let mut p = thesis(&[]);
    p.integrator.max_steps = 3;
    p.duration = 1000.0;
    match propagate(&p, &mut Control::default()) {
        Err(Error::IntegrationFailed { reason, .. }) => {
            assert!(reason.contains("runaway"), "{reason}")
        }
        other => panic!("expected a runaway error, got {other:?}"),
    }
}

#[test]
fn propagation_cancel_and_progress() {
    let p = thesis(&[(1, 5.0, 5.05)]);
    let flag = AtomicBool::new(true);
    let mut ctl = Control {
        cancel: Some(&flag),
        progress: None,
    };
    assert!(matches!(
        propagate(&p, &mut ctl),
        Err(Error::Cancelled { .. })
    ));
    let mut seen = Vec::new();
    let mut cb = |f: f64| seen.push(f);
    let mut ctl = Control {
        cancel: None,
        progress: Some(&mut cb),
    };
    propagate(&p, &mut ctl).unwrap();
    assert!(
        !seen.is_empty() && seen.len() <= 201,
        "{} reports",
        seen.len()
    );
    assert!(seen.windows(2).all(|w| w[1] >= w[0]) && (*seen.last().unwrap() - 1.0).abs() < 1e-12);
}

#[test]
fn propagation_rejects_bad_problems_with_the_field() {
    let mut p = thesis(&[(1, 5.0, 5.05)]);
    p.firings[0].end = 4.0;
    match propagate(&p, &mut Control::default()) {
        Err(Error::InvalidSpec { field, .. }) => assert_eq!(field, "firings[0].end"),
        other => panic!("{other:?}"),
    }
    let mut p = thesis(&[]);
    p.inertia_b = diag(1.0, 1.0, 3.0);
    assert!(
        matches!(propagate(&p, &mut Control::default()), Err(Error::InvalidSpec { field, .. }) if field == "inertia_b")
    );
    let mut p = thesis(&[]);
    p.mass = f64::NAN;
    assert!(
        matches!(propagate(&p, &mut Control::default()), Err(Error::InvalidSpec { field, .. }) if field == "mass")
    );
}

//! What the core checks during a run, because it depends on the trajectory (integrators/rk4.rs,
//! "The turn of a step"), and what no input may do to it: hold a worker (ramps.rs, a control
//! period beyond the step limit).

use impulso_core::control::ModeKind;
use impulso_core::error::Error;
use impulso_core::integrators::{TURN_STOP, TURN_WARN};
use impulso_core::ramps::{shortest_ramp, ValveSpec};
use impulso_core::spec::{Method, Problem};
use impulso_core::{batch, propagate, propagate::Control};

use crate::common::*;
use crate::control::{control, cubesat_3u, mode, SIZE, THRUST};

#[path = "../../benches/common/day_problem.rs"]
mod day_problem;

/// A 3U at rest, fired by thrusters 1 and 6 (a pure couple about body y: 2·c·F with c the
/// half-length along z, no net force) from 0 to `fire` s, at rk4 step `h`, no gravity gradient
/// (so no other torque): ω_y(t) = −α t exactly, α = 2cF/I_y, and RK4 is exact on it.
fn spin_up(h: f64, fire: f64, duration: f64) -> (Problem, f64) {
    let mut p = cubesat_3u([0.0; 3], duration, control(0.0, 1.0, vec![]));
    p.control = None;
    p.gravity_gradient = false;
    p.thrusters = impulso_core::thrusters::cube8(SIZE, THRUST, None);
    p.firings = thesis(&[(1, 0.0, fire), (6, 0.0, fire)]).firings;
    p.integrator = integrator(Method::Rk4, Some(h), 0.0);
    p.output_step = 1.0;
    let alpha = 2.0 * (0.5 * SIZE[2]) * THRUST / p.inertia_b[1][1];
    (p, alpha)
}

/// From rest under a constant torque the turn of a step, α t h, first passes a hundredth of a
/// turn at t* = TURN_WARN / (α h): the run records the first step end after t*, with |ω| = α t.
#[test]
fn a_spin_up_past_a_hundredth_of_a_turn_a_step_is_recorded_at_its_time() {
    let h = 0.1;
    let (p, alpha) = spin_up(h, 60.0, 60.0);
    let out = propagate(&p, &mut Control::default()).unwrap();
    let t_star = TURN_WARN / (alpha * h);
    assert!(t_star > 1.0 && t_star < 30.0, "{t_star}");
    let fast = out
        .stats
        .fast_turn
        .expect("the spin-up passes a hundredth of a turn a step");
    // The first step end past t* (steps end at k·h; 1e-9: their stamps' rounding).
    assert!(
        fast.t >= t_star - 1e-9 && fast.t < t_star + h + 1e-9,
        "{fast:?}, t* = {t_star}"
    );
    assert!(
        ((fast.rate - alpha * fast.t) / (alpha * fast.t)).abs() < 1e-9,
        "{fast:?}"
    );
    // The step before did not pass it.
    assert!(fast.rate * h > TURN_WARN && alpha * (fast.t - h) * h <= TURN_WARN * (1.0 + 1e-9));
    assert_eq!(fast.step, h);
    // The final rate is the closed form's too: nothing else turned the body.
    assert!((last(&out.table, "wy_rad_s") + alpha * 60.0).abs() < 1e-9 * alpha * 60.0);
}

/// Past 2√2 rad a step the run stops at the first step end beyond t = TURN_STOP / (α h),
/// naming the time and the rate.
#[test]
fn a_spin_up_past_rk4s_limit_stops_naming_the_time_and_the_rate() {
    let h = 1.0;
    let (p, alpha) = spin_up(h, 100.0, 100.0);
    let t_stop = TURN_STOP / (alpha * h);
    assert!(t_stop < 90.0, "{t_stop}");
    match propagate(&p, &mut Control::default()) {
        Err(Error::IntegrationFailed { t, reason }) => {
            assert!(
                t >= t_stop - 1e-9 && t < t_stop + h + 1e-9,
                "t = {t}, t_stop = {t_stop}"
            );
            let rate = format!("{:.4}", alpha * t);
            assert!(
                reason.contains(&format!("{rate} rad/s")),
                "{reason} ({rate})"
            );
            assert!(reason.contains("integrator.step"), "{reason}");
        }
        other => panic!("expected a stop past 2√2 rad a step, got {other:?}"),
    }
}

/// The same problem eight times in the batch's lanes gives the scalar path's record (a lane
/// that passes the warning's rate leaves its problem to the scalar path).
#[test]
fn the_batch_records_a_fast_turn_as_the_scalar_path_does() {
    let (p, _) = spin_up(0.1, 60.0, 60.0);
    let scalar = propagate(&p, &mut Control::default()).unwrap();
    assert!(scalar.stats.fast_turn.is_some());
    assert!(batch::kind_of(&p).is_some(), "the lanes take this problem");
    let many = batch::propagate_many(&vec![p; 8], None, &|_| {});
    for out in many {
        assert_eq!(out.unwrap().stats.fast_turn, scalar.stats.fast_turn);
    }
}

/// The day of alternating pulses (benches/README.md; 3U, 500 km, J2 and gravity gradient, RK4 at
/// 0.1 s, 144 pairs of 0.5 s pulses): the body never turns faster than about 0.08 rad/s, 0.008
/// rad a step, an eighth of the warning's: neither a warning nor a stop.
#[test]
fn the_day_of_alternating_pulses_neither_warns_nor_stops() {
    let p = day_problem::day_problem(Method::Rk4, 86_400.0);
    let out = propagate(&p, &mut Control::default()).unwrap();
    assert_eq!(out.stats.fast_turn, None);
    let w = ["wx_rad_s", "wy_rad_s", "wz_rad_s"].map(|c| col(&out.table, c).to_vec());
    let fastest = (0..w[0].len())
        .map(|k| (w[0][k].powi(2) + w[1][k].powi(2) + w[2][k].powi(2)).sqrt())
        .fold(0.0, f64::max);
    assert!(fastest > 0.01 && fastest < 0.1, "{fastest} rad/s");
    assert!(fastest * 0.1 < TURN_WARN / 4.0);
}

/// A valve ramp shorter than the run's time arithmetic resolves is refused, naming the field
/// and the bound; the bound itself is taken.
#[test]
fn a_ramp_below_the_resolution_of_the_run_is_refused_naming_the_bound() {
    for (ramp, duration) in [(1e-15, 10.0), (1e-300, 10.0), (1e-10, 2.1e6)] {
        let mut p = thesis(&[(1, 1.0, 2.0)]);
        p.duration = duration;
        p.output_step = duration / 10.0;
        p.valves = ValveSpec {
            ramp_up: ramp,
            ramp_down: 0.0,
        };
        match propagate(&p, &mut Control::default()) {
            Err(Error::InvalidSpec { field, reason }) => {
                assert_eq!(field, "valves.ramp_up");
                assert!(
                    reason.contains(&format!("{:.3e}", shortest_ramp(duration))),
                    "{reason}"
                );
            }
            other => panic!("ramp {ramp} over {duration} s: expected a refusal, got {other:?}"),
        }
    }
    let mut p = thesis(&[(1, 1.0, 2.0)]);
    p.valves.ramp_down = shortest_ramp(p.duration);
    assert!(propagate(&p, &mut Control::default()).is_ok());
}

/// The shortest ramp allowed, on pulses late in a long run (at 2e6 s a double resolves 2.3e-10 s,
/// the ramp is 7e-9 s): the run ends, and the impulse is the closed form F (D − up/2 + down/2).
#[test]
fn the_shortest_ramp_late_in_a_long_run_ends_with_its_closed_form_impulse() {
    let duration = 2.1e6;
    let ramp = shortest_ramp(duration);
    let mut p = thesis(&[(1, 2.0e6, 2.0e6 + 0.5), (6, 2.0e6 + 1e-9, 2.0e6 + 0.25)]);
    p.duration = duration;
    p.output_step = 1e4;
    p.gravity_gradient = false;
    p.valves = ValveSpec {
        ramp_up: ramp,
        ramp_down: ramp,
    };
    let out = propagate(&p, &mut Control::default()).unwrap();
    // F = 1 N each; the sum of the pulses' lengths (the second's start rounds at 2e6 s).
    let d = (2.0e6 + 0.5 - 2.0e6) + (2.0e6 + 0.25 - (2.0e6 + 1e-9));
    assert!(
        (out.impulse - d).abs() < 4.0 * ramp,
        "{} vs {d}",
        out.impulse
    );
}

/// A control period the step limit cannot reach (1e10 periods of 1 ns, each at least a step,
/// over 50 million steps allowed) is a runaway before anything is allocated for the periods.
#[test]
fn more_control_periods_than_steps_allowed_are_a_runaway_at_once() {
    let mut c = control(0.0, 1.0, vec![mode(0.0, ModeKind::Detumble)]);
    c.period = 1e-9;
    let mut p = cubesat_3u([0.0; 3], 10.0, c);
    p.integrator = integrator(Method::Rk4, Some(0.1), 0.0);
    match propagate(&p, &mut Control::default()) {
        Err(Error::IntegrationFailed { reason, .. }) => {
            assert!(reason.contains("runaway step count"), "{reason}")
        }
        other => panic!("expected a runaway, got {other:?}"),
    }
}

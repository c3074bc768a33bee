//! Integrators against closed forms: the harmonic oscillator (orders, dense output), y' = 1
//! (segment edges), the two-body circular orbit, y' = y² (blow-up), and the work counts.

use impulso_core::error::Error;
use impulso_core::integrators::{DenseStep, Integrator, OdeSystem, Settings, Stats};
use impulso_core::spec::Method;
use std::f64::consts::PI;

/// x'' = -x as (x, v); from (1, 0) the solution is (cos t, -sin t).
struct Oscillator;

impl OdeSystem<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &[f64; 2], dydt: &mut [f64; 2]) {
        dydt[0] = y[1];
        dydt[1] = -y[0];
    }
}

fn oscillator_exact(t: f64) -> [f64; 2] {
    [t.cos(), -t.sin()]
}

fn settings<const N: usize>(
    method: Method,
    step: Option<f64>,
    rtol: f64,
    atol: [f64; N],
) -> Settings<N> {
    Settings {
        method,
        step,
        rtol,
        atol,
        max_step: None,
        max_steps: 1_000_000,
    }
}

fn err2(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The oscillator over [0, t_end] with `samples` dense evaluations inside every step.
/// Returns (error at t_end, largest dense error, largest step-end error, stats).
fn oscillator_run(s: Settings<2>, t_end: f64, samples: usize) -> (f64, f64, f64, Stats) {
    let mut integ = Integrator::new(s);
    let mut y = [1.0, 0.0];
    let (mut dense_err, mut end_err) = (0.0_f64, 0.0_f64);
    integ
        .integrate_all(&Oscillator, 0.0, &mut y, t_end, |step: &DenseStep<2>| {
            end_err = end_err.max(err2(step.y1(), &oscillator_exact(step.t1())));
            let mut out = [0.0; 2];
            for j in 1..=samples {
                let t = step.t0() + (step.t1() - step.t0()) * j as f64 / (samples + 1) as f64;
                step.eval(t, &mut out);
                dense_err = dense_err.max(err2(&out, &oscillator_exact(t)));
            }
            Ok(())
        })
        .unwrap();
    (
        err2(&y, &oscillator_exact(t_end)),
        dense_err,
        end_err,
        integ.stats(),
    )
}

const FIVE_PERIODS: f64 = 10.0 * PI;

#[test]
fn integrators_rk4_global_error_is_fourth_order() {
    // Steps are L/n with n = ceil(L/h), so the observed order uses the steps actually taken.
    let runs: Vec<(f64, f64)> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| {
            let (e, _, _, st) = oscillator_run(
                settings(Method::Rk4, Some(h), 0.0, [1.0; 2]),
                FIVE_PERIODS,
                0,
            );
            (FIVE_PERIODS / st.steps as f64, e)
        })
        .collect();
    for w in runs.windows(2) {
        let order = (w[0].1 / w[1].1).ln() / (w[0].0 / w[1].0).ln();
        assert!(
            (3.7..=4.3).contains(&order),
            "observed order {order} from {w:?}"
        );
    }
}

#[test]
fn integrators_adaptive_reach_their_tolerance() {
    // Local errors are held to ~rtol per step (atol = rtol on unit-size components); over five
    // periods the global error may accumulate, and the contract is 100·rtol.
    for method in [Method::Dopri5, Method::Dop853] {
        for rtol in [1e-8, 1e-12] {
            let (e, _, end, st) =
                oscillator_run(settings(method, None, rtol, [rtol; 2]), FIVE_PERIODS, 0);
            assert!(
                e <= 100.0 * rtol && end <= 100.0 * rtol,
                "{method:?} rtol {rtol}: error {e}, max {end}, {st:?}"
            );
        }
    }
}

#[test]
fn integrators_dense_output_matches_step_accuracy() {
    // dopri5's continuous extension is 4th order: its error is of the order of the local error
    // estimate, which the controller holds at rtol; dop853's is 7th order, one below the
    // solution's 8th, so it is of the order of the estimate too. Both: within 100·rtol.
    for (method, rtol) in [(Method::Dopri5, 1e-8), (Method::Dop853, 1e-10)] {
        let (_, dense, end, st) =
            oscillator_run(settings(method, None, rtol, [rtol; 2]), FIVE_PERIODS, 9);
        assert!(
            dense <= 100.0 * rtol,
            "{method:?}: dense {dense}, step ends {end}, {st:?}"
        );
    }
}

#[test]
fn integrators_rk4_hermite_dense_output_is_bounded_by_h4() {
    // Cubic Hermite interpolation of exact data errs by at most h⁴/384·max|y⁗| (= h⁴/384 here);
    // the data's own error δ enters with weight ≤ 1 + (8/27)·h·L (L = 1): within
    // (1 + 0.3h)·δ + h⁴/384. And it shrinks as h⁴.
    let mut dense_errs = Vec::new();
    for h in [0.1, 0.05] {
        let (_, dense, end, st) = oscillator_run(
            settings(Method::Rk4, Some(h), 0.0, [1.0; 2]),
            FIVE_PERIODS,
            9,
        );
        let h_eff = FIVE_PERIODS / st.steps as f64;
        assert!(
            dense <= (1.0 + 0.3 * h_eff) * end + h_eff.powi(4) / 384.0,
            "h {h}: dense {dense}, ends {end}"
        );
        dense_errs.push((h_eff, dense));
    }
    let order = (dense_errs[0].1 / dense_errs[1].1).ln() / (dense_errs[0].0 / dense_errs[1].0).ln();
    assert!((3.7..=4.3).contains(&order), "dense order {order}");
}

/// y' = 1.
struct Constant;

impl OdeSystem<1> for Constant {
    fn rhs(&self, _t: f64, _y: &[f64; 1], dydt: &mut [f64; 1]) {
        dydt[0] = 1.0;
    }
}

#[test]
fn integrators_segment_edges_are_hit_exactly() {
    for method in [Method::Rk4, Method::Dopri5, Method::Dop853] {
        let mut integ = Integrator::new(settings(method, Some(0.03), 1e-9, [1e-9]));
        let mut y = [0.0];
        let mut t_prev = 0.0;
        for (a, b) in [(0.0, 0.37), (0.37, 1.0)] {
            let mut last_t1 = f64::NAN;
            integ
                .integrate_all(&Constant, a, &mut y, b, |step: &DenseStep<1>| {
                    // Contiguous steps, none straddling an edge.
                    assert_eq!(step.t0(), t_prev, "{method:?}");
                    assert!(
                        step.t0() >= a && step.t1() <= b && step.t1() > step.t0(),
                        "{method:?}"
                    );
                    t_prev = step.t1();
                    last_t1 = step.t1();
                    Ok(())
                })
                .unwrap();
            assert_eq!(
                last_t1, b,
                "{method:?}: the last step lands on t_end bitwise"
            );
            assert!((y[0] - b).abs() < 1e-15, "{method:?}: y = {} at {b}", y[0]);
        }
        assert!(integ.stats().steps >= 2);
    }
}

#[test]
fn integrators_adaptive_step_is_carried_across_segments() {
    // Splitting one smooth run into ten segments costs little more than the run in one piece:
    // the step guess survives each edge (only the first stage is redone there).
    let s = settings(Method::Dop853, None, 1e-10, [1e-10; 2]);
    let mut whole = Integrator::new(s);
    let mut y = [1.0, 0.0];
    whole
        .integrate_all(&Oscillator, 0.0, &mut y, FIVE_PERIODS, |_| Ok(()))
        .unwrap();
    let mut split = Integrator::new(s);
    let mut z = [1.0, 0.0];
    for i in 0..10 {
        let (a, b) = (
            FIVE_PERIODS * i as f64 / 10.0,
            FIVE_PERIODS * (i + 1) as f64 / 10.0,
        );
        split
            .integrate_all(&Oscillator, a, &mut z, b, |_| Ok(()))
            .unwrap();
    }
    let (w, p) = (whole.stats(), split.stats());
    assert!(p.steps <= w.steps + 10, "whole {w:?}, split {p:?}");
    assert!(err2(&z, &oscillator_exact(FIVE_PERIODS)) <= 100.0 * 1e-10);
}

/// Two-body point mass, state (r, v) in m and m/s.
struct Kepler {
    mu: f64,
}

impl OdeSystem<6> for Kepler {
    fn rhs(&self, _t: f64, y: &[f64; 6], dydt: &mut [f64; 6]) {
        let r = (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt();
        let k = -self.mu / (r * r * r);
        dydt[..3].copy_from_slice(&y[3..]);
        for i in 0..3 {
            dydt[3 + i] = k * y[i];
        }
    }
}

#[test]
fn integrators_dop853_closes_a_circular_orbit() {
    let mu: f64 = 3.986004418e14;
    let r0: f64 = 7.0e6;
    let v0 = (mu / r0).sqrt();
    let period = 2.0 * PI * (r0.powi(3) / mu).sqrt();
    let rtol = 1e-12;
    // atol scaled per component: rtol times the orbit's radius and speed.
    let atol = [
        rtol * r0,
        rtol * r0,
        rtol * r0,
        rtol * v0,
        rtol * v0,
        rtol * v0,
    ];
    let y0 = [r0, 0.0, 0.0, 0.0, v0 * 0.6, v0 * 0.8]; // inclined plane, still circular
    let energy = |y: &[f64; 6]| {
        0.5 * (y[3] * y[3] + y[4] * y[4] + y[5] * y[5])
            - mu / (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt()
    };
    let mut integ = Integrator::new(settings(Method::Dop853, None, rtol, atol));
    let mut y = y0;
    integ
        .integrate_all(&Kepler { mu }, 0.0, &mut y, period, |_| Ok(()))
        .unwrap();
    let st = integ.stats();
    let dr = ((y[0] - y0[0]).powi(2) + (y[1] - y0[1]).powi(2) + (y[2] - y0[2]).powi(2)).sqrt();
    let de = ((energy(&y) - energy(&y0)) / energy(&y0)).abs();
    // The oscillator's contract (global error within 100·rtol of the state's size) applied to
    // one orbit: 100·rtol·r0 = 0.7 mm. The energy errs by 2·δv/v at most, but the error of a
    // circular orbit is mostly along-track (a phase), which leaves it unchanged: 10·rtol.
    assert!(
        dr < 100.0 * rtol * r0,
        "position returns within {dr} m ({st:?})"
    );
    assert!(de < 10.0 * rtol, "relative energy drift {de}");
    assert!(st.steps < 400, "{st:?}");
}

/// y' = −y³, y(0) = 1: y = 1/√(1 + 2t), smooth; but a first step of 10 s cubes its stages past
/// any float (−4, −64, −2.6e5, ...), a trial that says only that the step is too long.
struct Cubic;

impl OdeSystem<1> for Cubic {
    fn rhs(&self, _t: f64, y: &[f64; 1], dydt: &mut [f64; 1]) {
        dydt[0] = -y[0] * y[0] * y[0];
    }
}

#[test]
fn integrators_reject_a_trial_step_that_overflows_and_go_on() {
    for method in [Method::Dopri5, Method::Dop853] {
        let mut integ = Integrator::new(settings(method, Some(10.0), 1e-10, [1e-12]));
        let mut y = [1.0];
        integ
            .integrate_all(&Cubic, 0.0, &mut y, 10.0, |_| Ok(()))
            .unwrap_or_else(|e| panic!("{method:?}: {e}"));
        let exact = 1.0 / 21f64.sqrt();
        assert!(
            (y[0] - exact).abs() < 1e-8,
            "{method:?}: {} vs {exact}",
            y[0]
        );
        assert!(
            integ.stats().rejected > 0,
            "{method:?}: the first trial overflowed"
        );
    }
}

/// y' = y², y(0) = 1: y = 1/(1 - t), singular at t = 1.
struct BlowUp;

impl OdeSystem<1> for BlowUp {
    fn rhs(&self, _t: f64, y: &[f64; 1], dydt: &mut [f64; 1]) {
        dydt[0] = y[0] * y[0];
    }
}

#[test]
fn integrators_blow_up_fails_cleanly() {
    for (method, step) in [
        (Method::Rk4, Some(0.01)),
        (Method::Dopri5, None),
        (Method::Dop853, None),
    ] {
        let mut integ = Integrator::new(settings(method, step, 1e-8, [1e-8]));
        let mut y = [1.0];
        let err = integ
            .integrate_all(&BlowUp, 0.0, &mut y, 2.0, |_| Ok(()))
            .unwrap_err();
        let Error::IntegrationFailed { t, reason } = &err else {
            panic!("{method:?}: {err:?}")
        };
        assert!(
            reason.contains("non-finite") || reason.contains("underflow"),
            "{method:?}: {reason}"
        );
        assert!(
            y[0].is_finite(),
            "{method:?}: y holds the last accepted state"
        );
        if method != Method::Rk4 {
            // The adaptive methods stop at the singularity, not past it.
            assert!((t - 1.0).abs() < 1e-3, "{method:?}: failed at t = {t}");
        }
    }
}

#[test]
fn integrators_runaway_step_count_is_refused() {
    for (method, step) in [
        (Method::Rk4, Some(0.1)),
        (Method::Dopri5, None),
        (Method::Dop853, None),
    ] {
        let mut s = settings(method, step, 1e-10, [1e-10; 2]);
        s.max_steps = 10;
        let mut integ = Integrator::new(s);
        let mut y = [1.0, 0.0];
        let mut seen = 0;
        let err = integ
            .integrate_all(&Oscillator, 0.0, &mut y, FIVE_PERIODS, |_| {
                seen += 1;
                Ok(())
            })
            .unwrap_err();
        let Error::IntegrationFailed { reason, .. } = &err else {
            panic!("{err:?}")
        };
        assert_eq!(
            reason, "runaway step count: more than 10 steps",
            "{method:?}"
        );
        // A fixed-step segment knows its step count: it is refused before the first step.
        let expected = if method == Method::Rk4 { 0 } else { 10 };
        assert_eq!(
            (seen, integ.stats().steps),
            (expected, expected),
            "{method:?}"
        );
    }
}

#[test]
fn integrators_callback_error_stops_the_run() {
    for method in [Method::Rk4, Method::Dopri5, Method::Dop853] {
        let mut integ = Integrator::new(settings(method, Some(0.1), 1e-10, [1e-10; 2]));
        let mut y = [1.0, 0.0];
        let (mut seen, mut y_seen) = (0, [0.0; 2]);
        let err = integ
            .integrate_all(
                &Oscillator,
                0.0,
                &mut y,
                FIVE_PERIODS,
                |step: &DenseStep<2>| {
                    seen += 1;
                    y_seen = *step.y1();
                    if step.t1() > 1.0 {
                        return Err(Error::Cancelled { t: step.t1() });
                    }
                    Ok(())
                },
            )
            .unwrap_err();
        assert!(
            matches!(err, Error::Cancelled { t } if t > 1.0 && t < 2.0),
            "{method:?}: {err:?}"
        );
        assert_eq!(
            integ.stats().steps,
            seen,
            "{method:?}: no step after the cancel"
        );
        assert_eq!(
            y, y_seen,
            "{method:?}: y is the state the callback last saw"
        );
    }
}

#[test]
fn integrators_bad_settings_are_refused() {
    let mut y = [1.0, 0.0];
    let cases = [
        (
            settings(Method::Rk4, None, 0.0, [1.0; 2]),
            "integrator.step",
        ),
        (
            settings(Method::Dopri5, None, 1e-9, [0.0, 1e-9]),
            "integrator.atol[0]",
        ),
        (
            settings(Method::Dop853, Some(-1.0), 1e-9, [1e-9; 2]),
            "integrator.step",
        ),
    ];
    for (s, field) in cases {
        let err = Integrator::new(s)
            .integrate_all(&Oscillator, 0.0, &mut y, 1.0, |_| Ok(()))
            .unwrap_err();
        assert!(
            matches!(&err, Error::InvalidSpec { field: f, .. } if f == field),
            "{err:?}"
        );
    }
    let err = Integrator::new(settings(Method::Dopri5, None, 1e-9, [1e-9; 2]))
        .integrate_all(&Oscillator, 1.0, &mut y, 0.0, |_| Ok(()))
        .unwrap_err();
    assert!(
        matches!(err, Error::InvalidSpec { .. }),
        "backward: {err:?}"
    );
}

#[test]
fn integrators_evaluation_counts_are_exact() {
    let two_segments = |s: Settings<2>, sample: bool| {
        let mut integ = Integrator::new(s);
        let mut y = [1.0, 0.0];
        for (a, b) in [(0.0, 3.0), (3.0, 7.0)] {
            integ
                .integrate_all(&Oscillator, a, &mut y, b, |step: &DenseStep<2>| {
                    if sample {
                        // Twice inside the step: the second evaluation reuses the first's stages.
                        let mut out = [0.0; 2];
                        step.eval(0.5 * (step.t0() + step.t1()), &mut out);
                        step.eval(0.25 * step.t0() + 0.75 * step.t1(), &mut out);
                    }
                    Ok(())
                })
                .unwrap();
        }
        integ.stats()
    };
    // rk4: first stage per segment, then 4 per step; dense output is free.
    let st = two_segments(settings(Method::Rk4, Some(0.1), 0.0, [1.0; 2]), true);
    assert_eq!(st.steps, 30 + 40);
    assert_eq!(st.evaluations, 4 * st.steps + 2, "{st:?}");
    // dopri5 (FSAL): 6 per attempted step after each segment's first stage, +1 for the
    // automatic initial step; dense output is free.
    let st = two_segments(settings(Method::Dopri5, None, 1e-9, [1e-9; 2]), true);
    assert_eq!(
        st.evaluations,
        2 + 6 * (st.steps + st.rejected) + 1,
        "{st:?}"
    );
    let st = two_segments(settings(Method::Dopri5, Some(0.01), 1e-9, [1e-9; 2]), false);
    assert_eq!(st.evaluations, 2 + 6 * (st.steps + st.rejected), "{st:?}");
    // dop853: 11 per attempt, 1 per accepted step (the FSAL stage is not needed by the
    // error test), +1 initial step, +3 per step whose dense output is evaluated.
    let st = two_segments(settings(Method::Dop853, None, 1e-9, [1e-9; 2]), false);
    assert_eq!(
        st.evaluations,
        2 + 11 * (st.steps + st.rejected) + st.steps + 1,
        "{st:?}"
    );
    let st = two_segments(settings(Method::Dop853, None, 1e-9, [1e-9; 2]), true);
    assert_eq!(
        st.evaluations,
        2 + 11 * (st.steps + st.rejected) + st.steps + 1 + 3 * st.steps,
        "{st:?}"
    );
}

/// The oscillator with its state projected back onto the unit circle after each step.
struct Projected;

impl OdeSystem<2> for Projected {
    fn rhs(&self, t: f64, y: &[f64; 2], dydt: &mut [f64; 2]) {
        Oscillator.rhs(t, y, dydt)
    }
    fn post_step(&self, _t: f64, y: &mut [f64; 2]) {
        let n = y[0].hypot(y[1]);
        y[0] /= n;
        y[1] /= n;
    }
}

#[test]
fn integrators_post_step_corrects_every_accepted_state() {
    for method in [Method::Rk4, Method::Dopri5, Method::Dop853] {
        let mut integ = Integrator::new(settings(method, Some(0.3), 1e-6, [1e-6; 2]));
        let mut y = [1.0, 0.0];
        integ
            .integrate_all(
                &Projected,
                0.0,
                &mut y,
                FIVE_PERIODS,
                |step: &DenseStep<2>| {
                    assert!((step.y1()[0].hypot(step.y1()[1]) - 1.0).abs() < 4.0 * f64::EPSILON);
                    Ok(())
                },
            )
            .unwrap();
        assert!(
            (y[0].hypot(y[1]) - 1.0).abs() < 4.0 * f64::EPSILON,
            "{method:?}"
        );
    }
}

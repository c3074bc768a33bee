//! The classic fixed-step Runge–Kutta method of order 4 (Kutta 1901; HNW I, Table II.1.2),
//! with cubic Hermite dense output, on its own loop.
//!
//! The tableau below documents the method and is checked against the order conditions; the
//! loop writes it out by hand as a careful C loop would: `h/2`, `h/6` and `h/3` once per
//! segment, one multiplication and one addition per component of a stage argument, and two
//! state buffers that take turns (step `a → b`, then `b → a`), so that no state or slope is
//! copied between steps. What is left per step besides the four evaluations is one test of the
//! new state (finite, in the model's domain), a compare of its rotation rate, and integer
//! counters; rows, progress and cancel live behind the observer's wake time.
//!
//! # The turn of a step
//!
//! A fixed step resolves a rotation only as far as the body turns little in it, and how fast
//! it turns depends on the trajectory (a pulse's torque spins it up): so each step's end is
//! checked, not the scenario. On the quaternion (q̇ = ½ Ω(ω) q, modes e^{±i|ω|t/2}) one step of
//! φ = |ω|h multiplies each mode by RK4's R(iφ/2), whose phase error makes an attitude error of
//! φ⁵/1920 rad a step (φ small; the renormalised quaternion keeps no amplitude error):
//! - past [`TURN_WARN`], a hundredth of a turn a step (5e-10 rad a step there), the first such
//!   step is recorded in [`Stats::fast_turn`] (the time, |ω|, the step): the run warns;
//! - past [`TURN_STOP`] = 2√2, the end of RK4's stability interval on the imaginary axis
//!   (|R(iφ)| > 1 beyond; HNW II, §IV.2), a rotation at |ω| itself grows from step to step (the
//!   rate vector's own turn in body axes, Euler's equations, is up to |ω| for the thinnest
//!   body), and the attitude already drifts 2.1° a step (a whole turn within 170 steps): the
//!   run stops there with the time and the rate.

use super::dense::DenseStep;
use super::engine::{all_finite, observe, rejected_state, runaway, Workspace};
use super::tableau::{Controller, DenseKind, ErrorEstimate, Tableau};
use super::{OdeSystem, Settings, Stats, Wake};
use crate::error::{Error, Result};

pub(crate) const RK4: Tableau = Tableau {
    stages: 4,
    c: &[0.0, 0.5, 0.5, 1.0],
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    order: 4.0,
    error: ErrorEstimate::None,
    dense: DenseKind::Hermite,
    // Unused: every rk4 step is accepted.
    control: Controller {
        safety: 1.0,
        fac_min: 1.0,
        fac_max: 1.0,
        beta: 0.0,
        expo: 0.0,
    },
};

/// A step that turns the body more than this, rad (a hundredth of a turn), is recorded.
pub const TURN_WARN: f64 = std::f64::consts::TAU / 100.0;
/// A step that turns the body more than this, rad (2√2, RK4's stability limit), stops the run.
pub const TURN_STOP: f64 = 2.0 * std::f64::consts::SQRT_2;

/// |ω|² past which a step of `h` turns the body more than `turn` (infinite for h = 0): the
/// batch's lanes compare with the same numbers.
#[inline(always)]
pub(crate) fn turn_limit_sq(turn: f64, h: f64) -> f64 {
    (turn / h) * (turn / h)
}

/// A step of `h` s ending at `t` with |ω|² = `rate_sq` past [`TURN_WARN`]: the first one is
/// recorded in `stats`; one past [`TURN_STOP`] is an error naming the time and the rate.
#[cold]
#[inline(never)]
fn turn_exceeded(stats: &mut Stats, t: f64, rate_sq: f64, h: f64) -> Result<()> {
    let rate = rate_sq.sqrt();
    if rate_sq > turn_limit_sq(TURN_STOP, h) {
        return Err(Error::IntegrationFailed {
            t,
            reason: format!(
                "the body turns at {rate:.4} rad/s, {turn:.3} rad a step of {h} s: past RK4's \
                 limit for a rotation ({TURN_STOP:.3} rad a step), so the attitude means nothing \
                 from here; give integrator.step below {hint:.3e} s (a hundredth of a turn a \
                 step) or an adaptive method",
                turn = rate * h,
                hint = TURN_WARN / rate,
            ),
        });
    }
    stats
        .fast_turn
        .get_or_insert(super::FastTurn { t, rate, step: h });
    Ok(())
}

/// The step's constant factors.
#[derive(Clone, Copy)]
struct Step {
    h: f64,
    half: f64,
    sixth: f64,
    third: f64,
}

/// Stage buffers of one step.
struct Stages<'a, const N: usize> {
    k2: &'a mut [f64; N],
    k3: &'a mut [f64; N],
    k4: &'a mut [f64; N],
    tmp: &'a mut [f64; N],
}

/// One step from `(y, f = f(t, y))` to `(y_out, f_out = f(t + h, y_out))`; Err with the new
/// state (in `y_out`) non-finite or outside the model's domain, before `f_out` is evaluated.
// A numeric kernel inlined into the loop: its states and stages are separate arguments so that
// the two buffers taking turns stay plain borrows (a struct of them would tie their lifetimes).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t: f64,
    c: Step,
    y: &[f64; N],
    f: &[f64; N],
    st: &mut Stages<N>,
    y_out: &mut [f64; N],
    f_out: &mut [f64; N],
) -> Result<()> {
    let Stages { k2, k3, k4, tmp } = st;
    for n in 0..N {
        tmp[n] = y[n] + c.half * f[n];
    }
    sys.rhs(t + c.half, tmp, k2);
    for n in 0..N {
        tmp[n] = y[n] + c.half * k2[n];
    }
    sys.rhs(t + c.half, tmp, k3);
    for n in 0..N {
        tmp[n] = y[n] + c.h * k3[n];
    }
    sys.rhs(t + c.h, tmp, k4);
    for n in 0..N {
        y_out[n] = y[n] + (c.sixth * (f[n] + k4[n]) + c.third * (k2[n] + k3[n]));
    }
    sys.post_step(t + c.h, y_out);
    if !(all_finite(y_out) & sys.admissible(y_out)) {
        return Err(rejected_state(sys, y_out, t + c.h));
    }
    sys.rhs(t + c.h, y_out, f_out);
    Ok(())
}

/// rk4 over `[t0, t_end]`: `n = ceil(L/h − 1e-9)` equal steps of `L/n`, so that the segment's
/// end is a step's end and no sliver step is left; the last step is stamped `t_end`. On entry
/// `ws.y0` holds the state and `ws.k[0]` its slope; on return (also on an error) `ws.y0` holds
/// the last accepted state and `ws.k[0]` its slope.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run<S: OdeSystem<N>, F: FnMut(&DenseStep<N>) -> Result<f64>, const N: usize>(
    settings: &Settings<N>,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
    wake: &mut Wake,
    sys: &S,
    t0: f64,
    t_end: f64,
    on_step: &mut F,
) -> Result<()> {
    let Some(h_max) = settings.step else {
        return Err(Error::invalid("integrator.step", "rk4 needs a step"));
    };
    let len = t_end - t0;
    let n = (len / h_max - 1e-9).ceil().max(1.0);
    // Saturating; a count that large is refused here, before the first step.
    let count = n as u64;
    if stats.steps.saturating_add(count) > settings.max_steps {
        return Err(runaway(settings, t0));
    }
    let h = len / n;
    let c = Step {
        h,
        half: 0.5 * h,
        sixth: h / 6.0,
        third: h / 3.0,
    };
    let Workspace {
        y0: ya,
        y1: yb,
        ytmp,
        k,
        dense,
    } = ws;
    let [fa, k2, k3, k4, fb, ..] = k;
    let mut st = Stages {
        k2,
        k3,
        k4,
        tmp: ytmp,
    };
    let turn_sq = turn_limit_sq(TURN_WARN, h);
    let mut t = t0;
    let mut i = 0u64;
    // Even steps a → b, odd steps b → a; `in_b` says where the last accepted state is.
    let mut in_b = false;
    let result = loop {
        if i == count {
            break Ok(());
        }
        i += 1;
        let t1 = if i == count { t_end } else { t0 + i as f64 * h };
        let stepped = if in_b {
            step(sys, t, c, yb, fb, &mut st, ya, fa)
        } else {
            step(sys, t, c, ya, fa, &mut st, yb, fb)
        };
        if let Err(e) = stepped {
            stats.evaluations += 3;
            break Err(e);
        }
        in_b = !in_b;
        stats.steps += 1;
        stats.evaluations += 4;
        let rate_sq = sys.turn_rate_sq(if in_b { yb } else { ya });
        if rate_sq > turn_sq {
            if let Err(e) = turn_exceeded(stats, t1, rate_sq, h) {
                break Err(e);
            }
        }
        wake.countdown -= 1;
        if t1 >= wake.at || wake.countdown == 0 {
            let (y0, y1, f0, f1) = if in_b {
                (&*ya, &*yb, &*fa, &*fb)
            } else {
                (&*yb, &*ya, &*fb, &*fa)
            };
            let shown = DenseStep {
                t0: t,
                t1,
                y0,
                y1,
                f0,
                f1,
                k: &[],
                tab: &RK4,
                sys,
                cache: dense,
            };
            if let Err(e) = observe(&shown, stats, wake, on_step) {
                break Err(e);
            }
        }
        t = t1;
    };
    if in_b {
        ya.copy_from_slice(yb);
        fa.copy_from_slice(fb);
    }
    result
}

/// One rk4 step that a caller took itself (the batch's lanes, `crate::batch`), shown to `with`
/// as [`run`] shows its steps: `f0` and `f1` are the slopes at its ends, the dense output the
/// same cubic Hermite.
#[allow(clippy::too_many_arguments)]
pub(crate) fn shown_step<const N: usize, R>(
    sys: &dyn OdeSystem<N>,
    t0: f64,
    t1: f64,
    y0: &[f64; N],
    y1: &[f64; N],
    f0: &[f64; N],
    f1: &[f64; N],
    with: impl FnOnce(&DenseStep<N>) -> R,
) -> R {
    let cache = std::cell::RefCell::new(super::dense::DenseCache::new());
    with(&DenseStep {
        t0,
        t1,
        y0,
        y1,
        f0,
        f1,
        k: &[],
        tab: &RK4,
        sys,
        cache: &cache,
    })
}

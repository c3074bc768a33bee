//! The one Runge–Kutta engine: stages from a tableau, error norm, step-size control, segment
//! edges. Method-specific parts are a `match` on the tableau's data.
//!
//! Why the code is shaped as it is (`benches/engine_overhead.rs` measures the engine alone):
//! - every function is generic over the method (`M: Scheme`, whose tableau is a constant) and
//!   inlined into one loop per method, so the stage loops unroll over constant rows and the
//!   `match`es on the tableau's data fold away: no loop over a runtime row length, no bounds
//!   check, no multiplication by a zero coefficient, no copy through `memmove`;
//! - a stage argument is built component by component, `y0[n] + h Σ_j a_ij k_j[n]`, in
//!   registers: no accumulator array to zero and re-read;
//! - an accepted state is scanned for non-finite values once, without early exit;
//! - the error norm's sum runs over four partial sums rather than one chain of N additions.

use std::cell::RefCell;

use super::dense::{DenseCache, DenseStep};
use super::tableau::{dot, Controller, ErrorEstimate, Scheme, Tableau, MAX_K};
use super::{OdeSystem, Settings, Stats, Wake};
use crate::error::{Error, Result};

/// Every buffer a step needs, allocated once per integrator.
pub(crate) struct Workspace<const N: usize> {
    /// State at the step's start.
    pub y0: [f64; N],
    /// State at the step's end.
    pub y1: [f64; N],
    /// Argument of the stage being evaluated.
    pub ytmp: [f64; N],
    /// Stage derivatives; `k[0] = f(t0, y0)`, `k[stages] = f(t1, y1)`.
    pub k: [[f64; N]; MAX_K],
    /// Dense-output coefficients, computed on the first `eval` of a step.
    pub dense: RefCell<DenseCache<N>>,
}

impl<const N: usize> Workspace<N> {
    pub fn new() -> Self {
        Workspace {
            y0: [0.0; N],
            y1: [0.0; N],
            ytmp: [0.0; N],
            k: [[0.0; N]; MAX_K],
            dense: RefCell::new(DenseCache::new()),
        }
    }
}

#[cold]
fn failed(t: f64, reason: impl Into<String>) -> Error {
    Error::IntegrationFailed {
        t,
        reason: reason.into(),
    }
}

#[cold]
pub(super) fn runaway<const N: usize>(settings: &Settings<N>, t: f64) -> Error {
    failed(
        t,
        format!("runaway step count: more than {} steps", settings.max_steps),
    )
}

/// Whether every component is finite. No early exit: on all but the last step of a failing
/// run the state is finite, and without the exit the scan is a few vector compares.
#[inline(always)]
pub(super) fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().fold(true, |ok, v| ok & v.is_finite())
}

#[cold]
fn non_finite<const N: usize>(y: &[f64; N], t: f64, what: &str) -> Error {
    let i = y.iter().position(|v| !v.is_finite()).unwrap_or(0);
    failed(
        t,
        format!("non-finite state{what} (component {i} = {})", y[i]),
    )
}

/// `out = y0 + h Σ_j coeffs[j] k[j]`, component by component (see [`dot`]).
#[inline(always)]
fn combine<const N: usize>(
    out: &mut [f64; N],
    y0: &[f64; N],
    h: f64,
    coeffs: &[f64],
    k: &[[f64; N]; MAX_K],
) {
    for n in 0..N {
        out[n] = y0[n] + h * dot(coeffs, k, n);
    }
}

/// Σ v over four partial sums: one running sum would be a chain of N dependent additions,
/// the longest latency of an error norm; four chains overlap (and pair into vector adds).
#[inline(always)]
fn sum<const N: usize>(v: &[f64; N]) -> f64 {
    let mut s = [0.0; 4];
    for (n, x) in v.iter().enumerate() {
        s[n % 4] += x;
    }
    (s[0] + s[1]) + (s[2] + s[3])
}

/// Stage `I` (`1 ≤ I < s`): `k[I] = f(t + c[I] h, y0 + h Σ_j a[I][j] k[j])`; nothing for a stage
/// index past the method's. `I` is a const parameter so that the row is a compile-time constant
/// (`const { }`), which guarantees what a loop over the stages only invites: LLVM does not
/// unroll a loop of 11 stages with a call in each, and a row indexed at run time leaves a loop
/// with a zero test per coefficient, bounds checks and no vectorisation (measured: dopri5 2.7×,
/// dop853 4.7× slower per step).
#[inline(always)]
fn stage<M: Scheme, S: OdeSystem<N>, const N: usize, const I: usize>(
    sys: &S,
    t: f64,
    h: f64,
    ws: &mut Workspace<N>,
) {
    if const { I < M::TAB.stages } {
        let Workspace { y0, ytmp, k, .. } = ws;
        // (`const` blocks are evaluated even where dead: hence the guarded accessors.)
        combine(ytmp, y0, h, const { M::TAB.row(I) }, k);
        sys.rhs(t + const { M::TAB.node(I) } * h, ytmp, &mut k[I]);
    }
}

/// Stages `k[1..s]` and `y1` of a step of size `h` from `(t, y0)`; `k[0]` holds `f(t, y0)`.
#[inline(always)]
fn stages<M: Scheme, S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t: f64,
    h: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
) {
    // Up to the largest method's stage count (DOP853: 12, i.e. stages 1..=11).
    const { assert!(M::TAB.stages <= 12) };
    stage::<M, S, N, 1>(sys, t, h, ws);
    stage::<M, S, N, 2>(sys, t, h, ws);
    stage::<M, S, N, 3>(sys, t, h, ws);
    stage::<M, S, N, 4>(sys, t, h, ws);
    stage::<M, S, N, 5>(sys, t, h, ws);
    stage::<M, S, N, 6>(sys, t, h, ws);
    stage::<M, S, N, 7>(sys, t, h, ws);
    stage::<M, S, N, 8>(sys, t, h, ws);
    stage::<M, S, N, 9>(sys, t, h, ws);
    stage::<M, S, N, 10>(sys, t, h, ws);
    stage::<M, S, N, 11>(sys, t, h, ws);
    let Workspace { y0, y1, k, .. } = ws;
    combine(y1, y0, h, const { M::TAB.b }, k);
    stats.evaluations += (M::TAB.stages - 1) as u64;
}

/// Hairer's scaled error norm of the step just computed (≤ 1: accept). Evaluates the FSAL
/// stage `k[s] = f(t1, y1)` first when the estimator needs it.
#[inline(always)]
fn error_norm<M: Scheme, S: OdeSystem<N>, const N: usize>(
    settings: &Settings<N>,
    sys: &S,
    t1: f64,
    h: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
) -> f64 {
    let tab = M::TAB;
    let s = tab.stages;
    let mut w = [0.0; N];
    sys.error_weights(&ws.y0, &ws.y1, settings.rtol, &settings.atol, &mut w);
    match tab.error {
        ErrorEstimate::None => 0.0,
        ErrorEstimate::Embedded(e) => {
            sys.rhs(t1, &ws.y1, &mut ws.k[s]);
            stats.evaluations += 1;
            let mut q = [0.0; N];
            for (n, q) in q.iter_mut().enumerate() {
                let d = dot(e, &ws.k, n) * w[n];
                *q = d * d;
            }
            h.abs() * (sum(&q) / N as f64).sqrt()
        }
        ErrorEstimate::Combined53 { e5, e3 } => {
            let (mut q5, mut q3) = ([0.0; N], [0.0; N]);
            for n in 0..N {
                let (d5, d3) = (dot(e5, &ws.k, n) * w[n], dot(e3, &ws.k, n) * w[n]);
                q5[n] = d5 * d5;
                q3[n] = d3 * d3;
            }
            let (sum5, sum3) = (sum(&q5), sum(&q3));
            // The 3rd-order estimate keeps the 5th-order one honest when it is accidentally
            // small; the ratio behaves like an 8th-order estimate (HNW I, §II.10).
            let deno = if sum5 + 0.01 * sum3 > 0.0 {
                sum5 + 0.01 * sum3
            } else {
                1.0
            };
            h.abs() * sum5 / (N as f64 * deno).sqrt()
        }
    }
}

/// Steps between two calls of the observer at most, whatever its wake time: the caller's cancel
/// flag is read there, so a run of tiny steps still stops within milliseconds (fewer when steps
/// are costly: [`Wake`](super::Wake)).
pub const POLL_STEPS: u32 = 4096;

/// An accepted step: correct the state, check it, complete `k[s] = f(t1, y1)`, show the step to
/// the observer if it wants it, then make its end the next step's start. The observer's result
/// is returned after the commit, so that on an error the workspace holds the state the caller
/// last saw.
#[inline(always)]
fn accept<M: Scheme, S: OdeSystem<N>, F: FnMut(&DenseStep<N>) -> Result<f64>, const N: usize>(
    sys: &S,
    t0: f64,
    t1: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
    wake: &mut Wake,
    on_step: &mut F,
) -> Result<()> {
    let tab = M::TAB;
    let s = tab.stages;
    sys.post_step(t1, &mut ws.y1);
    // One test, of the state the caller will see and the next step will start from: a
    // non-finite step stays non-finite through a correction (a renormalisation of NaN is NaN),
    // and a correction that breaks a finite state is caught too. The failures are out of line.
    if !(all_finite(&ws.y1) & sys.admissible(&ws.y1)) {
        return Err(rejected_state(sys, &ws.y1, t1));
    }
    if !matches!(tab.error, ErrorEstimate::Embedded(_)) {
        sys.rhs(t1, &ws.y1, &mut ws.k[s]);
        stats.evaluations += 1;
    }
    stats.steps += 1;
    let mut result = Ok(());
    wake.countdown -= 1;
    if t1 >= wake.at || wake.countdown == 0 {
        let step = DenseStep {
            t0,
            t1,
            y0: &ws.y0,
            y1: &ws.y1,
            f0: &ws.k[0],
            f1: &ws.k[s],
            k: &ws.k[..=s],
            tab,
            sys,
            cache: &ws.dense,
        };
        result = observe(&step, stats, wake, on_step);
    }
    // Swaps, not copies: what lands in `y1` and `k[s]` is overwritten before it is read again.
    // Slice swaps because they stay inline: an assignment or `mem::swap` of 144 bytes (N = 18)
    // becomes calls to libc `memcpy` on the SSE2 baseline, dearer than the moves themselves.
    ws.y0.swap_with_slice(&mut ws.y1);
    let (k0, rest) = ws.k.split_at_mut(1);
    k0[0].swap_with_slice(&mut rest[s - 1]);
    result
}

/// Show a step to the observer (out of line: most steps are not shown).
#[inline(never)]
pub(super) fn observe<F: FnMut(&DenseStep<N>) -> Result<f64>, const N: usize>(
    step: &DenseStep<N>,
    stats: &mut Stats,
    wake: &mut Wake,
    on_step: &mut F,
) -> Result<()> {
    wake.looked();
    let result = on_step(step).map(|at| wake.at = at);
    stats.evaluations += step.cache.borrow_mut().reset();
    result
}

#[cold]
#[inline(never)]
pub(super) fn rejected_state<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    y: &[f64; N],
    t: f64,
) -> Error {
    if !all_finite(y) {
        non_finite(y, t, "")
    } else {
        sys.inadmissible(t, y)
    }
}

/// Adaptive stepping over `[t0, t_end]` with Hairer's controller. `h_carry` holds the step the
/// controller proposes next, kept across segments.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_adaptive<
    M: Scheme,
    S: OdeSystem<N>,
    F: FnMut(&DenseStep<N>) -> Result<f64>,
    const N: usize,
>(
    settings: &Settings<N>,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
    wake: &mut Wake,
    h_carry: &mut Option<f64>,
    sys: &S,
    t0: f64,
    t_end: f64,
    on_step: &mut F,
) -> Result<()> {
    let tab = M::TAB;
    let ctl: &Controller = &tab.control;
    let max_step = settings.max_step.unwrap_or(f64::INFINITY);
    let mut h = match h_carry.or(settings.step) {
        Some(h) => h,
        None => initial_step(
            tab,
            settings,
            sys,
            t0,
            (t_end - t0).min(max_step),
            ws,
            stats,
        ),
    };
    // Hairer's facold, the previous accepted error (his initial 1e-4 at each segment start),
    // kept raised to Lund's beta. It is raised when the step is accepted, not when the next
    // error is known: the `pow` then overlaps the next step's stages instead of adding its
    // latency to the next step-size decision.
    let mut err_old_beta: f64 = pow_ctl(1e-4, ctl.beta);
    let mut rejected_last = false;
    let mut t = t0;
    loop {
        if stats.steps >= settings.max_steps {
            return Err(runaway(settings, t));
        }
        h = h.min(max_step);
        let remaining = t_end - t;
        // Stretch by up to 1% rather than leave a sliver before the edge (Hairer's rule).
        let last = t + 1.01 * h >= t_end;
        let h_try = if last { remaining } else { h };
        // Below a few ulps of t a step no longer advances t meaningfully.
        if h_try < 16.0 * f64::EPSILON * t.abs().max(1.0) && h_try < remaining {
            return Err(failed(t, format!("step size underflow (h = {h_try:e})")));
        }
        let t1 = if last { t_end } else { t + h_try };
        stages::<M, S, N>(sys, t, h_try, ws, stats);
        let err = error_norm::<M, S, N>(settings, sys, t1, h_try, ws, stats);
        if !err.is_finite() {
            // A trial step that overflows says the step is too long (a guess carried from a calm
            // segment into a fast spin-up, a stage out of range), not that the solution is: it is
            // rejected and the step shrunk as far as the controller shrinks at once, down to the
            // underflow, where the non-finite state is the reason given.
            if h_try * ctl.fac_min < 16.0 * f64::EPSILON * t.abs().max(1.0) {
                if !all_finite(&ws.y1) {
                    return Err(non_finite(&ws.y1, t, " in a trial step"));
                }
                return Err(failed(t, "non-finite state: non-finite error estimate"));
            }
            stats.rejected += 1;
            rejected_last = true;
            h = h_try * ctl.fac_min;
            continue;
        }
        let fac11 = pow_ctl(err, ctl.expo);
        if err <= 1.0 {
            // Lund stabilisation: divide by the previous error^beta; clamp the ratio.
            let fac = fac11 / err_old_beta / ctl.safety;
            let mut h_new = h_try / fac.clamp(1.0 / ctl.fac_max, 1.0 / ctl.fac_min);
            if rejected_last {
                h_new = h_new.min(h_try);
            }
            if last && h_try < h {
                // The step was shortened to land on t_end: its error says little about the
                // step the controller wanted, so keep that one unless the error argues lower.
                h_new = h_new.max(h.min(h_try / fac));
            }
            err_old_beta = pow_ctl(err.max(1e-4), ctl.beta);
            rejected_last = false;
            accept::<M, S, F, N>(sys, t, t1, ws, stats, wake, on_step)?;
            *h_carry = Some(h_new.min(max_step));
            if last {
                return Ok(());
            }
            t = t1;
            h = h_new;
        } else {
            stats.rejected += 1;
            rejected_last = true;
            h = h_try / (fac11 / ctl.safety).min(1.0 / ctl.fac_min);
        }
    }
}

/// `x^e` for a controller exponent `e`, a constant of the tableau: `pow` for DOPRI5's 0.17 and
/// 0.04, three square roots for DOP853's 1/8 (a shorter latency than `pow`'s, ~20 vs ~28 ns
/// here, on the critical path from one step's error to the next step's size; equal to within
/// an ulp or two), and 1 for DOP853's beta of 0.
#[inline(always)]
fn pow_ctl(x: f64, e: f64) -> f64 {
    if e == 0.0 {
        1.0
    } else if e == 0.125 {
        x.sqrt().sqrt().sqrt()
    } else {
        x.powf(e)
    }
}

/// Hairer's automatic initial step (HNW I, §II.4, `hinit`), with RMS norms: a step whose
/// explicit-Euler error estimate is about 0.01, from `‖y0‖`, `‖f0‖` and a finite-difference
/// `‖f'‖`. One evaluation. `h_max` bounds it (the segment, `max_step`).
fn initial_step<S: OdeSystem<N>, const N: usize>(
    tab: &Tableau,
    settings: &Settings<N>,
    sys: &S,
    t0: f64,
    h_max: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
) -> f64 {
    let sk: [f64; N] = std::array::from_fn(|i| settings.atol[i] + settings.rtol * ws.y0[i].abs());
    let rms = |v: &dyn Fn(usize) -> f64| {
        ((0..N).map(|i| (v(i) / sk[i]).powi(2)).sum::<f64>() / N as f64).sqrt()
    };
    let f0 = ws.k[0];
    let dnf = rms(&|i| f0[i]);
    let dny = rms(&|i| ws.y0[i]);
    let mut h = if dnf <= 1e-5 || dny <= 1e-5 {
        1e-6
    } else {
        0.01 * dny / dnf
    };
    h = h.min(h_max);
    for ((y, &y0), &f) in ws.ytmp.iter_mut().zip(&ws.y0).zip(&f0) {
        *y = y0 + h * f;
    }
    let mut f1 = [0.0; N];
    sys.rhs(t0 + h, &ws.ytmp, &mut f1);
    stats.evaluations += 1;
    let der2 = rms(&|i| f1[i] - f0[i]) / h;
    let der12 = der2.max(dnf);
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / tab.order)
    };
    let h = (100.0 * h).min(h1).min(h_max);
    // A non-finite trial (a singular start) leaves the controller to find its way down.
    if h.is_finite() && h > 0.0 {
        h
    } else {
        h_max.min(1e-6)
    }
}

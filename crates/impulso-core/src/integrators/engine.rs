//! The one Runge–Kutta engine: stages from a tableau, error norm, step-size control, segment
//! edges. Method-specific parts are a `match` on the tableau's data.

use std::cell::RefCell;

use super::dense::{DenseCache, DenseStep};
use super::tableau::{accumulate, Controller, ErrorEstimate, Tableau, MAX_K};
use super::{OdeSystem, Settings, Stats};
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

fn failed(t: f64, reason: impl Into<String>) -> Error {
    Error::IntegrationFailed {
        t,
        reason: reason.into(),
    }
}

fn check_runaway<const N: usize>(settings: &Settings<N>, stats: &Stats, t: f64) -> Result<()> {
    if stats.steps >= settings.max_steps {
        return Err(failed(
            t,
            format!("runaway step count: more than {} steps", settings.max_steps),
        ));
    }
    Ok(())
}

fn check_finite<const N: usize>(y: &[f64; N], t: f64, what: &str) -> Result<()> {
    match y.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(failed(
            t,
            format!("non-finite state{what} (component {i} = {})", y[i]),
        )),
        None => Ok(()),
    }
}

/// Stages `k[1..s]` and `y1` of a step of size `h` from `(t, y0)`; `k[0]` holds `f(t, y0)`.
#[inline]
fn stages<S: OdeSystem<N>, const N: usize>(
    tab: &Tableau,
    sys: &S,
    t: f64,
    h: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
) {
    let s = tab.stages;
    for i in 1..s {
        let mut acc = [0.0; N];
        accumulate(&mut acc, tab.a[i], &ws.k[..i]);
        for ((y, &y0), &d) in ws.ytmp.iter_mut().zip(&ws.y0).zip(&acc) {
            *y = y0 + h * d;
        }
        sys.rhs(t + tab.c[i] * h, &ws.ytmp, &mut ws.k[i]);
    }
    let mut acc = [0.0; N];
    accumulate(&mut acc, tab.b, &ws.k[..s]);
    for ((y, &y0), &d) in ws.y1.iter_mut().zip(&ws.y0).zip(&acc) {
        *y = y0 + h * d;
    }
    stats.evaluations += (s - 1) as u64;
}

/// Hairer's scaled error norm of the step just computed (≤ 1: accept). Evaluates the FSAL
/// stage `k[s] = f(t1, y1)` first when the estimator needs it.
fn error_norm<S: OdeSystem<N>, const N: usize>(
    tab: &Tableau,
    settings: &Settings<N>,
    sys: &S,
    t1: f64,
    h: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
) -> f64 {
    let s = tab.stages;
    let scale = |ws: &Workspace<N>, i: usize| {
        settings.atol[i] + settings.rtol * ws.y0[i].abs().max(ws.y1[i].abs())
    };
    match tab.error {
        ErrorEstimate::None => 0.0,
        ErrorEstimate::Embedded(e) => {
            sys.rhs(t1, &ws.y1, &mut ws.k[s]);
            stats.evaluations += 1;
            let mut d = [0.0; N];
            accumulate(&mut d, e, &ws.k[..=s]);
            let sum: f64 = (0..N).map(|i| (d[i] / scale(ws, i)).powi(2)).sum();
            h.abs() * (sum / N as f64).sqrt()
        }
        ErrorEstimate::Combined53 { e5, e3 } => {
            let (mut d5, mut d3) = ([0.0; N], [0.0; N]);
            accumulate(&mut d5, e5, &ws.k[..s]);
            accumulate(&mut d3, e3, &ws.k[..s]);
            let (mut sum5, mut sum3) = (0.0, 0.0);
            for i in 0..N {
                let sk = scale(ws, i);
                sum5 += (d5[i] / sk).powi(2);
                sum3 += (d3[i] / sk).powi(2);
            }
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

/// An accepted step: correct the state, complete `k[s] = f(t1, y1)`, show the step to the
/// caller, then make its end the next step's start. The callback's result is returned after
/// the commit, so that on an error the workspace holds the state the caller last saw.
fn accept<S: OdeSystem<N>, F: FnMut(&DenseStep<N>) -> Result<()>, const N: usize>(
    tab: &'static Tableau,
    sys: &S,
    t0: f64,
    t1: f64,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
    on_step: &mut F,
) -> Result<()> {
    let s = tab.stages;
    check_finite(&ws.y1, t1, "")?;
    sys.post_step(&mut ws.y1);
    check_finite(&ws.y1, t1, " after post_step")?;
    if !matches!(tab.error, ErrorEstimate::Embedded(_)) {
        sys.rhs(t1, &ws.y1, &mut ws.k[s]);
        stats.evaluations += 1;
    }
    stats.steps += 1;
    let result = {
        let step = DenseStep {
            t0,
            t1,
            y0: &ws.y0,
            y1: &ws.y1,
            k: &ws.k,
            tab,
            sys,
            cache: &ws.dense,
        };
        on_step(&step)
    };
    stats.evaluations += ws.dense.get_mut().reset();
    ws.y0 = ws.y1;
    ws.k[0] = ws.k[s];
    result
}

/// rk4 over `[t0, t_end]`: `n = ceil(L/h − 1e-9)` equal steps, so the segment's end is a step's
/// end and no sliver step is left.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_fixed<S: OdeSystem<N>, F: FnMut(&DenseStep<N>) -> Result<()>, const N: usize>(
    tab: &'static Tableau,
    settings: &Settings<N>,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
    sys: &S,
    t0: f64,
    t_end: f64,
    on_step: &mut F,
) -> Result<()> {
    let h_max = settings.step.expect("checked by Integrator::check");
    let len = t_end - t0;
    let n = (len / h_max - 1e-9).ceil().max(1.0);
    let count = n as u64; // saturating; a count that large is a runaway anyway
    let mut t = t0;
    for i in 1..=count {
        check_runaway(settings, stats, t)?;
        let t1 = if i == count {
            t_end
        } else {
            t0 + len * (i as f64 / n)
        };
        stages(tab, sys, t, t1 - t, ws, stats);
        accept(tab, sys, t, t1, ws, stats, on_step)?;
        t = t1;
    }
    Ok(())
}

/// Adaptive stepping over `[t0, t_end]` with Hairer's controller. `h_carry` holds the step the
/// controller proposes next, kept across segments.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_adaptive<
    S: OdeSystem<N>,
    F: FnMut(&DenseStep<N>) -> Result<()>,
    const N: usize,
>(
    tab: &'static Tableau,
    settings: &Settings<N>,
    ws: &mut Workspace<N>,
    stats: &mut Stats,
    h_carry: &mut Option<f64>,
    sys: &S,
    t0: f64,
    t_end: f64,
    on_step: &mut F,
) -> Result<()> {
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
    // Hairer's facold, the previous accepted error: his initial 1e-4 at each segment start.
    let mut err_old: f64 = 1e-4;
    let mut rejected_last = false;
    let mut t = t0;
    loop {
        check_runaway(settings, stats, t)?;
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
        stages(tab, sys, t, h_try, ws, stats);
        let err = error_norm(tab, settings, sys, t1, h_try, ws, stats);
        if !err.is_finite() {
            check_finite(&ws.y1, t, " in a trial step")?;
            return Err(failed(t, "non-finite state: non-finite error estimate"));
        }
        let fac11 = err.powf(ctl.expo);
        if err <= 1.0 {
            // Lund stabilisation: divide by the previous error^beta; clamp the ratio.
            let fac = fac11 / err_old.powf(ctl.beta) / ctl.safety;
            let mut h_new = h_try / fac.clamp(1.0 / ctl.fac_max, 1.0 / ctl.fac_min);
            if rejected_last {
                h_new = h_new.min(h_try);
            }
            if last && h_try < h {
                // The step was shortened to land on t_end: its error says little about the
                // step the controller wanted, so keep that one unless the error argues lower.
                h_new = h_new.max(h.min(h_try / fac));
            }
            err_old = err.max(1e-4);
            rejected_last = false;
            accept(tab, sys, t, t1, ws, stats, on_step)?;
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

//! Explicit Runge–Kutta integration with dense output: fixed-step RK4, adaptive Dormand–Prince
//! 5(4) and 8(5,3).
//!
//! One engine ([`engine`]) steps every method; the methods are data ([`tableau`], [`rk4`],
//! [`dopri5`], [`dop853`]). The state is a fixed-size `[f64; N]`, the system is a type parameter
//! (static dispatch), and every buffer lives in a workspace allocated once per [`Integrator`]:
//! the step loop does not allocate.
//!
//! A call to [`Integrator::integrate`] covers one segment on which the right-hand side is
//! smooth; the caller splits a run at its discontinuities (thruster edges). Each segment's last
//! step lands on its end exactly, and the adaptive step size is carried to the next segment.
//!
//! Evaluations of the right-hand side, per segment (what [`Stats::evaluations`] counts):
//! - rk4: `1 + 4·steps` (the first stage, then 3 stages and `f(t1, y1)` per step, which is the
//!   next step's first stage and the Hermite interpolant's end slope);
//! - dopri5: `1 + 6·(steps + rejected)`, plus 1 for the automatic initial step;
//! - dop853: `1 + 11·(steps + rejected) + steps`, plus 1 for the automatic initial step, plus 3
//!   for each step whose dense output is evaluated (the extra stages are computed lazily).
//!
//! The automatic initial step is computed only when no step size is known yet (first segment,
//! [`Settings::step`] is `None`).

mod dense;
mod dop853;
mod dopri5;
mod engine;
mod rk4;
mod tableau;

pub use dense::DenseStep;
pub use engine::POLL_STEPS;

pub(crate) use rk4::{shown_step, turn_limit_sq};
pub use rk4::{TURN_STOP, TURN_WARN};
use std::time::Instant;

use crate::error::{Error, Result};
use crate::spec::Method;
use engine::Workspace;

/// When the caller's observer wants to see a step: at the first accepted step that ends at or
/// after `at`, and in any case every few steps, so that a cancel flag read there is read often:
/// every [`FIRST_POLL`] steps at first, then as many as take about [`POLL_WALL`] of wall time
/// (doubling while steps are cheap, up to [`POLL_STEPS`]; cut when a costly environment makes a
/// step take milliseconds). The observer returns the next `at`. Kept by the caller across
/// segments and integrators.
#[derive(Debug, Clone, Copy)]
pub struct Wake {
    pub at: f64,
    pub(crate) countdown: u32,
    /// Steps between two looks when no row is due.
    pub(crate) poll: u32,
    /// When the observer last saw a step.
    pub(crate) seen: Option<Instant>,
}

/// Steps between the first looks at the cancel flag.
pub const FIRST_POLL: u32 = 16;
/// The wall time between two looks the pacing aims at, s.
pub const POLL_WALL: f64 = 0.005;

impl Wake {
    pub fn at(at: f64) -> Self {
        Wake {
            at,
            countdown: FIRST_POLL,
            poll: FIRST_POLL,
            seen: None,
        }
    }

    /// At an observed step: pace the next look (when this one came from the count, not from a
    /// row) by the wall time since the last, and restart the count.
    #[inline(never)]
    pub(crate) fn looked(&mut self) {
        let now = Instant::now();
        if let (0, Some(seen)) = (self.countdown, self.seen) {
            let dt = now.duration_since(seen).as_secs_f64();
            if dt > 2.0 * POLL_WALL {
                self.poll = ((f64::from(self.poll) * POLL_WALL / dt) as u32).max(1);
            } else if dt < 0.5 * POLL_WALL {
                self.poll = (self.poll * 2).min(POLL_STEPS);
            }
        }
        self.seen = Some(now);
        self.countdown = self.poll;
    }
}

/// An ODE `dy/dt = f(t, y)` with a state of `N` components.
pub trait OdeSystem<const N: usize> {
    /// dy/dt at (t, y).
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]);
    /// Called on every accepted step's new state (e.g. renormalise a quaternion). Default: nothing.
    /// The state is checked for non-finite values after this call (once per step), so it may
    /// see a non-finite state, which then fails the integration.
    ///
    /// For dopri5 the derivative at the step's end (FSAL stage, needed by the error test) is
    /// taken before this correction and reused as the next first stage: the mismatch is of the
    /// order of the correction, i.e. of the local error. rk4 and dop853 evaluate it after.
    fn post_step(&self, _t: f64, _y: &mut [f64; N]) {}

    /// |ω|², the square of the body's rotation rate in state `y`, rad²/s² (0: the system has
    /// no attitude). The fixed-step loop bounds the turn of a step with it (rk4.rs, "The turn
    /// of a step"): keep it a few multiplications.
    #[inline(always)]
    fn turn_rate_sq(&self, _y: &[f64; N]) -> f64 {
        0.0
    }

    /// Whether an accepted state lies in the model's domain (e.g. above the surface): tested on
    /// every accepted step with the finiteness scan, so keep it a compare or two. Default: yes.
    #[inline(always)]
    fn admissible(&self, _y: &[f64; N]) -> bool {
        true
    }

    /// The error that stops the integration at a state outside the domain.
    fn inadmissible(&self, t: f64, _y: &[f64; N]) -> Error {
        Error::IntegrationFailed {
            t,
            reason: "the state left the model's domain".into(),
        }
    }

    /// Inverse error scales per component for the adaptive methods' error norm, the mean of
    /// whose squares over the N components is tested against 1. Default: Hairer's
    /// component-wise `1/(atol_i + rtol·max(|y0_i|, |y1_i|))`. A system whose components form
    /// vectors may weigh each vector as a whole instead.
    #[inline(always)]
    fn error_weights(
        &self,
        y0: &[f64; N],
        y1: &[f64; N],
        rtol: f64,
        atol: &[f64; N],
        w: &mut [f64; N],
    ) {
        for n in 0..N {
            w[n] = 1.0 / (atol[n] + rtol * y0[n].abs().max(y1[n].abs()));
        }
    }
}

/// How to integrate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings<const N: usize> {
    pub method: Method,
    /// rk4: the largest step (required). Adaptive: first-step guess (None: Hairer's automatic initial step).
    pub step: Option<f64>,
    /// Relative tolerance of the adaptive methods (unused by rk4).
    pub rtol: f64,
    /// Absolute tolerance per component (the caller scales it per state component); each must be
    /// positive. Unused by rk4.
    pub atol: [f64; N],
    /// Largest step of the adaptive methods (None: unbounded).
    pub max_step: Option<f64>,
    /// Accepted steps allowed in total before IntegrationFailed("runaway step count").
    pub max_steps: u64,
}

/// Work done, cumulative over all segments of one [`Integrator`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected step attempts (adaptive methods).
    pub rejected: u64,
    /// Evaluations of the right-hand side (see the module documentation for the exact count).
    pub evaluations: u64,
    /// rk4: the first step that turned the body more than [`TURN_WARN`] (None: none did).
    pub fast_turn: Option<FastTurn>,
}

/// An rk4 step whose end turns the body faster than its step resolves well (rk4.rs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastTurn {
    /// The step's end, s.
    pub t: f64,
    /// |ω| there, rad/s.
    pub rate: f64,
    /// The step, s.
    pub step: f64,
}

impl Stats {
    /// The work of two integrators of one run together (the earlier fast turn).
    pub fn merged(&self, other: &Stats) -> Stats {
        Stats {
            steps: self.steps + other.steps,
            rejected: self.rejected + other.rejected,
            evaluations: self.evaluations + other.evaluations,
            fast_turn: match (self.fast_turn, other.fast_turn) {
                (Some(a), Some(b)) => Some(if b.t < a.t { b } else { a }),
                (a, b) => a.or(b),
            },
        }
    }
}

/// Integrates segment after segment with one method, carrying the step size between them.
pub struct Integrator<const N: usize> {
    settings: Settings<N>,
    ws: Box<Workspace<N>>,
    /// The step size the controller proposes next (adaptive methods), carried across segments.
    h: Option<f64>,
    stats: Stats,
}

impl<const N: usize> Integrator<N> {
    pub fn new(settings: Settings<N>) -> Self {
        Integrator {
            settings,
            ws: Box::new(Workspace::new()),
            h: None,
            stats: Stats::default(),
        }
    }

    /// Integrate y from t0 to exactly t_end (a segment with a smooth right-hand side: the caller
    /// splits the run at discontinuities). Never steps past t_end; the last step lands on t_end
    /// exactly. After an accepted step that `wake` asks for, calls `on_step(&DenseStep)`, which
    /// returns the next wake time; an Err from it stops the integration and is returned. The adaptive step size is carried from one segment to the
    /// next (restart: the first stage is re-evaluated since the RHS changed at the edge; the step
    /// guess is kept, clipped to the segment). y is updated in place to the state at t_end.
    ///
    /// On an error, y holds the state of the last accepted step (t0's state if none was).
    /// `t_end == t0` does nothing; `t_end < t0` (backward integration) is refused.
    pub fn integrate<S: OdeSystem<N>, F: FnMut(&DenseStep<N>) -> Result<f64>>(
        &mut self,
        sys: &S,
        t0: f64,
        y: &mut [f64; N],
        t_end: f64,
        wake: &mut Wake,
        mut on_step: F,
    ) -> Result<()> {
        self.check(t0, t_end)?;
        if t_end == t0 {
            return Ok(());
        }
        if !y.iter().all(|v| v.is_finite()) {
            return Err(Error::IntegrationFailed {
                t: t0,
                reason: "non-finite initial state".into(),
            });
        }
        let ws = &mut *self.ws;
        ws.y0 = *y;
        // A segment starts afresh: its right-hand side may differ from the previous one's.
        sys.rhs(t0, &ws.y0, &mut ws.k[0]);
        self.stats.evaluations += 1;
        // One monomorphised engine loop per method (see `engine`): the tableau is a constant
        // inside each.
        let (settings, stats, h) = (&self.settings, &mut self.stats, &mut self.h);

        let result = match settings.method {
            Method::Rk4 => {
                rk4::run::<_, _, N>(settings, ws, stats, wake, sys, t0, t_end, &mut on_step)
            }
            Method::Dopri5 => engine::run_adaptive::<dopri5::Dopri5, _, _, N>(
                settings,
                ws,
                stats,
                wake,
                h,
                sys,
                t0,
                t_end,
                &mut on_step,
            ),
            Method::Dop853 => engine::run_adaptive::<dop853::Dop853, _, _, N>(
                settings,
                ws,
                stats,
                wake,
                h,
                sys,
                t0,
                t_end,
                &mut on_step,
            ),
        };
        *y = ws.y0;
        result
    }

    /// [`integrate`](Self::integrate) showing every accepted step to `on_step`.
    pub fn integrate_all<S: OdeSystem<N>, F: FnMut(&DenseStep<N>) -> Result<()>>(
        &mut self,
        sys: &S,
        t0: f64,
        y: &mut [f64; N],
        t_end: f64,
        mut on_step: F,
    ) -> Result<()> {
        let mut wake = Wake::at(f64::NEG_INFINITY);
        self.integrate(sys, t0, y, t_end, &mut wake, |step| {
            on_step(step).map(|_| f64::NEG_INFINITY)
        })
    }

    /// Work done so far, cumulative over all segments.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Moves the recorded fast turn by `dt`: for a segment integrated in its own time (from 0)
    /// whose 0 is the run's `dt`.
    pub fn offset_fast_turn(&mut self, dt: f64) {
        if let Some(f) = self.stats.fast_turn.as_mut() {
            f.t += dt;
        }
    }

    pub fn settings(&self) -> &Settings<N> {
        &self.settings
    }

    /// The step size the adaptive controller will try next (None before the first step, and
    /// always for rk4).
    pub fn next_step(&self) -> Option<f64> {
        self.h
    }

    /// Hand over the step size another integrator of the same run proposed (the coasting and
    /// the firing systems of one propagation take turns).
    pub fn set_next_step(&mut self, h: Option<f64>) {
        if h.is_some() {
            self.h = h;
        }
    }

    /// Refuse settings or a segment the engine cannot honour, before any evaluation.
    fn check(&self, t0: f64, t_end: f64) -> Result<()> {
        let s = &self.settings;
        if !(t0.is_finite() && t_end.is_finite()) {
            return Err(Error::invalid(
                "integrator.t_end",
                format!("segment [{t0}, {t_end}] is not finite"),
            ));
        }
        if t_end < t0 {
            return Err(Error::invalid(
                "integrator.t_end",
                format!("t_end = {t_end} is before t0 = {t0}"),
            ));
        }
        let positive = |h: Option<f64>| h.is_none_or(|h| h.is_finite() && h > 0.0);
        if !positive(s.step) {
            return Err(Error::invalid(
                "integrator.step",
                "must be positive and finite",
            ));
        }
        if !positive(s.max_step) {
            return Err(Error::invalid(
                "integrator.max_step",
                "must be positive and finite",
            ));
        }
        match s.method {
            Method::Rk4 if s.step.is_none() => {
                Err(Error::invalid("integrator.step", "rk4 needs a step"))
            }
            Method::Rk4 => Ok(()),
            Method::Dopri5 | Method::Dop853 => {
                if !(s.rtol.is_finite() && s.rtol >= 0.0) {
                    return Err(Error::invalid(
                        "integrator.rtol",
                        "must be finite and non-negative",
                    ));
                }
                match s.atol.iter().position(|a| !(a.is_finite() && *a > 0.0)) {
                    Some(i) => Err(Error::invalid(
                        format!("integrator.atol[{i}]"),
                        "must be positive and finite",
                    )),
                    None => Ok(()),
                }
            }
        }
    }
}

//! Dense output: the solution anywhere inside an accepted step, from the step's stages.
//!
//! The interpolation coefficients are computed on the first [`DenseStep::eval`] of a step and
//! cached for the step's other evaluations; a step nobody samples costs nothing. For dop853 this
//! includes the three extra stages (three evaluations of the right-hand side). Those go
//! through `&dyn OdeSystem`, the one dynamic call of the engine, so that `DenseStep` carries no
//! system type parameter; it is taken at most three times per sampled step.

use std::cell::RefCell;

use super::tableau::{accumulate, DenseKind, Tableau};
use super::OdeSystem;

/// Interpolation coefficients of the current step (Hairer's `rcont`), built lazily.
pub(crate) struct DenseCache<const N: usize> {
    ready: bool,
    /// Right-hand-side evaluations made since the last [`reset`](Self::reset).
    evaluations: u64,
    r: [[f64; N]; 8],
    /// DOP853's dense-output stages 14–16.
    extra: [[f64; N]; 3],
    ytmp: [f64; N],
}

impl<const N: usize> DenseCache<N> {
    pub fn new() -> Self {
        DenseCache {
            ready: false,
            evaluations: 0,
            r: [[0.0; N]; 8],
            extra: [[0.0; N]; 3],
            ytmp: [0.0; N],
        }
    }

    /// Forget the step; return the evaluations it made, for the integrator's count.
    pub fn reset(&mut self) -> u64 {
        self.ready = false;
        std::mem::take(&mut self.evaluations)
    }
}

/// One accepted step, able to evaluate the solution anywhere in [t0, t1] (dense output).
pub struct DenseStep<'a, const N: usize> {
    pub(super) t0: f64,
    pub(super) t1: f64,
    pub(super) y0: &'a [f64; N],
    pub(super) y1: &'a [f64; N],
    /// f(t0, y0) and f(t1, y1), the Hermite interpolant's end slopes.
    pub(super) f0: &'a [f64; N],
    pub(super) f1: &'a [f64; N],
    /// The step's stages `k[0..=s]` (unused by the Hermite interpolant: rk4 passes none).
    pub(super) k: &'a [[f64; N]],
    pub(super) tab: &'static Tableau,
    pub(super) sys: &'a dyn OdeSystem<N>,
    pub(super) cache: &'a RefCell<DenseCache<N>>,
}

impl<'a, const N: usize> DenseStep<'a, N> {
    pub fn t0(&self) -> f64 {
        self.t0
    }

    pub fn t1(&self) -> f64 {
        self.t1
    }

    /// State at t0.
    pub fn y0(&self) -> &[f64; N] {
        self.y0
    }

    /// State at t1 (after post_step).
    pub fn y1(&self) -> &[f64; N] {
        self.y1
    }

    /// Dense output at `t` in [t0, t1]: cubic Hermite (rk4), 4th order (dopri5), 7th order
    /// (dop853). The ends return the step's states exactly. Outside [t0, t1] the polynomial
    /// extrapolates, with no accuracy promised.
    pub fn eval(&self, t: f64, out: &mut [f64; N]) {
        if t == self.t1 {
            *out = *self.y1;
            return;
        }
        if t == self.t0 {
            *out = *self.y0;
            return;
        }
        let mut cache = self.cache.borrow_mut();
        if !cache.ready {
            self.prepare(&mut cache);
        }
        let theta = (t - self.t0) / (self.t1 - self.t0);
        let theta1 = 1.0 - theta;
        let m = self.tab.dense.terms();
        // Hairer's nested form: the factor after r_j is θ for even j, 1 - θ for odd j.
        for (i, o) in out.iter_mut().enumerate() {
            let mut acc = cache.r[m - 1][i];
            for j in (0..m - 1).rev() {
                acc = cache.r[j][i] + if j % 2 == 0 { theta } else { theta1 } * acc;
            }
            *o = acc;
        }
    }

    fn prepare(&self, cache: &mut DenseCache<N>) {
        let h = self.t1 - self.t0;
        let s = self.tab.stages;
        let (k, y0, y1, f0, f1) = (self.k, self.y0, self.y1, self.f0, self.f1);
        let DenseCache {
            r,
            extra,
            ytmp,
            evaluations,
            ready,
        } = cache;
        for i in 0..N {
            let dy = y1[i] - y0[i];
            let bspl = h * f0[i] - dy;
            r[0][i] = y0[i];
            r[1][i] = dy;
            r[2][i] = bspl;
            r[3][i] = dy - h * f1[i] - bspl;
        }
        match self.tab.dense {
            DenseKind::Hermite => {}
            DenseKind::Quartic(d) => {
                let mut acc = [0.0; N];
                accumulate(&mut acc, d, &k[..=s]);
                r[4] = acc.map(|v| h * v);
            }
            DenseKind::Septic { c, a, d } => {
                for m in 0..3 {
                    let (main, ext) = a[m].split_at(s + 1);
                    let mut acc = [0.0; N];
                    accumulate(&mut acc, main, &k[..=s]);
                    accumulate(&mut acc, ext, &extra[..m]);
                    for i in 0..N {
                        ytmp[i] = y0[i] + h * acc[i];
                    }
                    self.sys.rhs(self.t0 + c[m] * h, ytmp, &mut extra[m]);
                }
                *evaluations += 3;
                for (row, dr) in d.iter().enumerate() {
                    let (main, ext) = dr.split_at(s + 1);
                    let mut acc = [0.0; N];
                    accumulate(&mut acc, main, &k[..=s]);
                    accumulate(&mut acc, ext, &extra[..]);
                    r[4 + row] = acc.map(|v| h * v);
                }
            }
        }
        *ready = true;
    }
}

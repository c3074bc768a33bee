//! A bounded-variable dual simplex for the allocation's linear programme (allocation.rs):
//!
//! ```text
//! minimise cᵀx   subject to   A x = b,   0 ≤ x ≤ ub   (ub may be +∞)
//! ```
//! with `A` of `ROWS` = 6 rows (torque and net force) and a few dozen columns, kept as a dense
//! tableau `[B⁻¹A | B⁻¹]` with its reduced-cost row. Between control periods only `b` (the torque)
//! changes, and a basis's reduced costs do not depend on `b`: the last optimal basis stays dual
//! feasible, so each solve starts from it and usually needs no pivot or a few (Koberstein,
//! *The dual simplex method, techniques for a fast and stable implementation*, ch. 3, for the
//! boxed ratio test used here).
//!
//! Pivots take the most infeasible row and, in the ratio test, the largest pivot among the
//! near-ties (Harris's two passes); after `BLAND_AFTER` pivots in one solve both choices switch to
//! Bland's smallest-index rule, which cannot cycle. Every few dozen pivots the tableau is
//! rebuilt from the basis to shed rounding, and the answer is checked (residual, bounds,
//! reduced-cost signs) before it is returned: a failed check is an error, and the caller falls
//! back to the interior-point solver.

use nalgebra::{SMatrix, SVector};

pub const ROWS: usize = 6;

/// A pivot below this (relative to the row's largest entry) is refused: it would amplify rounding.
const PIVOT_TOL: f64 = 1e-9;
/// Primal bounds are met to this (the data are normalised to order one).
const PRIMAL_TOL: f64 = 1e-11;
/// Reduced costs may have the wrong sign by this much (Harris's tolerance).
const DUAL_TOL: f64 = 1e-11;
/// Pivots in one solve before the smallest-index rule takes over.
pub const BLAND_AFTER: usize = 50;
/// Pivots between two rebuilds of the tableau from the basis.
const REFACTOR_EVERY: usize = 64;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Failure {
    /// More pivots than allowed.
    PivotLimit,
    /// No entering column: the problem is infeasible (the allocation's slacks make this a sign
    /// of lost accuracy).
    NoEntering,
    /// The basis became singular or the answer failed its check.
    Numerical,
}

pub struct DualSimplex {
    cols: usize,
    a: Vec<f64>, // ROWS × cols, row-major
    c: Vec<f64>,
    ub: Vec<f64>,
    basis: [usize; ROWS],
    start: [usize; ROWS],
    is_basic: Vec<bool>,
    at_upper: Vec<bool>,
    /// `[B⁻¹A | B⁻¹]`, ROWS × (cols + ROWS), row-major.
    tab: Vec<f64>,
    /// Reduced costs `c − c_Bᵀ B⁻¹ A`.
    d: Vec<f64>,
    xb: [f64; ROWS],
    b: [f64; ROWS],
    since_refactor: usize,
    /// The most pivots one solve may take, and those before Bland's rule takes over.
    pub max_pivots: usize,
    pub bland_after: usize,
    /// Pivots of the last solve.
    pub pivots: usize,
    /// The solution of the last successful solve.
    pub x: Vec<f64>,
}

impl DualSimplex {
    /// `a` row-major (ROWS × cols); `basis`: columns that form the identity, one per row, whose
    /// reduced costs against the other columns can be made dual feasible by putting every boxed
    /// column of negative reduced cost at its upper bound. Returns None otherwise.
    pub fn new(a: Vec<f64>, c: Vec<f64>, ub: Vec<f64>, basis: [usize; ROWS]) -> Option<Self> {
        let cols = c.len();
        if a.len() != ROWS * cols || ub.len() != cols {
            return None;
        }
        for (r, &j) in basis.iter().enumerate() {
            if j >= cols || (0..ROWS).any(|i| a[i * cols + j] != if i == r { 1.0 } else { 0.0 }) {
                return None;
            }
        }
        let mut s = DualSimplex {
            cols,
            a,
            c,
            ub,
            basis,
            start: basis,
            is_basic: vec![false; cols],
            at_upper: vec![false; cols],
            tab: vec![0.0; ROWS * (cols + ROWS)],
            d: vec![0.0; cols],
            xb: [0.0; ROWS],
            b: [0.0; ROWS],
            since_refactor: 0,
            max_pivots: 500,
            bland_after: BLAND_AFTER,
            pivots: 0,
            x: vec![0.0; cols],
        };
        s.reset().then_some(s)
    }

    /// Back to the starting basis (after a failure); false if it is not dual feasible.
    pub fn reset(&mut self) -> bool {
        self.basis = self.start;
        self.is_basic.fill(false);
        self.at_upper.fill(false);
        for &j in &self.start {
            self.is_basic[j] = true;
        }
        if !self.refactor() {
            return false;
        }
        for j in 0..self.cols {
            if !self.is_basic[j] && self.d[j] < 0.0 {
                if !self.ub[j].is_finite() {
                    return false;
                }
                self.at_upper[j] = true;
            }
        }
        true
    }

    fn width(&self) -> usize {
        self.cols + ROWS
    }

    /// Rebuilds the tableau and reduced costs from the basis; false if the basis is singular.
    fn refactor(&mut self) -> bool {
        let cols = self.cols;
        let bm = SMatrix::<f64, ROWS, ROWS>::from_fn(|i, k| self.a[i * cols + self.basis[k]]);
        let Some(binv) = bm.try_inverse() else {
            return false;
        };
        if !binv.iter().all(|v| v.is_finite()) {
            return false;
        }
        let w = self.width();
        for i in 0..ROWS {
            for j in 0..cols {
                self.tab[i * w + j] = (0..ROWS).map(|k| binv[(i, k)] * self.a[k * cols + j]).sum();
            }
            for k in 0..ROWS {
                self.tab[i * w + cols + k] = binv[(i, k)];
            }
        }
        // Basic columns are exactly unit vectors.
        for (r, &j) in self.basis.iter().enumerate() {
            for i in 0..ROWS {
                self.tab[i * w + j] = if i == r { 1.0 } else { 0.0 };
            }
        }
        let cb = SVector::<f64, ROWS>::from_fn(|k, _| self.c[self.basis[k]]);
        let y = binv.transpose() * cb;
        for j in 0..cols {
            self.d[j] = if self.is_basic[j] {
                0.0
            } else {
                self.c[j] - (0..ROWS).map(|k| y[k] * self.a[k * cols + j]).sum::<f64>()
            };
        }
        self.since_refactor = 0;
        true
    }

    /// Basic values `B⁻¹ (b − Σ_upper a_j ub_j)`, from the tableau.
    fn primal(&mut self) {
        let (cols, w) = (self.cols, self.width());
        for i in 0..ROWS {
            let row = &self.tab[i * w..(i + 1) * w];
            let mut v: f64 = (0..ROWS).map(|k| row[cols + k] * self.b[k]).sum();
            for (j, r) in row.iter().enumerate().take(cols) {
                if self.at_upper[j] {
                    v -= r * self.ub[j];
                }
            }
            self.xb[i] = v;
        }
    }

    /// The row to leave the basis and whether it leaves to its upper bound.
    fn leaving(&self, bland: bool) -> Option<(usize, bool)> {
        let mut best: Option<(usize, bool)> = None;
        let mut score = 0.0;
        for r in 0..ROWS {
            let (x, ub) = (self.xb[r], self.ub[self.basis[r]]);
            let (infeas, up) = if x < -PRIMAL_TOL {
                (-x, false)
            } else if x > ub + PRIMAL_TOL {
                (x - ub, true)
            } else {
                continue;
            };
            let better = match best {
                None => true,
                Some((b, _)) => {
                    if bland {
                        self.basis[r] < self.basis[b]
                    } else {
                        infeas > score
                    }
                }
            };
            if better {
                best = Some((r, up));
                score = infeas;
            }
        }
        best
    }

    /// The entering column for leaving row `r` (the boxed ratio test).
    fn entering(&self, r: usize, up: bool, bland: bool) -> Option<usize> {
        let w = self.width();
        let row = &self.tab[r * w..r * w + self.cols];
        let scale = row.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
        let tol = PIVOT_TOL * scale;
        // A column can enter if moving it off its bound moves x_r towards the violated bound.
        let eligible = |j: usize| -> bool {
            if self.is_basic[j] {
                return false;
            }
            let alpha = row[j];
            match (up, self.at_upper[j]) {
                (false, false) | (true, true) => alpha < -tol,
                (false, true) | (true, false) => alpha > tol,
            }
        };
        if bland {
            let mut best: Option<(usize, f64)> = None;
            for j in (0..self.cols).filter(|&j| eligible(j)) {
                let ratio = self.d[j].abs() / row[j].abs();
                if best.is_none_or(|(_, b)| ratio < b - DUAL_TOL) {
                    best = Some((j, ratio));
                }
            }
            return best.map(|(j, _)| j);
        }
        // Harris: the largest step any column allows with its reduced cost relaxed by the
        // tolerance, then the largest pivot among the columns within it.
        let mut bound = f64::INFINITY;
        for j in (0..self.cols).filter(|&j| eligible(j)) {
            bound = bound.min((self.d[j].abs() + DUAL_TOL) / row[j].abs());
        }
        let mut best: Option<usize> = None;
        for j in (0..self.cols).filter(|&j| eligible(j)) {
            if self.d[j].abs() / row[j].abs() <= bound
                && best.is_none_or(|b| row[j].abs() > row[b].abs())
            {
                best = Some(j);
            }
        }
        best
    }

    fn pivot(&mut self, r: usize, q: usize) {
        let w = self.width();
        let p = self.tab[r * w + q];
        for v in &mut self.tab[r * w..(r + 1) * w] {
            *v /= p;
        }
        for i in (0..ROWS).filter(|&i| i != r) {
            let f = self.tab[i * w + q];
            if f != 0.0 {
                for j in 0..w {
                    self.tab[i * w + j] -= f * self.tab[r * w + j];
                }
                self.tab[i * w + q] = 0.0;
            }
        }
        let f = self.d[q];
        for j in 0..self.cols {
            self.d[j] -= f * self.tab[r * w + j];
        }
        self.d[q] = 0.0;
        self.tab[r * w + q] = 1.0;
        let leaving = self.basis[r];
        self.is_basic[leaving] = false;
        self.is_basic[q] = true;
        self.at_upper[q] = false;
        self.basis[r] = q;
        self.since_refactor += 1;
    }

    /// Solves for the right-hand side `b` from the last basis.
    pub fn solve(&mut self, b: &[f64; ROWS]) -> Result<&[f64], Failure> {
        self.b = *b;
        self.pivots = 0;
        let mut rebuilt = false;
        loop {
            if self.since_refactor >= REFACTOR_EVERY && !self.refactor() {
                return Err(Failure::Numerical);
            }
            self.primal();
            let bland = self.pivots >= self.bland_after;
            let Some((r, up)) = self.leaving(bland) else {
                if self.check() {
                    return Ok(&self.x);
                }
                // Rounding: rebuild once and carry on from the same basis.
                if rebuilt || !self.refactor() {
                    return Err(Failure::Numerical);
                }
                rebuilt = true;
                continue;
            };
            if self.pivots >= self.max_pivots {
                return Err(Failure::PivotLimit);
            }
            let Some(q) = self.entering(r, up, bland) else {
                return Err(Failure::NoEntering);
            };
            let leaving = self.basis[r];
            self.pivot(r, q);
            // The leaving column goes to the bound it violated.
            self.at_upper[leaving] = up;
            self.pivots += 1;
        }
    }

    /// Writes `x` and checks it: within bounds, `A x = b`, reduced costs of the right signs.
    fn check(&mut self) -> bool {
        for j in 0..self.cols {
            self.x[j] = if self.at_upper[j] { self.ub[j] } else { 0.0 };
        }
        for (r, &j) in self.basis.iter().enumerate() {
            self.x[j] = self.xb[r].clamp(0.0, self.ub[j]);
        }
        let cols = self.cols;
        let bnorm = self.b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for i in 0..ROWS {
            let ax: f64 = (0..cols).map(|j| self.a[i * cols + j] * self.x[j]).sum();
            if !((ax - self.b[i]).abs() <= 1e-10 * bnorm) {
                return false;
            }
        }
        let dnorm = self.c.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        (0..cols).all(|j| {
            self.is_basic[j]
                || if self.at_upper[j] {
                    self.d[j] <= 10.0 * DUAL_TOL * dnorm
                } else {
                    self.d[j] >= -10.0 * DUAL_TOL * dnorm
                }
        })
    }
}

//! A Runge–Kutta method as data: its Butcher tableau, and what it adds to it (error estimate,
//! dense output, step-size controller). The engine reads these; it holds no method by name.

/// Stage derivatives kept for one step: the stages of the largest method (DOP853, 12) plus the
/// derivative at the step's end, `k[stages] = f(t1, y1)`, which is also the next step's `k[0]`.
pub(crate) const MAX_K: usize = 13;

/// An explicit Runge–Kutta method.
///
/// With `s = stages`: `k[0] = f(t0, y0)`; `k[i] = f(t0 + c[i] h, y0 + h Σ_j a[i][j] k[j])`
/// for `i` in `1..s`; `y1 = y0 + h Σ_i b[i] k[i]`. All methods here are used FSAL-style: the
/// derivative at the step's end is stored in `k[s]` and reused as the next step's first stage.
pub(crate) struct Tableau {
    pub stages: usize,
    pub c: &'static [f64],
    /// Row `i` holds `a[i][0..i]`; row 0 is empty.
    pub a: &'static [&'static [f64]],
    pub b: &'static [f64],
    /// `q` in Hairer's initial-step rule `h = (0.01 / ‖f'‖)^(1/q)`.
    pub order: f64,
    pub error: ErrorEstimate,
    pub dense: DenseKind,
    pub control: Controller,
}

impl Tableau {
    /// Row `i` of `a`, empty past the last stage.
    pub const fn row(&self, i: usize) -> &'static [f64] {
        if i < self.a.len() {
            self.a[i]
        } else {
            &[]
        }
    }

    /// Node `c[i]`, 0 past the last stage.
    pub const fn node(&self, i: usize) -> f64 {
        if i < self.c.len() {
            self.c[i]
        } else {
            0.0
        }
    }
}

/// How the local error of a step is estimated.
pub(crate) enum ErrorEstimate {
    /// Fixed step (rk4): no estimate, every step is accepted.
    None,
    /// `err = h Σ_i e[i] k[i]` over `k[0..=s]`: needs `k[s] = f(t1, y1)` before the test
    /// (DOPRI5: the FSAL stage is part of the embedded 4th-order formula).
    Embedded(&'static [f64]),
    /// DOP853's combination of a 5th- and a 3rd-order estimate over `k[0..s]`
    /// (HNW I, §II.10): `err = |h| ‖e5‖² / sqrt(‖e5‖² + 0.01 ‖e3‖²)`, RMS-scaled.
    Combined53 {
        e5: &'static [f64],
        e3: &'static [f64],
    },
}

/// How the solution is interpolated inside an accepted step.
///
/// All kinds share Hairer's nested form in `θ = (t - t0)/h`, `θ' = 1 - θ`:
/// `y(θ) = r0 + θ(r1 + θ'(r2 + θ(r3 + θ'(r4 + θ(r5 + θ'(r6 + θ r7))))))`,
/// with `r0 = y0`, `r1 = y1 - y0`, `r2 = h f0 - r1`, `r3 = r1 - h f1 - r2` (which alone is the
/// cubic Hermite interpolant) and higher terms that vanish at both ends.
pub(crate) enum DenseKind {
    /// Cubic Hermite from `y0, f0, y1, f1` (rk4; 3rd-order accurate, local error O(h⁴)).
    Hermite,
    /// DOPRI5's 4th-order continuous extension: `r4 = h Σ_i d[i] k[i]` over `k[0..=s]`.
    Quartic(&'static [f64]),
    /// DOP853's 7th-order continuous extension: three extra stages (numbered 14–16 in Hairer's
    /// code) with nodes `c` and rows `a` over `k[0..=s]` followed by the earlier extra stages,
    /// then `r4..r7 = h Σ_j d[row][j] K[j]` over the 16 stages `K = (k[0..=s], extra[0..3])`.
    Septic {
        c: &'static [f64; 3],
        a: &'static [&'static [f64]; 3],
        d: &'static [[f64; 16]; 4],
    },
}

impl DenseKind {
    /// Number of `r` terms in the nested form.
    pub fn terms(&self) -> usize {
        match self {
            DenseKind::Hermite => 4,
            DenseKind::Quartic(_) => 5,
            DenseKind::Septic { .. } => 8,
        }
    }
}

/// Hairer's step-size controller (HNW I §II.4, with Lund's "beta" stabilisation, §IV.2):
/// `fac = err^expo / err_prev^beta`, new step `h · clamp(safety / fac, fac_min, fac_max)`;
/// a rejected step shrinks by `max(fac_min, safety / err^expo)`.
pub(crate) struct Controller {
    pub safety: f64,
    pub fac_min: f64,
    pub fac_max: f64,
    pub beta: f64,
    /// Hairer's `expo1`: `1/(q+1) - beta·(correction)` for an error estimator of order `q`.
    pub expo: f64,
}

/// A method as a type whose tableau is a compile-time constant. The engine is generic over it
/// (one monomorphised copy per method, chosen by a `match` in [`Integrator`]), so its stage
/// loops run over constant rows: LLVM unrolls them, folds the coefficients into the code and
/// drops the zero ones, leaving the stage combinations a hand-written method would have.
///
/// [`Integrator`]: super::Integrator
pub(crate) trait Scheme {
    const TAB: &'static Tableau;
}

/// `Σ_j coeffs[j] · k[j][n]` in ascending `j`, skipping zero coefficients (the tableaux are
/// sparse). Inlined with a constant row it unrolls into the row's non-zero products only.
///
/// The sum starts from `-0.0`, the identity of floating-point addition (`-0.0 + x == x` for
/// every `x`; `0.0 + (-0.0)` is `0.0`), so the compiler can drop the first addition.
#[inline(always)]
pub(crate) fn dot<const N: usize>(coeffs: &[f64], k: &[[f64; N]; MAX_K], n: usize) -> f64 {
    let mut acc = -0.0;
    for (j, &a) in coeffs.iter().enumerate() {
        if a != 0.0 {
            acc += a * k[j][n];
        }
    }
    acc
}

/// Σ_j coeffs[j] · k[j] added into `acc`, skipping zero coefficients (the tableaux are sparse).
/// For the dense output, whose tableau is not a constant (see [`dot`] for the engine's).
#[inline(always)]
pub(crate) fn accumulate<const N: usize>(acc: &mut [f64; N], coeffs: &[f64], k: &[[f64; N]]) {
    for (&a, kj) in coeffs.iter().zip(k) {
        if a != 0.0 {
            for (s, &v) in acc.iter_mut().zip(kj) {
                *s += a * v;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    //! Order conditions the tableaux must meet; a mistyped digit fails one of them.
    use super::super::{dop853::DOP853, dopri5::DOPRI5, rk4::RK4};
    use super::*;

    fn check_rows(tab: &Tableau) {
        assert_eq!(tab.c.len(), tab.stages);
        assert_eq!(tab.b.len(), tab.stages);
        for (i, row) in tab.a.iter().enumerate() {
            assert_eq!(row.len(), i, "row {i}");
            let sum: f64 = row.iter().sum();
            assert!(
                (sum - tab.c[i]).abs() < 1e-14,
                "row {i}: Σa = {sum}, c = {}",
                tab.c[i]
            );
        }
    }

    /// Σ b_i c_i^m = 1/(m+1): the quadrature conditions up to the method's order.
    fn check_quadrature(b: &[f64], c: &[f64], order: usize, tol: f64) {
        for m in 0..order {
            let sum: f64 = b.iter().zip(c).map(|(b, c)| b * c.powi(m as i32)).sum();
            assert!((sum - 1.0 / (m as f64 + 1.0)).abs() < tol, "m = {m}: {sum}");
        }
    }

    #[test]
    fn tableaux_meet_order_conditions() {
        for tab in [&RK4, &DOPRI5, &DOP853] {
            check_rows(tab);
        }
        check_quadrature(RK4.b, RK4.c, 4, 1e-15);
        check_quadrature(DOPRI5.b, DOPRI5.c, 5, 1e-15);
        check_quadrature(DOP853.b, DOP853.c, 8, 1e-14);
        // Σ a_ij c_j = c_i²/2 for DOP853's stages past the second (its stage-order condition).
        for (i, row) in DOP853.a.iter().enumerate().skip(2) {
            let sum: f64 = row.iter().zip(DOP853.c).map(|(a, c)| a * c).sum();
            assert!(
                (sum - DOP853.c[i].powi(2) / 2.0).abs() < 1e-13,
                "row {i}: {sum}"
            );
        }
    }

    #[test]
    fn error_and_dense_coefficients_are_consistent() {
        // An error estimator is a difference of two solutions: its weights sum to zero.
        let ErrorEstimate::Embedded(e) = DOPRI5.error else {
            panic!()
        };
        assert!(e.iter().sum::<f64>().abs() < 1e-15);
        let ErrorEstimate::Combined53 { e5, e3 } = DOP853.error else {
            panic!()
        };
        assert!(e5.iter().sum::<f64>().abs() < 1e-14);
        assert!(e3.iter().sum::<f64>().abs() < 1e-14);
        // The extra dense stages are consistent stages: Σa = c.
        let DenseKind::Septic { c, a, d } = DOP853.dense else {
            panic!()
        };
        for (row, ci) in a.iter().zip(c) {
            assert!((row.iter().sum::<f64>() - ci).abs() < 1e-13);
        }
        // The dense polynomial terms r4.. vanish for y' = const (all stages equal): Σd = 0.
        for row in d {
            assert!(
                row.iter().sum::<f64>().abs() < 1e-11,
                "{}",
                row.iter().sum::<f64>()
            );
        }
        let DenseKind::Quartic(d5) = DOPRI5.dense else {
            panic!()
        };
        assert!(d5.iter().sum::<f64>().abs() < 1e-14);
    }
}

//! The slowly varying terms of the environment, evaluated every `update` seconds along the orbit
//! and extrapolated in between (docs/environment.md, "How often the environment is evaluated").
//!
//! The field beyond J2, the density, the Sun's and the Moon's positions, the shadow and the
//! geomagnetic field change on scales of tens of seconds along a low orbit (the field's degree
//! 120 terms over ~40 s, the density over minutes), while a fixed-step integrator may step every
//! 0.1 s and evaluate four or more times a step. So the exact terms are taken at accepted states
//! no closer than `update` apart (the knots), and a stage in between reads the quadratic through
//! the last three knots. The error of that extrapolation over one interval Δ is about
//! |f‴| Δ³ (for the degree-120 field at 500 km, 1e-11 m/s² at Δ = 1 s): far below what the
//! integrator itself commits. Whenever the knots do not bracket the stage closely (the first two
//! intervals, an adaptive step longer than `update`, `update` = 0) the terms are evaluated
//! exactly at the stage's own state instead.

/// A few knots of a vector of `M` slow values, and their extrapolation.
#[derive(Debug, Clone)]
pub struct SlowTerms<const M: usize> {
    update: f64,
    times: [f64; 3],
    values: [[f64; M]; 3],
    /// 1 / Π (t_i − t_j) of each knot's Lagrange weight, kept from `push`: no division a stage.
    inv_denominators: [f64; 3],
    /// Knots held (0..=3); the newest is at index 2.
    held: usize,
}

impl<const M: usize> SlowTerms<M> {
    pub fn new(update: f64) -> Self {
        SlowTerms {
            update,
            times: [f64::NAN; 3],
            values: [[0.0; M]; 3],
            inv_denominators: [0.0; 3],
            held: 0,
        }
    }

    /// Whether an accepted state at `t` should become a knot.
    #[inline(always)]
    pub fn wants(&self, t: f64) -> bool {
        self.update > 0.0 && (self.held == 0 || t - self.times[2] >= self.update)
    }

    pub fn push(&mut self, t: f64, value: [f64; M]) {
        self.times.rotate_left(1);
        self.values.rotate_left(1);
        self.times[2] = t;
        self.values[2] = value;
        self.held = (self.held + 1).min(3);
        let [t0, t1, t2] = self.times;
        self.inv_denominators = [
            1.0 / ((t0 - t1) * (t0 - t2)),
            1.0 / ((t1 - t0) * (t1 - t2)),
            1.0 / ((t2 - t0) * (t2 - t1)),
        ];
    }

    /// The extrapolated values at `t`, when three knots at most `2 update + ε` apart end at most
    /// `update` before `t` (and not after it: a stage never lies before the accepted state).
    #[inline(always)]
    pub fn at(&self, t: f64) -> Option<[f64; M]> {
        if self.held < 3 {
            return None;
        }
        let [t0, t1, t2] = self.times;
        let ahead = t - t2;
        // The spacing of accepted steps may exceed `update` by one step; beyond twice it, the
        // knots are too far apart to stand for the curve (an adaptive integrator's long steps).
        if !(ahead >= -1e-9 * self.update.max(t2.abs())
            && ahead <= self.update
            && t2 - t0 <= 4.0 * self.update)
        {
            return None;
        }
        // Lagrange weights of the quadratic through the three knots.
        let [d0, d1, d2] = self.inv_denominators;
        let w0 = (t - t1) * (t - t2) * d0;
        let w1 = (t - t0) * (t - t2) * d1;
        let w2 = (t - t0) * (t - t1) * d2;
        let mut out = [0.0; M];
        for (k, o) in out.iter_mut().enumerate() {
            *o = w0 * self.values[0][k] + w1 * self.values[1][k] + w2 * self.values[2][k];
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quadratic is extrapolated exactly; a sine with the error bound |f‴| Δ³ (the factor of
    /// the node polynomial on [t2, t2 + Δ] with unit spacing is at most 1: (1)(2)(3)/6).
    #[test]
    fn extrapolation_is_exact_for_quadratics_and_bounded_for_a_sine() {
        let mut q = SlowTerms::<2>::new(1.0);
        let f = |t: f64| [3.0 - 2.0 * t + 0.5 * t * t, (0.3 * t).sin()];
        for t in [0.0, 1.0, 2.0] {
            assert!(q.wants(t));
            q.push(t, f(t));
        }
        assert!(!q.wants(2.5));
        for t in [2.0, 2.3, 2.9, 3.0] {
            let got = q.at(t).unwrap();
            assert!((got[0] - f(t)[0]).abs() < 1e-13, "{t}");
            let bound = 0.3f64.powi(3) * 1.0 * 1.0;
            assert!(
                (got[1] - f(t)[1]).abs() <= bound,
                "{t}: {} vs {}",
                got[1],
                f(t)[1]
            );
            assert!(
                (got[1] - f(t)[1]).abs() > 1e-6 || t == 2.0,
                "the test must see the extrapolation"
            );
        }
        assert!(
            q.at(3.01).is_none(),
            "beyond one interval: exact evaluation"
        );
        assert!(
            q.at(1.5).is_none(),
            "before the newest knot: exact evaluation"
        );
    }

    #[test]
    fn too_few_or_too_sparse_knots_mean_exact_evaluation() {
        let mut q = SlowTerms::<1>::new(1.0);
        q.push(0.0, [0.0]);
        q.push(1.0, [1.0]);
        assert!(q.at(1.5).is_none());
        q.push(30.0, [2.0]);
        assert!(q.at(30.5).is_none(), "an adaptive step of 29 s");
        let never = SlowTerms::<1>::new(0.0);
        assert!(!never.wants(0.0));
    }
}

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

use std::cell::Cell;

/// A few knots of a vector of `M` slow values, and their extrapolation.
#[derive(Debug, Clone)]
pub struct SlowTerms<const M: usize> {
    /// Knots no closer than this, s (0: every accepted state).
    spacing: f64,
    /// How far beyond the newest knot a value is extrapolated, s (0: never), and the longest
    /// interval that reach may follow (`followed`).
    reach: f64,
    longest: f64,
    times: [f64; 3],
    values: [[f64; M]; 3],
    /// 1 / Π (t_i − t_j) of each knot's Lagrange weight, kept from `push`: no division a stage.
    inv_denominators: [f64; 3],
    /// Knots held (0..=3); the newest is at index 2.
    held: usize,
    /// Whether the knots stand for the curve (see `push`), and how far before the newest a
    /// time may lie (rounding).
    usable: bool,
    behind: f64,
    /// The last value extrapolated and its time: a stage repeated at one time (RK4's second
    /// and third) reads it again.
    last: Cell<(f64, [f64; M])>,
}

impl<const M: usize> SlowTerms<M> {
    /// Knots every `update` seconds, read up to 1.25 `update` beyond the newest: a knot is taken
    /// at the first accepted state `update` past the last, so the stages of the step that
    /// reaches it lie up to a step beyond `update` (a step longer than `update` / 4 is an
    /// adaptive integrator's: those read the exact terms).
    pub fn new(update: f64) -> Self {
        Self::spaced(update, 1.25 * update)
    }

    /// Knots spaced as the caller says at each (`push_spaced`, the loads that follow the
    /// attitude), read up to 1.25 times the larger of that spacing and the last interval
    /// beyond the newest, but never beyond 1.25 `longest`: a step longer than the spacing still
    /// reads the knots one step back, an adaptive integrator's long step reads exact values.
    /// `first_spacing` 0: never.
    pub fn followed(first_spacing: f64, longest: f64) -> Self {
        let mut s = Self::spaced(first_spacing, first_spacing);
        s.longest = longest;
        s
    }

    /// Whether knots taken at accepted steps `interval` s apart can be read at all: steps longer
    /// than the longest reach (an adaptive integrator's) leave them unread, so they are not
    /// worth taking.
    #[inline(always)]
    pub fn reads_after(&self, interval: f64) -> bool {
        interval <= 1.25 * self.longest
    }

    /// A knot, the next one `spacing` s (at most the first spacing) after it.
    pub fn push_spaced(&mut self, t: f64, value: [f64; M], spacing: f64) {
        let interval = if self.held > 0 {
            t - self.times[2]
        } else {
            0.0
        };
        self.spacing = spacing;
        self.reach = 1.25 * spacing.max(interval).min(self.longest);
        self.push(t, value);
    }

    fn spaced(spacing: f64, reach: f64) -> Self {
        SlowTerms {
            spacing,
            reach,
            longest: spacing.max(reach / 1.25),
            times: [f64::NAN; 3],
            values: [[0.0; M]; 3],
            inv_denominators: [0.0; 3],
            held: 0,
            usable: false,
            behind: 0.0,
            last: Cell::new((f64::NAN, [0.0; M])),
        }
    }

    /// Whether an accepted state at `t` should become a knot.
    #[inline(always)]
    pub fn wants(&self, t: f64) -> bool {
        self.reach > 0.0
            && (self.held == 0 || t - self.times[2] >= self.spacing && t > self.times[2])
    }

    pub fn push(&mut self, t: f64, value: [f64; M]) {
        self.times.rotate_left(1);
        self.values.rotate_left(1);
        self.times[2] = t;
        self.values[2] = value;
        self.held = (self.held + 1).min(3);
        let [t0, t1, t2] = self.times;
        // The spacing of accepted steps may exceed the knots' by one step; beyond four reaches,
        // the knots are too far apart to stand for the curve (an adaptive integrator's long
        // steps). Knots much closer than the reach (a short step at a pulse's edge) would weigh
        // their rounding by (reach / spacing)²: the exact value is taken until they pass.
        let r = self.reach;
        self.usable =
            self.held == 3 && t2 - t0 <= 4.0 * r && t2 - t1 >= 1e-3 * r && t1 - t0 >= 1e-3 * r;
        self.behind = -1e-9 * r.max(t2.abs());
        self.last.set((f64::NAN, [0.0; M]));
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
        let [t0, t1, t2] = self.times;
        let ahead = t - t2;
        if !(self.usable && ahead >= self.behind && ahead <= self.reach) {
            return None;
        }
        if ahead == 0.0 {
            return Some(self.values[2]);
        }
        let (t_last, last) = self.last.get();
        if t == t_last {
            return Some(last);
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
        self.last.set((t, out));
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quadratic is extrapolated exactly; a sine within Lagrange's remainder |f‴| |Π(t − tᵢ)| / 3!.
    #[test]
    fn extrapolation_is_exact_for_quadratics_and_bounded_for_a_sine() {
        let mut q = SlowTerms::<2>::new(1.0);
        let f = |t: f64| [3.0 - 2.0 * t + 0.5 * t * t, (0.3 * t).sin()];
        for t in [0.0, 1.0, 2.0] {
            assert!(q.wants(t));
            q.push(t, f(t));
        }
        assert!(!q.wants(2.5));
        for t in [2.0, 2.3, 2.9, 3.0, 3.25] {
            let got = q.at(t).unwrap();
            assert!((got[0] - f(t)[0]).abs() < 1e-13, "{t}");
            // |f‴| ≤ 0.3³ times the node polynomial over 3!
            let bound = 0.3f64.powi(3) * (t * (t - 1.0) * (t - 2.0)).abs() / 6.0;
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
            q.at(3.26).is_none(),
            "beyond 1.25 intervals: exact evaluation"
        );
        assert!(
            q.at(1.5).is_none(),
            "before the newest knot: exact evaluation"
        );
    }

    #[test]
    fn followed_knots_take_the_spacing_given_and_refuse_crowded_knots() {
        let mut q = SlowTerms::<1>::followed(0.5, 1.0);
        for t in [0.0, 0.1, 0.2] {
            assert!(q.wants(t));
            q.push_spaced(t, [t * t], 0.1);
        }
        assert!(!q.wants(0.2), "the same state twice");
        assert!(!q.wants(0.29) && q.wants(0.31));
        assert!((q.at(0.25).unwrap()[0] - 0.0625).abs() < 1e-15);
        assert!(q.at(0.2 + 0.126).is_none(), "beyond 1.25 spacings");
        // steps of 1 s with a spacing of 0.1 s: the reach is the step's
        q.push_spaced(1.2, [1.44], 0.1);
        q.push_spaced(2.2, [2.2 * 2.2], 0.1);
        assert!(q.at(3.2).is_some() && q.at(3.5).is_none());
        // an adaptive step of 10 s: beyond `longest`, the knots do not reach
        q.push_spaced(12.2, [12.2 * 12.2], 0.1);
        assert!(q.at(12.3).is_none());
        q.push_spaced(2.2 + 1e-6, [0.0], 0.1);
        assert!(q.at(2.25).is_none(), "a sliver between the newest knots");
        assert!(!SlowTerms::<1>::followed(0.0, 0.0).wants(0.0));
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

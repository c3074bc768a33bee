//! Small dense linear programmes, for the layout analysis (docs/layouts.md): what a set of
//! thrusters can reach along an axis, the least force or propellant a pure torque costs, what
//! the others can cancel of a thruster stuck on.
//!
//! ```text
//! minimise cᵀx   subject to   A_eq x = b_eq,   A_ub x ≤ b_ub,   lo ≤ x ≤ hi   (hi may be +∞)
//! ```
//!
//! The solver is the `microlp` crate's dual simplex (a vertex of the optimal face, as a
//! simplex method answers), held to a feasibility tolerance of `FEASIBILITY` in the data's
//! units: the callers scale their columns to order one. The allocation in the control loop has
//! its own warm-started simplex (control/simplex.rs); these programmes are solved once each.

/// Rows and bounds are met to this (the callers' data are of order one).
pub const FEASIBILITY: f64 = 1e-10;

/// A programme in the form above; matrices row-major, `a_eq.len() == b_eq.len() * c.len()`.
#[derive(Debug, Clone, Default)]
pub struct LinearProgramme {
    pub c: Vec<f64>,
    pub a_eq: Vec<f64>,
    pub b_eq: Vec<f64>,
    pub a_ub: Vec<f64>,
    pub b_ub: Vec<f64>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
}

/// What a solve found.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Optimal { x: Vec<f64>, objective: f64 },
    Infeasible,
    Unbounded,
}

/// Why a programme could not be solved: its data are malformed (`field`, the rule), or the
/// solver could not verify an answer.
#[derive(Debug, Clone, PartialEq)]
pub enum LpError {
    Invalid(String),
    Solver(String),
}

impl std::fmt::Display for LpError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LpError::Invalid(s) => write!(f, "invalid linear programme: {s}"),
            LpError::Solver(s) => write!(f, "the linear programme's solver failed: {s}"),
        }
    }
}

impl LinearProgramme {
    fn check(&self) -> Result<(), LpError> {
        let n = self.c.len();
        let shape = |name: &str, a: &[f64], b: &[f64]| {
            if a.len() != b.len() * n {
                Err(LpError::Invalid(format!(
                    "{name} has {} entries for {} rows of {n} columns",
                    a.len(),
                    b.len()
                )))
            } else {
                Ok(())
            }
        };
        shape("a_eq", &self.a_eq, &self.b_eq)?;
        shape("a_ub", &self.a_ub, &self.b_ub)?;
        if self.lower.len() != n || self.upper.len() != n {
            return Err(LpError::Invalid(format!(
                "lower and upper need {n} bounds each"
            )));
        }
        let finite = |name: &str, v: &[f64]| match v.iter().position(|x| !x.is_finite()) {
            Some(k) => Err(LpError::Invalid(format!("{name}[{k}] is not finite"))),
            None => Ok(()),
        };
        finite("c", &self.c)?;
        finite("a_eq", &self.a_eq)?;
        finite("b_eq", &self.b_eq)?;
        finite("a_ub", &self.a_ub)?;
        finite("b_ub", &self.b_ub)?;
        finite("lower", &self.lower)?;
        for (k, (&lo, &hi)) in self.lower.iter().zip(&self.upper).enumerate() {
            if hi.is_nan() || hi < lo {
                return Err(LpError::Invalid(format!(
                    "upper[{k}] = {hi} is below lower[{k}] = {lo}"
                )));
            }
        }
        Ok(())
    }

    /// Solves the programme; a malformed one is an error, never a panic.
    pub fn solve(&self) -> Result<Outcome, LpError> {
        use microlp::{ComparisonOp, Error, OptimizationDirection, Problem, SolveOptions};

        self.check()?;
        let n = self.c.len();
        let mut p = Problem::new(OptimizationDirection::Minimize);
        let vars: Vec<_> = (0..n)
            .map(|j| p.add_var(self.c[j], (self.lower[j], self.upper[j])))
            .collect();
        let mut add_rows = |a: &[f64], b: &[f64], op: ComparisonOp| {
            for (i, &rhs) in b.iter().enumerate() {
                let row = &a[i * n..(i + 1) * n];
                let terms: Vec<_> = vars
                    .iter()
                    .zip(row)
                    .filter(|(_, &v)| v != 0.0)
                    .map(|(&x, &v)| (x, v))
                    .collect();
                p.add_constraint(terms.as_slice(), op, rhs);
            }
        };
        add_rows(&self.a_eq, &self.b_eq, ComparisonOp::Eq);
        add_rows(&self.a_ub, &self.b_ub, ComparisonOp::Le);
        let mut options = SolveOptions::default();
        options.tolerances.feasibility = FEASIBILITY;
        match p.solve_with(options) {
            Ok(outcome) => match outcome.into_solution() {
                Ok(s) => Ok(Outcome::Optimal {
                    x: vars.iter().map(|&v| s.var_value(v)).collect(),
                    objective: s.objective(),
                }),
                Err(_) => Err(LpError::Solver("interrupted before an answer".into())),
            },
            Err(Error::Infeasible) => Ok(Outcome::Infeasible),
            Err(Error::Unbounded) => Ok(Outcome::Unbounded),
            Err(e) => Err(LpError::Solver(format!("{e:?}"))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lp(
        c: &[f64],
        a_eq: &[f64],
        b_eq: &[f64],
        a_ub: &[f64],
        b_ub: &[f64],
        lo: &[f64],
        hi: &[f64],
    ) -> LinearProgramme {
        LinearProgramme {
            c: c.to_vec(),
            a_eq: a_eq.to_vec(),
            b_eq: b_eq.to_vec(),
            a_ub: a_ub.to_vec(),
            b_ub: b_ub.to_vec(),
            lower: lo.to_vec(),
            upper: hi.to_vec(),
        }
    }

    #[test]
    fn a_textbook_programme_has_its_vertex_optimum() {
        // max x + 2y s.t. x + y ≤ 4, x + 3y ≤ 6, x, y ≥ 0: the vertex (3, 1), objective 5.
        let inf = f64::INFINITY;
        let r = lp(
            &[-1.0, -2.0],
            &[],
            &[],
            &[1.0, 1.0, 1.0, 3.0],
            &[4.0, 6.0],
            &[0.0, 0.0],
            &[inf, inf],
        )
        .solve()
        .unwrap();
        let Outcome::Optimal { x, objective } = r else {
            panic!("{r:?}")
        };
        assert!(
            (x[0] - 3.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12,
            "{x:?}"
        );
        assert!((objective + 5.0).abs() < 1e-12);
    }

    #[test]
    fn equality_rows_and_fixed_bounds_hold() {
        // min x1 + x2 + x3 s.t. x1 − x2 = 0.5, x3 fixed at 1 (lo = hi), all in [0, 1].
        let r = lp(
            &[1.0, 1.0, 1.0],
            &[1.0, -1.0, 0.0],
            &[0.5],
            &[],
            &[],
            &[0.0, 0.0, 1.0],
            &[1.0, 1.0, 1.0],
        )
        .solve()
        .unwrap();
        let Outcome::Optimal { x, objective } = r else {
            panic!("{r:?}")
        };
        assert!(
            (x[0] - 0.5).abs() < 1e-12 && x[1].abs() < 1e-12 && (x[2] - 1.0).abs() < 1e-12,
            "{x:?}"
        );
        assert!((objective - 1.5).abs() < 1e-12);
    }

    #[test]
    fn infeasible_and_unbounded_are_told_apart() {
        let inf = f64::INFINITY;
        // x = 2 with x in [0, 1].
        assert_eq!(
            lp(&[1.0], &[1.0], &[2.0], &[], &[], &[0.0], &[1.0]).solve(),
            Ok(Outcome::Infeasible)
        );
        // min −x, x ≥ 0.
        assert_eq!(
            lp(&[-1.0], &[], &[], &[], &[], &[0.0], &[inf]).solve(),
            Ok(Outcome::Unbounded)
        );
    }

    #[test]
    fn malformed_data_are_errors_not_panics() {
        let bad = [
            lp(&[1.0], &[1.0, 2.0], &[1.0], &[], &[], &[0.0], &[1.0]),
            lp(&[f64::NAN], &[], &[], &[], &[], &[0.0], &[1.0]),
            lp(&[1.0], &[], &[], &[], &[], &[0.0], &[-1.0]),
            lp(&[1.0], &[], &[], &[], &[], &[0.0, 1.0], &[1.0]),
            lp(&[1.0], &[], &[], &[], &[], &[f64::NEG_INFINITY], &[1.0]),
        ];
        for p in bad {
            assert!(matches!(p.solve(), Err(LpError::Invalid(_))), "{p:?}");
        }
    }
}

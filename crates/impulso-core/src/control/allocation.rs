//! Thruster allocation: the valve duty cycles that deliver a commanded torque with thrusts that
//! are never negative, at least propellant, and as little net force as the layout allows.
//!
//! One linear programme a control period, on duties `u ∈ [0, 1]ⁿ` (the fraction of the period
//! each valve is open):
//!
//! ```text
//! minimise   Σ wᵢ uᵢ  +  M Σ (s⁺ + s⁻)  +  W Σ (f⁺ + f⁻)
//! subject to Σ uᵢ τᵢ + s⁺ − s⁻ = τ_cmd     (torque, with a heavily weighted shortfall)
//!            Σ uᵢ Fᵢ + f⁺ − f⁻ = F_cmd     (net force, weighted: 0 outside a burn, so pure couples)
//!            0 ≤ u ≤ 1,  s, f ≥ 0
//! ```
//! `wᵢ` is thruster i's propellant flow (its thrust where no Isp is given), relative to the
//! largest. The shortfall makes every command feasible: a torque the layout cannot reach gives
//! the nearest one it can (in the L1 sense). The matrix is fixed per layout, so each period only
//! updates the right-hand side.
//!
//! It is solved exactly by a dual simplex warm-started from the last period's basis
//! (simplex.rs: a third of a microsecond, no pivot when the same thrusters stay the answer); should it
//! fail its own checks, Clarabel (an interior-point solver, the reference of the tests) answers
//! that period instead, and the fallback is counted.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::Vector3;

use super::simplex::{DualSimplex, ROWS};
use crate::error::{Error, Result};

/// Weight of a unit of normalised torque shortfall against a full-period pulse of the most
/// propellant-hungry thruster: the torque comes first.
const SHORTFALL_WEIGHT: f64 = 100.0;
/// Weight of a unit of normalised net force: below the torque, above the propellant of one
/// thruster's pulse, so that a pure couple is preferred to a cheaper pulse that pushes.
pub(super) const FORCE_WEIGHT: f64 = 2.0;

pub struct Allocator {
    n: usize,
    torque_scale: f64,
    force_scale: f64,
    /// Normalised torque and force of each thruster, and its normalised cost.
    torque_n: Vec<Vector3<f64>>,
    force_n: Vec<Vector3<f64>>,
    cost_n: Vec<f64>,
    simplex: Option<DualSimplex>,
    solver: DefaultSolver<f64>,
    b: Vec<f64>,
    /// Duties of the last solve.
    pub duty: Vec<f64>,
    /// Solves, the simplex's pivots over them, and the solves it left to Clarabel.
    pub solves: u64,
    pub pivots: u64,
    pub fallbacks: u64,
}

impl Allocator {
    /// `torques_b`, `forces_b`: each thruster's torque and force at full thrust; `flow`: its
    /// propellant flow or thrust (the cost of a unit of duty).
    pub fn new(
        torques_b: &[Vector3<f64>],
        forces_b: &[Vector3<f64>],
        flow: &[f64],
    ) -> Result<Self> {
        let n = torques_b.len();
        if n == 0 {
            return Err(Error::invalid("control", "needs thrusters to allocate"));
        }
        let torque_scale = torques_b.iter().map(|t| t.amax()).fold(0.0, f64::max);
        let force_scale = forces_b
            .iter()
            .map(|f| f.amax())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        if !(torque_scale > 0.0) {
            return Err(Error::invalid(
                "control",
                "no thruster produces a torque about the centre of mass",
            ));
        }
        let flow_scale = flow
            .iter()
            .cloned()
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        // Variables: u (n), s⁺ s⁻ (3 + 3), f⁺ f⁻ (3 + 3).
        let nv = n + 12;
        let mut q = vec![0.0; nv];
        for i in 0..n {
            q[i] = flow[i] / flow_scale;
        }
        q[n..n + 6].fill(SHORTFALL_WEIGHT);
        q[n + 6..n + 12].fill(FORCE_WEIGHT);
        // Rows: 3 torque equalities, 3 force equalities (zero cone), then u ≤ 1 (n), −x ≤ 0 (nv).
        let rows = 6 + n + nv;
        let mut dense = vec![vec![0.0; nv]; rows];
        for i in 0..n {
            for k in 0..3 {
                dense[k][i] = torques_b[i][k] / torque_scale;
                dense[3 + k][i] = forces_b[i][k] / force_scale;
            }
            dense[6 + i][i] = 1.0;
        }
        for k in 0..3 {
            dense[k][n + k] = 1.0;
            dense[k][n + 3 + k] = -1.0;
            dense[3 + k][n + 6 + k] = 1.0;
            dense[3 + k][n + 9 + k] = -1.0;
        }
        for j in 0..nv {
            dense[6 + n + j][j] = -1.0;
        }
        let a = CscMatrix::from(&dense);
        let mut b = vec![0.0; rows];
        b[6..6 + n].fill(1.0);
        let p = CscMatrix::<f64>::zeros((nv, nv));
        let cones = [
            SupportedConeT::ZeroConeT(6),
            SupportedConeT::NonnegativeConeT(n + nv),
        ];
        // Tight tolerances: the torque shortfall's weight multiplies any infeasibility left, and
        // this is the reference the simplex is checked against to 1e-9 of the objective.
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .presolve_enable(false)
            .input_sparse_dropzeros(false)
            .max_iter(100)
            .tol_gap_abs(1e-14)
            .tol_gap_rel(1e-14)
            .tol_feas(1e-14)
            .build()
            .map_err(|e| Error::invalid("control", format!("allocation solver settings: {e}")))?;
        let solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
            .map_err(|e| Error::invalid("control", format!("allocation problem: {e}")))?;
        // The simplex starts from the basis of the shortfall and force slacks s⁺, f⁺ (the identity).
        let mut ub = vec![f64::INFINITY; nv];
        ub[..n].fill(1.0);
        let start = [n, n + 1, n + 2, n + 6, n + 7, n + 8];
        let simplex = DualSimplex::new(dense[..ROWS].concat(), q.clone(), ub, start);
        let torque_n = (0..n).map(|i| torques_b[i] / torque_scale).collect();
        let force_n = (0..n).map(|i| forces_b[i] / force_scale).collect();
        Ok(Allocator {
            n,
            torque_scale,
            force_scale,
            torque_n,
            force_n,
            cost_n: q[..n].to_vec(),
            simplex,
            solver,
            b,
            duty: vec![0.0; n],
            solves: 0,
            pivots: 0,
            fallbacks: 0,
        })
    }

    /// Duties (each in [0, 1]) for the torque `tau_b` averaged over the period, N·m, with as
    /// little net force as the layout allows.
    pub fn solve(&mut self, tau_b: &Vector3<f64>) -> Result<&[f64]> {
        self.solve_with_force(tau_b, &Vector3::zeros())
    }

    /// Duties for the torque `tau_b` and, below it in priority, the net force `f_b`, N (a burn).
    pub fn solve_with_force(&mut self, tau_b: &Vector3<f64>, f_b: &Vector3<f64>) -> Result<&[f64]> {
        self.solves += 1;
        if tau_b.iter().chain(f_b.iter()).all(|v| *v == 0.0) {
            self.duty.fill(0.0);
            return Ok(&self.duty);
        }
        if let Some(s) = &mut self.simplex {
            let (ts, fs) = (self.torque_scale, self.force_scale);
            let b = [
                tau_b.x / ts,
                tau_b.y / ts,
                tau_b.z / ts,
                f_b.x / fs,
                f_b.y / fs,
                f_b.z / fs,
            ];
            let solved = s.solve(&b).is_ok();
            self.pivots += s.pivots as u64;
            if solved {
                self.duty.copy_from_slice(&s.x[..self.n]);
                return Ok(&self.duty);
            }
            self.fallbacks += 1;
            s.reset();
        }
        self.solve_reference_with_force(tau_b, f_b)
    }

    /// The most pivots the simplex may take in one solve (500 by default; fewer forces the
    /// fallback, as the tests do).
    pub fn set_max_pivots(&mut self, pivots: usize) {
        if let Some(s) = &mut self.simplex {
            s.max_pivots = pivots;
        }
    }

    /// Pivots before Bland's smallest-index rule replaces the largest-infeasibility and
    /// largest-pivot choices (50 by default; 0 tests that rule alone).
    pub fn set_bland_after(&mut self, pivots: usize) {
        if let Some(s) = &mut self.simplex {
            s.bland_after = pivots;
        }
    }

    /// The programme's objective at duties `u` for the command `tau_b` (the slacks at their
    /// least): what the simplex and Clarabel both minimise, to compare them.
    pub fn objective(&self, tau_b: &Vector3<f64>, u: &[f64]) -> f64 {
        let (mut t, mut f, mut c) = (-tau_b / self.torque_scale, Vector3::zeros(), 0.0);
        for (i, &ui) in u.iter().enumerate().take(self.n) {
            t += ui * self.torque_n[i];
            f += ui * self.force_n[i];
            c += ui * self.cost_n[i];
        }
        c + SHORTFALL_WEIGHT * t.abs().sum() + FORCE_WEIGHT * f.abs().sum()
    }

    /// Clarabel's own objective at its last solve (its slacks as it found them).
    pub fn reference_objective(&self) -> f64 {
        self.solver.solution.obj_val
    }

    /// The same duties from Clarabel (the fallback, and the reference the tests compare with).
    pub fn solve_reference(&mut self, tau_b: &Vector3<f64>) -> Result<&[f64]> {
        self.solve_reference_with_force(tau_b, &Vector3::zeros())
    }

    fn solve_reference_with_force(
        &mut self,
        tau_b: &Vector3<f64>,
        f_b: &Vector3<f64>,
    ) -> Result<&[f64]> {
        for k in 0..3 {
            self.b[k] = tau_b[k] / self.torque_scale;
            self.b[3 + k] = f_b[k] / self.force_scale;
        }
        if tau_b.iter().chain(f_b.iter()).all(|v| *v == 0.0) {
            self.duty.fill(0.0);
            return Ok(&self.duty);
        }
        self.solver
            .update_b(&self.b)
            .map_err(|e| Error::IntegrationFailed {
                t: f64::NAN,
                reason: format!("allocation update: {e}"),
            })?;
        self.solver.solve();
        match self.solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            other => {
                return Err(Error::IntegrationFailed {
                    t: f64::NAN,
                    reason: format!("thruster allocation found no solution ({other:?})"),
                })
            }
        }
        for (d, x) in self.duty.iter_mut().zip(&self.solver.solution.x[..self.n]) {
            // Interior-point answers sit a hair inside the bounds: clamp the rounding.
            *d = x.clamp(0.0, 1.0);
            if *d < 1e-9 {
                *d = 0.0;
            }
        }
        Ok(&self.duty)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuators::thrusters::{cube8, Thruster};

    fn cube8_allocator() -> (Allocator, Vec<Thruster>) {
        let specs = cube8([0.1, 0.1, 0.34], 0.01, Some(60.0));
        let ts: Vec<Thruster> = specs
            .iter()
            .map(|s| Thruster::from_spec(s, &Vector3::zeros()))
            .collect();
        let torques: Vec<_> = ts.iter().map(|t| t.torque_b).collect();
        let forces: Vec<_> = ts.iter().map(|t| t.force_b).collect();
        let flow: Vec<_> = ts.iter().map(|t| t.mdot).collect();
        (Allocator::new(&torques, &forces, &flow).unwrap(), ts)
    }

    fn delivered(ts: &[Thruster], u: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        ts.iter()
            .zip(u)
            .fold((Vector3::zeros(), Vector3::zeros()), |(t, f), (th, &d)| {
                (t + d * th.torque_b, f + d * th.force_b)
            })
    }

    /// A reachable torque is delivered exactly, by pure couples (no net force), with duties in [0, 1].
    #[test]
    fn cube8_delivers_a_reachable_torque_with_couples() {
        let (mut a, ts) = cube8_allocator();
        for tau in [
            Vector3::new(1e-4, -2e-4, 3e-4),
            Vector3::new(-5e-4, 0.0, 0.0),
            Vector3::new(0.0, 0.0, -1e-4),
        ] {
            let u = a.solve(&tau).unwrap().to_vec();
            assert!(u.iter().all(|d| (0.0..=1.0).contains(d)), "{u:?}");
            let (t, f) = delivered(&ts, &u);
            assert!((t - tau).norm() < 1e-7 * tau.norm() + 1e-12, "{t} vs {tau}");
            assert!(f.norm() < 1e-9, "net force {f}");
        }
    }

    /// Beyond what the layout can give, the nearest torque it can: every thruster that turns the
    /// body about +y, at full duty: 2+5 (2 c F) and 4+7 (2 a F), their x and z parts cancelling.
    #[test]
    fn cube8_saturates_instead_of_failing() {
        let (mut a, ts) = cube8_allocator();
        let tau = Vector3::new(0.0, 1.0, 0.0);
        let u = a.solve(&tau).unwrap().to_vec();
        let (t, _) = delivered(&ts, &u);
        let most = 2.0 * 0.01 * (0.17 + 0.05);
        // To the solver's tolerance: 1e-6 of a duty is 0.1 µs of a 0.1 s period.
        assert!(
            (t.y - most).abs() < 1e-6 * most && t.x.abs() < 1e-9 && t.z.abs() < 1e-9,
            "{t}"
        );
        for k in [1, 3, 4, 6] {
            assert!((u[k] - 1.0).abs() < 1e-6, "{u:?}");
        }
    }
}

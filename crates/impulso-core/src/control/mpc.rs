//! Model predictive control (`law: mpc`): each control period, the valve duties of the next
//! `horizon` periods that minimise the predicted attitude and rate errors plus the propellant,
//! within the valves' bounds and (when one is set) a limit on the body rate; the first period's
//! duties are applied (through the modulator) and the rest discarded (docs/control.md, "Model
//! predictive control").
//!
//! The state is the error to the mode's goal, `x = (θ, δω)`: the rotation vector of the body
//! relative to the target (its exact angle, so that a large step is not foreshortened) and the
//! rate error of law.rs, linearised per period about the present state: `θ̇ = δω`,
//! `δω̇ = J⁻¹ Σ uᵢ τᵢ + a_d`, with `a_d = −J⁻¹ (ω × Jω) + ω × ω_t` (the gyroscopic term and the
//! turn of the target's rate in body axes, held over the horizon) and the steps of the target's
//! rate (a slew's reference stopping) as known inputs. With the torque held over a period `T`
//! (zero-order hold) the double integrator is discretised exactly:
//!
//! ```text
//! θₖ₊₁  = θₖ + T δωₖ + T²/2 (J⁻¹ G uₖ + a_d)
//! δωₖ₊₁ = δωₖ + T (J⁻¹ G uₖ + a_d) − Δω_t,k
//! ```
//! One second-order cone programme (Clarabel) over `z = (uₖ, g⁺ₖ, g⁻ₖ, xₖ₊₁)ₖ`:
//!
//! ```text
//! minimise  Σₖ₌₁ᴺ (qθ |θₖ|² + qω |δωₖ|²) + x_Nᵀ P_N x_N  +  Σₖ c_p T Σᵢ ṁᵢ uᵢₖ  +  c_F Σₖ (g⁺ₖ + g⁻ₖ)
//! subject to the dynamics above,  Σᵢ uᵢₖ Fᵢ + g⁺ₖ − g⁻ₖ = 0,  0 ≤ uₖ ≤ 1,  g ≥ 0,
//!            |ω_t,k+1 + δωₖ₊₁| ≤ max(ω_max, |ω_coast,k+1|)          (only with a rate limit)
//! ```
//! The terminal cost `P_N` is what finishing from `x_N` under the PD law of the same gains
//! would cost (per axis, the Lyapunov solution of `θ̈ + 2ζωn θ̇ + ωn² θ = 0`), times
//! `terminal_weight`: a short horizon then still values a rate that closes the error. The net
//! force costs as in the allocation: a unit of the strongest thruster's force as two of its pulses.
//! The rate limit bounds the body rate at the end of every period by the limit, or by the rate
//! the body reaches coasting (zero duties) where that is more: zero duties always meet it, so
//! the programme is never infeasible, and a body already faster than the limit is not pushed
//! faster. (An exact penalty on the excess instead needs a price so far above the other costs
//! that the interior-point iterations lose their way.)
//!
//! Zero duties are the programme's optimum exactly when no duties lower the convex cost at first
//! order: one backward pass along the coast gives each duty's marginal cost, and a dual
//! certificate prices the net force (`no_descent`). That is checked first; where it holds the
//! solver is not called (a hold inside its dead band).
//!
//! The matrices' sparsity is fixed when the controller is built; a period updates `b` (the
//! initial error and the known inputs), `A`'s input block when the inertia changes (propellant
//! used) and `P`'s attitude weights when a mode without an attitude target (detumble) starts.

use super::allocation::FORCE_WEIGHT;
use super::law::{error_state, Goal};
use super::ActiveMode;
use crate::error::{Error, Result};
pub use crate::spec::control::{Law, MpcSpec, MAX_HORIZON};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// The PD loop's shape per body axis, whose cost-to-go closes the horizon: the bandwidth form's
/// ωn and ζ on every axis, or those of explicit gains, `√(Kp/I)` and `Kd / (2√(Kp I))`.
#[derive(Debug, Clone, Copy)]
pub struct Gains {
    pub natural_frequency: [f64; 3],
    pub damping: [f64; 3],
}

impl Gains {
    /// The same loop on every axis.
    pub fn uniform(natural_frequency: f64, damping: f64) -> Self {
        Gains {
            natural_frequency: [natural_frequency; 3],
            damping: [damping; 3],
        }
    }

    /// Explicit gains per body axis on the principal moments `inertia_diagonal`.
    pub fn explicit(kp: [f64; 3], kd: [f64; 3], inertia_diagonal: [f64; 3]) -> Self {
        let mut g = Gains::uniform(0.0, 0.0);
        for s in 0..3 {
            g.natural_frequency[s] = (kp[s] / inertia_diagonal[s]).sqrt();
            g.damping[s] = kd[s] / (2.0 * (kp[s] * inertia_diagonal[s]).sqrt());
        }
        g
    }
}

/// Per axis, `[p_θθ, p_θω, p_ωω]` of the cost to go `∫ (a θ² + b θ̇²) dt` of
/// `θ̈ + 2ζωn θ̇ + ωn² θ = 0` from `(θ, θ̇)`: the solution of `Aᵀ P + P A = −diag(a, b)`. With no
/// attitude target (`a = 0`, rate damping `θ̈ = −2ζωn θ̇`) only `b / (4ζωn)` remains.
fn cost_to_go(a: f64, b: f64, w: f64, z: f64, attitude: bool) -> [f64; 3] {
    if !attitude {
        return [0.0, 0.0, b / (4.0 * z * w)];
    }
    let p12 = a / (2.0 * w * w);
    let p22 = (b + 2.0 * p12) / (4.0 * z * w);
    [w * w * p22 + 2.0 * z * w * p12, p12, p22]
}

/// The error to the goal for the model: the rotation vector of the body relative to the target
/// (the short way round; its length is the angle) and the rate error of law.rs.
pub fn model_error(
    goal: &Goal,
    q_eci_from_b: &UnitQuaternion<f64>,
    omega_b: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let (_, d_omega) = error_state(goal, q_eci_from_b, omega_b);
    let theta = match goal {
        Goal::Detumble => Vector3::zeros(),
        Goal::Hold {
            q_eci_from_target, ..
        } => (q_eci_from_target.inverse() * q_eci_from_b).scaled_axis(),
    };
    (theta, d_omega)
}

pub struct Mpc {
    n: usize,
    horizon: usize,
    period: f64,
    spec: MpcSpec,
    gains: Gains,
    torques_b: Vec<Vector3<f64>>,
    /// Each thruster's cost of a full period's duty (propellant weight × flow × T), unscaled;
    /// its force over the strongest component of any, and the cost of a unit of net force.
    duty_cost: Vec<f64>,
    forces_hat: Vec<Vector3<f64>>,
    force_cost: f64,
    solver: DefaultSolver<f64>,
    b: Vec<f64>,
    /// Where `A`'s input block sits in its values, and the values to write.
    a_idx: Vec<usize>,
    a_val: Vec<f64>,
    /// Where `P`'s attitude-dependent entries sit, and their values.
    p_idx: Vec<usize>,
    p_val: Vec<f64>,
    inertia_b: Matrix3<f64>,
    /// `J⁻¹ τᵢ` for the inertia above, rad/s².
    accel_b: Vec<Vector3<f64>>,
    attitude: bool,
    /// Per axis: the stage weights on θ and δω, and the terminal cost (cost_to_go × weight).
    stage: [[f64; 2]; 3],
    terminal: [[f64; 3]; 3],
    /// The objective's scale: the cost of the strongest thruster's full-period pulse.
    scale: f64,
    /// The target's rate in present body axes at the start of each period of the horizon.
    target_b: Vec<Vector3<f64>>,
    /// The free (zero-duty) prediction, (θ, δω) at the start of each period (index 0 unused).
    free: Vec<[Vector3<f64>; 2]>,
    /// Duties of the first period of the last solve.
    pub duty: Vec<f64>,
    /// Periods it could not solve (the PD law answered them).
    pub fallbacks: u64,
    /// Periods the programme was solved, and periods where zero duties were shown optimal
    /// without it.
    pub solves: u64,
    pub skipped: u64,
    /// Whether zero duties shown optimal skip the solver (true; false solves every period).
    pub shortcut: bool,
}

/// The block of variables of one period: duties, net force slacks g⁺ g⁻, the state at its end.
fn block(n: usize) -> usize {
    n + 12
}

impl Mpc {
    /// `torques_b`, `forces_b`: each thruster's torque and force at full thrust; `flow`: its
    /// propellant flow, kg/s (or thrust without an Isp); `inertia_b` the inertia at the start.
    pub fn new(
        spec: &MpcSpec,
        gains: &Gains,
        period: f64,
        torques_b: &[Vector3<f64>],
        forces_b: &[Vector3<f64>],
        flow: &[f64],
        inertia_b: &Matrix3<f64>,
    ) -> Result<Self> {
        spec.validate()?;
        let (n, h, t) = (torques_b.len(), spec.horizon, period);
        if n == 0 {
            return Err(Error::invalid("control", "needs thrusters to allocate"));
        }
        for s in 0..3 {
            let (w, z) = (gains.natural_frequency[s], gains.damping[s]);
            if !(w.is_finite() && w > 0.0 && z.is_finite() && z > 0.0) {
                return Err(Error::invalid(
                    "control.natural_frequency",
                    format!("and damping about body axis {s} must be positive"),
                ));
            }
        }
        let limited = spec.max_rate.is_some();
        let lim = usize::from(limited);
        let nb = block(n);
        let nv = h * nb;
        let eq_rows = 9 * h;
        let ineq_per = 2 * n + 6;
        let soc_rows = 4 * h * lim;
        let soc0 = eq_rows + h * ineq_per;
        let rows = soc0 + soc_rows;
        let force_scale = forces_b
            .iter()
            .map(|f| f.amax())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let flow_max = flow.iter().cloned().fold(0.0, f64::max);
        let pulse = spec.propellant_weight * t * flow_max;
        let scale = if pulse > 0.0 { pulse } else { 1.0 };

        // Columns as (row, value, input-block tag) lists; tags mark A's entries that depend on J.
        let mut cols: Vec<Vec<(usize, f64, Option<usize>)>> = vec![Vec::new(); nv];
        for k in 0..h {
            let base = k * nb;
            let ineq = eq_rows + k * ineq_per;
            for i in 0..n {
                let c = &mut cols[base + i];
                for s in 0..6 {
                    c.push((9 * k + s, 0.0, Some((k * n + i) * 6 + s)));
                }
                for (s, f) in forces_b[i].iter().enumerate() {
                    c.push((9 * k + 6 + s, f / force_scale, None));
                }
                c.push((ineq + i, 1.0, None));
                c.push((ineq + n + i, -1.0, None));
            }
            for s in 0..3 {
                cols[base + n + s]
                    .extend([(9 * k + 6 + s, 1.0, None), (ineq + 2 * n + s, -1.0, None)]);
                cols[base + n + 3 + s].extend([
                    (9 * k + 6 + s, -1.0, None),
                    (ineq + 2 * n + 3 + s, -1.0, None),
                ]);
            }
            // x_{k+1}: +1 in its own step's dynamics; −A in the next step's.
            for s in 0..6 {
                let c = &mut cols[base + n + 6 + s];
                c.push((9 * k + s, 1.0, None));
                if k + 1 < h {
                    let next = 9 * (k + 1);
                    c.push((next + s, -1.0, None));
                    if s >= 3 {
                        c.push((next + s - 3, -t, None));
                    }
                }
                // The cone's rate: s₁..₃ = ω_t + δω.
                if limited && s >= 3 {
                    c.push((soc0 + 4 * k + 1 + s - 3, -1.0, None));
                }
            }
        }
        let mut colptr = vec![0usize];
        let (mut rowval, mut nzval) = (Vec::new(), Vec::new());
        let mut a_idx = vec![0usize; h * n * 6];
        for c in &mut cols {
            c.sort_by_key(|e| e.0);
            for &(r, v, tag) in c.iter() {
                if let Some(tag) = tag {
                    a_idx[tag] = nzval.len();
                }
                rowval.push(r);
                nzval.push(v);
            }
            colptr.push(nzval.len());
        }
        let a = CscMatrix::new(rows, nv, colptr, rowval, nzval);

        // P (upper triangle): the state weights, and the terminal cost's θ–δω cross terms.
        let mut p_colptr = vec![0usize];
        let (mut p_rows, mut p_vals) = (Vec::new(), Vec::new());
        let mut p_idx = Vec::new();
        for k in 0..h {
            for j in 0..nb {
                if (n + 6..n + 12).contains(&j) {
                    let s = j - n - 6;
                    if k + 1 == h && s >= 3 {
                        p_idx.push(p_vals.len());
                        p_rows.push(k * nb + n + 6 + s - 3);
                        p_vals.push(0.0);
                    }
                    p_idx.push(p_vals.len());
                    p_rows.push(k * nb + j);
                    p_vals.push(0.0);
                }
                p_colptr.push(p_vals.len());
            }
        }
        let p = CscMatrix::new(nv, nv, p_colptr, p_rows, p_vals);

        let duty_cost: Vec<f64> = flow
            .iter()
            .map(|f| spec.propellant_weight * t * f)
            .collect();
        let mut q = vec![0.0; nv];
        for k in 0..h {
            for i in 0..n {
                q[k * nb + i] = duty_cost[i] / scale;
            }
            q[k * nb + n..k * nb + n + 6].fill(FORCE_WEIGHT * pulse / scale);
        }
        let mut b = vec![0.0; rows];
        for k in 0..h {
            b[eq_rows + k * ineq_per..eq_rows + k * ineq_per + n].fill(1.0);
            if let Some(w) = spec.max_rate {
                b[soc0 + 4 * k] = w;
            }
        }
        let mut cones = vec![
            SupportedConeT::ZeroConeT(eq_rows),
            SupportedConeT::NonnegativeConeT(h * ineq_per),
        ];
        if limited {
            cones.extend(std::iter::repeat_n(SupportedConeT::SecondOrderConeT(4), h));
        }
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .presolve_enable(false)
            .input_sparse_dropzeros(false)
            .max_iter(100)
            // Duties to 1e-6 are 0.1 µs of a 0.1 s period; tighter costs 15 % more time.
            .tol_gap_abs(1e-6)
            .tol_gap_rel(1e-6)
            .tol_feas(1e-6)
            .build()
            .map_err(|e| Error::invalid("control.mpc", format!("solver settings: {e}")))?;
        let solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
            .map_err(|e| Error::invalid("control.mpc", format!("problem: {e}")))?;
        let mut mpc = Mpc {
            n,
            horizon: h,
            period,
            spec: *spec,
            gains: *gains,
            torques_b: torques_b.to_vec(),
            duty_cost,
            forces_hat: forces_b.iter().map(|f| f / force_scale).collect(),
            force_cost: FORCE_WEIGHT * pulse,
            solver,
            b,
            a_val: vec![0.0; a_idx.len()],
            a_idx,
            p_val: vec![0.0; p_idx.len()],
            p_idx,
            inertia_b: Matrix3::zeros(),
            accel_b: vec![Vector3::zeros(); n],
            attitude: false,
            stage: [[0.0; 2]; 3],
            terminal: [[0.0; 3]; 3],
            scale,
            target_b: vec![Vector3::zeros(); h + 1],
            free: vec![[Vector3::zeros(); 2]; h + 1],
            duty: vec![0.0; n],
            fallbacks: 0,
            solves: 0,
            skipped: 0,
            shortcut: true,
        };
        mpc.set_inertia(inertia_b)?;
        mpc.set_weights(true)?;
        Ok(mpc)
    }

    /// Writes `A`'s input block, `−(T²/2, T) J⁻¹ τᵢ`, for the inertia `inertia_b`.
    fn set_inertia(&mut self, inertia_b: &Matrix3<f64>) -> Result<()> {
        let inv = inertia_b
            .try_inverse()
            .ok_or_else(|| Error::invalid("inertia_b", "must be invertible"))?;
        let t = self.period;
        for (acc, tau) in self.accel_b.iter_mut().zip(&self.torques_b) {
            *acc = inv * tau;
        }
        for k in 0..self.horizon {
            for i in 0..self.n {
                let acc = self.accel_b[i];
                for s in 0..3 {
                    self.a_val[(k * self.n + i) * 6 + s] = -0.5 * t * t * acc[s];
                    self.a_val[(k * self.n + i) * 6 + 3 + s] = -t * acc[s];
                }
            }
        }
        self.solver
            .update_A(&self.a_idx.iter().zip(self.a_val.iter()))
            .map_err(|e| Error::invalid("control.mpc", format!("update: {e}")))?;
        self.inertia_b = *inertia_b;
        Ok(())
    }

    /// Writes `P` for a mode with (`attitude`) or without an attitude target. Without a target the attitude weight moves to the rate, as the error
    /// `θ ≈ δω/ωn` it would have under the PD law. Clarabel minimises ½ zᵀPz: the entries are
    /// twice the weights.
    fn set_weights(&mut self, attitude: bool) -> Result<()> {
        let (t, tw) = (self.period, self.spec.terminal_weight);
        for s in 0..3 {
            let (w, z) = (self.gains.natural_frequency[s], self.gains.damping[s]);
            let (qa, qr) = if attitude {
                (self.spec.attitude_weight, self.spec.rate_weight)
            } else {
                (
                    0.0,
                    self.spec.rate_weight + self.spec.attitude_weight / (w * w),
                )
            };
            self.stage[s] = [qa, qr];
            let p = cost_to_go(qa / t, qr / t, w, z, attitude);
            self.terminal[s] = [tw * p[0], tw * p[1], tw * p[2]];
        }
        let mut m = 0;
        for k in 0..self.horizon {
            let last = k + 1 == self.horizon;
            for s in 0..6 {
                let axis = s % 3;
                if last && s >= 3 {
                    self.p_val[m] = 2.0 * self.terminal[axis][1] / self.scale;
                    m += 1;
                }
                let (stage, terminal) = if s < 3 {
                    (self.stage[axis][0], self.terminal[axis][0])
                } else {
                    (self.stage[axis][1], self.terminal[axis][2])
                };
                self.p_val[m] = 2.0 * (stage + if last { terminal } else { 0.0 }) / self.scale;
                m += 1;
            }
        }
        self.solver
            .update_P(&self.p_idx.iter().zip(self.p_val.iter()))
            .map_err(|e| Error::invalid("control.mpc", format!("update: {e}")))?;
        self.attitude = attitude;
        Ok(())
    }

    /// The coast (zero duties) from the initial error and the known inputs already written in
    /// `self.b`'s dynamics rows: x₁ = b₀ (which holds Φ x₀), x_{k+1} = Φ x_k + b_k.
    fn coast(&mut self) {
        let t = self.period;
        for k in 0..self.horizon {
            let [th, om] = if k == 0 {
                [Vector3::zeros(); 2]
            } else {
                let [th, om] = self.free[k];
                [th + t * om, om]
            };
            let bk = |o: usize| {
                Vector3::new(
                    self.b[9 * k + o],
                    self.b[9 * k + o + 1],
                    self.b[9 * k + o + 2],
                )
            };
            self.free[k + 1] = [th + bk(0), om + bk(3)];
        }
    }

    /// Whether zero duties are the programme's optimum along the coast: the cost is convex and
    /// zero duties meet the rate limit (its bound is never below the coast), so they are optimal
    /// when no period's duties lower the cost at first order (the gradient of the state cost at
    /// zero duties by one backward pass, the propellant and the net force: `no_descent`).
    fn zero_is_optimal(&self) -> bool {
        let (h, t) = (self.horizon, self.period);
        // μ_k = dcost/dx_k from the end back: μ_k = ∇c_k(x_k) + Φᵀ μ_{k+1}, Φᵀ μ = (μθ, T μθ + μω);
        // the duties of period k−1 act through x_k, ∂cost/∂uᵢ = Bᵢᵀ μ_k, Bᵢ = (T²/2, T) J⁻¹τᵢ.
        let (mut mu_th, mut mu_om) = (Vector3::zeros(), Vector3::zeros());
        for k in (1..=h).rev() {
            let [th, om] = self.free[k];
            for s in 0..3 {
                let [qa, qr] = self.stage[s];
                let (mut g_th, mut g_om) = (2.0 * qa * th[s], 2.0 * qr * om[s]);
                if k == h {
                    let [p11, p12, p22] = self.terminal[s];
                    g_th += 2.0 * (p11 * th[s] + p12 * om[s]);
                    g_om += 2.0 * (p12 * th[s] + p22 * om[s]);
                }
                let next_th = mu_th[s];
                mu_th[s] = g_th + next_th;
                mu_om[s] += g_om + t * next_th;
            }
            if !self.no_descent(&mu_th, &mu_om) {
                return false;
            }
        }
        true
    }

    /// Whether no duties `d ≥ 0` of one period lower the cost at first order, given `μ` of the
    /// state they act on: `Σᵢ gᵢ dᵢ + c_F |Σᵢ dᵢ F̂ᵢ|₁ ≥ 0` with `gᵢ` the duty's propellant cost
    /// plus `Bᵢᵀ μ`. By duality that holds exactly when some `y`, `|y|∞ ≤ c_F`, gives every
    /// thruster `gᵢ + F̂ᵢ·y ≥ 0` (a pulse's benefit does not pay for it even with the net force
    /// it leaves priced at up to `c_F`). Thrusters pushing along one body axis bound `y` on that
    /// axis; `y` is taken nearest zero within the bounds, and checked on the others: a `y` found
    /// proves zero optimal, none found (with other thrusters) only stops the shortcut.
    fn no_descent(&self, mu_th: &Vector3<f64>, mu_om: &Vector3<f64>) -> bool {
        let t = self.period;
        let gain = |i: usize| {
            let acc = self.accel_b[i];
            self.duty_cost[i] + 0.5 * t * t * acc.dot(mu_th) + t * acc.dot(mu_om)
        };
        let cf = self.force_cost;
        let (mut lo, mut hi) = (Vector3::repeat(-cf), Vector3::repeat(cf));
        // Some(None): no force; Some(Some(s)): along body axis s only; None: more than one.
        let along = |f: &Vector3<f64>| {
            let (mut axis, mut count) = (None, 0);
            for s in 0..3 {
                if f[s].abs() > 1e-12 {
                    axis = Some(s);
                    count += 1;
                }
            }
            (count <= 1).then_some(axis)
        };
        for (i, f) in self.forces_hat.iter().enumerate() {
            let g = gain(i);
            match along(f) {
                Some(None) if g < 0.0 => return false,
                Some(Some(s)) if f[s] > 0.0 => lo[s] = lo[s].max(-g / f[s]),
                Some(Some(s)) => hi[s] = hi[s].min(g / -f[s]),
                _ => {}
            }
        }
        let mut y = Vector3::zeros();
        for s in 0..3 {
            if lo[s] > hi[s] {
                return false;
            }
            y[s] = 0.0f64.clamp(lo[s], hi[s]);
        }
        self.forces_hat
            .iter()
            .enumerate()
            .all(|(i, f)| along(f).is_some() || gain(i) + f.dot(&y) >= 0.0)
    }

    /// Duties for the next period from the error `theta`, `d_omega` (`attitude` false when the
    /// mode has no attitude target), the disturbance acceleration `accel_b` held over the
    /// horizon, `first_b` an acceleration in the first period only (body axes, rad/s²), and the
    /// target's rate in body axes at the start of each period, `target_b(k)` for k = 0..=horizon.
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        theta: &Vector3<f64>,
        d_omega: &Vector3<f64>,
        attitude: bool,
        accel_b: &Vector3<f64>,
        first_b: &Vector3<f64>,
        inertia_b: &Matrix3<f64>,
        target_b: impl Fn(usize) -> Vector3<f64>,
    ) -> Result<&[f64]> {
        if *inertia_b != self.inertia_b {
            self.set_inertia(inertia_b)?;
        }
        if attitude != self.attitude {
            self.set_weights(attitude)?;
        }
        let t = self.period;
        for k in 0..=self.horizon {
            self.target_b[k] = target_b(k);
        }
        for k in 0..self.horizon {
            let step = self.target_b[k + 1] - self.target_b[k];
            for s in 0..3 {
                let (mut th, mut om) = (0.5 * t * t * accel_b[s], t * accel_b[s] - step[s]);
                if k == 0 {
                    th += theta[s] + t * d_omega[s] + 0.5 * t * t * first_b[s];
                    om += d_omega[s] + t * first_b[s];
                }
                self.b[9 * k + s] = th;
                self.b[9 * k + 3 + s] = om;
            }
        }
        self.coast();
        if let Some(limit) = self.spec.max_rate {
            // |ω_t + δω| ≤ the limit, or what the coast reaches if that is more: the plan never
            // turns faster than both (and zero duties always meet it).
            let soc0 = self.b.len() - 4 * self.horizon;
            for k in 0..self.horizon {
                let rate = self.target_b[k + 1] + self.free[k + 1][1];
                self.b[soc0 + 4 * k] = limit.max(rate.norm());
                for s in 0..3 {
                    self.b[soc0 + 4 * k + 1 + s] = self.target_b[k + 1][s];
                }
            }
        }
        if self.shortcut && self.zero_is_optimal() {
            self.skipped += 1;
            self.duty.fill(0.0);
            return Ok(&self.duty);
        }
        self.solves += 1;
        self.solver
            .update_b(&self.b)
            .map_err(|e| Error::IntegrationFailed {
                t: f64::NAN,
                reason: format!("mpc update: {e}"),
            })?;
        self.solver.solve();
        let solved =
            |s: SolverStatus| matches!(s, SolverStatus::Solved | SolverStatus::AlmostSolved);
        if !solved(self.solver.solution.status) {
            // A stall short of the tolerances (seen near the dead band, where the optimum is a
            // hair from zero): once more with a little more regularisation and looser ones.
            self.solve_relaxed()?;
        }
        match self.solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            other => {
                return Err(Error::IntegrationFailed {
                    t: f64::NAN,
                    reason: format!("model predictive control found no solution ({other:?})"),
                })
            }
        }
        for (d, x) in self.duty.iter_mut().zip(&self.solver.solution.x[..self.n]) {
            // Interior-point answers sit a hair inside (or, to the tolerance, outside) the
            // bounds: that is rounding; more is a wrong answer.
            if !(*x > -1e-5 && *x < 1.0 + 1e-5) {
                return Err(Error::IntegrationFailed {
                    t: f64::NAN,
                    reason: format!("model predictive control gave a duty of {x}"),
                });
            }
            *d = if *x < 1e-7 { 0.0 } else { x.min(1.0) };
        }
        Ok(&self.duty)
    }

    /// Solves again with looser tolerances (duties to 1e-5 are 1 µs of a 0.1 s period) and a
    /// little more regularisation, then puts the usual settings back.
    fn solve_relaxed(&mut self) -> Result<()> {
        let usual = self.solver.settings().clone();
        let mut relaxed = usual.clone();
        relaxed.max_iter = 200;
        relaxed.static_regularization_constant = 1e-7;
        relaxed.tol_gap_abs = 1e-5;
        relaxed.tol_gap_rel = 1e-5;
        relaxed.tol_feas = 1e-5;
        relaxed.reduced_tol_gap_abs = 1e-4;
        relaxed.reduced_tol_gap_rel = 1e-4;
        let settings = |s| Error::invalid("control.mpc", format!("solver settings: {s}"));
        self.solver.update_settings(relaxed).map_err(settings)?;
        self.solver.solve();
        self.solver.update_settings(usual).map_err(settings)
    }

    /// One control period at `t`: writes the duties into `duty` and returns the torque they
    /// give (body axes, N·m), or None (counted) when the programme has no answer.
    #[allow(clippy::too_many_arguments)]
    pub fn tick(
        &mut self,
        active: &ActiveMode,
        goal: &Goal,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q_eci_from_b: &UnitQuaternion<f64>,
        omega_b: &Vector3<f64>,
        inertia_b: &Matrix3<f64>,
        owed: &[f64],
        duty: &mut [f64],
    ) -> Option<Vector3<f64>> {
        let (theta, d_omega) = model_error(goal, q_eci_from_b, omega_b);
        let attitude = matches!(goal, Goal::Hold { .. });
        // The target's rate in body axes at the start of period k (from the present attitude).
        let period = self.period;
        let target_b = |k: usize| match active.goal(t + k as f64 * period, r, v, q_eci_from_b) {
            Goal::Detumble => Vector3::zeros(),
            Goal::Hold {
                omega_target_eci, ..
            } => q_eci_from_b.inverse_transform_vector(&omega_target_eci),
        };
        let omega_t = omega_b - d_omega;
        let inv = inertia_b.try_inverse()?;
        let accel_b = -(inv * omega_b.cross(&(inertia_b * omega_b))) + omega_b.cross(&omega_t);
        // What the modulator owes (on-time asked, below the minimum pulse, to be fired with the
        // next asks) counts as given in the first period: asked again, it would be given twice.
        let owed_b = inv
            * self
                .torques_b
                .iter()
                .zip(owed)
                .fold(Vector3::zeros(), |s, (tau, &o)| s + (o / self.period) * tau);
        match self.solve(
            &theta, &d_omega, attitude, &accel_b, &owed_b, inertia_b, target_b,
        ) {
            Ok(u) => {
                duty.copy_from_slice(u);
                Some(
                    self.torques_b
                        .iter()
                        .zip(duty.iter())
                        .fold(Vector3::zeros(), |s, (tau, &d)| s + d * tau),
                )
            }
            Err(_) => {
                self.fallbacks += 1;
                None
            }
        }
    }
}

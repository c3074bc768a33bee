//! The reference model: the coupled nonlinear 6-DOF rigid body (docs/models.md, "The reference
//! model"), as two systems chosen once per run and per segment.
//!
//! ```text
//! r̈   = a_gravity(r) + (1/m) C_eci←b Σ F_i
//! I ω̇ = Σ (p_i − c) × F_i + τ_gg − ω × (I ω)
//! ṁ   = − Σ |F_i| / (Isp_i g0)
//! q̇   = ½ q ⊗ (0, ω)
//! ```
//! - [`Coast`] (13 states: r_eci, v_eci, q_eci_from_b (w, x, y, z), ω_b) between pulses: the
//!   mass and the Δv quadratures are constant there, and with the inertia scaling with the
//!   mass the rates do not depend on it (see [`crate::dynamics::inertia`]).
//! - [`Burn`] (18 states: the same, then m, ∫a_thrust dt in ECI and ∫|a_thrust| dt) while a
//!   thruster fires.
//!
//! Both are generic over the gravity field, the inertia's shape and whether the gravity-gradient
//! torque is on, so that the stepper inlines one straight-line right-hand side per run.
//!
//! Rotations use `C(q)` with the factor 2 of a unit quaternion rather than `2/|q|²`. Off the
//! unit sphere (inside a step's stages) that is a different smooth extension of the same
//! right-hand side, whose exact flow still keeps `|q|` constant: the method keeps its order,
//! and a division leaves the critical path.

use nalgebra::Vector3;

use crate::actuators::thrusters::Loads;
use crate::attitude::{quat_rate, to_body, to_eci};
use crate::dynamics::gravity::Gravity;
use crate::dynamics::inertia::Inertia;
use crate::environment::perturbations::Perturbations;
use crate::error::Error;
use crate::integrators::OdeSystem;
use crate::output::Sample;

/// Coasting state size.
pub const N_COAST: usize = 13;
/// Firing state size.
pub const N_BURN: usize = 18;

/// What both systems share: the field, the body, the environment, the checks and the error scales.
#[derive(Debug, Clone, Copy)]
pub struct Body<G: Gravity, I: Inertia, P: Perturbations> {
    pub gravity: G,
    pub inertia: I,
    /// The real environment's forces and torques (`()`: none).
    pub env: P,
    /// Orbit only (`model.attitude: none`): the attitude is held, the rates stay zero.
    pub attitude_held: bool,
    /// 3μ, for the gravity-gradient factor 3μ/|r|⁵.
    pub mu3: f64,
    /// Below this |r|² the run stops with `Reentry`.
    pub min_radius_sq: f64,
    pub body_radius: f64,
    /// Rates below this (the initial orbit rate) are weighed as if they were this, rad/s.
    pub omega_floor: f64,
}

/// `1/|r|` and `1/|r|²`: the root and the reciprocal of `|r|²` are independent, so they run side
/// by side instead of one after the other (`1/sqrt(r²)`), and one multiplication joins them.
#[inline(always)]
fn inverse_radius(r: &Vector3<f64>) -> (f64, f64) {
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let inv_r2 = 1.0 / r2;
    (rn * inv_r2, inv_r2)
}

impl<G: Gravity, I: Inertia, P: Perturbations> Body<G, I, P> {
    /// r̈ and ω̇ of the free body (gravity, gravity gradient, gyroscopic, the environment's
    /// loads) and q̇; `inv_k` = m0/m when the inertia scales with the mass (else 1).
    #[inline(always)]
    fn free<const GG: bool>(
        &self,
        t: f64,
        y: &[f64],
        inv_mass: f64,
        inv_k: f64,
    ) -> (Vector3<f64>, [f64; 4], Vector3<f64>) {
        let r = Vector3::new(y[0], y[1], y[2]);
        let (inv_r, inv_r2) = inverse_radius(&r);
        let mut a = self.gravity.accel(&r, inv_r, inv_r2);
        let q = [y[6], y[7], y[8], y[9]];
        let w = Vector3::new(y[10], y[11], y[12]);
        if self.attitude_held {
            if P::ANY {
                a += self
                    .env
                    .loads(t, &r, &Vector3::new(y[3], y[4], y[5]), &q, inv_mass, inv_k)
                    .0;
            }
            return (a, [0.0; 4], Vector3::zeros());
        }
        let mut w_dot = if GG {
            let r_b = to_body(q[0], &Vector3::new(q[1], q[2], q[3]), &r);
            let g = self.mu3 * inv_r2 * inv_r2 * inv_r;
            self.inertia.euler::<true>(&w, &r_b, g)
        } else {
            self.inertia.euler::<false>(&w, &r, 0.0)
        };
        if P::ANY {
            let (a_env, tau_env) =
                self.env
                    .loads(t, &r, &Vector3::new(y[3], y[4], y[5]), &q, inv_mass, inv_k);
            a += a_env;
            w_dot += self.inertia.solve(&tau_env);
        }
        (a, quat_rate(q, &w), w_dot)
    }

    /// An accepted state: the environment's slower terms may take a knot there.
    #[inline(always)]
    fn accepted(&self, t: f64, y: &[f64], inv_mass: f64, inv_k: f64) {
        if P::ANY {
            self.env.accepted(
                t,
                &Vector3::new(y[0], y[1], y[2]),
                &Vector3::new(y[3], y[4], y[5]),
                &[y[6], y[7], y[8], y[9]],
                &Vector3::new(y[10], y[11], y[12]),
                inv_mass,
                inv_k,
            );
        }
    }

    #[inline(always)]
    fn admissible(&self, y: &[f64]) -> bool {
        y[0] * y[0] + y[1] * y[1] + y[2] * y[2] >= self.min_radius_sq
    }

    #[cold]
    fn reentry(&self, t: f64, y: &[f64]) -> Error {
        Error::Reentry {
            t,
            altitude: (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt() - self.body_radius,
        }
    }

    /// Error weights of the rigid-body blocks, each weighed as one vector (frame-free): position
    /// relative to |r|, velocity to |v|, rates to |ω| (at least the orbit rate), and the
    /// quaternion so that its error means an attitude error in radians (δθ ≈ 2|δq|): rtol bounds
    /// the local error of the orbit's angle and of the attitude's alike. `norm` folds in the
    /// block count, so that the engine's mean over N components is the mean over blocks.
    #[inline(always)]
    fn weights(&self, y0: &[f64], y1: &[f64], rtol: f64, norm: f64, w: &mut [f64]) {
        let big = |lo: usize, n: usize| -> f64 {
            let (mut s0, mut s1) = (0.0, 0.0);
            for i in lo..lo + n {
                s0 += y0[i] * y0[i];
                s1 += y1[i] * y1[i];
            }
            f64::max(s0, s1).sqrt()
        };
        let wr = norm / (rtol * big(0, 3));
        let wv = norm / (rtol * big(3, 3).max(1.0));
        let wq = norm / (0.5 * rtol);
        let ww = norm / (rtol * big(10, 3).max(self.omega_floor));
        w[0..3].fill(wr);
        w[3..6].fill(wv);
        w[6..10].fill(wq);
        w[10..13].fill(ww);
    }
}

/// Between pulses: 13 states, no thrust.
#[derive(Debug, Clone, Copy)]
pub struct Coast<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> {
    pub body: Body<G, I, P>,
    /// The (constant) mass, for samples.
    pub mass: f64,
    /// 1/mass, and m0/m when the inertia scales with the mass (else 1): the environment's loads.
    pub inv_mass: f64,
    pub inv_k: f64,
}

impl<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> Coast<G, I, P, GG> {
    pub fn new(body: Body<G, I, P>, mass: f64, mass0: f64, scales_with_mass: bool) -> Self {
        Coast {
            body,
            mass,
            inv_mass: 1.0 / mass,
            inv_k: if scales_with_mass { mass0 / mass } else { 1.0 },
        }
    }
}

impl<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> OdeSystem<N_COAST>
    for Coast<G, I, P, GG>
{
    #[inline(always)]
    fn rhs(&self, t: f64, y: &[f64; N_COAST], dy: &mut [f64; N_COAST]) {
        let (a, q_dot, w_dot) = self.body.free::<GG>(t, y, self.inv_mass, self.inv_k);
        dy[0] = y[3];
        dy[1] = y[4];
        dy[2] = y[5];
        dy[3] = a.x;
        dy[4] = a.y;
        dy[5] = a.z;
        dy[6..10].copy_from_slice(&q_dot);
        dy[10] = w_dot.x;
        dy[11] = w_dot.y;
        dy[12] = w_dot.z;
    }

    #[inline(always)]
    fn post_step(&self, t: f64, y: &mut [f64; N_COAST]) {
        normalise_quaternion(y);
        self.body.accepted(t, y, self.inv_mass, self.inv_k);
    }

    #[inline(always)]
    fn turn_rate_sq(&self, y: &[f64; N_COAST]) -> f64 {
        y[10] * y[10] + y[11] * y[11] + y[12] * y[12]
    }

    #[inline(always)]
    fn admissible(&self, y: &[f64; N_COAST]) -> bool {
        self.body.admissible(y)
    }

    fn inadmissible(&self, t: f64, y: &[f64; N_COAST]) -> Error {
        self.body.reentry(t, y)
    }

    #[inline(always)]
    fn error_weights(
        &self,
        y0: &[f64; N_COAST],
        y1: &[f64; N_COAST],
        rtol: f64,
        _atol: &[f64; N_COAST],
        w: &mut [f64; N_COAST],
    ) {
        // sqrt(13 / 4): the mean over 13 components becomes the mean over 4 blocks.
        self.body.weights(y0, y1, rtol, 1.802_775_637_731_994_6, w);
    }
}

impl<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> Coast<G, I, P, GG> {
    pub fn sample(&self, y: &[f64; N_COAST]) -> Sample {
        sample_of(y, self.mass)
    }
}

/// While thrusters fire: 18 states, the mass and the Δv quadratures included.
#[derive(Debug, Clone, Copy)]
pub struct Burn<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> {
    pub body: Body<G, I, P>,
    /// Force of the firing thrusters, body axes, N.
    pub force_b: Vector3<f64>,
    /// `I0⁻¹ τ_thr`: the thrust's angular acceleration at the initial mass, rad/s².
    pub alpha_b: Vector3<f64>,
    pub mdot: f64,
    /// Σ|F_i|, N.
    pub thrust_sum: f64,
    /// The initial mass when the inertia scales with the mass (`I = (m/m0) I0`), else 0.
    pub mass0_scaling: f64,
    /// 1/m while no propellant flows (the mass is then constant).
    pub inv_mass_const: Option<f64>,
    /// While valves ramp (ramps.rs): the rates of change of the four loads above, per second
    /// after `t_ref`; zero otherwise.
    pub force_rate_b: Vector3<f64>,
    pub alpha_rate_b: Vector3<f64>,
    pub mdot_rate: f64,
    pub thrust_sum_rate: f64,
    pub t_ref: f64,
    /// The run's time at the system's t = 0, s: a ramp is integrated in its own time from 0
    /// (`ramped`), which resolves it however late in the run (at 2e6 s the run's time resolves
    /// only 2.3e-10 s, and a ramp's load sampled there is off by its rate times that); the
    /// environment reads the run's time. 0 otherwise.
    pub t_offset: f64,
}

impl<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> Burn<G, I, P, GG> {
    pub fn new(
        body: Body<G, I, P>,
        loads: &Loads,
        mass_now: f64,
        mass0: f64,
        scales_with_mass: bool,
    ) -> Self {
        Burn {
            body,
            force_b: loads.force_b,
            alpha_b: body.inertia.solve(&loads.torque_b),
            mdot: loads.mdot,
            thrust_sum: loads.thrust_sum,
            mass0_scaling: if scales_with_mass { mass0 } else { 0.0 },
            inv_mass_const: (loads.mdot == 0.0).then(|| 1.0 / mass_now),
            force_rate_b: Vector3::zeros(),
            alpha_rate_b: Vector3::zeros(),
            mdot_rate: 0.0,
            thrust_sum_rate: 0.0,
            t_ref: 0.0,
            t_offset: 0.0,
        }
    }

    /// Loads `loads` at the system's t = 0, the run's `t_offset`, changing at `rates` per second
    /// (valves ramping): integrate it from 0.
    pub fn ramped(
        body: Body<G, I, P>,
        loads: &Loads,
        rates: &Loads,
        t_offset: f64,
        mass_now: f64,
        mass0: f64,
        scales_with_mass: bool,
    ) -> Self {
        let mut burn = Self::new(body, loads, mass_now, mass0, scales_with_mass);
        burn.force_rate_b = rates.force_b;
        burn.alpha_rate_b = body.inertia.solve(&rates.torque_b);
        burn.mdot_rate = rates.mdot;
        burn.thrust_sum_rate = rates.thrust_sum;
        burn.t_offset = t_offset;
        if rates.mdot != 0.0 {
            burn.inv_mass_const = None;
        }
        burn
    }

    pub fn sample(&self, y: &[f64; N_BURN]) -> Sample {
        sample_of(y, y[13])
    }

    /// 1/m, and 1/k: τ/k with k = m/m0 when the inertia scales with the mass (see
    /// `crate::dynamics::inertia`), else 1.
    #[inline(always)]
    fn inverse_mass_and_k(&self, y: &[f64; N_BURN]) -> (f64, f64) {
        let inv_m = match self.inv_mass_const {
            Some(v) => v,
            None => 1.0 / y[13],
        };
        let inv_k = if self.mass0_scaling > 0.0 {
            self.mass0_scaling * inv_m
        } else {
            1.0
        };
        (inv_m, inv_k)
    }
}

impl<G: Gravity, I: Inertia, P: Perturbations, const GG: bool> OdeSystem<N_BURN>
    for Burn<G, I, P, GG>
{
    #[inline(always)]
    fn rhs(&self, t: f64, y: &[f64; N_BURN], dy: &mut [f64; N_BURN]) {
        let (inv_m, inv_k) = self.inverse_mass_and_k(y);
        let (a, q_dot, w_dot) = self.body.free::<GG>(t + self.t_offset, y, inv_m, inv_k);
        // Ramping valves: the loads at t (zero rates otherwise: the same numbers).
        let dt = t - self.t_ref;
        let force_b = self.force_b + self.force_rate_b * dt;
        let alpha_b = self.alpha_b + self.alpha_rate_b * dt;
        let a_thr = to_eci(y[6], &Vector3::new(y[7], y[8], y[9]), &(force_b * inv_m));
        let w_dot = if self.body.attitude_held {
            w_dot
        } else {
            w_dot + alpha_b * inv_k
        };
        dy[0] = y[3];
        dy[1] = y[4];
        dy[2] = y[5];
        dy[3] = a.x + a_thr.x;
        dy[4] = a.y + a_thr.y;
        dy[5] = a.z + a_thr.z;
        dy[6..10].copy_from_slice(&q_dot);
        dy[10] = w_dot.x;
        dy[11] = w_dot.y;
        dy[12] = w_dot.z;
        dy[13] = -(self.mdot + self.mdot_rate * dt);
        dy[14] = a_thr.x;
        dy[15] = a_thr.y;
        dy[16] = a_thr.z;
        dy[17] = (self.thrust_sum + self.thrust_sum_rate * dt) * inv_m;
    }

    #[inline(always)]
    fn post_step(&self, t: f64, y: &mut [f64; N_BURN]) {
        normalise_quaternion(y);
        let (inv_m, inv_k) = self.inverse_mass_and_k(y);
        self.body.accepted(t + self.t_offset, y, inv_m, inv_k);
    }

    #[inline(always)]
    fn turn_rate_sq(&self, y: &[f64; N_BURN]) -> f64 {
        y[10] * y[10] + y[11] * y[11] + y[12] * y[12]
    }

    #[inline(always)]
    fn admissible(&self, y: &[f64; N_BURN]) -> bool {
        self.body.admissible(y)
    }

    fn inadmissible(&self, t: f64, y: &[f64; N_BURN]) -> Error {
        self.body.reentry(t, y)
    }

    #[inline(always)]
    fn error_weights(
        &self,
        y0: &[f64; N_BURN],
        y1: &[f64; N_BURN],
        rtol: f64,
        _atol: &[f64; N_BURN],
        w: &mut [f64; N_BURN],
    ) {
        // Seven blocks: the rigid body's four, the mass, the Δv vector and its magnitude.
        const NORM: f64 = 1.603_567_451_474_546_8; // sqrt(18 / 7)
        self.body.weights(y0, y1, rtol, NORM, w);
        w[13] = NORM / (rtol * y0[13].abs().max(y1[13].abs()));
        let dv = (y1[14] * y1[14] + y1[15] * y1[15] + y1[16] * y1[16]).sqrt();
        w[14..17].fill(NORM / (rtol * (1.0 + dv)));
        w[17] = NORM / (rtol * (1.0 + y1[17].abs()));
    }
}

#[inline(always)]
fn normalise_quaternion(y: &mut [f64]) {
    let inv_n = 1.0 / (y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]).sqrt();
    for x in &mut y[6..10] {
        *x *= inv_n;
    }
}

fn sample_of(y: &[f64], mass: f64) -> Sample {
    let r = Vector3::new(y[0], y[1], y[2]);
    let v = Vector3::new(y[3], y[4], y[5]);
    Sample::from_quat(
        r,
        v,
        [y[6], y[7], y[8], y[9]],
        Vector3::new(y[10], y[11], y[12]),
        mass,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::rotation_from_quat_raw;

    fn body() -> Body<crate::dynamics::gravity::PointMass, crate::dynamics::inertia::Diagonal, ()> {
        Body {
            gravity: crate::dynamics::gravity::PointMass { mu: 3.986004418e14 },
            inertia: crate::dynamics::inertia::Diagonal::new([0.04, 0.04, 0.007]).unwrap(),
            env: (),
            attitude_held: false,
            mu3: 3.0 * 3.986004418e14,
            min_radius_sq: 0.0,
            body_radius: 6378137.0,
            omega_floor: 1e-3,
        }
    }

    /// The engine's norm is `sqrt(Σ (d_n w_n)² / N)`; these are the errors it rates 1.
    fn rated(w: &[f64], d: &[f64]) -> f64 {
        (d.iter().zip(w).map(|(d, w)| (d * w) * (d * w)).sum::<f64>() / w.len() as f64).sqrt()
    }

    /// With four blocks, one block's error at its tolerance (all others exact) rates 1/2 = 1/√4;
    /// an attitude error of rtol radians (|δq| = rtol/2) rates like a position error of rtol·|r|.
    #[test]
    fn attitude_and_position_errors_weigh_alike() {
        let coast = Coast::<_, _, _, true>::new(body(), 4.0, 4.0, true);
        let mut y = [0.0; N_COAST];
        y[0] = 6.9e6;
        y[4] = 7.6e3;
        y[6] = 1.0;
        y[12] = 0.2;
        let rtol = 1e-10;
        let mut w = [0.0; N_COAST];
        coast.error_weights(&y, &y, rtol, &[0.0; N_COAST], &mut w);
        let mut d = [0.0; N_COAST];
        d[1] = rtol * 6.9e6;
        let by_position = rated(&w, &d);
        let mut d = [0.0; N_COAST];
        d[8] = 0.5 * rtol;
        let by_attitude = rated(&w, &d);
        let mut d = [0.0; N_COAST];
        d[11] = rtol * 0.2;
        let by_rate = rated(&w, &d);
        for r in [by_position, by_attitude, by_rate] {
            assert!(
                (r - 0.5).abs() < 1e-12,
                "{by_position} {by_attitude} {by_rate}"
            );
        }
    }

    #[test]
    fn quaternion_rotations_match_the_dcm() {
        let q = nalgebra::UnitQuaternion::from_euler_angles(0.4, -1.1, 2.7);
        let (w, qv) = (q.w, Vector3::new(q.i, q.j, q.k));
        let c = rotation_from_quat_raw(q.w, q.i, q.j, q.k);
        let v = Vector3::new(6.7e6, -1.3e6, 2.2e5);
        assert!((to_eci(w, &qv, &v) - c * v).norm() < 1e-15 * v.norm() * 4.0);
        assert!((to_body(w, &qv, &v) - c.transpose() * v).norm() < 1e-15 * v.norm() * 4.0);
    }
}

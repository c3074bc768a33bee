//! The reference model: the coupled nonlinear 6-DOF rigid body (PHYSICS.md §4).
//!
//! ```text
//! r̈   = a_gravity(r) + (1/m) C_eci←b Σ F_i
//! I ω̇ = Σ (p_i − c) × F_i + τ_gg − ω × (I ω)
//! ṁ   = − Σ |F_i| / (Isp_i g0)
//! q̇   = ½ q ⊗ (0, ω)
//! ```
//! State (18): r_eci, v_eci, q_eci_from_b (w, x, y, z), ω_b, m, and two quadratures of the
//! thrust acceleration: its ECI vector integral and its magnitude integral (the Δv budget).

use nalgebra::{Matrix3, Vector3};

use crate::attitude::{quat_rate, rotation_from_quat_raw};
use crate::gravity::accel_gravity_with;
use crate::integrators::OdeSystem;
use crate::model::Model;
use crate::output::Sample;
use crate::spec::Problem;
use crate::thrusters::Loads;
use crate::torques::torque_gravity_gradient_of;

pub const N: usize = 18;

/// The central body's field, as both models use it.
#[derive(Debug, Clone, Copy)]
pub struct Environment {
    pub mu: f64,
    pub radius: f64,
    pub j: [f64; 5],
    pub zonal_degree: usize,
    pub gravity_gradient: bool,
}

impl Environment {
    pub fn of(p: &Problem) -> Self {
        let mut j = [0.0; 5];
        for (dst, src) in j.iter_mut().zip(&p.body.j) {
            *dst = *src;
        }
        Environment { mu: p.body.mu, radius: p.body.radius, j, zonal_degree: p.zonal_degree, gravity_gradient: p.gravity_gradient }
    }

    #[inline]
    pub fn gravity(&self, r_eci: &Vector3<f64>) -> Vector3<f64> {
        self.gravity_with(r_eci, 1.0 / r_eci.norm())
    }

    /// Gravity with 1/|r| given.
    #[inline]
    pub fn gravity_with(&self, r_eci: &Vector3<f64>, inv_r: f64) -> Vector3<f64> {
        accel_gravity_with(self.mu, self.radius, &self.j, self.zonal_degree, r_eci, inv_r)
    }
}

/// Mass properties: the inertia scales with the mass (uniform density) unless told otherwise.
#[derive(Debug, Clone, Copy)]
pub struct MassProperties {
    pub mass0: f64,
    pub inertia0_b: Matrix3<f64>,
    pub inertia0_inv_b: Matrix3<f64>,
    pub scales_with_mass: bool,
    /// Principal axes are body axes (the common case): products of inertia vanish and the
    /// matrix products shrink to three multiplications, off the RHS's critical path.
    pub diagonal: bool,
}

impl MassProperties {
    pub fn of(p: &Problem) -> Self {
        let inertia0_b = Matrix3::from(p.inertia_b).transpose();
        let inertia0_inv_b = inertia0_b.try_inverse().expect("validated positive definite");
        let diagonal = (0..3).all(|i| (0..3).all(|j| i == j || inertia0_b[(i, j)] == 0.0));
        MassProperties { mass0: p.mass, inertia0_b, inertia0_inv_b, scales_with_mass: p.inertia_scales_with_mass, diagonal }
    }

    /// `I0 v`.
    #[inline]
    pub fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        if self.diagonal {
            let i = &self.inertia0_b;
            Vector3::new(i[(0, 0)] * v.x, i[(1, 1)] * v.y, i[(2, 2)] * v.z)
        } else {
            self.inertia0_b * v
        }
    }

    /// `I0⁻¹ v`.
    #[inline]
    pub fn solve(&self, v: &Vector3<f64>) -> Vector3<f64> {
        if self.diagonal {
            let i = &self.inertia0_inv_b;
            Vector3::new(i[(0, 0)] * v.x, i[(1, 1)] * v.y, i[(2, 2)] * v.z)
        } else {
            self.inertia0_inv_b * v
        }
    }

    /// Factor applied to the initial inertia at mass `m`.
    #[inline]
    pub fn scale(&self, m: f64) -> f64 {
        if self.scales_with_mass { m / self.mass0 } else { 1.0 }
    }
}

#[derive(Debug, Clone)]
pub struct Coupled {
    pub env: Environment,
    pub mass: MassProperties,
    pub loads: Loads,
}

impl Coupled {
    pub fn new(p: &Problem) -> Self {
        Coupled { env: Environment::of(p), mass: MassProperties::of(p), loads: Loads::NONE }
    }
}

impl OdeSystem<N> for Coupled {
    #[inline]
    fn rhs(&self, _t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        let r = Vector3::new(y[0], y[1], y[2]);
        let q = [y[6], y[7], y[8], y[9]];
        let w = Vector3::new(y[10], y[11], y[12]);
        let inv_m = 1.0 / y[13];
        // One square root and one division serve gravity and the gravity gradient.
        let inv_r = 1.0 / r.norm();
        let dcm_eci_from_b = rotation_from_quat_raw(q[0], q[1], q[2], q[3]);

        let mut a = self.env.gravity_with(&r, inv_r);
        if !self.loads.is_none() {
            let a_thr = dcm_eci_from_b * (self.loads.force_b * inv_m);
            a += a_thr;
            dy[14] = a_thr.x;
            dy[15] = a_thr.y;
            dy[16] = a_thr.z;
            dy[17] = self.loads.thrust_sum * inv_m;
        } else {
            dy[14] = 0.0;
            dy[15] = 0.0;
            dy[16] = 0.0;
            dy[17] = 0.0;
        }
        // With I = k·I0, Euler's equation divided by k needs only I0:
        // I0 ω̇ = τ_thr/k + τ_gg(I0) − ω × (I0 ω).
        let inv_k = if self.mass.scales_with_mass { self.mass.mass0 * inv_m } else { 1.0 };
        let mut torque = self.loads.torque_b * inv_k - w.cross(&self.mass.apply(&w));
        if self.env.gravity_gradient {
            let c = &dcm_eci_from_b;
            // r_b = C_eci←bᵀ r, written out: nalgebra's generic tr_mul does not unroll here.
            let r_b = Vector3::new(
                c[(0, 0)] * r.x + c[(1, 0)] * r.y + c[(2, 0)] * r.z,
                c[(0, 1)] * r.x + c[(1, 1)] * r.y + c[(2, 1)] * r.z,
                c[(0, 2)] * r.x + c[(1, 2)] * r.y + c[(2, 2)] * r.z,
            );
            torque += torque_gravity_gradient_of(self.env.mu, &r_b, &self.mass.apply(&r_b), inv_r);
        }
        let w_dot = self.mass.solve(&torque);
        let q_dot = quat_rate(q, &w);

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
        dy[13] = -self.loads.mdot;
    }

    fn post_step(&self, y: &mut [f64; N]) {
        let inv_n = 1.0 / (y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]).sqrt();
        for x in &mut y[6..10] {
            *x *= inv_n;
        }
    }
}

impl Model<N> for Coupled {
    fn initial_state(&self, p: &Problem) -> [f64; N] {
        let mut y = [0.0; N];
        y[0..3].copy_from_slice(&p.r_eci);
        y[3..6].copy_from_slice(&p.v_eci);
        let qn = p.q_eci_from_b.iter().map(|x| x * x).sum::<f64>().sqrt();
        for k in 0..4 {
            y[6 + k] = p.q_eci_from_b[k] / qn;
        }
        y[10..13].copy_from_slice(&p.omega_b);
        y[13] = p.mass;
        y
    }

    fn scales(&self, p: &Problem) -> [f64; N] {
        let rn = Vector3::from(p.r_eci).norm();
        let vn = Vector3::from(p.v_eci).norm();
        let wn = Vector3::from(p.omega_b).norm().max(1e-3);
        let mut s = [0.0; N];
        s[0..3].fill(rn);
        s[3..6].fill(vn);
        s[6..10].fill(1.0);
        s[10..13].fill(wn);
        s[13] = p.mass;
        s[14..18].fill(1.0);
        s
    }

    fn set_loads(&mut self, loads: Loads) {
        self.loads = loads;
    }

    fn sample(&self, y: &[f64; N]) -> Sample {
        let r = Vector3::new(y[0], y[1], y[2]);
        let v = Vector3::new(y[3], y[4], y[5]);
        let dcm = rotation_from_quat_raw(y[6], y[7], y[8], y[9]);
        Sample::from_dcm(r, v, &dcm, Vector3::new(y[10], y[11], y[12]), y[13])
    }

    fn delta_v(&self, y: &[f64; N]) -> (Vector3<f64>, f64) {
        (Vector3::new(y[14], y[15], y[16]), y[17])
    }
}

//! The thesis's own attitude model, reproduced as published (docs/models.md, "The thesis's model"; thesis eqs.
//! 3-53 to 3-55, Simulink eqs. 4-6 to 4-8). With `g = 3μ/(2R³)` at the initial radius R:
//!
//! ```text
//! φ̈ = ( g (Iz − Iy) φ + (Iy − Iz) θ̇ ψ̇ + τx ) / Ix
//! θ̈ = ( g (Iz − Ix) θ + (Iz − Ix) φ̇ ψ̇ + τy ) / Iy
//! ψ̈ = (                  (Ix − Iy) φ̇ θ̇ + τz ) / Iz
//! ```
//! The Euler-angle rates stand in for the body rates, the gravity-gradient term is half the
//! correct one, and the orbital frame stays where it was at t = 0 (thesis 4.4.2:
//! `R_SO = Rz Ry Rx`, then the orbital-to-inertial rotation at the initial orbit position).
//! These are the thesis's deviations; the comparison feature exists to show them.
//!
//! State (17): r_eci, v_eci, (φ, θ, ψ), (φ̇, θ̇, ψ̇), m, ∫a_thrust dt (ECI), ∫|a_thrust| dt.

use nalgebra::{Matrix3, Vector3};

use crate::actuators::thrusters::Loads;
use crate::attitude::dcm_from_euler321;
use crate::dynamics::model::Model;
use crate::dynamics::{Environment, MassProperties};
use crate::error::{Error, Result};
use crate::frames::dcm_lvlh_from_eci;
use crate::integrators::OdeSystem;
use crate::output::Sample;
use crate::spec::Problem;

pub const N: usize = 17;

#[derive(Debug, Clone)]
pub struct ThesisLinear {
    pub env: Environment,
    pub mass: MassProperties,
    /// Principal moments (Ix, Iy, Iz) at the initial mass.
    pub moments0: Vector3<f64>,
    /// `g = 3μ/(2R³)` at the initial radius, 1/s².
    pub g: f64,
    /// The orbital frame frozen at t = 0.
    pub dcm_eci_from_orbit0: Matrix3<f64>,
    pub loads: Loads,
    /// Below this |r|² the run stops with `Reentry`.
    pub min_radius_sq: f64,
}

impl ThesisLinear {
    pub fn new(p: &Problem) -> Result<Self> {
        let env = Environment::of(p);
        let r0 = Vector3::from(p.r_eci);
        let v0 = Vector3::from(p.v_eci);
        let rn = r0.norm();
        let min_radius = p.body.radius + p.min_altitude;
        Ok(ThesisLinear {
            env,
            mass: MassProperties::of(p),
            moments0: Vector3::new(p.inertia_b[0][0], p.inertia_b[1][1], p.inertia_b[2][2]),
            g: 1.5 * env.mu / (rn * rn * rn),
            dcm_eci_from_orbit0: dcm_lvlh_from_eci(&r0, &v0).transpose(),
            loads: Loads::NONE,
            min_radius_sq: min_radius * min_radius,
        })
    }

    /// `C_orbit0←b = (R1(φ) R2(θ) R3(ψ))ᵀ = Rz(ψ) Ry(θ) Rx(φ)` as active rotations.
    fn dcm_eci_from_b(&self, phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
        self.dcm_eci_from_orbit0 * dcm_from_euler321(psi, theta, phi).transpose()
    }
}

impl OdeSystem<N> for ThesisLinear {
    #[inline]
    fn rhs(&self, _t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        let r = Vector3::new(y[0], y[1], y[2]);
        let (phi, theta, psi) = (y[6], y[7], y[8]);
        let (dphi, dtheta, dpsi) = (y[9], y[10], y[11]);
        let m = y[12];
        let k = self.mass.scale(m);
        let (ix, iy, iz) = (
            self.moments0.x * k,
            self.moments0.y * k,
            self.moments0.z * k,
        );
        let g = if self.env.gravity_gradient {
            self.g
        } else {
            0.0
        };
        let tau = self.loads.torque_b;

        let mut a = self.env.gravity(&r);
        if !self.loads.is_none() {
            let a_thr = self.dcm_eci_from_b(phi, theta, psi) * self.loads.force_b / m;
            a += a_thr;
            dy[13] = a_thr.x;
            dy[14] = a_thr.y;
            dy[15] = a_thr.z;
            dy[16] = self.loads.thrust_sum / m;
        } else {
            dy[13..17].fill(0.0);
        }
        dy[0] = y[3];
        dy[1] = y[4];
        dy[2] = y[5];
        dy[3] = a.x;
        dy[4] = a.y;
        dy[5] = a.z;
        dy[6] = dphi;
        dy[7] = dtheta;
        dy[8] = dpsi;
        dy[9] = (g * (iz - iy) * phi + (iy - iz) * dtheta * dpsi + tau.x) / ix;
        dy[10] = (g * (iz - ix) * theta + (iz - ix) * dphi * dpsi + tau.y) / iy;
        dy[11] = ((ix - iy) * dphi * dtheta + tau.z) / iz;
        dy[12] = -self.loads.mdot;
    }

    #[inline(always)]
    fn admissible(&self, y: &[f64; N]) -> bool {
        y[0] * y[0] + y[1] * y[1] + y[2] * y[2] >= self.min_radius_sq
    }

    fn inadmissible(&self, t: f64, y: &[f64; N]) -> Error {
        Error::Reentry {
            t,
            altitude: (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt() - self.env.radius,
        }
    }
}

impl Model<N> for ThesisLinear {
    fn initial_state(&self, p: &Problem) -> [f64; N] {
        let mut y = [0.0; N];
        y[0..3].copy_from_slice(&p.r_eci);
        y[3..6].copy_from_slice(&p.v_eci);
        // The initial angles relative to the orbital frame at t = 0.
        let dcm_eci_from_b = crate::attitude::quat_from_array(&p.q_eci_from_b)
            .to_rotation_matrix()
            .into_inner();
        let dcm_b_from_orbit0 = dcm_eci_from_b.transpose() * self.dcm_eci_from_orbit0;
        let (psi, theta, phi) = crate::attitude::euler321_from_dcm(&dcm_b_from_orbit0);
        y[6] = phi;
        y[7] = theta;
        y[8] = psi;
        y[9..12].copy_from_slice(&p.omega_b);
        y[12] = p.mass;
        y
    }

    fn scales(&self, p: &Problem) -> [f64; N] {
        let mut s = [1.0; N];
        s[0..3].fill(Vector3::from(p.r_eci).norm());
        s[3..6].fill(Vector3::from(p.v_eci).norm());
        s[9..12].fill(Vector3::from(p.omega_b).norm().max(1e-3));
        s[12] = p.mass;
        s
    }

    fn set_loads(&mut self, loads: Loads) {
        self.loads = loads;
    }

    fn sample(&self, y: &[f64; N]) -> Sample {
        let r = Vector3::new(y[0], y[1], y[2]);
        let v = Vector3::new(y[3], y[4], y[5]);
        let dcm = self.dcm_eci_from_b(y[6], y[7], y[8]);
        Sample {
            r_eci: r,
            v_eci: v,
            q_eci_from_b: crate::attitude::quat_from_dcm(&dcm),
            omega_b: Vector3::new(y[9], y[10], y[11]),
            roll: y[6],
            pitch: y[7],
            yaw: y[8],
            mass: y[12],
        }
    }

    fn delta_v(&self, y: &[f64; N]) -> (Vector3<f64>, f64) {
        (Vector3::new(y[13], y[14], y[15]), y[16])
    }
}

//! The vehicle's dynamics: the reference model (`coupled`), the thesis's (`thesis_linear`), what
//! both give the propagator (`model`), the gravity field (`gravity`), the inertia as Euler's
//! equation uses it (`inertia`) and the torques' reference forms (`torques`).
//!
//! Here: the central body's field and the vehicle's mass properties, as the thesis's model reads them
//! at run time (the reference model picks specialised forms once per run: `coupled`).

pub mod coupled;
pub mod gravity;
pub mod inertia;
pub mod model;
pub mod thesis_linear;
pub mod torques;

use nalgebra::Vector3;

use crate::dynamics::gravity::accel_gravity_with;
use crate::spec::Problem;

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
        Environment {
            mu: p.body.mu,
            radius: p.body.radius,
            j,
            zonal_degree: p.zonal_degree,
            gravity_gradient: p.gravity_gradient,
        }
    }

    #[inline]
    pub fn gravity(&self, r_eci: &Vector3<f64>) -> Vector3<f64> {
        self.gravity_with(r_eci, 1.0 / r_eci.norm())
    }

    /// Gravity with 1/|r| given.
    #[inline]
    pub fn gravity_with(&self, r_eci: &Vector3<f64>, inv_r: f64) -> Vector3<f64> {
        accel_gravity_with(
            self.mu,
            self.radius,
            &self.j,
            self.zonal_degree,
            r_eci,
            inv_r,
        )
    }
}

/// Mass properties: the inertia scales with the mass (uniform density) unless told otherwise.
#[derive(Debug, Clone, Copy)]
pub struct MassProperties {
    pub mass0: f64,
    pub scales_with_mass: bool,
}

impl MassProperties {
    pub fn of(p: &Problem) -> Self {
        MassProperties {
            mass0: p.mass,
            scales_with_mass: p.inertia_scales_with_mass,
        }
    }

    /// Factor applied to the initial inertia at mass `m`.
    #[inline]
    pub fn scale(&self, m: f64) -> f64 {
        if self.scales_with_mass {
            m / self.mass0
        } else {
            1.0
        }
    }
}

//! Forces and torques of the flow and of sunlight on the vehicle's surface: flat plates (facets,
//! each seen or lit on its outward side only, no self-shadowing) and the cannonball. Forces in N,
//! in the frame the inputs are given in (the body frame for facets); the caller divides by mass.
//!
//! Drag on a plate (Vallado, *Fundamentals of Astrodynamics*, 4th ed., §8.6.1; Montenbruck &
//! Gill, *Satellite Orbits*, §3.5.1): a face whose outward normal n meets the relative velocity v
//! (the body's velocity relative to the air) with n·v̂ > 0 sweeps the area A (n·v̂) and takes
//! F = −½ ρ |v|² C_D A (n·v̂) v̂.
//!
//! Solar radiation pressure on a plate (Montenbruck & Gill §3.4.2, eq. 3.75 with its diffuse
//! term): with ŝ the unit vector to the Sun, cos θ = n·ŝ > 0 and the fractions of the light
//! reflected specularly ρs and diffusely ρd (the rest, 1 − ρs − ρd, absorbed),
//! F = −P A cos θ [(1 − ρs) ŝ + 2 (ρs cos θ + ρd/3) n].

use nalgebra::Vector3;

use crate::error::{Error, Result};

/// The astronomical unit, m (IAU 2012 Resolution B2).
pub const AU: f64 = 149_597_870_700.0;
/// The solar radiation pressure at 1 au on an absorbing surface, N/m²: the solar constant
/// 1367 W/m² over c (Montenbruck & Gill §3.4.1, P☉ = 4.56e-6 N/m²).
pub const SOLAR_PRESSURE_1AU: f64 = 4.56e-6;
/// How far from 1 a facet's normal's length may be.
const UNIT_TOLERANCE: f64 = 1e-6;

/// One flat plate of the vehicle's surface, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Facet {
    /// Area, m².
    pub area: f64,
    /// Outward unit normal.
    pub normal_b: Vector3<f64>,
    /// Centre of pressure (the plate's centroid), m, from the body origin.
    pub centre_b: Vector3<f64>,
    /// Drag coefficient of the plate (2.2 is usual for free molecular flow on flat plates).
    pub cd: f64,
    /// Fractions of the incident light reflected specularly and diffusely.
    pub specular: f64,
    pub diffuse: f64,
}

impl Facet {
    /// Absorbed fraction, 1 − specular − diffuse.
    pub fn absorption(&self) -> f64 {
        1.0 - self.specular - self.diffuse
    }

    /// Checks the plate; `field` names it in the error (`surfaces.facets[3]`).
    pub fn validate(&self, field: &str) -> Result<()> {
        if !(self.area.is_finite() && self.area > 0.0) {
            return Err(Error::invalid(
                format!("{field}.area"),
                format!("must be a finite number greater than 0 (got {})", self.area),
            ));
        }
        let n = self.normal_b.norm();
        if !(n.is_finite() && (n - 1.0).abs() <= UNIT_TOLERANCE) {
            return Err(Error::invalid(
                format!("{field}.normal_b"),
                format!("must be a unit vector (its length is {n})"),
            ));
        }
        if !self.centre_b.iter().all(|x| x.is_finite()) {
            return Err(Error::invalid(
                format!("{field}.centre_b"),
                "must be finite",
            ));
        }
        if !(self.cd.is_finite() && self.cd >= 0.0) {
            return Err(Error::invalid(
                format!("{field}.cd"),
                format!("must be a finite number at least 0 (got {})", self.cd),
            ));
        }
        for (name, x) in [("specular", self.specular), ("diffuse", self.diffuse)] {
            if !(0.0..=1.0).contains(&x) {
                return Err(Error::invalid(
                    format!("{field}.{name}"),
                    format!("must be a fraction in [0, 1] (got {x})"),
                ));
            }
        }
        if self.specular + self.diffuse > 1.0 {
            return Err(Error::invalid(
                format!("{field}.diffuse"),
                format!(
                    "specular + diffuse must be at most 1 (the rest is absorbed; got {} + {})",
                    self.specular, self.diffuse
                ),
            ));
        }
        Ok(())
    }
}

/// Checks every facet, naming the first broken one as `{field}[k]`.
pub fn validate_facets(facets: &[Facet], field: &str) -> Result<()> {
    if facets.is_empty() {
        return Err(Error::invalid(field, "needs at least one facet"));
    }
    facets
        .iter()
        .enumerate()
        .try_for_each(|(k, f)| f.validate(&format!("{field}[{k}]")))
}

/// The six faces of a box of size [x, y, z] m centred on the body origin: +x, −x, +y, −y, +z, −z.
pub fn box_facets(size: [f64; 3], cd: f64, specular: f64, diffuse: f64) -> Vec<Facet> {
    let mut facets = Vec::with_capacity(6);
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for sign in [1.0, -1.0] {
            let normal_b = Vector3::ith(axis, sign);
            facets.push(Facet {
                area: size[u] * size[v],
                normal_b,
                centre_b: normal_b * (0.5 * size[axis]),
                cd,
                specular,
                diffuse,
            });
        }
    }
    facets
}

/// Drag force and torque about `com_b` on the facets, with `v_rel_b` the body's velocity relative
/// to the air and `rho` the density, kg/m³. Zero at zero relative speed.
pub fn drag_facets(
    facets: &[Facet],
    v_rel_b: &Vector3<f64>,
    rho: f64,
    com_b: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let speed = v_rel_b.norm();
    let mut force = Vector3::zeros();
    let mut torque = Vector3::zeros();
    if speed == 0.0 {
        return (force, torque);
    }
    let v_hat = v_rel_b / speed;
    let q = 0.5 * rho * speed * speed;
    for f in facets {
        let cos = f.normal_b.dot(&v_hat);
        if cos > 0.0 {
            let df = v_hat * (-q * f.cd * f.area * cos);
            force += df;
            torque += (f.centre_b - com_b).cross(&df);
        }
    }
    (force, torque)
}

/// Radiation force and torque about `com_b` on the facets, with `sun_b` the unit vector from the
/// vehicle to the Sun and `pressure` the solar pressure there (`solar_pressure`, times the
/// shadow's lit fraction), N/m².
pub fn srp_facets(
    facets: &[Facet],
    sun_b: &Vector3<f64>,
    pressure: f64,
    com_b: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let mut force = Vector3::zeros();
    let mut torque = Vector3::zeros();
    for f in facets {
        let cos = f.normal_b.dot(sun_b);
        if cos > 0.0 {
            let df = -pressure
                * f.area
                * cos
                * ((1.0 - f.specular) * sun_b
                    + 2.0 * (f.specular * cos + f.diffuse / 3.0) * f.normal_b);
            force += df;
            torque += (f.centre_b - com_b).cross(&df);
        }
    }
    (force, torque)
}

/// Drag on a sphere (or a body of constant cross-section): −½ ρ C_D A |v| v.
pub fn drag_cannonball(area: f64, cd: f64, v_rel: &Vector3<f64>, rho: f64) -> Vector3<f64> {
    v_rel * (-0.5 * rho * cd * area * v_rel.norm())
}

/// Radiation force on a cannonball of cross-section `area` and coefficient `cr` (1 absorbing, 2
/// a flat mirror face-on): −P C_R A ŝ, `sun_unit` towards the Sun.
pub fn srp_cannonball(area: f64, cr: f64, sun_unit: &Vector3<f64>, pressure: f64) -> Vector3<f64> {
    sun_unit * (-pressure * cr * area)
}

/// Solar radiation pressure at `distance` m from the Sun, N/m²: 4.56e-6 N/m² (at 1 au,
/// Montenbruck & Gill §3.4.1) × (1 au / d)².
pub fn solar_pressure(distance: f64) -> f64 {
    let ratio = AU / distance;
    SOLAR_PRESSURE_1AU * ratio * ratio
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_has_six_outward_faces_and_no_moment_of_area() {
        let b = box_facets([1.0, 2.0, 3.0], 2.2, 0.1, 0.2);
        assert_eq!(b.len(), 6);
        assert!(validate_facets(&b, "surfaces.facets").is_ok());
        assert_eq!(b[0].area, 6.0);
        assert_eq!(b[2].area, 3.0);
        assert_eq!(b[5].centre_b, Vector3::new(0.0, 0.0, -1.5));
        for f in &b {
            assert!(f.normal_b.dot(&f.centre_b) > 0.0);
        }
    }

    #[test]
    fn bad_facets_are_named() {
        let mut b = box_facets([1.0, 1.0, 1.0], 2.2, 0.5, 0.3);
        b[2].diffuse = 0.6;
        let e = validate_facets(&b, "surfaces.facets")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("surfaces.facets[2].diffuse: specular + diffuse must be at most 1"),
            "{e}"
        );
        b[2].diffuse = 0.3;
        b[4].normal_b *= 1.1;
        assert!(validate_facets(&b, "f")
            .unwrap_err()
            .to_string()
            .starts_with("f[4].normal_b"));
        b[4].normal_b /= 1.1;
        b[1].area = f64::NAN;
        assert!(validate_facets(&b, "f")
            .unwrap_err()
            .to_string()
            .starts_with("f[1].area"));
        b[1].area = 1.0;
        b[0].specular = -0.1;
        assert!(validate_facets(&b, "f")
            .unwrap_err()
            .to_string()
            .starts_with("f[0].specular"));
        assert!(validate_facets(&[], "f").is_err());
    }

    #[test]
    fn one_au_and_the_inverse_square() {
        assert_eq!(solar_pressure(AU), 4.56e-6);
        assert!((solar_pressure(2.0 * AU) - 1.14e-6).abs() < 1e-20);
    }
}

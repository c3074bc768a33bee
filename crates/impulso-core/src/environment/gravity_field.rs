//! The Earth's gravity field as a spherical-harmonic series in the Earth-fixed frame
//! (Montenbruck & Gill, *Satellite Orbits*, 2000, §3.2): `Φ = −(GM/R) Σ (C̄ₙₘ V̄ₙₘ + S̄ₙₘ W̄ₙₘ)`,
//! `a = −∇Φ`, evaluated by the singularity-free recursions of `legendre`. The shipped field is
//! EGM2008 (NGA; Pavlis et al. 2012) to degree and order 120, tide-free, fully normalised
//! (data/README.md); it is parsed once, on first use.
//!
//! Also here: the gradient of the point mass plus J2 in closed form, and the torque a gravity
//! gradient exerts on a rigid body, for the attitude (docs/models.md).

use std::sync::OnceLock;

use nalgebra::{Matrix3, Vector3};

use super::legendre::{tri, Series, MAX_DEGREE};
use crate::error::{Error, Result};

/// EGM2008 to degree and order 120 in ICGEM's .gfc format (data/README.md).
const EGM2008_GFC: &str = include_str!("../../data/EGM2008_120.gfc");

/// A field's constants and triangular coefficients as read from its file.
#[derive(Debug)]
struct Model {
    gm: f64,
    radius: f64,
    degree: usize,
    c: Vec<f64>,
    s: Vec<f64>,
}

/// Reads an ICGEM .gfc file (static field: the `gfc` lines): GM, R, the maximum degree and
/// the fully normalised coefficients. The shipped file is a constant: a malformed one is a
/// defect caught by the tests, so this panics with the line.
fn parse_gfc(text: &str) -> Model {
    let (mut gm, mut radius, mut degree) = (None, None, None);
    let mut lines = text.lines();
    for line in lines.by_ref() {
        let mut words = line.split_whitespace();
        match (words.next(), words.next()) {
            (Some("earth_gravity_constant"), Some(v)) => gm = Some(number(v)),
            (Some("radius"), Some(v)) => radius = Some(number(v)),
            (Some("max_degree"), Some(v)) => degree = Some(v.parse::<usize>().expect("max_degree")),
            (Some("end_of_head"), _) => break,
            _ => {}
        }
    }
    let degree = degree.expect("max_degree in the header").min(MAX_DEGREE);
    let size = tri(degree, degree) + 1;
    let (mut c, mut s) = (vec![0.0; size], vec![0.0; size]);
    for line in lines {
        let w: Vec<&str> = line.split_whitespace().collect();
        if w.first() != Some(&"gfc") {
            continue;
        }
        let (n, m): (usize, usize) = (w[1].parse().expect("degree"), w[2].parse().expect("order"));
        if n <= degree && m <= n {
            c[tri(n, m)] = number(w[3]);
            s[tri(n, m)] = number(w[4]);
        }
    }
    Model {
        gm: gm.expect("earth_gravity_constant"),
        radius: radius.expect("radius"),
        degree,
        c,
        s,
    }
}

/// A number in Fortran's notation too (`1.0d0`).
fn number(text: &str) -> f64 {
    text.replace(['d', 'D'], "e")
        .parse()
        .unwrap_or_else(|_| panic!("not a number in the field's file: {text}"))
}

fn egm2008() -> &'static Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL.get_or_init(|| parse_gfc(EGM2008_GFC))
}

/// The fields shipped, by name.
pub const FIELDS: [&str; 1] = ["egm2008"];

/// A gravity field truncated to a degree and order, ready to evaluate.
#[derive(Debug, Clone)]
pub struct GravityField {
    gm: f64,
    radius: f64,
    c20: f64,
    series: Series,
}

impl GravityField {
    /// A shipped field (`FIELDS`) to `degree` (2..=120) and `order` (≤ degree).
    pub fn named(name: &str, degree: usize, order: usize) -> Result<GravityField> {
        let model = match name {
            "egm2008" => egm2008(),
            _ => {
                return Err(Error::invalid(
                    "environment.gravity.field",
                    format!(
                        "unknown field '{name}': the fields are {}",
                        FIELDS.join(", ")
                    ),
                ))
            }
        };
        if degree > model.degree {
            return Err(Error::invalid(
                "environment.gravity.degree",
                format!(
                    "{degree} is above {}, the degree {name} is shipped to",
                    model.degree
                ),
            ));
        }
        GravityField::from_normalised(model.gm, model.radius, degree, order, &model.c, &model.s)
    }

    /// A field from its GM (m³/s²), reference radius (m) and fully normalised coefficients,
    /// triangular and degree-major (`(n, m)` at `n(n+1)/2 + m`, C̄₀₀ = 1 for the central term),
    /// truncated to `degree` (2..=120) and `order` (≤ degree).
    pub fn from_normalised(
        gm: f64,
        radius: f64,
        degree: usize,
        order: usize,
        c: &[f64],
        s: &[f64],
    ) -> Result<GravityField> {
        if degree < 2 {
            return Err(Error::invalid(
                "environment.gravity.degree",
                format!("{degree} is below 2: the point mass alone is the two-body model"),
            ));
        }
        if degree > MAX_DEGREE {
            return Err(Error::invalid(
                "environment.gravity.degree",
                format!("{degree} is above {MAX_DEGREE}, the highest degree supported"),
            ));
        }
        if order > degree {
            return Err(Error::invalid(
                "environment.gravity.order",
                format!("{order} is above the degree, {degree}"),
            ));
        }
        let size = tri(degree, degree) + 1;
        if c.len() < size || s.len() < size {
            return Err(Error::invalid(
                "environment.gravity.field",
                format!(
                    "degree {degree} needs {size} coefficients C̄ and S̄, given {} and {}",
                    c.len(),
                    s.len()
                ),
            ));
        }
        if !(gm.is_finite() && gm > 0.0 && radius.is_finite() && radius > 0.0)
            || c[..size].iter().chain(&s[..size]).any(|x| !x.is_finite())
        {
            return Err(Error::invalid(
                "environment.gravity.field",
                "GM and R must be positive and every coefficient finite",
            ));
        }
        Ok(GravityField {
            gm,
            radius,
            c20: c[tri(2, 0)],
            series: Series::new(degree, order, c, s),
        })
    }

    pub fn gm(&self) -> f64 {
        self.gm
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }

    pub fn degree(&self) -> usize {
        self.series.degree()
    }

    pub fn order(&self) -> usize {
        self.series.order()
    }

    /// The fully normalised (C̄ₙₘ, S̄ₙₘ); zero beyond the truncation.
    pub fn coefficient(&self, n: usize, m: usize) -> (f64, f64) {
        self.series.coefficient(n, m)
    }

    /// Unnormalised J2 = −√5 C̄₂₀ (the J2 of `gravity::J2`, with this field's GM and R).
    pub fn j2(&self) -> f64 {
        -(5f64).sqrt() * self.c20
    }

    /// Acceleration at `r_itrf` (m, Earth-fixed), m/s², Earth-fixed axes: every term of the field.
    #[inline]
    pub fn accel(&self, r_itrf: &Vector3<f64>) -> Vector3<f64> {
        self.series.gradient(self.radius, r_itrf, 0) * (self.gm / self.radius)
    }

    /// The acceleration without the central term and without C̄₂₀ (J2), for a caller that
    /// evaluates those itself: `accel = point mass + J2 + accel_beyond_j2`.
    #[inline]
    pub fn accel_beyond_j2(&self, r_itrf: &Vector3<f64>) -> Vector3<f64> {
        self.series.gradient(self.radius, r_itrf, 3) * (self.gm / self.radius)
    }

    /// Potential energy per unit mass at `r_itrf`, J/kg (negative: `a = −∇Φ`, Φ → −GM/r far out).
    pub fn potential(&self, r_itrf: &Vector3<f64>) -> f64 {
        -self.gm / self.radius * self.series.value(self.radius, r_itrf)
    }
}

/// The gradient `∂a/∂r` (symmetric, traceless) of the point mass plus J2 about the unit pole
/// `pole`, 1/s², in the axes of `r`. With `r̂ = r/|r|`, `s = pole·r̂`, `K = −3/2 J2 μ R²/|r|⁵`,
/// differentiating `a = −μ r/|r|³ + K [(1 − 5s²) r + 2 (pole·r) pole]` (Vallado eq. 8-30):
/// `G = μ/|r|³ (3 r̂r̂ᵀ − 1) + K [(1 − 5s²) 1 + (35s² − 5) r̂r̂ᵀ − 10 s (r̂ poleᵀ + pole r̂ᵀ) + 2 pole poleᵀ]`.
pub fn gradient_point_mass_j2(
    gm: f64,
    radius: f64,
    j2: f64,
    pole: &Vector3<f64>,
    r: &Vector3<f64>,
) -> Matrix3<f64> {
    let inv_r = 1.0 / r.norm();
    let u = r * inv_r;
    let s = pole.dot(&u);
    let inv_r3 = inv_r * inv_r * inv_r;
    let k = -1.5 * j2 * gm * radius * radius * inv_r3 * inv_r * inv_r;
    let uu = u * u.transpose();
    let up = u * pole.transpose();
    Matrix3::identity() * (k * (1.0 - 5.0 * s * s) - gm * inv_r3)
        + uu * (3.0 * gm * inv_r3 + k * (35.0 * s * s - 5.0))
        - (up + up.transpose()) * (10.0 * k * s)
        + pole * pole.transpose() * (2.0 * k)
}

/// The torque, N·m, that a gravity gradient `g` (1/s²) exerts on a rigid body of inertia
/// `inertia` (kg·m², about its centre of mass), both in the same axes, to first order in the
/// body's size. A mass element at ρ feels `g ρ` more than the centre, so
/// `τ = ∫ ρ × (g ρ) dm`, `τᵢ = εᵢⱼₖ gₖₗ Jₗⱼ` with `J = ∫ ρρᵀ dm = ½ tr(I) 1 − I`; g being
/// symmetric, the trace part gives nothing: `τᵢ = −εᵢⱼₖ (g I)ₖⱼ`. For the point mass,
/// `g = μ/r³ (3 r̂r̂ᵀ − 1)`, this is `3μ/r⁵ r × (I r)` (Hughes, *Spacecraft Attitude Dynamics*, §8.1).
pub fn torque_of_gradient(g: &Matrix3<f64>, inertia: &Matrix3<f64>) -> Vector3<f64> {
    let gi = g * inertia;
    // −εᵢⱼₖ Mₖⱼ = M_jk − M_kj over the cyclic (i, j, k).
    Vector3::new(
        gi[(1, 2)] - gi[(2, 1)],
        gi[(2, 0)] - gi[(0, 2)],
        gi[(0, 1)] - gi[(1, 0)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_reads_whole() {
        let m = egm2008();
        assert_eq!(m.degree, 120);
        assert_eq!(m.gm, 3.986004415e14);
        assert_eq!(m.radius, 6378136.3);
        assert_eq!(m.c[0], 1.0);
        assert_eq!(m.c[tri(2, 0)], -0.484165143790815e-03);
        assert!(m.c[tri(120, 120)] != 0.0 && m.s[tri(120, 120)] != 0.0);
        assert_eq!(m.c[tri(1, 0)], 0.0);
    }

    #[test]
    fn bad_truncations_name_the_field() {
        let field = |r: Result<GravityField>| match r {
            Err(Error::InvalidSpec { field, .. }) => field,
            _ => panic!("accepted"),
        };
        assert_eq!(
            field(GravityField::named("egm2008", 121, 0)),
            "environment.gravity.degree"
        );
        assert_eq!(
            field(GravityField::named("egm2008", 1, 0)),
            "environment.gravity.degree"
        );
        assert_eq!(
            field(GravityField::named("egm2008", 10, 11)),
            "environment.gravity.order"
        );
        assert_eq!(
            field(GravityField::named("jgm3", 10, 10)),
            "environment.gravity.field"
        );
        assert_eq!(
            field(GravityField::from_normalised(
                1.0, 1.0, 3, 3, &[1.0; 9], &[0.0; 9]
            )),
            "environment.gravity.field"
        );
        assert!(GravityField::named("egm2008", 120, 120).is_ok());
    }

    /// −εᵢⱼₖ Mₖⱼ written out against the explicit Levi-Civita sum.
    #[test]
    fn the_torque_is_the_levi_civita_contraction() {
        let g = Matrix3::new(1.0, 0.2, -0.3, 0.2, -2.0, 0.5, -0.3, 0.5, 1.0);
        let i = Matrix3::new(3.0, 0.1, 0.2, 0.1, 2.0, -0.4, 0.2, -0.4, 1.0);
        let gi = g * i;
        let eps = |i: usize, j: usize, k: usize| {
            ((i as i32 - j as i32) * (j as i32 - k as i32) * (k as i32 - i as i32)) as f64 / 2.0
        };
        let mut expect = Vector3::zeros();
        for a in 0..3 {
            for b in 0..3 {
                for c in 0..3 {
                    expect[a] -= eps(a, b, c) * gi[(c, b)];
                }
            }
        }
        assert!(
            (torque_of_gradient(&g, &i) - expect).norm() < 1e-15,
            "{expect}"
        );
    }
}

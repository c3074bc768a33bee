//! The geomagnetic main field: IGRF-14 (IAGA Division V, Working Group V-MOD; data/README.md).
//!
//! `V = a Σₙ₌₁ (a/r)ⁿ⁺¹ Σₘ (gₙᵐ cos mλ + hₙᵐ sin mλ) P̃ₙᵐ(cos θ)`, `B = −∇V`, with `a` = 6371.2 km
//! and `P̃` Schmidt semi-normalised, `P̃ₙᵐ = P̄ₙₘ/√(2n + 1)`. So V is the fully normalised series
//! of `legendre` with `C̄ = g/√(2n+1)`, `S̄ = h/√(2n+1)` and reference radius a, scaled by a:
//! evaluated in Earth-fixed Cartesian axes without the poles' singularity of the usual
//! spherical-component formulas. The coefficients are linear in time between the 5-year
//! epochs of the model, and after its last epoch follow the secular variation (the file's last
//! column, 5 years on, is the last epoch plus 5 years of it).

use std::sync::OnceLock;

use nalgebra::Vector3;

use super::legendre::{tri, Series, MAX_DEGREE};
use crate::error::{Error, Result};

/// IGRF-14 in the .shc format of its release (data/README.md).
const IGRF14_SHC: &str = include_str!("../../data/IGRF14.shc");

/// The reference radius of IGRF, m.
pub const IGRF_RADIUS: f64 = 6_371_200.0;

/// The model: Schmidt semi-normalised gₙᵐ, hₙᵐ (nT, triangular `tri(n, m)`) at each epoch.
#[derive(Debug)]
pub struct Igrf {
    degree: usize,
    years: Vec<f64>,
    g: Vec<Vec<f64>>,
    h: Vec<Vec<f64>>,
}

impl Igrf {
    /// IGRF-14, parsed once.
    pub fn igrf14() -> &'static Igrf {
        static MODEL: OnceLock<Igrf> = OnceLock::new();
        MODEL.get_or_init(|| parse_shc(IGRF14_SHC))
    }

    /// The first and last years the model covers (the last one by its secular variation).
    pub fn years(&self) -> (f64, f64) {
        (self.years[0], self.years[self.years.len() - 1])
    }

    /// The field's coefficients at a decimal year: linear between the 5-year epochs, the
    /// secular variation after the last.
    pub fn at_year(&self, year: f64) -> Result<MagneticField> {
        let (first, last) = self.years();
        if !(year >= first && year <= last) {
            return Err(Error::invalid(
                "orbit.epoch",
                format!("year {year} is outside IGRF-14's years, {first} to {last}"),
            ));
        }
        let i = self
            .years
            .partition_point(|&y| y <= year)
            .clamp(1, self.years.len() - 1)
            - 1;
        let f = (year - self.years[i]) / (self.years[i + 1] - self.years[i]);
        let lerp = |v: &[Vec<f64>]| {
            v[i].iter()
                .zip(&v[i + 1])
                .map(|(a, b)| a + f * (b - a))
                .collect::<Vec<_>>()
        };
        MagneticField::from_schmidt(self.degree, &lerp(&self.g), &lerp(&self.h))
    }
}

/// Reads a .shc file (comments `#`; a header `n_min n_max n_times order step first last`; the
/// epochs; a row `n m values…` per coefficient, m < 0 for h). The shipped file is a constant:
/// a malformed one is a defect the tests catch, so this panics.
fn parse_shc(text: &str) -> Igrf {
    let mut lines = text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let header: Vec<usize> = lines
        .next()
        .expect("header")
        .split_whitespace()
        .take(3)
        .map(|w| w.parse().expect("header"))
        .collect();
    let (degree, epochs) = (header[1], header[2]);
    let years: Vec<f64> = lines
        .next()
        .expect("epochs")
        .split_whitespace()
        .map(|w| w.parse().expect("epoch"))
        .collect();
    assert_eq!(years.len(), epochs, "the epochs line");
    let size = tri(degree, degree) + 1;
    let (mut g, mut h) = (vec![vec![0.0; size]; epochs], vec![vec![0.0; size]; epochs]);
    for line in lines {
        let w: Vec<&str> = line.split_whitespace().collect();
        let (n, m): (usize, i64) = (w[0].parse().expect("degree"), w[1].parse().expect("order"));
        let target = if m >= 0 { &mut g } else { &mut h };
        let k = tri(n, m.unsigned_abs() as usize);
        for (e, v) in w[2..].iter().enumerate() {
            target[e][k] = v.parse().expect("coefficient");
        }
    }
    Igrf {
        degree,
        years,
        g,
        h,
    }
}

/// A geomagnetic field at one time, ready to evaluate.
#[derive(Debug, Clone)]
pub struct MagneticField {
    g: Vec<f64>,
    h: Vec<f64>,
    series: Series,
}

impl MagneticField {
    /// A field of degree 1..=120 from Schmidt semi-normalised gₙᵐ, hₙᵐ (nT, triangular,
    /// degree-major: `(n, m)` at `n(n+1)/2 + m`; the n = 0 entries are ignored) about the
    /// reference radius of IGRF.
    pub fn from_schmidt(degree: usize, g: &[f64], h: &[f64]) -> Result<MagneticField> {
        if !(1..=MAX_DEGREE).contains(&degree) {
            return Err(Error::invalid(
                "environment.magnetic.degree",
                format!("{degree} is outside 1 to {MAX_DEGREE}"),
            ));
        }
        let size = tri(degree, degree) + 1;
        if g.len() < size
            || h.len() < size
            || g[..size].iter().chain(&h[..size]).any(|x| !x.is_finite())
        {
            return Err(Error::invalid(
                "environment.magnetic.field",
                format!("degree {degree} needs {size} finite g and h"),
            ));
        }
        let (mut c, mut s) = (vec![0.0; size], vec![0.0; size]);
        for n in 1..=degree {
            let k = 1.0 / ((2 * n + 1) as f64).sqrt();
            for m in 0..=n {
                c[tri(n, m)] = g[tri(n, m)] * k;
                s[tri(n, m)] = h[tri(n, m)] * k;
            }
        }
        Ok(MagneticField {
            g: g[..size].to_vec(),
            h: h[..size].to_vec(),
            series: Series::new(degree, degree, &c, &s),
        })
    }

    pub fn degree(&self) -> usize {
        self.series.degree()
    }

    /// (gₙᵐ, hₙᵐ), nT.
    pub fn coefficient(&self, n: usize, m: usize) -> (f64, f64) {
        (self.g[tri(n, m)], self.h[tri(n, m)])
    }

    /// B at `r_itrf` (geocentric, m), tesla, Earth-fixed Cartesian axes. No allocation.
    #[inline]
    pub fn b_itrf(&self, r_itrf: &Vector3<f64>) -> Vector3<f64> {
        // V = a S (nT·m): B = −a ∇S nT.
        self.series.gradient(IGRF_RADIUS, r_itrf, 0) * (-IGRF_RADIUS * 1e-9)
    }

    /// The scalar potential V at `r_itrf`, T·m (`B = −∇V`).
    pub fn potential(&self, r_itrf: &Vector3<f64>) -> f64 {
        IGRF_RADIUS * 1e-9 * self.series.value(IGRF_RADIUS, r_itrf)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_reads_whole() {
        let m = Igrf::igrf14();
        assert_eq!(m.degree, 13);
        assert_eq!(m.years(), (1900.0, 2030.0));
        assert_eq!(m.years.len(), 27);
        let e2020 = m.years.iter().position(|&y| y == 2020.0).unwrap();
        assert_eq!(m.g[e2020][tri(1, 0)], -29403.41);
        assert_eq!(m.h[e2020][tri(1, 1)], 4653.35);
        assert_eq!(m.h[m.years.len() - 1][tri(13, 13)], -0.5);
    }

    /// At an epoch the field is the epoch's; between, linear; after 2025, 2025 plus the secular
    /// variation; outside, an error naming the epoch.
    #[test]
    fn coefficients_follow_the_epochs() {
        let m = Igrf::igrf14();
        assert_eq!(m.at_year(2020.0).unwrap().coefficient(1, 0).0, -29403.41);
        let mid = m.at_year(2017.5).unwrap().coefficient(1, 1).1;
        assert!((mid - 0.5 * (4795.99 + 4653.35)).abs() < 1e-9, "{mid}");
        let (g2025, g2030) = (
            m.at_year(2025.0).unwrap().coefficient(1, 0).0,
            m.at_year(2030.0).unwrap().coefficient(1, 0).0,
        );
        let g2027 = m.at_year(2027.0).unwrap().coefficient(1, 0).0;
        assert!((g2027 - (g2025 + 0.4 * (g2030 - g2025))).abs() < 1e-9);
        for bad in [1899.9, 2030.1, f64::NAN] {
            assert!(
                matches!(m.at_year(bad), Err(Error::InvalidSpec { field, .. }) if field == "orbit.epoch")
            );
        }
        assert!(MagneticField::from_schmidt(0, &[0.0], &[0.0]).is_err());
        assert!(MagneticField::from_schmidt(2, &[0.0; 3], &[0.0; 3]).is_err());
    }
}

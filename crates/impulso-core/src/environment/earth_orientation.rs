//! GCRF → ITRF with the IAU 2006/2000A precession-nutation in its CIO-based form (IERS
//! Conventions 2010, chapter 5; docs/models.md, "Time and Earth orientation"):
//!
//! `dcm_itrf_from_gcrf = W(xp, yp, s′) · R3(ERA) · C(X, Y, s)`
//!
//! - `C(X, Y, s)`: GCRS → CIRS from the CIP coordinates X, Y and the CIO locator s (eq. 5.10,
//!   transposed), tabulated by the Python layer (pyerfa's `xys06a`) at compile time and
//!   interpolated here;
//! - `R3(ERA)`: the Earth rotation angle of UT1 (eq. 5.15), UT1 − TT interpolated from the
//!   table (an IERS EOP file's UT1 − UTC and the leap seconds, or UT1 = UTC at the epoch);
//! - `W = R1(−yp) R2(−xp) R3(s′)`: polar motion (eq. 5.3) with the TIO locator
//!   `s′ = −47 µas · t` (eq. 5.13), xp and yp interpolated from the table (zero without a file).
//!
//! Rotations are frame rotations (`attitude::r1..r3`), as in SOFA/ERFA.

use std::f64::consts::TAU;

use nalgebra::{Matrix3, Vector3};

use super::lagrange::{Stencil, POINTS};
use crate::attitude::r3;
#[cfg(test)]
use crate::attitude::{r1, r2};
use crate::error::{Error, Result};
use crate::spec::EarthOrientationSpec;

/// Seconds per day.
const DAY: f64 = 86400.0;
/// Days per Julian century.
const CENTURY: f64 = 36525.0;
/// One microarcsecond, rad.
const MICROARCSECOND: f64 = std::f64::consts::PI / (180.0 * 3600.0 * 1e6);
/// The Earth rotation angle's rate, rad per UT1 second (eq. 5.15's 1.00273781191135448 rev/day).
#[allow(clippy::excessive_precision)] // the digits as the Conventions print them
pub const ERA_RATE: f64 = TAU * 1.002_737_811_911_354_48 / DAY;
/// The most nodes a table may have (30 days at 0.5-day nodes need 70).
pub const MAX_NODES: usize = 100_000;

const X: usize = 0;
const Y: usize = 1;
const S: usize = 2;
const UT1_MINUS_TT: usize = 3;
const XP: usize = 4;
const YP: usize = 5;

/// The Earth's orientation over one run: the tables, checked, as rows.
#[derive(Debug, Clone)]
pub struct EarthOrientation {
    whole_days: f64,
    day_fraction: f64,
    t_first: f64,
    step: f64,
    rows: Vec<[f64; 6]>,
}

/// The Earth's orientation at one instant.
#[derive(Debug, Clone, Copy)]
pub struct Orientation {
    /// `C_itrf←gcrf`.
    pub dcm_itrf_from_gcrf: Matrix3<f64>,
    /// `W`: TIRS → ITRF (polar motion).
    pub dcm_itrf_from_tirs: Matrix3<f64>,
    /// The Earth's rotation rate about the CIP, rad/s (the ERA's rate, UT1's rate included).
    pub omega: f64,
    /// Earth rotation angle, rad (0..2π).
    pub era: f64,
}

impl Orientation {
    /// An inertial (GCRF) state in ITRF: position, and velocity relative to the rotating Earth.
    pub fn state_itrf(
        &self,
        r_gcrf: &Vector3<f64>,
        v_gcrf: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let dcm_tirs_from_gcrf = self.dcm_itrf_from_tirs.transpose() * self.dcm_itrf_from_gcrf;
        let r_tirs = dcm_tirs_from_gcrf * r_gcrf;
        // v_tirs = C v − ω × r_tirs, ω along the CIP (TIRS z).
        let v_tirs = dcm_tirs_from_gcrf * v_gcrf
            - Vector3::new(-self.omega * r_tirs.y, self.omega * r_tirs.x, 0.0);
        (
            self.dcm_itrf_from_tirs * r_tirs,
            self.dcm_itrf_from_tirs * v_tirs,
        )
    }

    /// An Earth-fixed (ITRF) state in GCRF: the inverse of [`Orientation::state_itrf`].
    pub fn state_gcrf(
        &self,
        r_itrf: &Vector3<f64>,
        v_itrf: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let dcm_gcrf_from_tirs =
            (self.dcm_itrf_from_tirs.transpose() * self.dcm_itrf_from_gcrf).transpose();
        let r_tirs = self.dcm_itrf_from_tirs.transpose() * r_itrf;
        let v_tirs = self.dcm_itrf_from_tirs.transpose() * v_itrf
            + Vector3::new(-self.omega * r_tirs.y, self.omega * r_tirs.x, 0.0);
        (dcm_gcrf_from_tirs * r_tirs, dcm_gcrf_from_tirs * v_tirs)
    }
}

/// Earth rotation angle (rad, 0..2π) of UT1 `whole + fraction` days after J2000.0 (JD 2451545.0
/// UT1), `whole` an integer: ERA = 2π (0.7790572732640 + 1.00273781191135448 · Du) (eq. 5.15),
/// with the whole days' revolutions dropped before they cost precision (as ERFA's `era00`).
pub fn earth_rotation_angle(whole: f64, fraction: f64) -> f64 {
    let du = whole + fraction;
    // x − floor(x) rather than rem_euclid: the same here, without fmod's cost.
    let turns = (fraction - fraction.floor()) + 0.779_057_273_264_0 + 0.002_737_811_911_354_48 * du;
    TAU * (turns - turns.floor())
}

/// `C(X, Y, s)`: GCRS → CIRS (IERS Conventions 2010 eq. 5.10 transposed, exact in X and Y:
/// `a = 1/(1 + cos d)` with `cos d = √(1 − X² − Y²)`).
pub fn dcm_cirs_from_gcrs(x: f64, y: f64, s: f64) -> Matrix3<f64> {
    let cos_d = (1.0 - x * x - y * y).sqrt();
    let a = 1.0 / (1.0 + cos_d);
    // Eq. 5.10 is Q = M R3(s), GCRS ← CIRS: its transpose is R3(−s) Mᵀ.
    let m_t = Matrix3::new(
        1.0 - a * x * x,
        -a * x * y,
        -x,
        -a * x * y,
        1.0 - a * y * y,
        -y,
        x,
        y,
        1.0 - a * (x * x + y * y),
    );
    let (ss, cs) = small_sin_cos(-s);
    Matrix3::new(cs, ss, 0.0, -ss, cs, 0.0, 0.0, 0.0, 1.0) * m_t
}

/// `W`: TIRS → ITRF, `R1(−yp) R2(−xp) R3(s′)` as ERFA's `pom00` (frame rotations).
pub fn dcm_itrf_from_tirs(xp: f64, yp: f64, sp: f64) -> Matrix3<f64> {
    let (sx, cx) = small_sin_cos(-xp);
    let (sy, cy) = small_sin_cos(-yp);
    let (ss, cs) = small_sin_cos(sp);
    let r1_ = Matrix3::new(1.0, 0.0, 0.0, 0.0, cy, sy, 0.0, -sy, cy);
    let r2_ = Matrix3::new(cx, 0.0, -sx, 0.0, 1.0, 0.0, sx, 0.0, cx);
    let r3_ = Matrix3::new(cs, ss, 0.0, -ss, cs, 0.0, 0.0, 0.0, 1.0);
    r1_ * r2_ * r3_
}

/// sin and cos of an angle of at most 1e-3 rad (the validated bound of s, xp and yp) by their
/// series to the fifth order: the first term left out, x⁷/5040 < 2e-25, is below the rounding.
fn small_sin_cos(x: f64) -> (f64, f64) {
    debug_assert!(x.abs() <= 1e-3);
    let x2 = x * x;
    (
        x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0)),
        1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0)),
    )
}

impl EarthOrientation {
    pub fn new(spec: &EarthOrientationSpec, duration: f64) -> Result<Self> {
        spec.validate(duration)?;
        let rows = (0..spec.x.len())
            .map(|k| {
                [
                    spec.x[k],
                    spec.y[k],
                    spec.s[k],
                    spec.ut1_minus_tt[k],
                    spec.xp[k],
                    spec.yp[k],
                ]
            })
            .collect();
        Ok(EarthOrientation {
            whole_days: spec.tt0_days[0],
            day_fraction: spec.tt0_days[1],
            t_first: spec.t_first,
            step: spec.step,
            rows,
        })
    }

    /// The orientation `t` seconds (TT) after the run's epoch.
    pub fn at(&self, t: f64) -> Orientation {
        let st = Stencil::at(t, self.t_first, self.step, self.rows.len());
        let v = |c| st.value_of(&self.rows, c);
        let tt_fraction = self.day_fraction + t / DAY;
        let ut1_fraction = tt_fraction + v(UT1_MINUS_TT) / DAY;
        let era = earth_rotation_angle(self.whole_days, ut1_fraction);
        let sp = -47.0 * MICROARCSECOND * (self.whole_days + tt_fraction) / CENTURY;
        let w = dcm_itrf_from_tirs(v(XP), v(YP), sp);
        let dcm_itrf_from_gcrf = w * r3(era) * dcm_cirs_from_gcrs(v(X), v(Y), v(S));
        let omega = ERA_RATE * (1.0 + st.rate_of(&self.rows, UT1_MINUS_TT));
        Orientation {
            dcm_itrf_from_gcrf,
            dcm_itrf_from_tirs: w,
            omega,
            era,
        }
    }
}

impl EarthOrientationSpec {
    /// The tables cover the run, are finite and within physical bounds.
    pub fn validate(&self, duration: f64) -> Result<()> {
        let f = "earth_orientation";
        let n = self.x.len();
        if !(POINTS..=MAX_NODES).contains(&n) {
            return Err(Error::invalid(
                format!("{f}.x"),
                format!("needs {POINTS} to {MAX_NODES} nodes (got {n})"),
            ));
        }
        for (name, col) in [
            ("y", &self.y),
            ("s", &self.s),
            ("ut1_minus_tt", &self.ut1_minus_tt),
            ("xp", &self.xp),
            ("yp", &self.yp),
        ] {
            if col.len() != n {
                return Err(Error::invalid(
                    format!("{f}.{name}"),
                    format!("must have as many nodes as x ({n}; got {})", col.len()),
                ));
            }
        }
        // Bounds a factor of ten or more beyond any value from 1900 to 2200 (X, Y < 0.012 rad;
        // polar motion < 1″; |UT1 − TT| < 200 s), so that C and W stay rotations.
        let bounds: [(&str, &Vec<f64>, f64); 6] = [
            ("x", &self.x, 0.2),
            ("y", &self.y, 0.2),
            ("s", &self.s, 1e-3),
            ("ut1_minus_tt", &self.ut1_minus_tt, 1e4),
            ("xp", &self.xp, 1e-4),
            ("yp", &self.yp, 1e-4),
        ];
        for (name, col, bound) in bounds {
            for (k, &value) in col.iter().enumerate() {
                if !(value.abs() <= bound) {
                    return Err(Error::invalid(
                        format!("{f}.{name}[{k}]"),
                        format!("must be a finite number within ±{bound:e}"),
                    ));
                }
            }
        }
        let [whole, fraction] = self.tt0_days;
        if !(whole.abs() <= 1e6 && whole.fract() == 0.0) {
            return Err(Error::invalid(
                format!("{f}.tt0_days[0]"),
                "must be a whole number of days within ±1e6",
            ));
        }
        if !(0.0..1.0).contains(&fraction) {
            return Err(Error::invalid(
                format!("{f}.tt0_days[1]"),
                "must be a day fraction, 0 <= f < 1",
            ));
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(Error::invalid(
                format!("{f}.step"),
                "must be a finite number greater than 0",
            ));
        }
        let last = self.t_first + (n - 1) as f64 * self.step;
        if !(self.t_first.is_finite() && self.t_first <= 0.0 && last >= duration) {
            return Err(Error::invalid(
                format!("{f}.t_first"),
                format!(
                    "the nodes ({} to {last} s) must cover the run (0 to {duration} s)",
                    self.t_first
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_angles_take_their_series() {
        for &x in &[0.0, 1e-9, -3e-6, 1e-4, -1e-3] {
            let (s, c) = small_sin_cos(x);
            assert!(
                (s - x.sin()).abs() <= 1e-19 && (c - x.cos()).abs() <= 2e-16,
                "{x}"
            );
        }
        let w = dcm_itrf_from_tirs(2e-6, -1.5e-6, 1e-10);
        assert!((w - r1(1.5e-6) * r2(-2e-6) * r3(1e-10)).abs().max() < 1e-16);
    }

    #[test]
    fn earth_rotation_angle_matches_the_sofa_test_value() {
        // SOFA's t_era00: era00(2400000.5, 54388.0) = 0.4022837240028158102 rad.
        let days: f64 = 2400000.5 + 54388.0 - 2451545.0;
        let whole = days.floor();
        let era = earth_rotation_angle(whole, days - whole);
        // SOFA's figure as it prints it, digits past an f64's included.
        #[allow(clippy::excessive_precision)]
        let sofa = 0.402_283_724_002_815_810_2;
        assert!((era - sofa).abs() < 1e-12, "{era}");
    }

    #[test]
    fn the_closed_form_of_c_is_the_rotation_sequence_of_erfa() {
        // ERFA's c2ixys: R3(−(E + s)) R2(d) R3(E), E = atan2(Y, X), d = atan(√((X² + Y²)/(1 − X² − Y²))).
        let (x, y, s): (f64, f64, f64) = (2.5e-3, -1.7e-4, 3.1e-8);
        let e = y.atan2(x);
        let r2_ = x * x + y * y;
        let d = (r2_ / (1.0 - r2_)).sqrt().atan();
        let expected = r3(-(e + s)) * r2(d) * r3(e);
        let err = (dcm_cirs_from_gcrs(x, y, s) - expected).abs().max();
        assert!(err < 1e-15, "{err:e}");
    }

    #[test]
    fn state_itrf_and_state_gcrf_are_inverses() {
        let o = Orientation {
            dcm_itrf_from_gcrf: dcm_itrf_from_tirs(1e-6, 2e-6, 0.0)
                * r3(1.3)
                * dcm_cirs_from_gcrs(1e-3, 2e-4, 1e-8),
            dcm_itrf_from_tirs: dcm_itrf_from_tirs(1e-6, 2e-6, 0.0),
            omega: ERA_RATE,
            era: 1.3,
        };
        let (r, v) = (
            Vector3::new(7e6, -1e6, 2e6),
            Vector3::new(100.0, 7.5e3, -300.0),
        );
        let (ri, vi) = o.state_itrf(&r, &v);
        let (r2_, v2) = o.state_gcrf(&ri, &vi);
        assert!((r2_ - r).norm() < 1e-8 && (v2 - v).norm() < 1e-11);
        // A point fixed on the equator at 6378 km moves at ω R ≈ 465 m/s inertially.
        let (_, v_eq) = o.state_gcrf(&Vector3::new(6378137.0, 0.0, 0.0), &Vector3::zeros());
        assert!((v_eq.norm() - ERA_RATE * 6378137.0).abs() < 1e-3);
    }
}

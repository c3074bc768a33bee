//! The resolved numeric problem: what the Python layer compiles a scenario into, and all the
//! engine needs. SI units throughout; frames in the names. Serialised as JSON across the binding.

use serde::{Deserialize, Serialize};

use crate::constants;
use crate::error::{Error, Result};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AttitudeModel {
    /// Coupled nonlinear rigid body with quaternion kinematics (docs/models.md, "The reference model").
    Nonlinear,
    /// The thesis's linearised Euler-angle model, as published (docs/models.md, "The thesis's model").
    ThesisLinear,
    /// The orbit alone (docs/environment.md, "Orbit only"): the attitude is held at its initial
    /// value, the rates stay zero, thrust acts along the thrusters' directions rotated by it.
    None,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    Rk4,
    Dopri5,
    Dop853,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSpec {
    pub method: Method,
    /// Fixed step for rk4 (required); first-step guess for the adaptive methods (optional).
    #[serde(default)]
    pub step: Option<f64>,
    /// Relative tolerance of the adaptive methods.
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Largest step of the adaptive methods (None: unbounded).
    #[serde(default)]
    pub max_step: Option<f64>,
    /// A run that needs more accepted steps than this has diverged.
    #[serde(default = "default_max_steps")]
    pub max_steps: u64,
}

fn default_rtol() -> f64 {
    1e-10
}
fn default_max_steps() -> u64 {
    50_000_000
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CentralBody {
    pub mu: f64,
    pub radius: f64,
    /// Zonal coefficients J2, J3, ... (index 0 is J2).
    pub j: Vec<f64>,
}

impl Default for CentralBody {
    fn default() -> Self {
        CentralBody {
            mu: constants::MU_EARTH,
            radius: constants::R_EARTH,
            j: constants::J_EARTH.to_vec(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrusterSpec {
    /// Nozzle position in body axes, m.
    pub position_b: [f64; 3],
    /// Unit vector of the force on the vehicle, body axes.
    pub direction_b: [f64; 3],
    /// Thrust magnitude, N.
    pub thrust: f64,
    /// Specific impulse, s (None: no propellant use).
    #[serde(default)]
    pub isp: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FiringSpec {
    /// Index into `thrusters` (0-based).
    pub thruster: usize,
    pub start: f64,
    pub end: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Problem {
    pub duration: f64,
    pub output_step: f64,
    #[serde(default)]
    pub body: CentralBody,
    /// 0 or 1: point mass; 2..=6: zonal terms up to that degree.
    #[serde(default)]
    pub zonal_degree: usize,
    #[serde(default)]
    pub gravity_gradient: bool,
    /// Initial (wet) mass, kg.
    pub mass: f64,
    /// Inertia tensor about the centre of mass at `mass`, body axes, kg·m².
    pub inertia_b: [[f64; 3]; 3],
    /// Uniform density: the inertia scales with the mass as propellant is used.
    #[serde(default = "yes")]
    pub inertia_scales_with_mass: bool,
    /// Centre of mass in body axes, m.
    #[serde(default)]
    pub com_b: [f64; 3],
    #[serde(default)]
    pub thrusters: Vec<ThrusterSpec>,
    #[serde(default)]
    pub firings: Vec<FiringSpec>,
    pub r_eci: [f64; 3],
    pub v_eci: [f64; 3],
    /// Scalar-first unit quaternion rotating body vectors into ECI.
    pub q_eci_from_b: [f64; 4],
    /// Body rate relative to ECI, body axes, rad/s.
    #[serde(default)]
    pub omega_b: [f64; 3],
    pub model: AttitudeModel,
    pub integrator: IntegratorSpec,
    /// The run stops with `Reentry` below this altitude, m.
    #[serde(default)]
    pub min_altitude: f64,
    /// Closed-loop attitude control with the thrusters (on top of `firings`).
    #[serde(default)]
    pub control: Option<crate::control::ControlSpec>,
    /// Valves stuck off or on from a given time (on hand-written firings and control alike).
    #[serde(default)]
    pub failures: Vec<crate::failures::FailureSpec>,
    /// Valve opening and closing ramps (instant by default).
    #[serde(default)]
    pub valves: crate::ramps::ValveSpec,
    /// The Earth's orientation over the run (GCRF → ITRF); without it the geodetic columns are NaN.
    #[serde(default)]
    pub earth_orientation: Option<EarthOrientationSpec>,
    /// When given, rows at these times only (ascending, within 0..=duration) and always one at
    /// `duration`, instead of every `output_step`: a campaign wants the figures, not the series.
    #[serde(default)]
    pub output_times: Option<Vec<f64>>,
    /// The real environment (gravity field, third bodies, drag, SRP, magnetic field).
    #[serde(default)]
    pub environment: Option<crate::perturbations::EnvironmentSpec>,
    /// Below `min_altitude`, end the run there with the rows so far (a lifetime), instead of
    /// failing with `Reentry`. Not with `control`.
    #[serde(default)]
    pub end_at_reentry: bool,
}

/// The Earth's orientation over the run, tabulated at compile time (docs/models.md, "Time and
/// Earth orientation"); `environment::earth_orientation` interpolates it and checks it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EarthOrientationSpec {
    /// TT at t = 0: whole days since J2000.0 (JD 2451545.0 TT) and the day's fraction (0..1).
    pub tt0_days: [f64; 2],
    /// Run time of the first node, s (at or before 0), and the spacing of the nodes, s.
    pub t_first: f64,
    pub step: f64,
    /// CIP coordinates X, Y and CIO locator s, rad (IAU 2006/2000A), at the nodes.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub s: Vec<f64>,
    /// UT1 − TT at the nodes, s.
    pub ut1_minus_tt: Vec<f64>,
    /// Polar motion xp, yp at the nodes, rad.
    pub xp: Vec<f64>,
    pub yp: Vec<f64>,
}

/// The most output rows a problem may ask for (4 GB of table).
pub const MAX_OUTPUT_ROWS: usize = 20_000_000;

fn yes() -> bool {
    true
}

fn finite(field: &str, x: f64) -> Result<()> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(field, "must be a finite number"))
    }
}

fn positive(field: &str, x: f64) -> Result<()> {
    finite(field, x)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, "must be greater than 0"))
    }
}

pub(crate) fn finite_all(field: &str, xs: &[f64]) -> Result<()> {
    for (k, &x) in xs.iter().enumerate() {
        finite(&format!("{field}[{k}]"), x)?;
    }
    Ok(())
}

impl Problem {
    pub fn from_json(text: &str) -> Result<Self> {
        serde_json::from_str(text).map_err(|e| Error::invalid("problem", e.to_string()))
    }

    /// The engine's own checks. The Python scenario checks the user's fields first; these
    /// guard the core against any caller.
    pub fn validate(&self) -> Result<()> {
        positive("duration", self.duration)?;
        positive("output_step", self.output_step)?;
        // The table is allocated up front: bound it (200 bytes a row) before anything else.
        let rows = self.duration / self.output_step;
        if !(rows <= MAX_OUTPUT_ROWS as f64) {
            return Err(Error::invalid(
                "output_step",
                format!("gives {rows:.3e} output rows; at most {MAX_OUTPUT_ROWS} (raise output_step or shorten duration)"),
            ));
        }
        if let Some(times) = &self.output_times {
            if times.len() > MAX_OUTPUT_ROWS {
                return Err(Error::invalid(
                    "output_times",
                    format!("at most {MAX_OUTPUT_ROWS} times"),
                ));
            }
            finite_all("output_times", times)?;
            for (k, &t) in times.iter().enumerate() {
                if !(0.0..=self.duration).contains(&t) {
                    return Err(Error::invalid(
                        format!("output_times[{k}]"),
                        "must be within 0..=duration",
                    ));
                }
                if k > 0 && !(t > times[k - 1]) {
                    return Err(Error::invalid(
                        format!("output_times[{k}]"),
                        "must be greater than the time before it",
                    ));
                }
            }
        }
        positive("body.mu", self.body.mu)?;
        positive("body.radius", self.body.radius)?;
        finite_all("body.j", &self.body.j)?;
        if self.zonal_degree > 6 {
            return Err(Error::invalid("zonal_degree", "must be at most 6"));
        }
        if self.zonal_degree >= 2 && self.body.j.len() < self.zonal_degree - 1 {
            return Err(Error::invalid(
                "body.j",
                format!("needs J2..J{}", self.zonal_degree),
            ));
        }
        positive("mass", self.mass)?;
        for (i, row) in self.inertia_b.iter().enumerate() {
            finite_all(&format!("inertia_b[{i}]"), row)?;
        }
        let m = nalgebra::Matrix3::from(self.inertia_b).transpose();
        if (m - m.transpose()).abs().max() > 1e-12 * m.abs().max() {
            return Err(Error::invalid("inertia_b", "must be symmetric"));
        }
        let eig = m.symmetric_eigenvalues();
        if eig.iter().any(|&l| !(l > 0.0)) {
            return Err(Error::invalid("inertia_b", "must be positive definite"));
        }
        let (l1, l2, l3) = (eig[0], eig[1], eig[2]);
        let (lo, hi) = (l1.min(l2).min(l3), l1.max(l2).max(l3));
        if !(1.0 / lo).is_finite() || hi > 1e12 * lo {
            return Err(Error::invalid(
                "inertia_b",
                format!("is ill-conditioned (principal moments {lo:e} to {hi:e} kg·m²)"),
            ));
        }
        let tol = 1e-9 * (l1 + l2 + l3);
        if l1 + l2 < l3 - tol || l2 + l3 < l1 - tol || l1 + l3 < l2 - tol {
            return Err(Error::invalid(
                "inertia_b",
                "principal moments must satisfy the triangle inequality",
            ));
        }
        if self.model == AttitudeModel::ThesisLinear
            && (0..3).any(|i| (0..3).any(|j| i != j && self.inertia_b[i][j] != 0.0))
        {
            return Err(Error::invalid(
                "inertia_b",
                "thesis_linear needs principal body axes (a diagonal inertia)",
            ));
        }
        finite_all("com_b", &self.com_b)?;
        for (k, t) in self.thrusters.iter().enumerate() {
            finite_all(&format!("thrusters[{k}].position_b"), &t.position_b)?;
            finite_all(&format!("thrusters[{k}].direction_b"), &t.direction_b)?;
            let n = t.direction_b.iter().map(|x| x * x).sum::<f64>().sqrt();
            if (n - 1.0).abs() > 1e-9 {
                return Err(Error::invalid(
                    format!("thrusters[{k}].direction_b"),
                    "must be a unit vector",
                ));
            }
            finite(&format!("thrusters[{k}].thrust"), t.thrust)?;
            if t.thrust < 0.0 {
                return Err(Error::invalid(
                    format!("thrusters[{k}].thrust"),
                    "must not be negative",
                ));
            }
            if let Some(isp) = t.isp {
                positive(&format!("thrusters[{k}].isp"), isp)?;
            }
        }
        for (k, f) in self.firings.iter().enumerate() {
            if f.thruster >= self.thrusters.len() {
                return Err(Error::invalid(
                    format!("firings[{k}].thruster"),
                    format!("there are {} thrusters", self.thrusters.len()),
                ));
            }
            finite(&format!("firings[{k}].start"), f.start)?;
            finite(&format!("firings[{k}].end"), f.end)?;
            if f.start < 0.0 {
                return Err(Error::invalid(
                    format!("firings[{k}].start"),
                    "must not be negative",
                ));
            }
            if !(f.end > f.start) {
                return Err(Error::invalid(
                    format!("firings[{k}].end"),
                    "must be greater than start",
                ));
            }
        }
        finite_all("r_eci", &self.r_eci)?;
        finite_all("v_eci", &self.v_eci)?;
        finite_all("q_eci_from_b", &self.q_eci_from_b)?;
        finite_all("omega_b", &self.omega_b)?;
        let qn = self.q_eci_from_b.iter().map(|x| x * x).sum::<f64>().sqrt();
        if (qn - 1.0).abs() > 1e-9 {
            return Err(Error::invalid("q_eci_from_b", "must be a unit quaternion"));
        }
        let r = self.r_eci.iter().map(|x| x * x).sum::<f64>().sqrt();
        if r - self.body.radius < self.min_altitude {
            return Err(Error::invalid("r_eci", "starts below the minimum altitude"));
        }
        finite("min_altitude", self.min_altitude)?;
        let it = &self.integrator;
        match it.method {
            Method::Rk4 => match it.step {
                Some(h) => positive("integrator.step", h)?,
                None => return Err(Error::invalid("integrator.step", "rk4 needs a step")),
            },
            Method::Dopri5 | Method::Dop853 => {
                positive("integrator.rtol", it.rtol)?;
                if it.rtol < 1e-14 {
                    return Err(Error::invalid("integrator.rtol", "must be at least 1e-14"));
                }
                if let Some(h) = it.step {
                    positive("integrator.step", h)?;
                }
            }
        }
        if let Some(h) = it.max_step {
            positive("integrator.max_step", h)?;
        }
        if it.max_steps == 0 {
            return Err(Error::invalid(
                "integrator.max_steps",
                "must be greater than 0",
            ));
        }
        crate::failures::validate(&self.failures, self.thrusters.len())?;
        self.valves.validate(self.duration)?;
        if !self.valves.is_instant() && self.model != AttitudeModel::Nonlinear {
            return Err(Error::invalid(
                "valves",
                "ramps need the nonlinear attitude model",
            ));
        }
        if let Some(c) = &self.control {
            if self.model != AttitudeModel::Nonlinear {
                return Err(Error::invalid(
                    "control",
                    "needs the nonlinear attitude model",
                ));
            }
            c.validate(
                self.thrusters.len(),
                [
                    self.inertia_b[0][0],
                    self.inertia_b[1][1],
                    self.inertia_b[2][2],
                ],
            )?;
        }
        if let Some(e) = &self.earth_orientation {
            e.validate(self.duration)?;
        }
        Ok(())
    }
}

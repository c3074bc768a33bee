//! The central body, the Earth's orientation, the real environment (perturbations.rs) and the
//! space weather (environment/space_weather.rs) a problem asks for.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::constants;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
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

/// The Earth's orientation over the run, tabulated at compile time (docs/models.md, "Time and
/// Earth orientation"); `environment::earth_orientation` interpolates it and checks it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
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

/// What the problem asks of the environment (compiled from the scenario's `environment`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSpec {
    /// A spherical-harmonic field in the Earth-fixed frame, replacing `zonal_degree`.
    #[serde(default)]
    pub gravity_field: Option<GravityFieldSpec>,
    #[serde(default)]
    pub sun: bool,
    #[serde(default)]
    pub moon: bool,
    #[serde(default)]
    pub drag: Option<DragSpec>,
    #[serde(default)]
    pub srp: Option<SrpSpec>,
    #[serde(default)]
    pub magnetic: Option<MagneticSpec>,
    /// The box's edges, m, and its faces' coefficients; the panels besides it.
    pub box_size: [f64; 3],
    pub surface: SurfaceSpec,
    #[serde(default)]
    pub panels: Vec<PanelSpec>,
    /// How often the slow terms are evaluated, s (0: every evaluation).
    pub update: f64,
    /// UTC at t = 0, modified Julian date (the atmosphere's day and time, the space weather).
    pub utc0_mjd: f64,
    /// The decimal year at t = 0 (the magnetic field's coefficients).
    pub year0: f64,
    /// Add one column triple per force and torque.
    #[serde(default)]
    pub force_columns: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GravityFieldSpec {
    pub name: String,
    pub degree: usize,
    pub order: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AtmosphereSpec {
    Exponential,
    HarrisPriester { n: u32 },
    Nrlmsise00,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeSpec {
    Facets,
    /// Area, m², and Cd (drag) or Cr (SRP).
    Cannonball {
        area: f64,
        coefficient: f64,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DragSpec {
    pub atmosphere: AtmosphereSpec,
    pub space_weather: SpaceWeatherSpec,
    pub shape: ShapeSpec,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ShadowSpec {
    Conical,
    Cylindrical,
    None,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SrpSpec {
    pub shape: ShapeSpec,
    pub shadow: ShadowSpec,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MagneticSpec {
    /// Residual dipole, body axes, A·m².
    pub dipole_b: [f64; 3],
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSpec {
    pub cd: f64,
    pub specular: f64,
    pub diffuse: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PanelSpec {
    pub area: f64,
    pub normal_b: [f64; 3],
    pub centre_b: [f64; 3],
    pub cd: f64,
    pub specular: f64,
    pub diffuse: f64,
}

/// The activity over a run: constants, or a table of days.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum SpaceWeatherSpec {
    /// The same activity throughout, with Ap as a daily value (NRLMSISE-00's switch 9 = 1).
    /// Below 80 km the model asks for 150, 150, 4.
    Constant { f107: f64, f107a: f64, ap: f64 },
    /// Daily values from `first_mjd` (a whole MJD, 0 h UTC), one entry a day in each column.
    Table(SpaceWeatherTable),
}

/// Daily space weather, as CelesTrak's CSSI file gives it (the observed, not the 1 au adjusted,
/// fluxes: NRLMSISE-00 wants the flux at the Earth's distance).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SpaceWeatherTable {
    pub first_mjd: f64,
    /// Observed F10.7 of each day, sfu (1e-22 W m⁻² Hz⁻¹).
    pub f107: Vec<f64>,
    /// The 81-day average of the observed F10.7 centred on each day, sfu.
    pub f107a: Vec<f64>,
    /// Daily Ap.
    pub ap: Vec<f64>,
    /// The eight 3-hourly ap of each day (0–3 h UTC first).
    pub ap_3h: Vec<[f64; 8]>,
}

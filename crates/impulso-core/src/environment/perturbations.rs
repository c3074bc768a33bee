//! The real environment's forces and torques on the vehicle (docs/environment.md): the gravity
//! field in the Earth-fixed frame, the Sun and the Moon, drag, solar radiation pressure and the
//! residual-dipole torque, as one [`Perturbations`] the reference model adds to its right-hand
//! side.
//!
//! The terms split by how fast they change along the orbit:
//! - every stage, in the right-hand side itself: the point mass and J2 about the z axis in
//!   closed form (the field's own μ, R and J2);
//! - at accepted steps at most `update / 10` s apart, and no further apart than the body turns
//!   0.05 rad, extrapolated to the stages between (the step tier): the sum of everything else,
//!   the loads that follow the attitude (the facets' drag and SRP, the dipole torque, the J2
//!   part of the gravity-gradient torque), the Earth's shadow (its edges in time are followed
//!   at the steps, not extrapolated) and J2 about the true pole less J2 about z;
//! - every `update` seconds, extrapolated between ([`SlowTerms`]): the two harmonic fields, the
//!   gravity field beyond J2 and the geomagnetic field;
//! - every 10 `update` seconds, extrapolated between: the pole and the Earth's rate, the density,
//!   the Sun's position, the Sun's and the Moon's pulls and J2's gravity gradient, which change
//!   with the orbit's period.
//!
//! Where the knots do not reach a stage (the first steps, a step longer than the tier's
//! spacing, `update` = 0) it is evaluated exactly at the stage's own state.

use std::cell::{Cell, RefCell};

use nalgebra::{Matrix3, Vector3};

use crate::environment::atmosphere::exponential::exponential_density;
use crate::environment::atmosphere::harris_priester::harris_priester_density;
use crate::environment::atmosphere::nrlmsise::Nrlmsise00;
use crate::environment::earth_orientation::EarthOrientation;
use crate::environment::facet_set::FacetSet;
use crate::environment::geodetic::geodetic_from_itrf;
use crate::environment::gravity_field::{gradient_point_mass_j2, torque_of_gradient, GravityField};
use crate::environment::magnetic::{Igrf, MagneticField};
use crate::environment::moon::moon_gcrf;
use crate::environment::shadow::{shadow_conical, shadow_cylindrical};
use crate::environment::slow_terms::SlowTerms;
use crate::environment::space_weather::SpaceWeather;
use crate::environment::sun::sun_gcrf;
use crate::environment::surfaces::{
    box_facets, drag_cannonball, solar_pressure, srp_cannonball, Facet,
};
use crate::environment::third_body::{third_body_accel, GM_MOON, GM_SUN};
use crate::error::{Error, Result};
pub use crate::spec::environment::{
    AtmosphereSpec, DragSpec, EnvironmentSpec, GravityFieldSpec, MagneticSpec, PanelSpec,
    ShadowSpec, ShapeSpec, SrpSpec, SurfaceSpec,
};

/// Seconds per day and days per Julian century.
const DAY: f64 = 86400.0;
const CENTURY: f64 = 36525.0;

/// What the environment adds to the rigid body's right-hand side. `()` adds nothing, and the
/// propagator compiled with it is the thesis's world exactly as before.
pub trait Perturbations: Copy {
    /// False for `()`: the call disappears.
    const ANY: bool;
    /// The acceleration, inertial axes, m/s², and the torque, body axes, N·m, at run time `t`,
    /// position and velocity (inertial), unit attitude `q` = (w, x, y, z) of `q_eci_from_b`, and 1/mass.
    /// The torque comes divided by `k = 1/inv_k` (m/m0 when the inertia scales with the mass),
    /// as Euler's equation at the initial inertia takes it (`crate::dynamics::inertia`).
    fn loads(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        inv_mass: f64,
        inv_k: f64,
    ) -> (Vector3<f64>, Vector3<f64>);
    /// An accepted state (the arguments of `loads`): the slow terms may take a knot there.
    #[allow(clippy::too_many_arguments)]
    fn accepted(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        w: &Vector3<f64>,
        inv_mass: f64,
        inv_k: f64,
    );
}

impl Perturbations for () {
    const ANY: bool = false;
    #[inline(always)]
    fn loads(
        &self,
        _: f64,
        _: &Vector3<f64>,
        _: &Vector3<f64>,
        _: &[f64; 4],
        _: f64,
        _: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        (Vector3::zeros(), Vector3::zeros())
    }
    #[inline(always)]
    fn accepted(
        &self,
        _: f64,
        _: &Vector3<f64>,
        _: &Vector3<f64>,
        _: &[f64; 4],
        _: &Vector3<f64>,
        _: f64,
        _: f64,
    ) {
    }
}

/// The field tier (every `update` seconds): the two harmonic fields, whose shortest
/// wavelengths pass fastest: the gravity field beyond J2 and the geomagnetic field, inertial
/// axes.
const FIELD: usize = 6;
const B: usize = 3;
/// The slower tier (every `SLOWER_EVERY` updates), in order.
const POLE: usize = 0;
const OMEGA: usize = 3;
const RHO: usize = 4;
const R_SUN: usize = 5;
const A_SUN: usize = 8;
const A_MOON: usize = 11;
const G_J2: usize = 14;
const SLOWER: usize = 20;
const SLOWER_EVERY: f64 = 10.0;
/// The step tier: the acceleration beyond the right-hand side's own field (J2 about the z
/// axis) and the torque, taken at accepted steps at most `update / STEP_FRACTION` apart and no
/// further than the body turns `STEP_ANGLE` rad.
const STEP: usize = 6;
const STEP_FRACTION: f64 = 10.0;
const STEP_ANGLE: f64 = 0.05;

/// The density model of a run.
#[derive(Debug)]
enum Atmosphere {
    Exponential,
    HarrisPriester(f64),
    // Boxed: the model holds 400 bytes of tables, the other variants one number at most.
    Nrlmsise00(Box<Nrlmsise00>),
}

impl Atmosphere {
    fn new(spec: AtmosphereSpec) -> Result<Self> {
        Ok(match spec {
            AtmosphereSpec::Exponential => Atmosphere::Exponential,
            AtmosphereSpec::HarrisPriester { n } if (2..=6).contains(&n) => {
                Atmosphere::HarrisPriester(n as f64)
            }
            AtmosphereSpec::HarrisPriester { .. } => {
                return Err(Error::invalid(
                    "environment.drag.harris_priester_n",
                    "must be from 2 to 6",
                ))
            }
            AtmosphereSpec::Nrlmsise00 => Atmosphere::Nrlmsise00(Box::new(Nrlmsise00::new())),
        })
    }

    /// kg/m³ at run time `t`, geodetic (lat, lon, height), inertial position and Sun position.
    // Each model takes its own subset of the eight inputs; grouping them would only add a copy.
    #[allow(clippy::too_many_arguments)]
    fn density(
        &self,
        t: f64,
        lat: f64,
        lon: f64,
        height: f64,
        r: &Vector3<f64>,
        r_sun: &Vector3<f64>,
        weather: &SpaceWeather,
    ) -> f64 {
        match self {
            Atmosphere::Exponential => exponential_density(height),
            Atmosphere::HarrisPriester(n) => {
                harris_priester_density(r, &r_sun.normalize(), height, *n)
            }
            Atmosphere::Nrlmsise00(m) => m.density_at(weather, t, height, lat, lon),
        }
    }
}

#[derive(Debug, Clone)]
enum Shape {
    Facets,
    Cannonball { area: f64, coefficient: f64 },
}

impl From<ShapeSpec> for Shape {
    fn from(s: ShapeSpec) -> Self {
        match s {
            ShapeSpec::Facets => Shape::Facets,
            ShapeSpec::Cannonball { area, coefficient } => Shape::Cannonball { area, coefficient },
        }
    }
}

/// One run's environment, built once from the problem.
#[derive(Debug)]
pub struct Environment {
    earth: EarthOrientation,
    field: Option<GravityField>,
    /// `−3/2 J2 μ R²` of the field, for J2 about the pole every stage (0 without a field).
    c2: f64,
    j2: f64,
    mu: f64,
    radius: f64,
    sun: bool,
    moon: bool,
    drag: Option<(Atmosphere, SpaceWeather, Shape)>,
    srp: Option<(Shape, ShadowSpec)>,
    magnetic: Option<(MagneticField, Vector3<f64>)>,
    facets: FacetSet,
    /// The inertia at the initial mass, body axes (the J2 gravity-gradient torque).
    inertia_b: Matrix3<f64>,
    gradient: bool,
    tt0_centuries: f64,
    force_columns: bool,
    update: f64,
    /// The last accepted state's time (the interval of the steps, for `reads_after`).
    last_accepted: Cell<f64>,
    field_tier: RefCell<SlowTerms<FIELD>>,
    slower: RefCell<SlowTerms<SLOWER>>,
    step: RefCell<SlowTerms<STEP>>,
}

/// What the recorder reports of the environment at one row.
#[derive(Debug, Clone, Copy, Default)]
pub struct Report {
    /// 1 − the fraction of the Sun's disc visible (0 lit, 1 umbra); NaN without the Sun.
    pub eclipse: f64,
    pub density: f64,
    pub b_b: Vector3<f64>,
    /// Per force, inertial axes, m/s²: field beyond the point mass, Sun, Moon, drag, SRP.
    pub acc: [Vector3<f64>; 5],
    /// Per torque, body axes, N·m: drag, SRP, magnetic.
    pub torque: [Vector3<f64>; 3],
}

/// The force columns' names, in the order of `Report::acc` and `Report::torque`.
pub const ACC_NAMES: [&str; 5] = ["gravity_field", "sun", "moon", "drag", "srp"];
pub const TORQUE_NAMES: [&str; 3] = ["drag", "srp", "magnetic"];

impl Environment {
    pub fn new(spec: &EnvironmentSpec, p: &crate::spec::Problem) -> Result<Self> {
        let eo = p.earth_orientation.as_ref().ok_or_else(|| {
            Error::invalid(
                "earth_orientation",
                "the real environment needs the Earth's orientation",
            )
        })?;
        let earth = EarthOrientation::new(eo, p.duration)?;
        let tt0_centuries = (eo.tt0_days[0] + eo.tt0_days[1]) / CENTURY;
        for (f, x) in [
            ("environment.update", spec.update),
            ("environment.utc0_mjd", spec.utc0_mjd),
            ("environment.year0", spec.year0),
        ] {
            if !x.is_finite() || x < 0.0 {
                return Err(Error::invalid(f, "must be a finite number at least 0"));
            }
        }
        let field = match &spec.gravity_field {
            Some(g) => Some(GravityField::named(&g.name, g.degree, g.order)?),
            None => None,
        };
        let (mu, radius, j2) = match &field {
            Some(f) => (f.gm(), f.radius(), f.j2()),
            None => (p.body.mu, p.body.radius, 0.0),
        };
        let drag = match &spec.drag {
            Some(d) => Some((
                Atmosphere::new(d.atmosphere)?,
                SpaceWeather::new(&d.space_weather, spec.utc0_mjd, p.duration)?,
                Shape::from(d.shape),
            )),
            None => None,
        };
        let magnetic = match &spec.magnetic {
            Some(m) => {
                crate::spec::finite_all("environment.magnetic.dipole_b", &m.dipole_b)?;
                Some((
                    Igrf::igrf14().at_year(spec.year0 + 0.5 * p.duration / (365.25 * DAY))?,
                    Vector3::from(m.dipole_b),
                ))
            }
            None => None,
        };
        let s = spec.surface;
        let mut facets = box_facets(spec.box_size, s.cd, s.specular, s.diffuse);
        for (k, f) in spec.panels.iter().enumerate() {
            let field = format!("environment.panels[{k}]");
            crate::spec::finite_all(&field, &[f.area, f.cd, f.specular, f.diffuse])?;
            crate::spec::finite_all(&field, &f.normal_b)?;
            crate::spec::finite_all(&field, &f.centre_b)?;
            let n = Vector3::from(f.normal_b);
            if !(f.area > 0.0) || n.norm() < 1e-12 {
                return Err(Error::invalid(
                    &field,
                    "needs a positive area and a non-zero normal",
                ));
            }
            facets.push(Facet {
                area: f.area,
                normal_b: n.normalize(),
                centre_b: Vector3::from(f.centre_b),
                cd: f.cd,
                specular: f.specular,
                diffuse: f.diffuse,
            });
        }
        let gradient = p.gravity_gradient && field.is_some();
        Ok(Environment {
            earth,
            c2: -1.5 * j2 * mu * radius * radius,
            j2,
            mu,
            radius,
            field,
            sun: spec.sun,
            moon: spec.moon,
            drag,
            srp: spec.srp.map(|s| (Shape::from(s.shape), s.shadow)),
            magnetic,
            facets: FacetSet::new(&facets, &Vector3::from(p.com_b)),
            inertia_b: Matrix3::from(p.inertia_b).transpose(),
            gradient,
            tt0_centuries,
            force_columns: spec.force_columns,
            update: spec.update,
            last_accepted: Cell::new(0.0),
            field_tier: RefCell::new(SlowTerms::new(spec.update)),
            slower: RefCell::new(SlowTerms::new(SLOWER_EVERY * spec.update)),
            // A step longer than the spacing reads exact loads: extrapolated over a whole 1 s
            // step of a tumbling body (0.02 rad/s), the facets' drag moved the orbit 1e-4 m in
            // 2 h, 150 times what RK4 itself commits there.
            step: RefCell::new(SlowTerms::followed(
                spec.update / STEP_FRACTION,
                spec.update / STEP_FRACTION,
            )),
        })
    }

    /// The time series' columns this environment adds (docs/environment.md, "Outputs").
    pub fn column_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        if self.needs_sun() {
            names.push("eclipse".to_string());
        }
        if self.drag.is_some() {
            names.push("density_kg_m3".to_string());
        }
        if self.magnetic.is_some() {
            names.extend(["b_x_T", "b_y_T", "b_z_T"].map(String::from));
        }
        if self.force_columns {
            for (k, name) in ACC_NAMES.iter().enumerate() {
                if self.has_acc(k) {
                    names.extend(["x", "y", "z"].map(|c| format!("acc_{name}_{c}_m_s2")));
                }
            }
            for (k, name) in TORQUE_NAMES.iter().enumerate() {
                if self.has_torque(k) {
                    names.extend(["x", "y", "z"].map(|c| format!("torque_{name}_{c}_N_m")));
                }
            }
        }
        names
    }

    fn has_acc(&self, k: usize) -> bool {
        [
            self.field.is_some(),
            self.sun,
            self.moon,
            self.drag.is_some(),
            self.srp.is_some(),
        ][k]
    }

    fn has_torque(&self, k: usize) -> bool {
        let facets = |shape: &Shape| matches!(shape, Shape::Facets);
        [
            matches!(&self.drag, Some((_, _, s)) if facets(s)),
            matches!(&self.srp, Some((s, _)) if facets(s)),
            self.magnetic.is_some(),
        ][k]
    }

    /// One row of `column_names`, into `row` (cleared first).
    pub fn row(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        mass: f64,
        row: &mut Vec<f64>,
    ) {
        row.clear();
        let rep = self.report(t, r, v, q, mass);
        if self.needs_sun() {
            row.push(rep.eclipse);
        }
        if self.drag.is_some() {
            row.push(rep.density);
        }
        if self.magnetic.is_some() {
            row.extend(rep.b_b.iter());
        }
        if self.force_columns {
            for k in 0..ACC_NAMES.len() {
                if self.has_acc(k) {
                    row.extend(rep.acc[k].iter());
                }
            }
            for k in 0..TORQUE_NAMES.len() {
                if self.has_torque(k) {
                    row.extend(rep.torque[k].iter());
                }
            }
        }
    }

    /// The geomagnetic field in body axes at a full state (r, v, q, ...), T, when there is one.
    pub fn b_body(&self, t: f64, y: &[f64]) -> Option<Vector3<f64>> {
        let (m, _) = self.magnetic.as_ref()?;
        let o = self.earth.at(t);
        let r = Vector3::new(y[0], y[1], y[2]);
        let b_eci = o.dcm_itrf_from_gcrf.transpose() * m.b_itrf(&(o.dcm_itrf_from_gcrf * r));
        Some(to_body(&[y[6], y[7], y[8], y[9]], &b_eci))
    }

    /// The field's (μ, R, J2), when there is one: the right-hand side then takes the point mass
    /// and J2 about the z axis in closed form at every stage, and the environment the rest.
    pub fn field_j2(&self) -> Option<(f64, f64, f64)> {
        self.field.as_ref().map(|_| (self.mu, self.radius, self.j2))
    }

    /// Whether the Sun's position is computed (third body, SRP or a bulge needs it).
    fn needs_sun(&self) -> bool {
        self.sun
            || self.srp.is_some()
            || matches!(self.drag, Some((Atmosphere::HarrisPriester(_), _, _)))
    }

    /// TT in Julian centuries at run time `t`, and the Sun's position then (zero when unused).
    fn sun_at(&self, t: f64) -> (f64, Vector3<f64>) {
        let tt = self.tt0_centuries + t / (DAY * CENTURY);
        if !self.needs_sun() {
            return (tt, Vector3::zeros());
        }
        let (u, d) = sun_gcrf(tt);
        (tt, u * d)
    }

    /// The field tier exactly at (t, r): the gravity field beyond J2 and the geomagnetic field,
    /// inertial axes (zeros for those absent).
    fn field_exact(&self, t: f64, r: &Vector3<f64>) -> [f64; FIELD] {
        let mut s = [0.0; FIELD];
        if !self.has_field_tier() {
            return s;
        }
        let c = self.earth.at(t).dcm_itrf_from_gcrf;
        let r_itrf = c * r;
        if let Some(f) = &self.field {
            s[0..3].copy_from_slice((c.transpose() * f.accel_beyond_j2(&r_itrf)).as_slice());
        }
        if let Some((m, _)) = &self.magnetic {
            s[B..B + 3].copy_from_slice((c.transpose() * m.b_itrf(&r_itrf)).as_slice());
        }
        s
    }

    fn has_field_tier(&self) -> bool {
        self.field.is_some() || self.magnetic.is_some()
    }

    /// The slower tier exactly at (t, r): the pole and the Earth's rate, the density, the Sun's
    /// position and the Sun's and the Moon's pulls, and J2's gravity gradient. They change with
    /// the orbit's period (the density's scale height passes in minutes): every `SLOWER_EVERY`
    /// updates is as close as the field's highest degree every update.
    fn slower_exact(&self, t: f64, r: &Vector3<f64>) -> [f64; SLOWER] {
        let mut s = [0.0; SLOWER];
        let o = self.earth.at(t);
        let c = &o.dcm_itrf_from_gcrf;
        let pole = c.row(2).transpose();
        put(&mut s, POLE, &pole);
        s[OMEGA] = o.omega;
        let (tt, r_sun) = self.sun_at(t);
        put(&mut s, R_SUN, &r_sun);
        if self.sun {
            put(&mut s, A_SUN, &third_body_accel(GM_SUN, r, &r_sun));
        }
        if self.moon {
            put(
                &mut s,
                A_MOON,
                &third_body_accel(GM_MOON, r, &moon_gcrf(tt)),
            );
        }
        if let Some((atmosphere, weather, _)) = &self.drag {
            let (lat, lon, height) = geodetic_from_itrf(&(c * r));
            s[RHO] = atmosphere.density(t, lat, lon, height, r, &r_sun, weather);
        }
        if self.gradient {
            // The J2 part of the gradient: the point mass's is in Euler's equation already.
            let g = gradient_point_mass_j2(self.mu, self.radius, self.j2, &pole, r)
                - gradient_point_mass_j2(self.mu, self.radius, 0.0, &pole, r);
            s[G_J2..G_J2 + 6].copy_from_slice(&[
                g[(0, 0)],
                g[(1, 1)],
                g[(2, 2)],
                g[(0, 1)],
                g[(0, 2)],
                g[(1, 2)],
            ]);
        }
        s
    }

    /// Both tiers at `t`: extrapolated from their knots, or exact at (t, r) where the knots do
    /// not reach.
    #[inline(always)]
    fn tiers_at(&self, t: f64, r: &Vector3<f64>) -> ([f64; FIELD], [f64; SLOWER]) {
        let field = if self.has_field_tier() {
            match self.field_tier.borrow().at(t) {
                Some(a) => a,
                None => self.field_exact(t, r),
            }
        } else {
            [0.0; FIELD]
        };
        let slower = match self.slower.borrow().at(t) {
            Some(b) => b,
            None => self.slower_exact(t, r),
        };
        (field, slower)
    }

    /// The field's J2 about the pole `pole` (unit, inertial), m/s² (zero without a field).
    #[inline(always)]
    fn j2_about(&self, pole: &Vector3<f64>, r: &Vector3<f64>) -> Vector3<f64> {
        if self.field.is_none() {
            return Vector3::zeros();
        }
        let inv_r2 = 1.0 / r.norm_squared();
        let inv_r = inv_r2.sqrt();
        let z = pole.dot(r);
        let k = self.c2 * inv_r2 * inv_r2 * inv_r;
        let s2 = z * z * inv_r2;
        k * ((1.0 - 5.0 * s2) * r + 2.0 * z * pole)
    }

    /// J2 about the pole less J2 about the z axis, m/s² (zero without a field): from
    /// `j2_about`, 5 (s_z² − s_p²) r + 2 (z_p pole − z_z ẑ) times the common factor.
    #[inline(always)]
    fn j2_tilt(&self, pole: &Vector3<f64>, r: &Vector3<f64>) -> Vector3<f64> {
        if self.field.is_none() {
            return Vector3::zeros();
        }
        let inv_r2 = 1.0 / r.norm_squared();
        let k = self.c2 * inv_r2 * inv_r2 * inv_r2.sqrt();
        let (zp, zz) = (pole.dot(r), r.z);
        let mut d = (5.0 * (zz * zz - zp * zp) * inv_r2) * r + (2.0 * zp) * pole;
        d.z -= 2.0 * zz;
        k * d
    }

    /// Every force and torque at one state, one by one (the rows' columns), all evaluated
    /// exactly there.
    pub fn report(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        mass: f64,
    ) -> Report {
        let (field, s) = (self.field_exact(t, r), self.slower_exact(t, r));
        let mut rep = Report {
            eclipse: f64::NAN,
            density: f64::NAN,
            ..Default::default()
        };
        let (mut acc, torque, lit) = self.parts(&field, &s, r, v, q, 1.0 / mass);
        acc[0] += self.j2_about(&get(&s, POLE), r);
        rep.acc = acc;
        rep.torque = torque;
        if self.needs_sun() {
            rep.eclipse = 1.0 - lit;
        }
        if self.drag.is_some() {
            rep.density = s[RHO];
        }
        if self.magnetic.is_some() {
            rep.b_b = to_body(q, &Vector3::new(field[B], field[B + 1], field[B + 2]));
        }
        rep
    }

    /// The accelerations (the field beyond J2, Sun, Moon, drag, SRP) and torques (drag, SRP,
    /// magnetic), given the tiers, and the lit fraction of the Sun's disc (the shadow is
    /// decided here, at the state: it has edges in time that no extrapolation follows). The
    /// J2 gravity-gradient torque is added by `loads` only (it is the gravity gradient's,
    /// reported with the rates).
    #[inline(always)]
    fn parts(
        &self,
        field: &[f64; FIELD],
        s: &[f64; SLOWER],
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        inv_mass: f64,
    ) -> ([Vector3<f64>; 5], [Vector3<f64>; 3], f64) {
        let mut acc = [Vector3::zeros(); 5];
        let mut torque = [Vector3::zeros(); 3];
        acc[0] = Vector3::new(field[0], field[1], field[2]);
        let r_sun = get(s, R_SUN);
        acc[1] = get(s, A_SUN);
        acc[2] = get(s, A_MOON);
        if let Some((_, _, shape)) = &self.drag {
            let rho = s[RHO].max(0.0);
            let v_rel = v - (s[OMEGA] * get(s, POLE)).cross(r);
            match shape {
                Shape::Cannonball { area, coefficient } => {
                    acc[3] = drag_cannonball(*area, *coefficient, &v_rel, rho) * inv_mass
                }
                Shape::Facets => {
                    let (f_b, t_b) = self.facets.drag(&to_body(q, &v_rel), rho);
                    acc[3] = to_eci(q, &f_b) * inv_mass;
                    torque[0] = t_b;
                }
            }
        }
        let lit = match &self.srp {
            Some((_, ShadowSpec::Conical)) => shadow_conical(r, &r_sun),
            Some((_, ShadowSpec::Cylindrical)) => shadow_cylindrical(r, &r_sun.normalize()),
            _ => 1.0,
        };
        if let Some((shape, _)) = &self.srp {
            if lit > 0.0 {
                let d = r_sun - r;
                let dist = d.norm();
                let u = d / dist;
                let pressure = solar_pressure(dist) * lit;
                match shape {
                    Shape::Cannonball { area, coefficient } => {
                        acc[4] = srp_cannonball(*area, *coefficient, &u, pressure) * inv_mass
                    }
                    Shape::Facets => {
                        let (f_b, t_b) = self.facets.srp(&to_body(q, &u), pressure);
                        acc[4] = to_eci(q, &f_b) * inv_mass;
                        torque[1] = t_b;
                    }
                }
            }
        }
        if let Some((_, dipole_b)) = &self.magnetic {
            torque[2] = dipole_b.cross(&to_body(
                q,
                &Vector3::new(field[B], field[B + 1], field[B + 2]),
            ));
        }
        (acc, torque, lit)
    }

    /// The J2 part of the gravity-gradient torque, body axes, at the initial mass's inertia.
    #[inline(always)]
    fn gradient_torque(&self, s: &[f64; SLOWER], q: &[f64; 4]) -> Vector3<f64> {
        let g = &s[G_J2..G_J2 + 6];
        let g_eci = Matrix3::new(g[0], g[3], g[4], g[3], g[1], g[5], g[4], g[5], g[2]);
        // G_b = Cᵀ G C from the body axes in ECI (C's columns): three products, six dots.
        let c = dcm_eci_from_b(q);
        let (x, y, z) = (c.column(0), c.column(1), c.column(2));
        let (gx, gy, gz) = (g_eci * x, g_eci * y, g_eci * z);
        let (xy, xz, yz) = (x.dot(&gy), x.dot(&gz), y.dot(&gz));
        let g_b = Matrix3::new(x.dot(&gx), xy, xz, xy, y.dot(&gy), yz, xz, yz, z.dot(&gz));
        torque_of_gradient(&g_b, &self.inertia_b)
    }

    /// The loads at one state from the tiers: the acceleration (inertial) beyond the point mass
    /// and J2 about the z axis (the right-hand side's: for a field, J2 about the true pole less
    /// J2 about z is added here, a correction of 1e-4 m/s² as smooth as the orbit) and the
    /// torque (body axes, divided by k as `loads` returns it). Out of line: once a step, while
    /// the stages read the step tier.
    #[inline(never)]
    fn loads_beyond_j2(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        inv_mass: f64,
        inv_k: f64,
    ) -> [f64; STEP] {
        let (field, s) = self.tiers_at(t, r);
        let (acc, torque, _) = self.parts(&field, &s, r, v, q, inv_mass);
        let a = acc[0] + acc[1] + acc[2] + acc[3] + acc[4] + self.j2_tilt(&get(&s, POLE), r);
        let mut tau = (torque[0] + torque[1] + torque[2]) * inv_k;
        if self.gradient {
            // Linear in the inertia like the point mass's: k cancels (`crate::dynamics::inertia`).
            tau += self.gradient_torque(&s, q);
        }
        [a.x, a.y, a.z, tau.x, tau.y, tau.z]
    }
}

impl Environment {
    /// The knots an accepted state gives: the tiers' when they are due, then the step tier's,
    /// the next no further than the body turns `STEP_ANGLE` at its rate `w`.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn knots(
        &self,
        t: f64,
        interval: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        w: &Vector3<f64>,
        inv_mass: f64,
        inv_k: f64,
    ) {
        // Each tier takes a knot only where its knots can be read (`reads_after`): under an
        // adaptive integrator's long steps the stages are evaluated exactly anyway.
        let field = &self.field_tier;
        if self.has_field_tier() && field.borrow().wants(t) && field.borrow().reads_after(interval)
        {
            let a = self.field_exact(t, r);
            field.borrow_mut().push(t, a);
        }
        if self.slower.borrow().wants(t) && self.slower.borrow().reads_after(interval) {
            let b = self.slower_exact(t, r);
            self.slower.borrow_mut().push(t, b);
        }
        if self.step.borrow().reads_after(interval) {
            let k = self.loads_beyond_j2(t, r, v, q, inv_mass, inv_k);
            let spacing = (self.update / STEP_FRACTION).min(STEP_ANGLE / w.norm());
            self.step.borrow_mut().push_spaced(t, k, spacing);
        }
    }
}

impl Perturbations for &Environment {
    const ANY: bool = true;

    /// At a stage between accepted steps, the loads are read from the quadratic through the
    /// last three accepted steps (the step tier).
    #[inline(always)]
    fn loads(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        inv_mass: f64,
        inv_k: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let k = match self.step.borrow().at(t) {
            Some(k) => k,
            None => self.loads_beyond_j2(t, r, v, q, inv_mass, inv_k),
        };
        (
            Vector3::new(k[0], k[1], k[2]),
            Vector3::new(k[3], k[4], k[5]),
        )
    }

    #[inline(always)]
    fn accepted(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q: &[f64; 4],
        w: &Vector3<f64>,
        inv_mass: f64,
        inv_k: f64,
    ) {
        let interval = t - self.last_accepted.replace(t);
        if self.step.borrow().wants(t) {
            self.knots(t, interval, r, v, q, w, inv_mass, inv_k);
        }
    }
}

#[inline(always)]
fn put(s: &mut [f64; SLOWER], at: usize, v: &Vector3<f64>) {
    s[at] = v.x;
    s[at + 1] = v.y;
    s[at + 2] = v.z;
}

#[inline(always)]
fn get(s: &[f64; SLOWER], at: usize) -> Vector3<f64> {
    Vector3::new(s[at], s[at + 1], s[at + 2])
}

/// `C_eci←bᵀ v` for the unit quaternion (w, x, y, z): the reference model's rotation.
#[inline(always)]
fn to_body(q: &[f64; 4], v: &Vector3<f64>) -> Vector3<f64> {
    crate::attitude::to_body(q[0], &Vector3::new(q[1], q[2], q[3]), v)
}

#[inline(always)]
fn to_eci(q: &[f64; 4], v: &Vector3<f64>) -> Vector3<f64> {
    crate::attitude::to_eci(q[0], &Vector3::new(q[1], q[2], q[3]), v)
}

fn dcm_eci_from_b(q: &[f64; 4]) -> Matrix3<f64> {
    crate::attitude::rotation_from_quat_raw(q[0], q[1], q[2], q[3])
}

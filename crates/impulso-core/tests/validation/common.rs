//! Problems shared by the validation cases.

use impulso_core::constants::{MU_EARTH, R_EARTH};
use impulso_core::frames::{dcm_eci_from_b, Reference};
use impulso_core::output::Table;
use impulso_core::spec::{
    AttitudeModel, CentralBody, FiringSpec, IntegratorSpec, Method, Problem, ThrusterSpec,
};
use impulso_core::{attitude, elements, propagate, propagate::Control, thrusters::cube8, Output};

pub const THESIS_ALTITUDE: f64 = 1_000_000.0;

pub fn dop853(rtol: f64) -> IntegratorSpec {
    IntegratorSpec {
        method: Method::Dop853,
        step: None,
        rtol,
        max_step: None,
        max_steps: 50_000_000,
    }
}

pub fn integrator(method: Method, step: Option<f64>, rtol: f64) -> IntegratorSpec {
    IntegratorSpec {
        method,
        step,
        rtol,
        max_step: None,
        max_steps: 50_000_000,
    }
}

pub fn box_inertia(m: f64, size: [f64; 3]) -> [[f64; 3]; 3] {
    let [x, y, z] = size;
    [
        [m / 12.0 * (y * y + z * z), 0.0, 0.0],
        [0.0, m / 12.0 * (x * x + z * z), 0.0],
        [0.0, 0.0, m / 12.0 * (x * x + y * y)],
    ]
}

pub fn diag(ix: f64, iy: f64, iz: f64) -> [[f64; 3]; 3] {
    [[ix, 0.0, 0.0], [0.0, iy, 0.0], [0.0, 0.0, iz]]
}

/// Circular orbit state at `altitude`, inclination `i`, argument of latitude `u`.
pub fn circular(altitude: f64, i: f64, u: f64) -> ([f64; 3], [f64; 3]) {
    let (r, v) = elements::to_state(MU_EARTH, R_EARTH + altitude, 0.0, i, 0.0, 0.0, u).unwrap();
    (r.into(), v.into())
}

/// q_eci_from_b of a body at the given 3-2-1 angles relative to LVLH.
pub fn q_lvlh(r: [f64; 3], v: [f64; 3], yaw: f64, pitch: f64, roll: f64) -> [f64; 4] {
    let dcm = dcm_eci_from_b(Reference::Lvlh, &r.into(), &v.into(), yaw, pitch, roll);
    attitude::quat_to_array(&attitude::quat_from_dcm(&dcm))
}

/// The thesis app's defaults (docs/validation.md, "The thesis's numbers"): 5 kg, 0.1 m cube, 1 N cube8, 1000 km circular
/// equatorial, LVLH-aligned at rest in ECI, 10 s, output every 0.01 s. `firings` use the
/// thesis's numbering (1..8).
pub fn thesis(firings: &[(usize, f64, f64)]) -> Problem {
    let (r, v) = circular(THESIS_ALTITUDE, 0.0, 0.0);
    Problem {
        duration: 10.0,
        output_step: 0.01,
        body: CentralBody::default(),
        zonal_degree: 0,
        gravity_gradient: true,
        mass: 5.0,
        inertia_b: box_inertia(5.0, [0.1; 3]),
        inertia_scales_with_mass: true,
        com_b: [0.0; 3],
        thrusters: cube8([0.1; 3], 1.0, None),
        firings: firings
            .iter()
            .map(|&(k, start, end)| FiringSpec {
                thruster: k - 1,
                start,
                end,
            })
            .collect(),
        r_eci: r,
        v_eci: v,
        q_eci_from_b: q_lvlh(r, v, 0.0, 0.0, 0.0),
        omega_b: [0.0; 3],
        model: AttitudeModel::Nonlinear,
        integrator: dop853(1e-10),
        min_altitude: 0.0,
        control: None,
        failures: vec![],
        valves: Default::default(),
        earth_orientation: None,
        output_times: None,
        environment: None,
        end_at_reentry: false,
    }
}

/// A thruster at the centre of mass (no torque) pushing along body `direction`.
pub fn central_thruster(direction: [f64; 3], thrust: f64, isp: Option<f64>) -> ThrusterSpec {
    ThrusterSpec {
        position_b: [0.0; 3],
        direction_b: direction,
        thrust,
        isp,
    }
}

pub fn run(p: &Problem) -> Output {
    propagate(p, &mut Control::default()).unwrap_or_else(|e| panic!("propagation failed: {e}"))
}

pub fn col<'a>(t: &'a Table, name: &str) -> &'a [f64] {
    t.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

pub fn last(t: &Table, name: &str) -> f64 {
    *col(t, name).last().unwrap()
}

/// Value of column `name` at the first row with t ≥ `time`.
pub fn at(t: &Table, name: &str, time: f64) -> f64 {
    let ts = col(t, "t_s");
    let k = ts.iter().position(|&x| x >= time - 1e-12).unwrap();
    col(t, name)[k]
}

/// Mean motion of a circular orbit at `altitude`.
pub fn mean_motion(altitude: f64) -> f64 {
    let a = R_EARTH + altitude;
    (MU_EARTH / (a * a * a)).sqrt()
}

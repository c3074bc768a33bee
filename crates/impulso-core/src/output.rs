//! The sampled time series: one row per output time, the columns of docs/scenario.md, "Results".

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use crate::attitude::{euler321_from_dcm, quat_from_dcm};
use crate::elements;
use crate::frames::dcm_lvlh_from_eci;

/// The float columns, in order (`thrusters_on` is kept apart as integers).
pub const COLUMNS: [&str; 27] = [
    "t_s",
    "x_m",
    "y_m",
    "z_m",
    "vx_m_s",
    "vy_m_s",
    "vz_m_s",
    "qw",
    "qx",
    "qy",
    "qz",
    "wx_rad_s",
    "wy_rad_s",
    "wz_rad_s",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
    "mass_kg",
    "radius_m",
    "altitude_m",
    "speed_m_s",
    "a_m",
    "e",
    "i_deg",
    "lat_deg",
    "lon_deg",
    "height_m",
];

/// A model's state at one instant, in the terms every model can report.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub r_eci: Vector3<f64>,
    pub v_eci: Vector3<f64>,
    pub q_eci_from_b: UnitQuaternion<f64>,
    /// Body rate relative to ECI (the thesis model reports its Euler-angle rates).
    pub omega_b: Vector3<f64>,
    /// 3-2-1 angles of the body relative to LVLH, rad.
    pub yaw: f64,
    pub pitch: f64,
    pub roll: f64,
    pub mass: f64,
}

impl Sample {
    /// Roll, pitch and yaw of `q_eci_from_b` relative to the LVLH frame of (r, v).
    pub fn euler_lvlh(
        r_eci: &Vector3<f64>,
        v_eci: &Vector3<f64>,
        dcm_eci_from_b: &Matrix3<f64>,
    ) -> (f64, f64, f64) {
        let dcm_b_from_lvlh =
            dcm_eci_from_b.transpose() * dcm_lvlh_from_eci(r_eci, v_eci).transpose();
        euler321_from_dcm(&dcm_b_from_lvlh)
    }

    pub fn from_dcm(
        r_eci: Vector3<f64>,
        v_eci: Vector3<f64>,
        dcm_eci_from_b: &Matrix3<f64>,
        omega_b: Vector3<f64>,
        mass: f64,
    ) -> Self {
        let (yaw, pitch, roll) = Self::euler_lvlh(&r_eci, &v_eci, dcm_eci_from_b);
        Sample {
            r_eci,
            v_eci,
            q_eci_from_b: quat_from_dcm(dcm_eci_from_b),
            omega_b,
            yaw,
            pitch,
            roll,
            mass,
        }
    }

    /// From a quaternion state `[w, x, y, z]` of any norm (normalised here).
    pub fn from_quat(
        r_eci: Vector3<f64>,
        v_eci: Vector3<f64>,
        q: [f64; 4],
        omega_b: Vector3<f64>,
        mass: f64,
    ) -> Self {
        let q_eci_from_b = UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]));
        let dcm = q_eci_from_b.to_rotation_matrix().into_inner();
        let (yaw, pitch, roll) = Self::euler_lvlh(&r_eci, &v_eci, &dcm);
        Sample {
            r_eci,
            v_eci,
            q_eci_from_b,
            omega_b,
            yaw,
            pitch,
            roll,
            mass,
        }
    }
}

/// The columns a run under `control` adds, in order.
pub const CONTROL_COLUMNS: [&str; 12] = [
    "torque_cmd_x_N_m",
    "torque_cmd_y_N_m",
    "torque_cmd_z_N_m",
    "attitude_error_deg",
    "mode",
    "rate_error_deg_s",
    "torque_given_x_N_m",
    "torque_given_y_N_m",
    "torque_given_z_N_m",
    "force_given_x_N",
    "force_given_y_N",
    "force_given_z_N",
];
/// The control columns a row is pushed with; the rest (what the thrusters gave over the
/// period) are known once the period is over (`set_given`).
const CONTROL_AT_ROW: usize = 6;

/// Column-major table, preallocated for the known number of rows.
#[derive(Debug, Clone, Default)]
pub struct Table {
    pub columns: Vec<Vec<f64>>,
    pub thrusters_on: Vec<u64>,
    /// With `control`: the commanded torque held over the period (body axes), the attitude error
    /// to the mode's target (NaN while detumbling or before the first mode) and the mode (0
    /// detumble, 1 hold, 2 slew, NaN none), one value a row (CONTROL_COLUMNS).
    pub control: Option<Vec<Vec<f64>>>,
    /// With the real environment: its columns (`environment`), named in `environment_names`.
    pub environment: Vec<Vec<f64>>,
    pub environment_names: Vec<String>,
}

impl Table {
    pub fn with_capacity(rows: usize) -> Self {
        Table {
            columns: (0..COLUMNS.len())
                .map(|_| Vec::with_capacity(rows))
                .collect(),
            thrusters_on: Vec::with_capacity(rows),
            control: None,
            environment: Vec::new(),
            environment_names: Vec::new(),
        }
    }

    /// Make room for the environment's columns (before the first row).
    pub fn with_environment(mut self, names: Vec<String>, rows: usize) -> Self {
        self.environment = names.iter().map(|_| Vec::with_capacity(rows)).collect();
        self.environment_names = names;
        self
    }

    /// One row of the environment's columns, in the order of `environment_names`.
    pub fn push_environment(&mut self, row: &[f64]) {
        for (c, x) in self.environment.iter_mut().zip(row) {
            c.push(*x);
        }
    }

    /// Make room for the control columns (before the first row).
    pub fn with_control(mut self, rows: usize) -> Self {
        self.control = Some(
            (0..CONTROL_COLUMNS.len())
                .map(|_| Vec::with_capacity(rows))
                .collect(),
        );
        self
    }

    /// One row of the control columns (call once per `push` on a table `with_control`).
    pub fn push_control(&mut self, row: [f64; CONTROL_AT_ROW]) {
        if let Some(cols) = self.control.as_mut() {
            for (c, x) in cols.iter_mut().zip(row) {
                c.push(x);
            }
            for c in &mut cols[CONTROL_AT_ROW..] {
                c.push(f64::NAN);
            }
        }
    }

    /// The torque and force the thrusters gave, averaged over each control period (body axes,
    /// N·m and N; `given[k]` for the period from k·period), into the rows of that period.
    pub fn set_given(&mut self, period: f64, given: &[[f64; 6]]) {
        let times = self.columns[0].clone();
        if let Some(cols) = self.control.as_mut() {
            for (row, &t) in times.iter().enumerate() {
                let k = ((t / period + 1e-9).floor() as usize).min(given.len().saturating_sub(1));
                if let Some(g) = given.get(k) {
                    for (j, x) in g.iter().enumerate() {
                        cols[CONTROL_AT_ROW + j][row] = *x;
                    }
                }
            }
        }
    }

    pub fn len(&self) -> usize {
        self.thrusters_on.len()
    }

    pub fn is_empty(&self) -> bool {
        self.thrusters_on.is_empty()
    }

    /// A column by name, the control columns included when the table has them.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        if let Some(k) = COLUMNS.iter().position(|c| *c == name) {
            return Some(self.columns[k].as_slice());
        }
        if let Some(k) = self.environment_names.iter().position(|c| c == name) {
            return Some(self.environment[k].as_slice());
        }
        let k = CONTROL_COLUMNS.iter().position(|c| *c == name)?;
        self.control.as_ref().map(|c| c[k].as_slice())
    }

    /// One row; `geodetic` is the WGS84 latitude, longitude (rad) and height (m), NaN when the
    /// problem has no Earth orientation.
    pub fn push(
        &mut self,
        t: f64,
        s: &Sample,
        mask: u64,
        mu: f64,
        body_radius: f64,
        geodetic: (f64, f64, f64),
    ) {
        let (a, e, i) = elements::size_shape_tilt(mu, &s.r_eci, &s.v_eci);
        let radius = s.r_eci.norm();
        let q = s.q_eci_from_b;
        let row: [f64; 27] = [
            t,
            s.r_eci.x,
            s.r_eci.y,
            s.r_eci.z,
            s.v_eci.x,
            s.v_eci.y,
            s.v_eci.z,
            q.w,
            q.i,
            q.j,
            q.k,
            s.omega_b.x,
            s.omega_b.y,
            s.omega_b.z,
            s.roll.to_degrees(),
            s.pitch.to_degrees(),
            s.yaw.to_degrees(),
            s.mass,
            radius,
            radius - body_radius,
            s.v_eci.norm(),
            a,
            e,
            i.to_degrees(),
            geodetic.0.to_degrees(),
            geodetic.1.to_degrees(),
            geodetic.2,
        ];
        for (col, x) in self.columns.iter_mut().zip(row) {
            col.push(x);
        }
        self.thrusters_on.push(mask);
    }
}

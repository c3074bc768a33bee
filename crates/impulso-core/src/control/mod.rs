//! Closed-loop attitude control with the thrusters: at every control period the law turns the
//! sampled state into a torque command (held for the period), the allocator into valve duties,
//! the modulator into on-times; every valve edge becomes a segment edge of the propagation, so
//! the delivered impulse is exact under any integrator (docs/control.md).
//!
//! Modes, each from its start time until the next: `detumble` (rate damping), `hold` (a target
//! attitude relative to LVLH or ECI) and `slew` (the same target, reached by a reference that
//! turns from the attitude at the mode's start at no more than a rate limit, about one axis),
//! `point` (a body axis at a direction, the roll about it free) and `burn` (point the thrust
//! axis, then push along it until the Δv is given).

pub mod allocation;
pub mod external;
pub mod law;
pub mod modulation;
pub mod mpc;
pub mod sensors;
pub mod simplex;
pub mod wire;

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use crate::actuators::failures::{self, FailureSpec};
use crate::actuators::thrusters::Thruster;
use crate::environment::sun;
use crate::error::{Error, Result};
use crate::frames::dcm_lvlh_from_eci;
pub use crate::spec::control::{
    ControlSpec, ModeKind, ModeSpec, TargetFrame, Toward, MAX_WN_PERIOD,
};
use allocation::Allocator;
use external::External;
use law::{Gains, Goal};
use modulation::Modulator;
use mpc::Mpc;
pub use mpc::{Law, MpcSpec};
use sensors::Sensors;

/// What the controller did over the run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ControlReport {
    /// Valve openings per thruster.
    pub pulses: Vec<u64>,
    /// Total on-time per thruster, s.
    pub on_time: Vec<f64>,
    /// The attitude error at the last tick of a `hold`, rad (0 if none).
    pub last_error: f64,
    /// Per `burn` mode, in order: the Δv given along its axis, m/s (as the controller counts
    /// it: the table's thrust over the current mass).
    pub burn_dv: Vec<f64>,
    /// The `external` law's exchanges.
    pub external: Option<external::ExternalReport>,
    /// Periods a solver left to its fallback: the allocation's simplex to Clarabel, the model
    /// predictive control to the PD law.
    pub fallbacks: u64,
    /// `law: mpc`: the periods its programme was solved (the others had zero duties shown
    /// optimal without the solver, or fell back).
    pub mpc_solves: u64,
}

pub struct Controller {
    spec: ControlSpec,
    gains: Gains,
    /// What the allocation believes: each thruster's torque, force and cost, body axes.
    nominal: Vec<Thruster>,
    allocator: Allocator,
    mpc: Option<Mpc>,
    modulator: Modulator,
    sensors: Sensors,
    failures: Vec<FailureSpec>,
    /// The valves the allocation has been told are stuck (off | on), and the torque of those
    /// stuck on, as it believes them.
    told: u64,
    stuck_on_torque_b: Vector3<f64>,
    duty: Vec<f64>,
    on: Vec<f64>,
    mode: Option<usize>,
    /// `slew`: the body's attitude in the reference frame when the mode began.
    slew_start: Option<UnitQuaternion<f64>>,
    /// `burn`: the most force the layout gives along the axis with no torque, N, and the Δv
    /// given so far, m/s.
    burn_force: f64,
    burn_done: f64,
    /// Per mode: a burn's most force along its axis, N (0 for other modes).
    burn_forces: Vec<f64>,
    /// TT at t = 0, Julian centuries since J2000 (NaN when the problem has no epoch).
    tt0: f64,
    /// The mode in force, for the time series.
    pub active: Option<ActiveMode>,
    pub report: ControlReport,
    /// The torque command held over the current period, N·m, body axes.
    pub torque_cmd: Vector3<f64>,
}

/// The allocation over `thrusters`, those in `excluded` left out (their columns zero: a valve
/// that delivers nothing and costs propellant is never chosen).
fn allocator_for(thrusters: &[Thruster], excluded: u64) -> Result<Allocator> {
    let keep = |i: usize| excluded & (1 << i) == 0;
    let torques: Vec<_> = thrusters
        .iter()
        .enumerate()
        .map(|(i, t)| {
            if keep(i) {
                t.torque_b
            } else {
                Vector3::zeros()
            }
        })
        .collect();
    let forces: Vec<_> = thrusters
        .iter()
        .enumerate()
        .map(|(i, t)| if keep(i) { t.force_b } else { Vector3::zeros() })
        .collect();
    // The cost of a unit of duty: propellant flow, or thrust where no Isp is given.
    let flow: Vec<_> = thrusters
        .iter()
        .map(|t| {
            if t.mdot > 0.0 {
                t.mdot
            } else {
                t.force_b.norm()
            }
        })
        .collect();
    Allocator::new(&torques, &forces, &flow).map_err(|e| match (e, excluded) {
        (Error::InvalidSpec { reason, .. }, x) if x != 0 => Error::invalid(
            "failures",
            format!("the thrusters left after the failures cannot be allocated: {reason}"),
        ),
        (e, _) => e,
    })
}

/// The most force along `axis_b` the layout gives with no torque, N (one allocation asked for
/// far more than that); an error naming mode `k` when it gives none.
fn most_force_along(
    allocator: &mut Allocator,
    thrusters: &[Thruster],
    axis_b: &Vector3<f64>,
    k: usize,
) -> Result<f64> {
    let most: f64 = thrusters.iter().map(|th| th.force_b.norm()).sum();
    let duty = allocator.solve_with_force(&Vector3::zeros(), &(axis_b * 10.0 * most))?;
    let f_b: Vector3<f64> = thrusters
        .iter()
        .zip(duty)
        .map(|(th, &u)| th.force_b * u)
        .sum();
    let along = f_b.dot(axis_b);
    if !(along > 1e-6 * most) {
        return Err(Error::invalid(
            format!("control.modes[{k}].axis_b"),
            "the thrusters cannot push along this axis without turning the body",
        ));
    }
    Ok(along)
}

impl Controller {
    /// `thrusters`: the real ones; `com_b`: the centre of mass the nominal table is taken about.
    /// `inertia_b`: the inertia at the start (the model predictive control's first model).
    /// `tt0_days`: TT at t = 0 as whole days and a fraction since J2000 (the epoch), if known.
    pub fn new(
        spec: &ControlSpec,
        thrusters: &[Thruster],
        com_b: &Vector3<f64>,
        failures: &[FailureSpec],
        inertia_b: &Matrix3<f64>,
        tt0_days: Option<[f64; 2]>,
    ) -> Result<Self> {
        let tt0 = tt0_days.map_or(f64::NAN, |[whole, fraction]| (whole + fraction) / 36_525.0);
        if let Some(k) = spec.modes.iter().position(|m| {
            m.toward == Toward::Sun && matches!(m.mode, ModeKind::Point | ModeKind::Burn)
        }) {
            if tt0.is_nan() {
                return Err(Error::invalid(
                    format!("control.modes[{k}].toward"),
                    "the Sun needs the epoch (the problem's earth_orientation)",
                ));
            }
        }
        let nominal: Vec<Thruster> = match &spec.nominal_thrusters {
            Some(table) => table
                .iter()
                .map(|t| Thruster::from_spec(t, com_b))
                .collect(),
            None => thrusters.to_vec(),
        };
        let n = thrusters.len();
        let gains = match (spec.kp, spec.kd) {
            (Some(kp), Some(kd)) => Gains::Explicit {
                kp: Vector3::from(kp),
                kd: Vector3::from(kd),
            },
            _ => Gains::Bandwidth {
                natural_frequency: spec.natural_frequency,
                damping: spec.damping,
            },
        };
        let mpc = match &spec.law {
            Law::Pd => None,
            Law::Mpc(m) => {
                let torques: Vec<_> = nominal.iter().map(|t| t.torque_b).collect();
                let forces: Vec<_> = nominal.iter().map(|t| t.force_b).collect();
                let flow: Vec<_> = nominal
                    .iter()
                    .map(|t| {
                        if t.mdot > 0.0 {
                            t.mdot
                        } else {
                            t.force_b.norm()
                        }
                    })
                    .collect();
                // The terminal cost is the PD loop's: explicit gains give each axis its own.
                let shape = match (spec.kp, spec.kd) {
                    (Some(kp), Some(kd)) => {
                        let d = inertia_b.diagonal();
                        mpc::Gains::explicit(kp, kd, [d.x, d.y, d.z])
                    }
                    _ => mpc::Gains::uniform(spec.natural_frequency, spec.damping),
                };
                Some(Mpc::new(
                    m,
                    &shape,
                    spec.period,
                    &torques,
                    &forces,
                    &flow,
                    inertia_b,
                )?)
            }
        };
        let mut allocator = allocator_for(&nominal, 0)?;
        // Every burn's push is known before the run: a burn the layout cannot give fails now.
        let mut burn_forces = vec![0.0; spec.modes.len()];
        for (k, m) in spec.modes.iter().enumerate() {
            if m.mode == ModeKind::Burn {
                burn_forces[k] =
                    most_force_along(&mut allocator, &nominal, &Vector3::from(m.axis_b), k)?;
            }
        }
        Ok(Controller {
            spec: spec.clone(),
            gains,
            allocator,
            mpc,
            nominal,
            burn_forces,
            tt0,
            modulator: Modulator::new(n, spec.min_on_time, spec.modulation),
            sensors: Sensors::new(&spec.sensors),
            failures: if spec.knows_failures {
                failures.to_vec()
            } else {
                Vec::new()
            },
            told: 0,
            stuck_on_torque_b: Vector3::zeros(),
            duty: vec![0.0; n],
            on: vec![0.0; n],
            mode: None,
            slew_start: None,
            burn_force: 0.0,
            burn_done: 0.0,
            active: None,
            report: ControlReport {
                pulses: vec![0; n],
                on_time: vec![0.0; n],
                last_error: 0.0,
                burn_dv: Vec::new(),
                external: None,
                fallbacks: 0,
                mpc_solves: 0,
            },
            torque_cmd: Vector3::zeros(),
        })
    }

    pub fn period(&self) -> f64 {
        self.spec.period
    }

    /// The on-times of the last tick, s.
    pub fn on_times(&self) -> &[f64] {
        &self.on
    }

    /// The `external` law's tick: the sensors (with their noise) to the flight software, its
    /// valve on-times back, checked against the minimum on-time.
    /// `b_b`: the geomagnetic field in body axes when the environment has one (the packet's
    /// magnetometer), else NaN.
    pub fn tick_external(
        &mut self,
        t: f64,
        span: f64,
        y: &[f64],
        b_b: Option<Vector3<f64>>,
        ext: &mut External,
        cancel: Option<&std::sync::atomic::AtomicBool>,
    ) -> Result<&[f64]> {
        let r = Vector3::new(y[0], y[1], y[2]);
        let v = Vector3::new(y[3], y[4], y[5]);
        let q_true = UnitQuaternion::from_quaternion(Quaternion::new(y[6], y[7], y[8], y[9]));
        let w_true = Vector3::new(y[10], y[11], y[12]);
        let (q, w) = self.sensors.measure(&q_true, &w_true);
        let current = self.spec.modes.iter().rposition(|m| m.start <= t);
        self.active = current.map(|k| ActiveMode {
            spec: self.spec.modes[k],
            slew_start: None,
            tt0: self.tt0,
        });
        let mode = self.active.map_or(f64::NAN, |a| a.index());
        let q = q.into_inner();
        let b = b_b.unwrap_or(Vector3::repeat(f64::NAN));
        let sensors: [f64; wire::SENSOR_FIELDS] = [
            t, q.w, q.i, q.j, q.k, w.x, w.y, w.z, r.x, r.y, r.z, v.x, v.y, v.z, b.x, b.y, b.z,
            y[13], mode,
        ];
        ext.exchange(t, self.spec.period, &sensors, &mut self.on, cancel)?;
        for (k, &o) in self.on.iter().enumerate() {
            if o > 0.0 && o < self.spec.min_on_time * (1.0 - 1e-12) {
                return Err(Error::IntegrationFailed {
                    t,
                    reason: format!("flight software: on_time[{k}] = {o} s is shorter than the minimum on-time {} s", self.spec.min_on_time),
                });
            }
        }
        let period = self.spec.period;
        self.torque_cmd = self
            .nominal
            .iter()
            .zip(&self.on)
            .map(|(th, &o)| th.torque_b * (o / period))
            .sum();
        let mut on = std::mem::take(&mut self.on);
        for o in &mut on {
            *o = o.min(span);
        }
        for (i, &o) in on.iter().enumerate() {
            if o > 0.0 {
                self.report.pulses[i] += 1;
                self.report.on_time[i] += o;
            }
        }
        self.on = on;
        self.report.external = Some(ext.report.clone());
        Ok(&self.on)
    }

    /// A burn begins: nothing given yet.
    fn begin_burn(&mut self, k: usize) -> Result<()> {
        self.burn_force = self.burn_forces[k];
        self.burn_done = 0.0;
        self.report.burn_dv.push(0.0);
        Ok(())
    }

    /// Tell the allocation of the failures that have happened by `t` (when it is to know).
    fn learn_failures(&mut self, t: f64) -> Result<()> {
        let (off, on) = failures::masks_at(&self.failures, t);
        if off | on != self.told {
            self.told = off | on;
            self.allocator = allocator_for(&self.nominal, self.told)?;
            self.stuck_on_torque_b = self
                .nominal
                .iter()
                .enumerate()
                .filter(|(i, _)| on & (1 << i) != 0)
                .map(|(_, th)| th.torque_b)
                .sum();
        }
        Ok(())
    }

    /// On-times, s, of every thruster for the period that starts at `t` and lasts `span` (the
    /// control period, or what is left of the run), from the state (r_eci, v_eci, q_eci_from_b,
    /// ω_b) there; `inertia_b` is the inertia at the current mass.
    pub fn tick(
        &mut self,
        t: f64,
        span: f64,
        y: &[f64],
        inertia_b: &Matrix3<f64>,
    ) -> Result<&[f64]> {
        let current = self.spec.modes.iter().rposition(|m| m.start <= t);
        if current != self.mode {
            self.modulator.reset();
            self.mode = current;
            self.slew_start = None;
            if let Some(k) = current {
                if self.spec.modes[k].mode == ModeKind::Burn {
                    self.begin_burn(k)?;
                }
            }
        }
        let Some(k) = current else {
            self.on.fill(0.0);
            self.torque_cmd = Vector3::zeros();
            self.active = None;
            return Ok(&self.on);
        };
        self.learn_failures(t)?;
        let r = Vector3::new(y[0], y[1], y[2]);
        let v = Vector3::new(y[3], y[4], y[5]);
        let q_true = UnitQuaternion::from_quaternion(Quaternion::new(y[6], y[7], y[8], y[9]));
        let w_true = Vector3::new(y[10], y[11], y[12]);
        // The law sees what the sensors give; the time series' error is the true one.
        let (q, w) = self.sensors.measure(&q_true, &w_true);
        let m = self.spec.modes[k];
        let m = &m;
        if m.mode == ModeKind::Slew && self.slew_start.is_none() {
            self.slew_start = Some(reference_frame(m, &r, &v).0.inverse() * q);
        }
        let active = ActiveMode {
            spec: *m,
            slew_start: self.slew_start,
            tt0: self.tt0,
        };
        self.active = Some(active);
        let goal = active.goal(t, &r, &v, &q);
        let (tau, _) = law::command(&goal, &self.gains, inertia_b, &q, &w);
        self.torque_cmd = tau;
        if m.mode != ModeKind::Detumble {
            self.report.last_error = active.error(t, &r, &v, &q_true);
        }
        // A burn pushes once the axis is on the direction, no harder than the layout can
        // without turning the body, and no longer than the Δv asks.
        let axis_b = Vector3::from(m.axis_b);
        let mass = y[13];
        let mut force_b = Vector3::zeros();
        if m.mode == ModeKind::Burn
            && self.burn_done < m.dv
            && active.error(t, &r, &v, &q) <= m.align
        {
            force_b = axis_b * self.burn_force.min((m.dv - self.burn_done) * mass / span);
        }
        // MPC: its first period's duties, or (should it fail) the PD law's allocation.
        let mpc_torque = match self.mpc.as_mut() {
            Some(mpc) if force_b == Vector3::zeros() => mpc.tick(
                &active,
                &goal,
                t,
                &r,
                &v,
                &q,
                &w,
                inertia_b,
                self.modulator.owed(),
                &mut self.duty,
            ),
            _ => None,
        };
        if let Some(torque) = mpc_torque {
            self.torque_cmd = torque;
        } else {
            let duty = self
                .allocator
                .solve_with_force(&(tau - self.stuck_on_torque_b), &force_b)
                .map_err(|e| match e {
                    Error::IntegrationFailed { reason, .. } => {
                        Error::IntegrationFailed { t, reason }
                    }
                    other => other,
                })?;
            self.duty.copy_from_slice(duty);
        }
        self.report.fallbacks =
            self.allocator.fallbacks + self.mpc.as_ref().map_or(0, |m| m.fallbacks);
        self.report.mpc_solves = self.mpc.as_ref().map_or(0, |m| m.solves);
        self.modulator
            .on_times(&self.duty, self.spec.period, &mut self.on);
        for o in &mut self.on {
            *o = o.min(span); // the run ends mid-pulse
        }
        if m.mode == ModeKind::Burn {
            let impulse_b: Vector3<f64> = self
                .nominal
                .iter()
                .zip(&self.on)
                .map(|(th, &o)| th.force_b * o)
                .sum();
            self.burn_done += impulse_b.dot(&axis_b) / mass;
            if let Some(last) = self.report.burn_dv.last_mut() {
                *last = self.burn_done;
            }
        }
        for (i, &o) in self.on.iter().enumerate() {
            if o > 0.0 {
                self.report.pulses[i] += 1;
                self.report.on_time[i] += o;
            }
        }
        Ok(&self.on)
    }
}

/// The reference frame's attitude and rate in ECI.
fn reference_frame(
    m: &ModeSpec,
    r: &Vector3<f64>,
    v: &Vector3<f64>,
) -> (UnitQuaternion<f64>, Vector3<f64>) {
    match m.reference {
        TargetFrame::Eci => (UnitQuaternion::identity(), Vector3::zeros()),
        TargetFrame::Lvlh => {
            let dcm_eci_from_lvlh = dcm_lvlh_from_eci(r, v).transpose();
            (
                crate::attitude::quat_from_dcm(&dcm_eci_from_lvlh),
                r.cross(v) / r.norm_squared(),
            )
        }
    }
}

/// A mode in force: what it aims at any time, for the law and for the time series.
#[derive(Debug, Clone, Copy)]
pub struct ActiveMode {
    pub spec: ModeSpec,
    slew_start: Option<UnitQuaternion<f64>>,
    /// TT at t = 0, Julian centuries since J2000 (NaN without an epoch): for the Sun.
    tt0: f64,
}

impl ActiveMode {
    /// 0 detumble, 1 hold, 2 slew (the time series' `mode` column).
    pub fn index(&self) -> f64 {
        match self.spec.mode {
            ModeKind::Detumble => 0.0,
            ModeKind::Hold => 1.0,
            ModeKind::Slew => 2.0,
            ModeKind::Point => 3.0,
            ModeKind::Burn => 4.0,
        }
    }

    /// What the law aims at, at `t`, for the state (r, v, q) there.
    pub fn goal(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q_eci_from_b: &UnitQuaternion<f64>,
    ) -> Goal {
        let m = &self.spec;
        let [qw, qx, qy, qz] = m.q_ref_from_target;
        let q_ref_from_target = UnitQuaternion::from_quaternion(Quaternion::new(qw, qx, qy, qz));
        let (q_eci_from_ref, omega_ref_eci) = reference_frame(m, r, v);
        match m.mode {
            ModeKind::Detumble => Goal::Detumble,
            ModeKind::Hold => Goal::Hold {
                q_eci_from_target: q_eci_from_ref * q_ref_from_target,
                omega_target_eci: omega_ref_eci,
            },
            ModeKind::Point | ModeKind::Burn => {
                // The attitude nearest the present one with the axis on the direction: the
                // shortest rotation that takes one to the other. The direction turns with the
                // orbit (velocity, nadir) or stays (inertial); its rate is fed forward.
                let (d, omega_d) = match m.toward {
                    Toward::Inertial => (Vector3::from(m.direction_eci), Vector3::zeros()),
                    Toward::Velocity => (v.normalize(), r.cross(v) / r.norm_squared()),
                    Toward::AntiVelocity => (-v.normalize(), r.cross(v) / r.norm_squared()),
                    Toward::Nadir => (-r.normalize(), r.cross(v) / r.norm_squared()),
                    Toward::Zenith => (r.normalize(), r.cross(v) / r.norm_squared()),
                    // The Sun turns a degree a day: its rate is not worth feeding forward.
                    Toward::Sun => {
                        let (u, distance) = sun::sun_gcrf(self.tt0 + t / (86_400.0 * 36_525.0));
                        ((u * distance - r).normalize(), Vector3::zeros())
                    }
                };
                let axis_eci = q_eci_from_b.transform_vector(&Vector3::from(m.axis_b));
                let turn = UnitQuaternion::rotation_between(&axis_eci, &d).unwrap_or_else(|| {
                    // Exactly opposite: a half turn about any perpendicular.
                    let other = if axis_eci.x.abs() < 0.9 {
                        Vector3::x()
                    } else {
                        Vector3::y()
                    };
                    UnitQuaternion::from_axis_angle(
                        &nalgebra::Unit::new_normalize(axis_eci.cross(&other)),
                        std::f64::consts::PI,
                    )
                });
                Goal::Hold {
                    q_eci_from_target: turn * q_eci_from_b,
                    omega_target_eci: omega_d,
                }
            }
            ModeKind::Slew => {
                let start = self.slew_start.unwrap_or(q_ref_from_target);
                // One rotation about a fixed axis from the start to the target, taken at the
                // rate limit: the reference is where that rotation has got to.
                let delta = start.inverse() * q_ref_from_target;
                let (axis, total) = match delta.axis_angle() {
                    Some((axis, angle)) => (axis.into_inner(), angle),
                    None => (Vector3::x(), 0.0),
                };
                let done = (m.max_rate * (t - m.start)).clamp(0.0, total);
                let q_ref = start * UnitQuaternion::from_scaled_axis(axis * done);
                let turning = if done < total { m.max_rate } else { 0.0 };
                let q_eci_from_target = q_eci_from_ref * q_ref;
                Goal::Hold {
                    q_eci_from_target,
                    omega_target_eci: omega_ref_eci
                        + q_eci_from_target.transform_vector(&(axis * turning)),
                }
            }
        }
    }

    /// The attitude error (rad; NaN while detumbling) and the rate error (rad/s: the body rate
    /// less the target's, all of it while detumbling) at `t`, for the time series.
    pub fn errors(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q_eci_from_b: &UnitQuaternion<f64>,
        omega_b: &Vector3<f64>,
    ) -> (f64, f64) {
        let goal = self.goal(t, r, v, q_eci_from_b);
        let rate = law::error_state(&goal, q_eci_from_b, omega_b).1.norm();
        let attitude = match goal {
            Goal::Detumble => f64::NAN,
            Goal::Hold {
                q_eci_from_target, ..
            } => (q_eci_from_target.inverse() * q_eci_from_b).angle(),
        };
        (attitude, rate)
    }

    /// The attitude error at `t`, rad (NaN while detumbling: there is no target).
    pub fn error(
        &self,
        t: f64,
        r: &Vector3<f64>,
        v: &Vector3<f64>,
        q_eci_from_b: &UnitQuaternion<f64>,
    ) -> f64 {
        self.errors(t, r, v, q_eci_from_b, &Vector3::zeros()).0
    }
}

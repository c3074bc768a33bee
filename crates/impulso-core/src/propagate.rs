//! Piecewise propagation: the run is cut at every thruster edge, each segment integrated with
//! a smooth right-hand side, and the solution sampled at `output_step` by dense output.
//!
//! The model is chosen once per run: [`propagate`] picks the gravity field, the inertia's shape
//! and the gravity-gradient switch, and calls a loop monomorphised for them, whose stepper
//! inlines the right-hand side. Within the run each segment takes the coasting (13 states) or
//! the firing (18 states) system.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use nalgebra::{Matrix3, Vector3};

use crate::actuators::failures;
use crate::actuators::ramps::Valves;
use crate::actuators::thrusters::{
    segments, total_impulse, Loads, Segment, Thruster, MAX_THRUSTERS,
};
use crate::control::external::External;
use crate::control::{ActiveMode, ControlReport, Controller};
use crate::dynamics::coupled::{Body, Burn, Coast, N_BURN, N_COAST};
use crate::dynamics::gravity::{Gravity, PointMass, Zonal, J2};
use crate::dynamics::inertia::{Diagonal, Full, Inertia};
use crate::dynamics::model::Model;
use crate::dynamics::thesis_linear::{self, ThesisLinear};
use crate::environment::earth_orientation::EarthOrientation;
use crate::environment::geodetic::geodetic_from_itrf;
use crate::environment::perturbations::{Environment, Perturbations};
use crate::error::{Error, Result};
use crate::integrators::{DenseStep, Integrator, Settings, Stats, Wake};
use crate::output::{Sample, Table};
use crate::spec::{AttitudeModel, Method, Problem};

/// Progress is reported each time the run advances this fraction of its duration.
const PROGRESS_QUANTUM: f64 = 0.005;

/// The caller's handles on a running propagation.
#[derive(Default)]
pub struct Control<'a> {
    /// Raised by another thread to stop the run with `Error::Cancelled`.
    pub cancel: Option<&'a AtomicBool>,
    /// Called with the fraction done (0..=1), at most a few hundred times per run.
    pub progress: Option<&'a mut dyn FnMut(f64)>,
}

#[derive(Debug, Clone)]
pub struct Output {
    pub table: Table,
    pub method: Method,
    pub stats: Stats,
    pub wall_time: f64,
    /// ∫|F|/m dt, m/s.
    pub delta_v: f64,
    /// ∫ a_thrust dt in ECI, m/s.
    pub delta_v_eci: Vector3<f64>,
    /// Σ thrust × firing time within the run, N·s.
    pub impulse: f64,
    pub propellant: f64,
    /// What the attitude controller did, when the problem has one.
    pub control: Option<ControlReport>,
    /// With `end_at_reentry`: the time the vehicle went below `min_altitude`, s (the rows stop there).
    pub reentry: Option<f64>,
}

/// Propagates a problem: validates it, then runs the model it names.
pub fn propagate(p: &Problem, ctl: &mut Control) -> Result<Output> {
    p.validate()?;
    if p.thrusters.len() > MAX_THRUSTERS {
        return Err(Error::invalid(
            "thrusters",
            format!("at most {MAX_THRUSTERS} thrusters"),
        ));
    }
    match p.model {
        AttitudeModel::Nonlinear | AttitudeModel::None => coupled(p, ctl),
        AttitudeModel::ThesisLinear => {
            run_model::<{ thesis_linear::N }, _>(p, ThesisLinear::new(p)?, ctl)
        }
    }
}

/// Output times `k·output_step`, the last one landing exactly on `duration`.
pub fn output_times(duration: f64, output_step: f64) -> Vec<f64> {
    let n = (duration / output_step + 1e-9).floor() as usize;
    let mut times: Vec<f64> = (0..=n).map(|k| k as f64 * output_step).collect();
    // The last row lands on `duration`; the first stays at 0 however short the run.
    if n > 0 && (times[n] - duration).abs() <= 1e-9 * output_step {
        times[n] = duration;
    } else if duration > times[n] {
        times.push(duration);
    }
    times
}

/// The times a caller chose (validated: ascending, within the run), the last one `duration`.
fn chosen_times(given: &[f64], duration: f64) -> Vec<f64> {
    let mut times = given.to_vec();
    if times.last() != Some(&duration) {
        times.push(duration);
    }
    times
}

/// The output table, progress and cancel: what the propagation shows its caller, behind the
/// integrator's wake time so that the step loop holds none of it.
pub(crate) struct Recorder<'c, 'a> {
    pub(crate) table: Table,
    times: Vec<f64>,
    next: usize,
    mu: f64,
    body_radius: f64,
    duration: f64,
    next_progress: f64,
    ctl: &'c mut Control<'a>,
    /// Under `control`: the torque command and the mode in force, for the control columns.
    control_row: Option<(Vector3<f64>, Option<ActiveMode>)>,
    /// For the geodetic columns.
    earth: Option<EarthOrientation>,
    /// The real environment, for its columns (eclipse, density, B, the forces).
    env: Option<&'c Environment>,
    env_row: Vec<f64>,
}

impl<'c, 'a> Recorder<'c, 'a> {
    pub(crate) fn new(
        p: &Problem,
        ctl: &'c mut Control<'a>,
        env: Option<&'c Environment>,
    ) -> Result<Self> {
        let times = match &p.output_times {
            Some(given) => chosen_times(given, p.duration),
            None => output_times(p.duration, p.output_step),
        };
        let earth = p
            .earth_orientation
            .as_ref()
            .map(|e| EarthOrientation::new(e, p.duration))
            .transpose()?;
        let mut table = Table::with_capacity(times.len());
        if let Some(e) = env {
            table = table.with_environment(e.column_names(), times.len());
        }
        Ok(Recorder {
            table,
            times,
            next: 0,
            mu: p.body.mu,
            body_radius: p.body.radius,
            duration: p.duration,
            next_progress: PROGRESS_QUANTUM,
            ctl,
            control_row: None,
            earth,
            env,
            env_row: Vec::new(),
        })
    }

    fn push(&mut self, t: f64, s: &Sample, mask: u64) {
        let geodetic = match &self.earth {
            Some(earth) => geodetic_from_itrf(&(earth.at(t).dcm_itrf_from_gcrf * s.r_eci)),
            None => (f64::NAN, f64::NAN, f64::NAN),
        };
        self.table
            .push(t, s, mask, self.mu, self.body_radius, geodetic);
        if let Some(env) = self.env {
            let q = s.q_eci_from_b;
            env.row(
                t,
                &s.r_eci,
                &s.v_eci,
                &[q.w, q.i, q.j, q.k],
                s.mass,
                &mut self.env_row,
            );
            self.table.push_environment(&self.env_row);
        }
        if let Some((torque, active)) = &self.control_row {
            let (error, mode, rate) = match active {
                Some(a) => {
                    let (attitude, rate) =
                        a.errors(t, &s.r_eci, &s.v_eci, &s.q_eci_from_b, &s.omega_b);
                    (attitude.to_degrees(), a.index(), rate.to_degrees())
                }
                None => (f64::NAN, f64::NAN, f64::NAN),
            };
            self.table
                .push_control([torque.x, torque.y, torque.z, error, mode, rate]);
        }
    }

    /// The time of the next row (infinity when all are out).
    pub(crate) fn next_row(&self) -> f64 {
        self.times.get(self.next).copied().unwrap_or(f64::INFINITY)
    }

    /// The next time anything is due: a row or a progress report.
    fn wake_at(&self) -> f64 {
        let row = self.times.get(self.next).copied().unwrap_or(f64::INFINITY);
        row.min(self.next_progress * self.duration)
    }

    /// Rows exactly at a segment's start belong to its thruster state.
    pub(crate) fn rows_at_start(&mut self, seg: &Segment, sample: impl Fn() -> Sample) {
        while self.next < self.times.len() && self.times[self.next] <= seg.t0 {
            let s = sample();
            self.push(self.times[self.next], &s, seg.mask);
            self.next += 1;
        }
    }

    /// An observed step: its rows, the cancel flag, progress; returns the next wake time.
    pub(crate) fn observe<const N: usize>(
        &mut self,
        step: &DenseStep<N>,
        seg: &Segment,
        is_last: bool,
        sample: impl Fn(&[f64; N]) -> Sample,
    ) -> Result<f64> {
        self.observe_from(step, 0.0, step.t1(), seg, is_last, sample)
    }

    /// [`observe`](Self::observe) of a step of a system whose time 0 is the run's `origin`
    /// (a ramp, `Coupled::piece`), ending at the run's time `t1`.
    pub(crate) fn observe_from<const N: usize>(
        &mut self,
        step: &DenseStep<N>,
        origin: f64,
        t1: f64,
        seg: &Segment,
        is_last: bool,
        sample: impl Fn(&[f64; N]) -> Sample,
    ) -> Result<f64> {
        let mut scratch = [0.0; N];
        // A row on the segment end waits for the next segment (whose thruster state it has),
        // except at the very end of the run.
        while self.next < self.times.len() {
            let t = self.times[self.next];
            if t > t1 || (t == seg.t1 && !is_last) {
                break;
            }
            let s = if t == t1 {
                sample(step.y1())
            } else {
                step.eval(t - origin, &mut scratch);
                sample(&scratch)
            };
            self.push(t, &s, seg.mask);
            self.next += 1;
        }
        self.check_cancel(t1)?;
        let frac = t1 / self.duration;
        if frac >= self.next_progress {
            if let Some(cb) = self.ctl.progress.as_mut() {
                cb(frac.min(1.0));
            }
            self.next_progress =
                (frac / PROGRESS_QUANTUM).floor() * PROGRESS_QUANTUM + PROGRESS_QUANTUM;
        }
        Ok(self.wake_at())
    }

    pub(crate) fn check_cancel(&self, t: f64) -> Result<()> {
        match self.ctl.cancel {
            Some(flag) if flag.load(Ordering::Relaxed) => Err(Error::Cancelled { t }),
            _ => Ok(()),
        }
    }
}

fn settings<const N: usize>(p: &Problem, rtol: f64, scales: &[f64; N]) -> Settings<N> {
    let mut atol = [0.0; N];
    for k in 0..N {
        atol[k] = rtol * scales[k];
    }
    Settings {
        method: p.integrator.method,
        step: p.integrator.step,
        rtol,
        atol,
        max_step: p.integrator.max_step,
        max_steps: p.integrator.max_steps,
    }
}

fn rtol_of(p: &Problem) -> f64 {
    match p.integrator.method {
        Method::Rk4 => 0.0,
        _ => p.integrator.rtol,
    }
}

pub(crate) fn thrusters_of(p: &Problem) -> Vec<Thruster> {
    let com_b = Vector3::from(p.com_b);
    p.thrusters
        .iter()
        .map(|t| Thruster::from_spec(t, &com_b))
        .collect()
}

/// The coupled model: pick the field, the inertia and the gravity-gradient switch once.
fn coupled(p: &Problem, ctl: &mut Control) -> Result<Output> {
    let inertia0 = Matrix3::from(p.inertia_b).transpose();
    let diagonal = (0..3).all(|i| (0..3).all(|j| i == j || inertia0[(i, j)] == 0.0));
    let (mu, radius) = (p.body.mu, p.body.radius);
    let mut j = [0.0; 5];
    for (d, s) in j.iter_mut().zip(&p.body.j) {
        *d = *s;
    }
    if let Some(spec) = &p.environment {
        // The real environment: J2 in closed form about the z axis (the field's own, or the
        // zonal J2) at every stage, the environment adding the rest (for a field, J2 about the
        // true pole less that); otherwise the zonal recursion or the point mass.
        let env = Environment::new(spec, p)?;
        return match env.field_j2() {
            Some((mu, radius, j2)) => {
                with_environment(p, ctl, J2::new(mu, radius, j2), inertia0, diagonal, &env)
            }
            None if p.zonal_degree == 2 => {
                with_environment(p, ctl, J2::new(mu, radius, j[0]), inertia0, diagonal, &env)
            }
            None => {
                let gravity = Zonal {
                    mu,
                    radius,
                    j,
                    degree: p.zonal_degree,
                };
                with_environment(p, ctl, gravity, inertia0, diagonal, &env)
            }
        };
    }
    if diagonal {
        let inertia = Diagonal::new([inertia0[(0, 0)], inertia0[(1, 1)], inertia0[(2, 2)]])?;
        match p.zonal_degree {
            0 | 1 => with_gradient(p, ctl, PointMass { mu }, inertia, ()),
            2 => with_gradient(p, ctl, J2::new(mu, radius, j[0]), inertia, ()),
            degree => with_gradient(
                p,
                ctl,
                Zonal {
                    mu,
                    radius,
                    j,
                    degree,
                },
                inertia,
                (),
            ),
        }
    } else {
        // Products of inertia are rare: one general path serves every field.
        with_gradient(
            p,
            ctl,
            Zonal {
                mu,
                radius,
                j,
                degree: p.zonal_degree,
            },
            Full::new(inertia0)?,
            (),
        )
    }
}

/// The environment a recorder reports (none for `()`).
trait Reported: Perturbations {
    fn environment(&self) -> Option<&Environment>;
}

impl Reported for () {
    fn environment(&self) -> Option<&Environment> {
        None
    }
}

impl Reported for &Environment {
    fn environment(&self) -> Option<&Environment> {
        Some(self)
    }
}

/// One path per inertia shape under the real environment.
fn with_environment<G: Gravity>(
    p: &Problem,
    ctl: &mut Control,
    gravity: G,
    inertia0: Matrix3<f64>,
    diagonal: bool,
    env: &Environment,
) -> Result<Output> {
    if diagonal {
        let inertia = Diagonal::new([inertia0[(0, 0)], inertia0[(1, 1)], inertia0[(2, 2)]])?;
        with_gradient(p, ctl, gravity, inertia, env)
    } else {
        with_gradient(p, ctl, gravity, Full::new(inertia0)?, env)
    }
}

fn with_gradient<G: Gravity, I: Inertia, P: Reported>(
    p: &Problem,
    ctl: &mut Control,
    gravity: G,
    inertia: I,
    env: P,
) -> Result<Output> {
    let body = body_of(p, gravity, inertia, env);
    if p.gravity_gradient {
        run_coupled::<G, I, P, true>(p, body, ctl)
    } else {
        run_coupled::<G, I, P, false>(p, body, ctl)
    }
}

/// The reference model's body for a problem: its field, inertia and environment, its checks.
pub(crate) fn body_of<G: Gravity, I: Inertia, P: Perturbations>(
    p: &Problem,
    gravity: G,
    inertia: I,
    env: P,
) -> Body<G, I, P> {
    let r0 = Vector3::from(p.r_eci);
    let min_radius = p.body.radius + p.min_altitude;
    Body {
        gravity,
        inertia,
        env,
        attitude_held: p.model == AttitudeModel::None,
        mu3: 3.0 * p.body.mu,
        min_radius_sq: min_radius * min_radius,
        body_radius: p.body.radius,
        omega_floor: Vector3::from(p.v_eci).norm() / r0.norm(),
    }
}

/// The reference model's initial state (18 components: the quaternion normalised, the mass, no Δv).
pub(crate) fn initial_state(p: &Problem) -> [f64; N_BURN] {
    let mut y = [0.0; N_BURN];
    y[0..3].copy_from_slice(&p.r_eci);
    y[3..6].copy_from_slice(&p.v_eci);
    let qn = p.q_eci_from_b.iter().map(|x| x * x).sum::<f64>().sqrt();
    for k in 0..4 {
        y[6 + k] = p.q_eci_from_b[k] / qn;
    }
    y[10..13].copy_from_slice(&p.omega_b);
    y[13] = p.mass;
    y
}

/// One propagation of the reference model: both systems' integrators, the full state, and what
/// is recorded, advanced segment by segment.
struct Coupled<'c, 'a, G: Gravity, I: Inertia, P: Perturbations, const GG: bool> {
    p: &'c Problem,
    body: Body<G, I, P>,
    thrusters: Vec<Thruster>,
    coast_int: Integrator<N_COAST>,
    burn_int: Integrator<N_BURN>,
    /// The adaptive step size, handed from one system to the other across edges.
    h: Option<f64>,
    wake: Wake,
    rec: Recorder<'c, 'a>,
    y: [f64; N_BURN],
    /// Σ thrust × time of the segments run, N·s.
    impulse: f64,
    /// The valves' throttles when they ramp (None: instant valves).
    valves: Option<Valves>,
    /// ∫ torque dt and ∫ force dt of the thrusters since `given_from` (body axes): what a
    /// control period was given.
    given: [f64; 6],
    reentry: Option<f64>,
}

impl<'c, 'a, G: Gravity, I: Inertia, P: Perturbations, const GG: bool>
    Coupled<'c, 'a, G, I, P, GG>
{
    fn new(
        p: &'c Problem,
        body: Body<G, I, P>,
        ctl: &'c mut Control<'a>,
        env: Option<&'c Environment>,
    ) -> Result<Self> {
        let rtol = rtol_of(p);
        let y = initial_state(p);
        let rec = Recorder::new(p, ctl, env)?;
        let wake = Wake::at(rec.wake_at());
        Ok(Coupled {
            p,
            body,
            thrusters: thrusters_of(p),
            // The coupled systems weigh their errors by blocks (`coupled`): atol is not read.
            coast_int: Integrator::new(settings(p, rtol, &[1.0; N_COAST])),
            burn_int: Integrator::new(settings(p, rtol, &[1.0; N_BURN])),
            h: None,
            wake,
            rec,
            y,
            impulse: 0.0,
            valves: (!p.valves.is_instant()).then(|| Valves::new(p.valves, p.thrusters.len())),
            given: [0.0; 6],
            reentry: None,
        })
    }

    /// Integrate one segment with the system its thrusters call for.
    /// A commanded segment: as it is, or through the valves' ramps cut into linear pieces.
    fn advance(&mut self, seg: &Segment, is_last: bool) -> Result<()> {
        let Some(mut valves) = self.valves.take() else {
            return self.segment(seg, is_last);
        };
        let result = valves.run(seg.t0, seg.t1, seg.mask, |a, b, level, slope| {
            self.piece(a, b, level, slope, is_last && b >= seg.t1)
        });
        self.valves = Some(valves);
        result
    }

    /// One stretch of ramping valves: throttles `level` at `a`, changing at `slope` per second.
    fn piece(&mut self, a: f64, b: f64, level: &[f64], slope: &[f64], is_last: bool) -> Result<()> {
        let mask = level
            .iter()
            .zip(slope)
            .enumerate()
            .fold(
                0u64,
                |m, (i, (&l, &s))| if l > 0.0 || s > 0.0 { m | (1 << i) } else { m },
            );
        let seg = Segment { t0: a, t1: b, mask };
        if mask == 0 {
            return self.segment(&seg, is_last);
        }
        let loads = Loads::weighted(&self.thrusters, level);
        let rates = Loads::weighted(&self.thrusters, slope);
        self.impulse += (loads.thrust_sum + 0.5 * rates.thrust_sum * (b - a)) * (b - a);
        give(
            &mut self.given,
            &(loads.torque_b + rates.torque_b * (0.5 * (b - a))),
            &(loads.force_b + rates.force_b * (0.5 * (b - a))),
            b - a,
        );
        let Coupled {
            p,
            body,
            burn_int,
            h,
            rec,
            y,
            ..
        } = self;
        let sys = Burn::<G, I, P, GG>::ramped(
            *body,
            &loads,
            &rates,
            a,
            y[13],
            p.mass,
            p.inertia_scales_with_mass,
        );
        rec.rows_at_start(&seg, || sys.sample(y));
        burn_int.set_next_step(*h);
        // In the ramp's own time, from 0 (coupled.rs, `Burn::t_offset`), every step shown: a
        // stretch of ramp takes few steps.
        let len = b - a;
        let mut every = Wake::at(f64::NEG_INFINITY);
        let seen_fast = burn_int.stats().fast_turn.is_some();
        let result = burn_int.integrate(&sys, 0.0, y, len, &mut every, |step| {
            let t1 = if step.t1() == len { b } else { a + step.t1() };
            rec.observe_from(step, a, t1, &seg, is_last, |y| sys.sample(y))
                .map(|_| f64::NEG_INFINITY)
        });
        if !seen_fast {
            burn_int.offset_fast_turn(a);
        }
        result.map_err(|e| later_by(e, a))?;
        *h = burn_int.next_step();
        Ok(())
    }

    fn segment(&mut self, seg: &Segment, is_last: bool) -> Result<()> {
        let Coupled {
            p,
            body,
            coast_int,
            burn_int,
            h,
            wake,
            rec,
            y,
            ..
        } = self;
        if seg.mask == 0 {
            let sys = Coast::<G, I, P, GG>::new(*body, y[13], p.mass, p.inertia_scales_with_mass);
            let mut yc = [0.0; N_COAST];
            yc.copy_from_slice(&y[..N_COAST]);
            rec.rows_at_start(seg, || sys.sample(&yc));
            coast_int.set_next_step(*h);
            let result = coast_int.integrate(&sys, seg.t0, &mut yc, seg.t1, wake, |step| {
                rec.observe(step, seg, is_last, |y| sys.sample(y))
            });
            y[..N_COAST].copy_from_slice(&yc);
            result?;
            *h = coast_int.next_step();
        } else {
            let loads = Loads::of(&self.thrusters, seg.mask);
            self.impulse += loads.thrust_sum * (seg.t1 - seg.t0);
            give(
                &mut self.given,
                &loads.torque_b,
                &loads.force_b,
                seg.t1 - seg.t0,
            );
            let sys =
                Burn::<G, I, P, GG>::new(*body, &loads, y[13], p.mass, p.inertia_scales_with_mass);
            rec.rows_at_start(seg, || sys.sample(y));
            burn_int.set_next_step(*h);
            burn_int.integrate(&sys, seg.t0, y, seg.t1, wake, |step| {
                rec.observe(step, seg, is_last, |y| sys.sample(y))
            })?;
            *h = burn_int.next_step();
        }
        Ok(())
    }

    fn finish(self, started: Instant, control: Option<ControlReport>) -> Result<Output> {
        self.rec.check_cancel(self.p.duration)?;
        debug_assert!(self.reentry.is_some() || self.rec.table.len() == self.rec.times.len());
        let (c, b) = (self.coast_int.stats(), self.burn_int.stats());
        let y = self.y;
        Ok(Output {
            table: self.rec.table,
            method: self.p.integrator.method,
            stats: c.merged(&b),
            wall_time: started.elapsed().as_secs_f64(),
            delta_v: y[17],
            delta_v_eci: Vector3::new(y[14], y[15], y[16]),
            impulse: self.impulse,
            propellant: self.p.mass - y[13],
            control,
            reentry: self.reentry,
        })
    }
}

fn run_coupled<G: Gravity, I: Inertia, P: Reported, const GG: bool>(
    p: &Problem,
    body: Body<G, I, P>,
    ctl: &mut Control,
) -> Result<Output> {
    let started = Instant::now();
    let segs = failures::apply(&p.failures, segments(&p.firings, p.duration));
    let env = body.env;
    let mut run = Coupled::<G, I, P, GG>::new(p, body, ctl, env.environment())?;
    match &p.control {
        None => {
            let last = segs.len() - 1;
            for (k, seg) in segs.iter().enumerate() {
                match run.advance(seg, k == last) {
                    Err(Error::Reentry { t, .. }) if p.end_at_reentry => {
                        run.reentry = Some(t);
                        break;
                    }
                    other => other?,
                }
            }
            run.finish(started, None)
        }
        Some(spec) => {
            let tt0 = p.earth_orientation.as_ref().map(|e| e.tt0_days);
            let mut controller = Controller::new(
                spec,
                &run.thrusters,
                &Vector3::from(p.com_b),
                &p.failures,
                &Matrix3::from(p.inertia_b).transpose(),
                tt0,
            )?;
            let rows = run.rec.times.len();
            run.rec.table = std::mem::take(&mut run.rec.table).with_control(rows);
            controlled(&mut run, &mut controller, &segs)?;
            let report = controller.report.clone();
            run.finish(started, Some(report))
        }
    }
}

/// An error of a system integrated in its own time, whose 0 is the run's `origin`, in the
/// run's time (a cancel is stamped with the run's time already, by the recorder).
fn later_by(e: Error, origin: f64) -> Error {
    match e {
        Error::IntegrationFailed { t, reason } => Error::IntegrationFailed {
            t: origin + t,
            reason,
        },
        Error::Reentry { t, altitude } => Error::Reentry {
            t: origin + t,
            altitude,
        },
        other => other,
    }
}

/// Adds `torque_b dt` and `force_b dt` to what the thrusters gave.
fn give(given: &mut [f64; 6], torque_b: &Vector3<f64>, force_b: &Vector3<f64>, dt: f64) {
    for k in 0..3 {
        given[k] += torque_b[k] * dt;
        given[3 + k] += force_b[k] * dt;
    }
}

/// The closed loop: a control period at a time, the valve edges of the period merged with the
/// scheduled firings' into the period's segments.
fn controlled<G: Gravity, I: Inertia, P: Reported, const GG: bool>(
    run: &mut Coupled<G, I, P, GG>,
    controller: &mut Controller,
    scheduled: &[Segment],
) -> Result<()> {
    let p = run.p;
    let period = controller.period();
    let periods = ((p.duration / period) - 1e-9).ceil().max(1.0);
    // Each period takes a step at least: more periods than steps allowed is a runaway already.
    if !(periods <= p.integrator.max_steps as f64) {
        return Err(Error::IntegrationFailed {
            t: 0.0,
            reason: format!(
                "runaway step count: {periods:.3e} control periods, more than the {} steps allowed",
                p.integrator.max_steps
            ),
        });
    }
    let periods = periods as u64;
    let inertia0 = Matrix3::from(p.inertia_b).transpose();
    let mut edges: Vec<f64> = Vec::with_capacity(p.thrusters.len() + 8);
    let mut on_until: Vec<f64> = vec![0.0; p.thrusters.len()];
    let mut s = 0usize; // the scheduled segment the period starts in
    let cancel = run.rec.ctl.cancel;
    let spec = p
        .control
        .as_ref()
        .expect("a controlled run has a control spec");
    let mut external = match &spec.external {
        Some(e) => Some(External::connect(
            e,
            spec.nominal_thrusters.as_deref().unwrap_or(&p.thrusters),
            period,
            spec.min_on_time,
            cancel,
        )?),
        None => None,
    };
    let mut given: Vec<[f64; 6]> = Vec::with_capacity(periods as usize);
    for k in 0..periods {
        let t0 = k as f64 * period;
        // A law's tick may cost more than the steps between the integrator's own checks.
        run.rec.check_cancel(t0)?;
        let t1 = if k + 1 == periods {
            p.duration
        } else {
            (k + 1) as f64 * period
        };
        run.given = [0.0; 6];
        let scale = if p.inertia_scales_with_mass {
            run.y[13] / p.mass
        } else {
            1.0
        };
        match external.as_mut() {
            Some(ext) => {
                let b_b = run
                    .body
                    .env
                    .environment()
                    .and_then(|e| e.b_body(t0, &run.y));
                controller.tick_external(t0, t1 - t0, &run.y, b_b, ext, cancel)?
            }
            None => controller.tick(t0, t1 - t0, &run.y, &(inertia0 * scale))?,
        };
        run.rec.control_row = Some((controller.torque_cmd, controller.active));
        edges.clear();
        edges.push(t0);
        for (until, &o) in on_until.iter_mut().zip(controller.on_times()) {
            *until = t0 + o;
            if o > 0.0 && *until < t1 {
                edges.push(*until);
            }
        }
        while s + 1 < scheduled.len() && scheduled[s].t1 <= t0 {
            s += 1;
        }
        let mut j = s;
        while j < scheduled.len() && scheduled[j].t0 < t1 {
            if scheduled[j].t0 > t0 {
                edges.push(scheduled[j].t0);
            }
            j += 1;
        }
        edges.push(t1);
        edges.sort_by(f64::total_cmp);
        edges.dedup_by(|b, a| *b - *a <= 8.0 * f64::EPSILON * b.abs().max(1.0));
        let n = edges.len();
        edges[n - 1] = t1;
        for w in 0..n - 1 {
            let (a, b) = (edges[w], edges[w + 1]);
            let mid = 0.5 * (a + b);
            let mut mask =
                on_until
                    .iter()
                    .enumerate()
                    .fold(0u64, |m, (i, &u)| if mid < u { m | (1 << i) } else { m });
            let mut i = s;
            while i < scheduled.len() && scheduled[i].t0 <= mid {
                if mid < scheduled[i].t1 {
                    mask |= scheduled[i].mask;
                }
                i += 1;
            }
            // The valves as they are, not as they were told (the scheduled part already is).
            let mask = failures::delivered(&p.failures, mask, mid);
            run.advance(
                &Segment { t0: a, t1: b, mask },
                k + 1 == periods && w == n - 2,
            )?;
        }
        given.push(run.given.map(|x| x / (t1 - t0)));
    }
    run.rec.table.set_given(period, &given);
    if let Some(ext) = external.as_mut() {
        ext.close();
    }
    Ok(())
}

/// A model with one state layout throughout (the thesis's).
fn run_model<const N: usize, M: Model<N>>(
    p: &Problem,
    mut model: M,
    ctl: &mut Control,
) -> Result<Output> {
    let started = Instant::now();
    let thrusters = thrusters_of(p);
    let segs = failures::apply(&p.failures, segments(&p.firings, p.duration));
    let mut integrator = Integrator::<N>::new(settings(p, rtol_of(p), &model.scales(p)));
    let mut y = model.initial_state(p);
    let mut rec = Recorder::new(p, ctl, None)?;
    let mut wake = Wake::at(rec.wake_at());
    let last = segs.len() - 1;
    for (k, seg) in segs.iter().enumerate() {
        model.set_loads(Loads::of(&thrusters, seg.mask));
        rec.rows_at_start(seg, || model.sample(&y));
        let m = &model;
        integrator.integrate(m, seg.t0, &mut y, seg.t1, &mut wake, |step| {
            rec.observe(step, seg, k == last, |y| m.sample(y))
        })?;
    }
    rec.check_cancel(p.duration)?;
    debug_assert_eq!(rec.table.len(), rec.times.len());
    let (delta_v_eci, delta_v) = model.delta_v(&y);
    let mass_end = model.sample(&y).mass;
    Ok(Output {
        table: rec.table,
        method: p.integrator.method,
        stats: integrator.stats(),
        wall_time: started.elapsed().as_secs_f64(),
        delta_v,
        delta_v_eci,
        impulse: total_impulse(&thrusters, &segs),
        propellant: p.mass - mass_end,
        control: None,
        reentry: None,
    })
}

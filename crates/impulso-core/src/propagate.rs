//! Piecewise propagation: the run is cut at every thruster edge, each segment integrated with
//! a smooth right-hand side, and the solution sampled at `output_step` by dense output.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use nalgebra::Vector3;

use crate::dynamics::{self, Coupled};
use crate::error::{Error, Result};
use crate::integrators::{Integrator, Settings, Stats};
use crate::model::Model;
use crate::output::Table;
use crate::spec::{AttitudeModel, Method, Problem};
use crate::thesis_linear::{self, ThesisLinear};
use crate::thrusters::{segments, total_impulse, Loads, Thruster, MAX_THRUSTERS};

/// How often (accepted steps) the cancel flag is read.
const CANCEL_EVERY: u64 = 256;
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
}

/// Propagates a problem: validates it, then runs the model it names.
pub fn propagate(p: &Problem, ctl: &mut Control) -> Result<Output> {
    p.validate()?;
    if p.thrusters.len() > MAX_THRUSTERS {
        return Err(Error::invalid("thrusters", format!("at most {MAX_THRUSTERS} thrusters")));
    }
    match p.model {
        AttitudeModel::Nonlinear => run::<{ dynamics::N }, _>(p, Coupled::new(p), ctl),
        AttitudeModel::ThesisLinear => run::<{ thesis_linear::N }, _>(p, ThesisLinear::new(p), ctl),
    }
}

/// Output times `k·output_step`, the last one landing exactly on `duration`.
pub fn output_times(duration: f64, output_step: f64) -> Vec<f64> {
    let n = (duration / output_step + 1e-9).floor() as usize;
    let mut times: Vec<f64> = (0..=n).map(|k| k as f64 * output_step).collect();
    if (times[n] - duration).abs() <= 1e-9 * output_step {
        times[n] = duration;
    } else {
        times.push(duration);
    }
    times
}

fn run<const N: usize, M: Model<N>>(p: &Problem, mut model: M, ctl: &mut Control) -> Result<Output> {
    let started = Instant::now();
    let com_b = Vector3::from(p.com_b);
    let thrusters: Vec<Thruster> = p.thrusters.iter().map(|t| Thruster::from_spec(t, &com_b)).collect();
    let segs = segments(&p.firings, p.duration);
    let times = output_times(p.duration, p.output_step);

    let scales = model.scales(p);
    let rtol = match p.integrator.method {
        Method::Rk4 => 0.0,
        _ => p.integrator.rtol,
    };
    let mut atol = [0.0; N];
    for k in 0..N {
        atol[k] = rtol * scales[k];
    }
    let mut integrator = Integrator::<N>::new(Settings {
        method: p.integrator.method,
        step: p.integrator.step,
        rtol,
        atol,
        max_step: p.integrator.max_step,
        max_steps: p.integrator.max_steps,
    });

    let mu = p.body.mu;
    let body_radius = p.body.radius;
    let min_radius = body_radius + p.min_altitude;
    let min_radius_sq = min_radius * min_radius;
    let inv_duration = 1.0 / p.duration;
    let mut table = Table::with_capacity(times.len());
    let mut next = 0usize;
    let mut y = model.initial_state(p);
    let mut steps_seen = 0u64;
    let mut next_progress = PROGRESS_QUANTUM;
    let mut scratch = [0.0; N];
    let last = segs.len() - 1;

    for (k, seg) in segs.iter().enumerate() {
        model.set_loads(Loads::of(&thrusters, seg.mask));
        // Rows exactly at the segment start belong to this segment's thruster state.
        while next < times.len() && times[next] <= seg.t0 {
            table.push(times[next], &model.sample(&y), seg.mask, mu, body_radius);
            next += 1;
        }
        let is_last = k == last;
        let model_ref = &model;
        let table_ref = &mut table;
        let next_ref = &mut next;
        let progress = &mut ctl.progress;
        let cancel = ctl.cancel;
        integrator.integrate(model_ref, seg.t0, &mut y, seg.t1, |step| {
            let t1 = step.t1();
            let y1 = step.y1();
            // The integrator has checked y1 is finite. Compare squares: no root per step.
            if model_ref.radius_squared(y1) < min_radius_sq {
                return Err(Error::Reentry { t: t1, altitude: model_ref.radius_squared(y1).sqrt() - body_radius });
            }
            // Rows inside this step; a row on the segment end waits for the next segment
            // (whose thruster state it has), except at the very end of the run.
            while *next_ref < times.len() {
                let t = times[*next_ref];
                if t > t1 || (t == seg.t1 && !is_last) {
                    break;
                }
                let sample = if t == t1 {
                    model_ref.sample(y1)
                } else {
                    step.eval(t, &mut scratch);
                    model_ref.sample(&scratch)
                };
                table_ref.push(t, &sample, seg.mask, mu, body_radius);
                *next_ref += 1;
            }
            steps_seen += 1;
            if steps_seen % CANCEL_EVERY == 0 {
                if let Some(flag) = cancel {
                    if flag.load(Ordering::Relaxed) {
                        return Err(Error::Cancelled { t: t1 });
                    }
                }
            }
            let frac = t1 * inv_duration;
            if frac >= next_progress {
                if let Some(cb) = progress.as_mut() {
                    cb(frac.min(1.0));
                }
                next_progress = (frac / PROGRESS_QUANTUM).floor() * PROGRESS_QUANTUM + PROGRESS_QUANTUM;
            }
            Ok(())
        })?;
    }
    if let Some(flag) = ctl.cancel {
        if flag.load(Ordering::Relaxed) {
            return Err(Error::Cancelled { t: p.duration });
        }
    }
    debug_assert_eq!(table.len(), times.len());
    let (delta_v_eci, delta_v) = model.delta_v(&y);
    let mass_end = model.sample(&y).mass;
    Ok(Output {
        table,
        method: p.integrator.method,
        stats: integrator.stats(),
        wall_time: started.elapsed().as_secs_f64(),
        delta_v,
        delta_v_eci,
        impulse: total_impulse(&thrusters, &segs),
        propellant: p.mass - mass_end,
    })
}

//! Many problems at once, in parallel (Monte Carlo campaigns, comparisons).
//!
//! Problems of the common kind — RK4, the coupled nonlinear model with a point-mass or closed-form
//! J2 field, principal axes, open-loop firings, no real environment — run eight at a time in
//! vector lanes ([`lanes`], [`group`]); every other problem runs on the scalar path
//! ([`propagate`]). Both give the same [`Output`] (docs/campaigns.md, "The batch").

mod group;
mod lane;
mod lanes;
#[cfg(test)]
mod tests;

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::actuators::thrusters::MAX_THRUSTERS;
use crate::dynamics::gravity::{PointMass, J2};
use crate::error::{catch_panic, Error, Result};
use crate::propagate::{propagate, Control, Output};
use crate::spec::{AttitudeModel, Method, Problem};

pub use lanes::LANES;

/// The kinds of problem the lanes run: the field, and the gravity-gradient switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    PointMass { gradient: bool },
    J2 { gradient: bool },
}

const KINDS: [Kind; 4] = [
    Kind::PointMass { gradient: false },
    Kind::PointMass { gradient: true },
    Kind::J2 { gradient: false },
    Kind::J2 { gradient: true },
];

/// The lanes' kind of a problem, or None when it takes the scalar path: what the lanes do not
/// carry (an adaptive method, the zonal recursion, products of inertia, the real environment,
/// closed-loop control, valve ramps, the thesis's or the orbit-only model) or an invalid
/// problem (the scalar path gives its error).
pub fn kind_of(p: &Problem) -> Option<Kind> {
    let m = &p.inertia_b;
    let diagonal = (0..3).all(|i| (0..3).all(|j| i == j || m[i][j] == 0.0));
    let plain = p.model == AttitudeModel::Nonlinear
        && p.integrator.method == Method::Rk4
        && p.environment.is_none()
        && p.control.is_none()
        && p.valves.is_instant()
        && diagonal
        && p.thrusters.len() <= MAX_THRUSTERS;
    if !plain || p.validate().is_err() {
        return None;
    }
    let gradient = p.gravity_gradient;
    match p.zonal_degree {
        0 | 1 => Some(Kind::PointMass { gradient }),
        2 => Some(Kind::J2 { gradient }),
        _ => None,
    }
}

/// A problem on the scalar path, as `propagate_many` always ran it.
fn scalar(p: &Problem, cancel: Option<&AtomicBool>) -> Result<Output> {
    #[cfg(test)]
    tests::SCALAR_RUNS.with(|n| n.set(n.get() + 1));
    let mut ctl = Control {
        cancel,
        progress: None,
    };
    catch_panic(|| propagate(p, &mut ctl))
}

/// One piece of the batch's work: a problem on the scalar path, or problems of one kind in lanes.
enum Task {
    Scalar(usize),
    Lanes(Kind, Vec<usize>),
}

/// Problems per lane task: enough for each thread to take a few tasks, whole groups of eight,
/// and at most 16 problems a lane (a task's lanes empty one by one at its end).
fn task_size(n: usize, threads: usize) -> usize {
    let per = n.div_ceil(2 * threads.max(1));
    per.div_ceil(LANES).clamp(1, 16) * LANES
}

fn tasks(problems: &[Problem], threads: usize) -> Vec<Task> {
    let mut tasks = Vec::new();
    let mut groups: [Vec<usize>; 4] = Default::default();
    for (i, p) in problems.iter().enumerate() {
        match kind_of(p) {
            Some(kind) => {
                let g = KINDS.iter().position(|k| *k == kind).unwrap_or(0);
                groups[g].push(i);
            }
            None => tasks.push(Task::Scalar(i)),
        }
    }
    for (kind, members) in KINDS.iter().zip(groups) {
        // One problem alone fills no lanes: the scalar path is as fast.
        if members.len() == 1 {
            tasks.push(Task::Scalar(members[0]));
            continue;
        }
        let size = task_size(members.len(), threads);
        for chunk in members.chunks(size) {
            tasks.push(Task::Lanes(*kind, chunk.to_vec()));
        }
    }
    tasks
}

/// Runs one task; `report` is called once per problem finished.
fn run_task(
    task: &Task,
    problems: &[Problem],
    cancel: Option<&AtomicBool>,
    report: &(dyn Fn() + Sync),
) -> Vec<(usize, Result<Output>)> {
    let (kind, members) = match task {
        Task::Scalar(i) => {
            let out = scalar(&problems[*i], cancel);
            report();
            return vec![(*i, out)];
        }
        Task::Lanes(kind, members) => (*kind, members),
    };
    let mine: Vec<&Problem> = members.iter().map(|&i| &problems[i]).collect();
    let mut results: Vec<Option<Result<Output>>> = (0..mine.len()).map(|_| None).collect();
    {
        let mut done = |k: usize, out: Result<Output>| {
            if let Some(slot) = results.get_mut(k) {
                if slot.is_none() {
                    report();
                }
                *slot = Some(out);
            }
        };
        // A defect in the lanes must not take the batch down: what they did not finish runs
        // on the scalar path below.
        let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match kind {
            Kind::PointMass { gradient: false } => {
                group::run::<PointMass, false>(&mine, cancel, &mut done)
            }
            Kind::PointMass { gradient: true } => {
                group::run::<PointMass, true>(&mine, cancel, &mut done)
            }
            Kind::J2 { gradient: false } => group::run::<J2, false>(&mine, cancel, &mut done),
            Kind::J2 { gradient: true } => group::run::<J2, true>(&mine, cancel, &mut done),
        }));
    }
    members
        .iter()
        .zip(results)
        .map(|(&i, r)| {
            let out = r.unwrap_or_else(|| {
                let out = scalar(&problems[i], cancel);
                report();
                out
            });
            (i, out)
        })
        .collect()
}

/// Propagates every problem on the rayon pool; one result per problem, in order.
/// `on_done(n)` is called (from worker threads) each time a problem finishes, n = finished so far.
pub fn propagate_many(
    problems: &[Problem],
    cancel: Option<&AtomicBool>,
    on_done: &(dyn Fn(usize) + Sync),
) -> Vec<Result<Output>> {
    let finished = AtomicUsize::new(0);
    let report = || on_done(finished.fetch_add(1, Ordering::Relaxed) + 1);
    let tasks = tasks(problems, rayon::current_num_threads());
    let done: Vec<Vec<(usize, Result<Output>)>> = tasks
        .par_iter()
        .map(|t| run_task(t, problems, cancel, &report))
        .collect();
    let mut out: Vec<Option<Result<Output>>> = (0..problems.len()).map(|_| None).collect();
    for (i, r) in done.into_iter().flatten() {
        out[i] = Some(r);
    }
    out.into_iter()
        .map(|r| {
            r.unwrap_or_else(|| {
                Err(Error::Internal {
                    reason: "a problem of the batch was not run".into(),
                })
            })
        })
        .collect()
}

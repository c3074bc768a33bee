//! The lanes against the scalar path.
//!
//! The tolerance is zero: each lane runs the scalar path's own right-hand side and RK4
//! arithmetic (the same operations in the same order), each operation is a correctly rounded
//! IEEE-754 one in both builds, and neither fuses multiply-adds, so the vector code must give
//! the scalar numbers to the last bit. (A reassociated sum would show as ~1e-16 relative per
//! step, ~1e-12 over these runs' thousands of steps; that would be a defect here, not noise.)
//! Only the sign of a zero may differ (a coasting lane adds `+0` thrust where the coasting
//! system adds nothing); `==` does not see it, nor does anything computed from the state.

use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use nalgebra::UnitQuaternion;

use super::*;
use crate::actuators::thrusters::cube8;
use crate::constants::{MU_EARTH, R_EARTH};
use crate::elements;
use crate::spec::{CentralBody, EarthOrientationSpec, FiringSpec, IntegratorSpec};

thread_local! {
    /// Problems this thread ran on the scalar path (`batch::scalar`).
    pub(super) static SCALAR_RUNS: Cell<usize> = const { Cell::new(0) };
}

/// xorshift64*: reproducible draws without a dependency.
struct Draws(u64);

impl Draws {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn pick(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }
}

fn earth_orientation(duration: f64) -> EarthOrientationSpec {
    let nodes = 8 + (duration / 600.0) as usize;
    EarthOrientationSpec {
        tt0_days: [9496.0, 0.25],
        t_first: -3.0 * 600.0,
        step: 600.0,
        x: (0..nodes).map(|k| 1e-4 * k as f64).collect(),
        y: vec![2e-5; nodes],
        s: vec![0.0; nodes],
        ut1_minus_tt: vec![-69.184; nodes],
        xp: vec![1e-6; nodes],
        yp: vec![-1e-6; nodes],
    }
}

/// A problem the lanes run: drawn orbit, attitude, rates, body, thrusts, firings (edges inside
/// steps, on steps and overlapping), field, gradient switch and rows.
fn drawn(d: &mut Draws) -> Problem {
    let step = [0.1, 0.05, 0.13][d.pick(3)];
    let duration = d.within(60.0, 240.0);
    let (r, v) = elements::to_state(
        MU_EARTH,
        R_EARTH + d.within(350e3, 900e3),
        d.within(0.0, 0.02),
        d.within(0.0, 3.1),
        d.within(0.0, 6.2),
        d.within(0.0, 6.2),
        d.within(0.0, 6.2),
    )
    .unwrap();
    let q = UnitQuaternion::from_euler_angles(
        d.within(-3.1, 3.1),
        d.within(-1.5, 1.5),
        d.within(-3.1, 3.1),
    );
    let mass = d.within(2.0, 6.0);
    let (x, y, z) = (d.within(0.08, 0.3), d.within(0.08, 0.3), d.within(0.1, 0.4));
    let isp = (d.next() < 0.5).then(|| d.within(50.0, 250.0));
    let mut thrusters = cube8([x, y, z], 0.01, isp);
    for t in &mut thrusters {
        t.thrust = d.within(0.002, 0.05);
    }
    let mut firings = Vec::new();
    for _ in 0..2 + d.pick(6) {
        let start = if d.next() < 0.2 {
            (d.pick(200) as f64) * step
        } else {
            d.within(0.0, duration)
        };
        firings.push(FiringSpec {
            thruster: d.pick(8),
            start,
            end: start + d.within(0.01, 4.0),
        });
    }
    let mut p = Problem {
        duration,
        output_step: duration,
        body: CentralBody::default(),
        zonal_degree: d.pick(3),
        gravity_gradient: d.next() < 0.6,
        mass,
        inertia_b: [
            [mass / 12.0 * (y * y + z * z), 0.0, 0.0],
            [0.0, mass / 12.0 * (x * x + z * z), 0.0],
            [0.0, 0.0, mass / 12.0 * (x * x + y * y)],
        ],
        inertia_scales_with_mass: d.next() < 0.7,
        com_b: [
            d.within(-0.01, 0.01),
            d.within(-0.01, 0.01),
            d.within(-0.01, 0.01),
        ],
        thrusters,
        firings,
        r_eci: r.into(),
        v_eci: v.into(),
        q_eci_from_b: [q.w, q.i, q.j, q.k],
        omega_b: [
            d.within(-0.03, 0.03),
            d.within(-0.03, 0.03),
            d.within(-0.03, 0.03),
        ],
        model: AttitudeModel::Nonlinear,
        integrator: IntegratorSpec {
            method: Method::Rk4,
            step: Some(step),
            rtol: 1e-10,
            max_step: None,
            max_steps: 50_000_000,
        },
        min_altitude: 0.0,
        control: None,
        failures: vec![],
        valves: Default::default(),
        earth_orientation: None,
        output_times: None,
        environment: None,
        end_at_reentry: false,
    };
    match d.pick(4) {
        // The campaign's: the final row only.
        0 => p.output_times = Some(vec![duration]),
        // A series.
        1 => p.output_step = d.within(0.7, 9.0),
        // Chosen times: inside steps, on firing edges, on step ends.
        2 => {
            let mut times: Vec<f64> = (0..6).map(|_| d.within(0.0, duration)).collect();
            times.extend(p.firings.iter().map(|f| f.start).filter(|&t| t < duration));
            times.push(10.0 * step);
            times.sort_by(f64::total_cmp);
            times.dedup();
            p.output_times = Some(times);
        }
        _ => {
            p.output_step = d.within(2.0, 20.0);
            p.earth_orientation = Some(earth_orientation(duration));
        }
    }
    p
}

fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

/// Every figure of two outputs equal (the run's wall time aside).
fn assert_same(k: usize, lanes: &Output, reference: &Output) {
    let (a, b) = (&lanes.table, &reference.table);
    assert_eq!(a.len(), b.len(), "problem {k}: rows");
    assert_eq!(a.thrusters_on, b.thrusters_on, "problem {k}: thrusters_on");
    for (c, (x, y)) in a.columns.iter().zip(&b.columns).enumerate() {
        for (row, (u, v)) in x.iter().zip(y).enumerate() {
            assert!(
                same(*u, *v),
                "problem {k}, column {}, row {row}: {u:e} against {v:e} ({:e} relative)",
                crate::output::COLUMNS[c],
                (u - v) / v
            );
        }
    }
    assert_eq!(lanes.stats, reference.stats, "problem {k}: stats");
    assert_eq!(lanes.method, reference.method);
    for (name, u, v) in [
        ("delta_v", lanes.delta_v, reference.delta_v),
        ("impulse", lanes.impulse, reference.impulse),
        ("propellant", lanes.propellant, reference.propellant),
    ] {
        assert!(same(u, v), "problem {k}: {name} {u:e} against {v:e}");
    }
    assert_eq!(lanes.delta_v_eci, reference.delta_v_eci, "problem {k}: Δv");
    assert_eq!(lanes.reentry, reference.reentry);
}

fn reference(p: &Problem) -> Result<Output> {
    propagate(p, &mut Control::default())
}

/// Each result equal to its problem's scalar run: the same output, or the same error.
fn assert_same_results(out: &[Result<Output>], problems: &[&Problem]) {
    assert_eq!(out.len(), problems.len());
    for (k, (o, p)) in out.iter().zip(problems).enumerate() {
        match (o, reference(p)) {
            (Ok(o), Ok(r)) => assert_same(k, o, &r),
            (Err(e), Err(r)) => assert_eq!(e, &r, "problem {k}"),
            (o, r) => panic!("problem {k}: {o:?} against {r:?}"),
        }
    }
}

/// Runs a group of one kind on this thread, directly: the results, and how many problems the
/// group left to the scalar path.
fn in_lanes(problems: &[&Problem], cancel: Option<&AtomicBool>) -> (Vec<Result<Output>>, usize) {
    let kind = kind_of(problems[0]).expect("an eligible problem");
    let mut out: Vec<Option<Result<Output>>> = (0..problems.len()).map(|_| None).collect();
    let before = SCALAR_RUNS.with(Cell::get);
    let mut done = |k: usize, r: Result<Output>| {
        assert!(out[k].is_none(), "problem {k} reported twice");
        out[k] = Some(r);
    };
    match kind {
        Kind::PointMass { gradient: false } => {
            group::run::<PointMass, false>(problems, cancel, &mut done)
        }
        Kind::PointMass { gradient: true } => {
            group::run::<PointMass, true>(problems, cancel, &mut done)
        }
        Kind::J2 { gradient: false } => group::run::<J2, false>(problems, cancel, &mut done),
        Kind::J2 { gradient: true } => group::run::<J2, true>(problems, cancel, &mut done),
    }
    let fallbacks = SCALAR_RUNS.with(Cell::get) - before;
    let out = out
        .into_iter()
        .enumerate()
        .map(|(k, r)| r.unwrap_or_else(|| panic!("problem {k} not reported")))
        .collect();
    (out, fallbacks)
}

/// Drawn problems of every kind, 8 to 21 of a kind (not multiples of 8 mostly), each equal to
/// its scalar run, none left to the scalar path.
#[test]
fn lanes_equal_the_scalar_path() {
    let mut d = Draws(0x1234_5678_9abc_def1);
    let mut problems: Vec<Problem> = (0..160).map(|_| drawn(&mut d)).collect();
    // Of every kind.
    for (k, p) in problems.iter_mut().enumerate() {
        p.zonal_degree = [0, 2, 1, 2][k % 4];
        p.gravity_gradient = k % 3 != 0;
    }
    let mut ran = 0;
    for kind in KINDS {
        let mine: Vec<&Problem> = problems
            .iter()
            .filter(|p| kind_of(p) == Some(kind))
            .collect();
        for count in [mine.len().min(3 + ran % 7), mine.len()] {
            let (out, fallbacks) = in_lanes(&mine[..count], None);
            assert_eq!(fallbacks, 0, "{kind:?}: problems left to the scalar path");
            for (k, (o, p)) in out.iter().zip(&mine).enumerate() {
                let o = o.as_ref().expect("the lanes run it");
                assert_same(k, o, &reference(p).unwrap());
                ran += 1;
            }
        }
    }
    assert!(ran >= 160, "{ran}");
}

/// A lane whose vehicle goes below the surface leaves its problem to the scalar path, which
/// gives the same error (or, with `end_at_reentry`, the truncated run); the other lanes go on.
#[test]
fn a_lane_that_reenters_gives_the_scalar_result() {
    let mut d = Draws(77);
    let mut problems: Vec<Problem> = (0..11).map(|_| drawn(&mut d)).collect();
    for p in &mut problems {
        p.zonal_degree = 2;
        p.gravity_gradient = true;
        p.duration = 400.0;
        p.output_times = None;
        p.output_step = 5.0;
        p.earth_orientation = None;
    }
    // Falling straight down from 300 km: reentry within about 250 s.
    for k in [2, 9] {
        let p = &mut problems[k];
        p.r_eci = [R_EARTH + 300e3, 0.0, 0.0];
        p.v_eci = [-100.0, 0.0, 0.0];
        p.end_at_reentry = k == 9;
    }
    let mine: Vec<&Problem> = problems.iter().collect();
    let (out, fallbacks) = in_lanes(&mine, None);
    assert_eq!(fallbacks, 2);
    assert_same_results(&out, &mine);
    assert!(matches!(out[2], Err(Error::Reentry { .. })), "{:?}", out[2]);
    assert!(out[9].as_ref().unwrap().reentry.is_some());
}

/// The batch keeps the order, runs what the lanes do not carry on the scalar path, and each
/// result equals the scalar one.
#[test]
fn a_mixed_batch_keeps_its_order() {
    let mut d = Draws(4242);
    let mut problems: Vec<Problem> = (0..37).map(|_| drawn(&mut d)).collect();
    problems[3].integrator.method = Method::Dop853;
    problems[4].zonal_degree = 4;
    problems[5].inertia_b[0][1] = 1e-4;
    problems[5].inertia_b[1][0] = 1e-4;
    problems[6].model = AttitudeModel::ThesisLinear;
    problems[7].mass = -1.0; // invalid: the scalar path's error
    problems[8].model = AttitudeModel::None;
    problems[9].valves.ramp_up = 0.01;
    for k in [3, 4, 5, 6, 7, 8, 9] {
        assert_eq!(kind_of(&problems[k]), None, "problem {k}");
    }
    let calls = AtomicUsize::new(0);
    let out = propagate_many(&problems, None, &|_| {
        calls.fetch_add(1, Ordering::Relaxed);
    });
    assert_eq!(out.len(), problems.len());
    assert_eq!(calls.load(Ordering::Relaxed), problems.len());
    assert_same_results(&out, &problems.iter().collect::<Vec<_>>());
    assert!(matches!(out[7], Err(Error::InvalidSpec { .. })));
}

/// A raised flag stops the lanes: every problem not finished reports `Cancelled`, none panics,
/// `on_done` is called once for each.
#[test]
fn cancel_stops_the_lanes() {
    let mut d = Draws(99);
    let mut problems: Vec<Problem> = (0..40).map(|_| drawn(&mut d)).collect();
    for p in &mut problems {
        p.zonal_degree = 2;
        p.gravity_gradient = true;
        // Long enough that no problem ends before the flag (at 100 ms: 100,000 s was, on a quiet
        // machine, 8 ns a lane-step), with weak thrusters: a body the drawn pulses spun past 2√2
        // rad a step would stop at once (rk4.rs, "The turn of a step"), not be cancelled.
        p.duration = 2_000_000.0;
        for t in &mut p.thrusters {
            t.thrust = 0.002;
        }
        p.output_times = Some(vec![p.duration]);
        p.earth_orientation = None;
    }
    let flag = AtomicBool::new(true);
    let (out, _) = in_lanes(&problems.iter().collect::<Vec<_>>(), Some(&flag));
    assert!(out
        .iter()
        .all(|o| matches!(o, Err(Error::Cancelled { .. }))));
    // Raised while the batch runs: from another thread, after a moment.
    let flag = AtomicBool::new(false);
    let calls = AtomicUsize::new(0);
    let out = std::thread::scope(|s| {
        s.spawn(|| {
            std::thread::sleep(std::time::Duration::from_millis(100));
            flag.store(true, Ordering::Relaxed);
        });
        propagate_many(&problems, Some(&flag), &|_| {
            calls.fetch_add(1, Ordering::Relaxed);
        })
    });
    assert_eq!(calls.load(Ordering::Relaxed), problems.len());
    for (k, o) in out.iter().enumerate() {
        assert!(
            matches!(o, Err(Error::Cancelled { .. })),
            "problem {k}: {:?}",
            o.as_ref().map(|o| o.stats)
        );
    }
}

/// Drawn problems spun up (rates of 0.3 to 1 rad/s at steps of 0.05 to 0.13 s: past a
/// hundredth of a turn a step, some from the start, some after their pulses): the lanes record
/// each first fast step as the scalar path does, without leaving the problem to it; a problem
/// that turns past RK4's limit (25 rad/s at 0.13 s, 3.25 rad a step) is left to it, which stops with its error.
#[test]
fn lanes_record_the_turn_of_a_step_as_the_scalar_path_does() {
    let mut d = Draws(0x5eed_f00d);
    let mut problems: Vec<Problem> = (0..19).map(|_| drawn(&mut d)).collect();
    for (k, p) in problems.iter_mut().enumerate() {
        p.zonal_degree = 2;
        p.gravity_gradient = true;
        p.earth_orientation = None;
        let w = [0.0, 0.3, 0.6, 1.0][k % 4];
        p.omega_b = [w, -0.5 * w, 0.25 * w];
        for f in &mut p.firings {
            f.end = f.start + 4.0;
        }
        for t in &mut p.thrusters {
            t.thrust = 0.2;
        }
    }
    problems[7].omega_b = [25.0, 0.0, 0.0];
    problems[7].integrator.step = Some(0.13);
    let mine: Vec<&Problem> = problems.iter().collect();
    let (out, fallbacks) = in_lanes(&mine, None);
    assert_eq!(fallbacks, 1);
    assert_same_results(&out, &mine);
    let fast = out
        .iter()
        .filter(|o| matches!(o, Ok(o) if o.stats.fast_turn.is_some()))
        .count();
    assert!(fast >= 12, "{fast} of {} record a fast turn", out.len());
    assert!(
        matches!(&out[7], Err(Error::IntegrationFailed { reason, .. }) if reason.contains("past RK4's limit"))
    );
}

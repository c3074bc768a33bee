//! The batch (issue 11): 1024 copies of the day scenario (benches/README.md) shortened to one
//! orbit (5 677 s, 56 770 RK4 steps of 0.1 s), final row only as a campaign asks, in one
//! `propagate_many` call. Prints ns per satellite-step on one thread (thread CPU time: a pool of
//! one, whose thread does all the work) and on two (wall time, and the threads' CPU time:
//! on a shared machine the wall time is what the cores were free for), the scalar path beside them
//! (each problem through `propagate`, one thread), and satellite 0's final position.
//! `cargo bench -p impulso-core --bench batch`; `IMPULSO_BENCH_RUNS` (default 3) runs each,
//! best kept; `IMPULSO_BENCH_SATELLITES` (default 1024). `benches/batch_vs_c.py` runs it beside
//! the C batch loop of `benches/batch_loop.c`.

use std::time::Instant;

use impulso_core::batch::propagate_many;
use impulso_core::spec::{Method, Problem};
use impulso_core::{propagate, Control, Output};

#[path = "common/day_problem.rs"]
mod day_problem;
use day_problem::day_problem;

/// One orbit at 500 km is 5 676.98 s; a whole number of 0.1 s steps keeps the C loop's
/// phase counter on the same grid.
const DURATION: f64 = 5677.0;
const STEP: f64 = 0.1;

/// CPU time of a clock (the calling thread's, the process's), s.
fn cpu_time(clock: libc::clockid_t) -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec to write into; the clock ids are constants of the platform.
    unsafe { libc::clock_gettime(clock, &mut ts) };
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

fn thread_cpu_time() -> f64 {
    cpu_time(libc::CLOCK_THREAD_CPUTIME_ID)
}

/// The day scenario (benches/day.rs) over one orbit, asked for its final row.
fn orbit_problem() -> Problem {
    let mut p = day_problem(Method::Rk4, DURATION);
    assert_eq!(p.integrator.step, Some(STEP));
    p.output_step = DURATION;
    p.output_times = Some(vec![DURATION]);
    p
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

fn final_position(out: &Output) -> [f64; 3] {
    let last = |c: &str| *out.table.column(c).unwrap().last().unwrap();
    [last("x_m"), last("y_m"), last("z_m")]
}

/// All outputs at the same final state (the copies are identical) and equal to `reference`.
fn check(outs: &[Result<Output, impulso_core::Error>], reference: [f64; 3]) -> [f64; 3] {
    for (k, o) in outs.iter().enumerate() {
        let r = final_position(o.as_ref().expect("the orbit runs"));
        assert_eq!(r, reference, "satellite {k} differs from the scalar path");
    }
    reference
}

fn main() {
    let env = |name: &str, default: usize| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let runs = env("IMPULSO_BENCH_RUNS", 3);
    let sats = env("IMPULSO_BENCH_SATELLITES", 1024);
    let p = orbit_problem();
    let problems = vec![p.clone(); sats];
    let scalar = propagate(&p, &mut Control::default()).expect("the orbit runs");
    let steps = scalar.stats.steps;
    let reference = final_position(&scalar);
    let per = |s: f64, n: usize| s * 1e9 / (n as f64 * steps as f64);

    let one = pool(1);
    let two = pool(2);
    let (mut cpu1, mut wall2, mut cpu2, mut cpu_scalar) =
        (f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY);
    // The scalar path on a quarter of the satellites (it is the slow one).
    let some = &problems[..(sats / 4).max(1)];
    for _ in 0..runs {
        let (t, outs) = one.install(|| {
            let c0 = thread_cpu_time();
            let outs = propagate_many(&problems, None, &|_| {});
            (thread_cpu_time() - c0, outs)
        });
        check(&outs, reference);
        cpu1 = cpu1.min(t);
        let (t, c, outs) = two.install(|| {
            let (w0, c0) = (Instant::now(), cpu_time(libc::CLOCK_PROCESS_CPUTIME_ID));
            let outs = propagate_many(&problems, None, &|_| {});
            let c = cpu_time(libc::CLOCK_PROCESS_CPUTIME_ID) - c0;
            (w0.elapsed().as_secs_f64(), c, outs)
        });
        check(&outs, reference);
        wall2 = wall2.min(t);
        cpu2 = cpu2.min(c);
        let c0 = thread_cpu_time();
        for q in some {
            let out = propagate(q, &mut Control::default()).expect("the orbit runs");
            assert_eq!(final_position(&out), reference);
        }
        cpu_scalar = cpu_scalar.min(thread_cpu_time() - c0);
    }
    let [x, y, z] = reference;
    println!(
        "batch/day-orbit satellites {sats}  steps {steps}  best of {runs}:  1 thread {:.2} ns/satellite-step (thread CPU time, {:.3} s)  2 threads {:.2} ns/satellite-step (wall, {:.3} s; CPU time of the threads {:.2})  scalar path {:.2} ns/satellite-step (thread CPU time)  final r_eci {x:.6} {y:.6} {z:.6} m",
        per(cpu1, sats),
        cpu1,
        per(wall2, sats),
        wall2,
        per(cpu2, sats),
        per(cpu_scalar, some.len()),
    );
}

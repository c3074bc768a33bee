//! The day scenario (issue 2): a 3U CubeSat (4 kg, 0.1 × 0.1 × 0.34 m, long axis body z) on a
//! circular 500 km orbit at 51.6°, starting LVLH-aligned with zero inertial rate, J2 and gravity
//! gradient, cube8 thrusters of 0.01 N: 1+6 for 0.5 s every 600 s from t = 0, 2+5 for 0.5 s
//! starting 60 s after each; 86400 s, output every 10 s. RK4 at 0.1 s, then dop853 at 1e-10.
//! Prints ns per step in thread CPU time (what the run costs, not what other processes took;
//! wall time beside it); `cargo bench -p impulso-core --bench day`. `IMPULSO_BENCH_RUNS`
//! (default 5) runs per method, best kept; `IMPULSO_BENCH_METHODS=rk4` for one method.
//! `benches/day_vs_c.py` runs it beside the C loop of `benches/plain_loop.c`.

use std::time::Instant;

/// CPU time of the calling thread, s.
fn thread_cpu_time() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec to write into; the clock id is a constant of the platform.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

use impulso_core::spec::Method;
use impulso_core::{propagate, propagate::Control};

#[path = "common/day_problem.rs"]
mod day_problem;
use day_problem::day_problem;

fn main() {
    let runs = std::env::var("IMPULSO_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5usize);
    let only = std::env::var("IMPULSO_BENCH_METHODS").unwrap_or_default();
    for method in [Method::Rk4, Method::Dop853] {
        if !only.is_empty() && !only.split(',').any(|m| m == method.name()) {
            continue;
        }
        let p = day_problem(method, 86400.0);
        let mut best = f64::INFINITY;
        let mut walls = Vec::new();
        let mut last = None;
        for _ in 0..runs {
            let (started, cpu0) = (Instant::now(), thread_cpu_time());
            let out = propagate(&p, &mut Control::default()).expect("the day scenario runs");
            best = best.min(thread_cpu_time() - cpu0);
            walls.push(started.elapsed().as_secs_f64());
            last = Some(out);
        }
        walls.sort_by(f64::total_cmp);
        let out = last.unwrap();
        let s = out.stats;
        let last_of = |c: &str| *out.table.column(c).unwrap().last().unwrap();
        println!(
            "day/{:<6} steps {:>8}  rejected {:>5}  evaluations {:>9}  rows {:>5}  cpu min {:>7.4} s  wall median {:>7.4} s  {:>7.2} ns/step  {:>6.2} ns/evaluation  final a {:.3} m  final r_eci {:.6} {:.6} {:.6} m",
            method.name(),
            s.steps,
            s.rejected,
            s.evaluations,
            out.table.len(),
            best,
            walls[walls.len() / 2],
            best * 1e9 / s.steps as f64,
            best * 1e9 / s.evaluations as f64,
            last_of("a_m"),
            last_of("x_m"),
            last_of("y_m"),
            last_of("z_m"),
        );
    }
}

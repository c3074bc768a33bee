//! The allocation's linear programme (docs/control.md, "Speed and cost"): µs per solve of the
//! warm-started dual simplex and of Clarabel (the fallback, at its tight tolerances) on the 3U's
//! cube8 layout, over 20 000 torque commands that drift as a hold's do (each near the last, a
//! jump every hundred, a fifth of them beyond reach). Thread CPU time, the two methods
//! interleaved in rounds and the best round kept, so that other load on the machine counts little.
//! `cargo bench -p impulso-core --bench allocation` (`IMPULSO_BENCH_RUNS`, default 5).

use std::hint::black_box;

use impulso_core::control::allocation::Allocator;
use impulso_core::thrusters::{cube8, Thruster};
use nalgebra::Vector3;

fn cpu_time() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the struct it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn torques(count: usize) -> Vec<Vector3<f64>> {
    let mut state = 12345u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let reach = 2.0 * 0.01 * 0.22; // the strongest couple's torque, N·m
    let mut tau = Vector3::zeros();
    (0..count)
        .map(|k| {
            let fresh =
                Vector3::new(next(), next(), next()) * reach * if k % 5 == 0 { 1.5 } else { 0.05 };
            tau = if k % 100 == 0 {
                fresh
            } else {
                tau * 0.9 + fresh * 0.1
            };
            tau
        })
        .collect()
}

fn main() {
    let runs = std::env::var("IMPULSO_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5usize);
    let ts: Vec<Thruster> = cube8([0.1, 0.1, 0.34], 0.01, Some(60.0))
        .iter()
        .map(|s| Thruster::from_spec(s, &Vector3::zeros()))
        .collect();
    let torques_b: Vec<_> = ts.iter().map(|t| t.torque_b).collect();
    let forces_b: Vec<_> = ts.iter().map(|t| t.force_b).collect();
    let flow: Vec<_> = ts.iter().map(|t| t.mdot).collect();
    let mut a = Allocator::new(&torques_b, &forces_b, &flow).expect("cube8 allocates");
    let taus = torques(20_000);
    let (mut simplex, mut clarabel) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..runs {
        let t0 = cpu_time();
        for tau in &taus {
            black_box(a.solve(black_box(tau)).expect("solves"));
        }
        simplex = simplex.min((cpu_time() - t0) / taus.len() as f64);
        let t0 = cpu_time();
        for tau in taus.iter().step_by(10) {
            black_box(a.solve_reference(black_box(tau)).expect("solves"));
        }
        clarabel = clarabel.min((cpu_time() - t0) / (taus.len() / 10) as f64);
    }
    println!(
        "control/allocation cube8, {} torques: dual simplex {:.2} µs/solve ({:.2} pivots a solve, {} fallbacks in {} solves), Clarabel {:.1} µs/solve, {:.0}× faster",
        taus.len(),
        simplex * 1e6,
        a.pivots as f64 / a.solves as f64,
        a.fallbacks,
        a.solves,
        clarabel * 1e6,
        clarabel / simplex,
    );
}

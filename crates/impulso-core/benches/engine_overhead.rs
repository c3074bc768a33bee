//! The integrator engine's own cost: every method on a trivial N = 18 linear system
//! `y' = -λ y` (λ small), whose right-hand side is 18 multiplications, so that what is timed is
//! the stage combinations, the error norm, the controller and the step bookkeeping.
//! The adaptive methods are held at `max_step` (the error of this system is far below the
//! tolerance), so all three take the same ~1e6 steps. Prints ns per step and per evaluation,
//! and the same minus the timed cost of the right-hand side alone (the engine's overhead).
//! `cargo bench -p impulso-core --bench engine_overhead` (`IMPULSO_BENCH_RUNS`, default 5;
//! `IMPULSO_BENCH_METHODS=dopri5,dop853` to time some methods only, e.g. under `perf`).

use std::hint::black_box;
use std::time::Instant;

use impulso_core::integrators::{Integrator, OdeSystem, Settings, Wake, POLL_STEPS};
use impulso_core::spec::Method;

const N: usize = 18;
const STEPS: u64 = 1_000_000;
const H: f64 = 1e-3;

struct Decay {
    lambda: f64,
}

impl OdeSystem<N> for Decay {
    fn rhs(&self, _t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        for (d, &v) in dydt.iter_mut().zip(y) {
            *d = -self.lambda * v;
        }
    }
}

fn y0() -> [f64; N] {
    std::array::from_fn(|i| 1.0 + i as f64)
}

/// Best-of-`runs` wall time of the right-hand side alone, per evaluation, in ns.
fn rhs_ns(sys: &Decay, runs: usize) -> f64 {
    let mut y = y0();
    let mut dy = [0.0; N];
    let n = 10_000_000;
    let mut best = f64::INFINITY;
    for _ in 0..runs {
        let started = Instant::now();
        for k in 0..n {
            y[0] = k as f64;
            black_box(sys).rhs(0.0, black_box(&y), &mut dy);
            black_box(&mut dy);
        }
        best = best.min(started.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    best
}

fn main() {
    let runs = std::env::var("IMPULSO_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5usize);
    let sys = Decay { lambda: 1e-3 };
    let rhs = rhs_ns(&sys, runs);
    println!("rhs alone {rhs:.2} ns/evaluation (N = {N})");
    let only = std::env::var("IMPULSO_BENCH_METHODS").ok();
    let t_end = STEPS as f64 * H;
    for method in [Method::Rk4, Method::Dopri5, Method::Dop853] {
        if only
            .as_ref()
            .is_some_and(|o| !o.split(',').any(|m| m == method.name()))
        {
            continue;
        }
        let settings = Settings {
            method,
            step: Some(H),
            rtol: 1e-10,
            atol: [1e-12; N],
            max_step: Some(H),
            max_steps: u64::MAX,
        };
        let mut best = f64::INFINITY;
        let mut stats = None;
        let mut y_end = [0.0; N];
        for _ in 0..runs {
            let mut integ = Integrator::new(settings);
            let mut y = y0();
            let mut seen = 0u64;
            let started = Instant::now();
            // As the propagator uses it: the observer sees the steps its wake time asks for (none
            // here) and every few, where a run reads its cancel flag (paced to the wall clock, up
            // to every POLL_STEPS-th).
            let mut wake = Wake::at(f64::INFINITY);
            integ
                .integrate(black_box(&sys), 0.0, &mut y, t_end, &mut wake, |step| {
                    seen += 1;
                    black_box(step.t1());
                    Ok(f64::INFINITY)
                })
                .expect("the decay integrates");
            best = best.min(started.elapsed().as_secs_f64());
            assert!(seen >= integ.stats().steps / u64::from(POLL_STEPS));
            stats = Some(integ.stats());
            y_end = y;
        }
        let s = stats.unwrap();
        let per_step = best * 1e9 / s.steps as f64;
        let evals_per_step = s.evaluations as f64 / s.steps as f64;
        // Exact solution y0·exp(-λ t): a sanity check that the run did the work.
        let err = (y_end[N - 1] - y0()[N - 1] * (-sys.lambda * t_end).exp()).abs();
        println!(
            "{:<6} steps {:>8}  rejected {:>3}  evaluations {:>9}  {:>7.1} ns/step  {:>6.2} ns/evaluation  engine overhead {:>6.1} ns/step  (|err| {err:.1e})",
            method.name(),
            s.steps,
            s.rejected,
            s.evaluations,
            per_step,
            best * 1e9 / s.evaluations as f64,
            per_step - evals_per_step * rhs,
        );
    }
}

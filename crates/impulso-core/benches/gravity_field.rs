//! The spherical-harmonic fields (environment/gravity_field.rs, environment/magnetic.rs): ns per
//! evaluation of EGM2008's acceleration at degree and order 20, 70 and 120 (and of the part
//! beyond J2 at 20, what a right-hand side calls), and of IGRF-14's B, over 10 000 points of
//! LEO orbits of every inclination. Thread CPU time, best of `IMPULSO_BENCH_RUNS` rounds (5).
//! `cargo bench -p impulso-core --bench gravity_field`.

use std::hint::black_box;

use impulso_core::environment::gravity_field::GravityField;
use impulso_core::environment::magnetic::Igrf;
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

fn points(count: usize) -> Vec<Vector3<f64>> {
    (0..count)
        .map(|k| {
            let (u, inc) = (
                k as f64 * 0.0137,
                (k % 97) as f64 / 96.0 * std::f64::consts::PI,
            );
            let r = 6.778e6 + 2e5 * (k as f64 * 0.001).sin();
            let (su, cu) = u.sin_cos();
            Vector3::new(r * cu, r * su * inc.cos(), r * su * inc.sin())
        })
        .collect()
}

/// Best-of-runs ns per call of `f` over `pts`.
fn time(runs: usize, pts: &[Vector3<f64>], f: impl Fn(&Vector3<f64>) -> Vector3<f64>) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..runs {
        let t0 = cpu_time();
        for r in pts {
            black_box(f(black_box(r)));
        }
        best = best.min((cpu_time() - t0) / pts.len() as f64);
    }
    best * 1e9
}

fn main() {
    let runs = std::env::var("IMPULSO_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5usize);
    let pts = points(10_000);
    let mut figures = Vec::new();
    for degree in [20, 70, 120] {
        let field = GravityField::named("egm2008", degree, degree).expect("shipped");
        figures.push(format!(
            "{degree}x{degree} {:.0} ns",
            time(runs, &pts, |r| field.accel(r))
        ));
    }
    let field = GravityField::named("egm2008", 20, 20).expect("shipped");
    let beyond = time(runs, &pts, |r| field.accel_beyond_j2(r));
    let igrf = Igrf::igrf14()
        .at_year(2026.0)
        .expect("in the model's years");
    let b = time(runs, &pts, |r| igrf.b_itrf(r));
    println!("environment/gravity_field EGM2008 accel: {}; beyond J2 at 20x20 {beyond:.0} ns; IGRF-14 B (13x13) {b:.0} ns", figures.join(", "));
}

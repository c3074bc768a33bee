//! ns per call of the environment models a right-hand side evaluates: the three densities, the
//! shadow, the Moon, a third body, drag and SRP on a box. Inputs vary from call to call (a point
//! along a 500 km orbit) so nothing is hoisted out of the loop; each figure is the best of five
//! runs, the inputs' own cost in a first row. `cargo bench -p impulso-core --bench atmosphere`.

use std::hint::black_box;
use std::time::Instant;

use impulso_core::environment::atmosphere::{
    exponential::exponential_density, harris_priester::harris_priester_density,
    nrlmsise::Nrlmsise00,
};
use impulso_core::environment::facet_set::FacetSet;
use impulso_core::environment::moon::moon_gcrf;
use impulso_core::environment::shadow::{shadow_conical, shadow_cylindrical};
use impulso_core::environment::space_weather::SolarActivity;
use impulso_core::environment::sun::sun_gcrf;
use impulso_core::environment::surfaces::{box_facets, drag_facets, srp_facets};
use impulso_core::environment::third_body::{third_body_accel, GM_SUN};
use nalgebra::Vector3;

const CALLS: usize = 200_000;

fn bench(name: &str, mut f: impl FnMut(usize) -> f64) {
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let start = Instant::now();
        let mut acc = 0.0;
        for i in 0..CALLS {
            acc += f(i);
        }
        black_box(acc);
        best = best.min(start.elapsed().as_secs_f64() / CALLS as f64);
    }
    println!("{name:<28} {:8.1} ns/call", best * 1e9);
}

fn main() {
    let r_at = |i: usize| {
        let u = i as f64 * 1e-3;
        Vector3::new(
            6.878e6 * u.cos(),
            6.878e6 * u.sin() * 0.6,
            6.878e6 * u.sin() * 0.8,
        )
    };
    let height = |i: usize| 200e3 + (i % 800) as f64 * 1e3;
    let (sun, sun_distance) = sun_gcrf(0.25);
    let r_sun = sun * sun_distance;
    // what making the inputs costs (a sine and a cosine): subtract it from the rows below
    bench("(inputs alone)", |i| r_at(i).x + black_box(height(i)));
    bench("exponential_density", |i| {
        exponential_density(black_box(height(i)))
    });
    bench("harris_priester_density", |i| {
        harris_priester_density(&r_at(i), &sun, black_box(height(i)), 2.0)
    });
    let msis = Nrlmsise00::new();
    let daily = SolarActivity::daily(150.0, 150.0, 4.0);
    let history = SolarActivity {
        ap: [20.0, 15.0, 30.0, 12.0, 8.0, 10.0, 9.0],
        history: true,
        ..daily
    };
    bench("nrlmsise00 (daily Ap)", |i| {
        msis.density(
            172,
            (i % 86400) as f64,
            black_box(height(i)),
            0.7,
            (i % 360) as f64 * 0.0174,
            &daily,
        )
    });
    bench("nrlmsise00 (Ap history)", |i| {
        msis.density(
            172,
            (i % 86400) as f64,
            black_box(height(i)),
            0.7,
            (i % 360) as f64 * 0.0174,
            &history,
        )
    });
    bench("shadow_conical", |i| shadow_conical(&r_at(i), &r_sun));
    bench("shadow_cylindrical", |i| shadow_cylindrical(&r_at(i), &sun));
    bench("moon_gcrf", |i| moon_gcrf(black_box(i as f64 * 1e-7)).x);
    bench("third_body_accel", |i| {
        third_body_accel(GM_SUN, &r_at(i), &r_sun).x
    });
    let facets = box_facets([0.1, 0.1, 0.34], 2.2, 0.2, 0.3);
    let com = Vector3::new(0.0, 0.0, 0.01);
    bench("drag_facets (box)", |i| {
        drag_facets(&facets, &(r_at(i) * 1e-3), 1e-12, &com).0.x
    });
    bench("srp_facets (box)", |i| {
        srp_facets(&facets, &r_at(i).normalize(), 4.56e-6, &com).0.x
    });
    // the same sums regrouped, as the right-hand side takes them
    let set = FacetSet::new(&facets, &com);
    bench("FacetSet::drag (box)", |i| {
        set.drag(&(r_at(i) * 1e-3), 1e-12).0.x
    });
    bench("FacetSet::srp (box)", |i| {
        set.srp(&r_at(i).normalize(), 4.56e-6).0.x
    });
}

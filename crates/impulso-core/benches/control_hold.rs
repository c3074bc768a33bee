//! One orbit of LVLH hold at 10 Hz with PWM (issue: closed-loop control): a 4 kg 3U with the
//! cube8 thrusters of 10 mN, Isp 60 s, a 10 ms minimum on-time, J2 and gravity gradient, DOP853
//! at rtol 1e-10. Prints the wall time, ns per integration step, control updates (law,
//! allocation and modulation) per second, and the propellant and pointing it ends with.
//! `cargo bench -p impulso-core --bench control_hold` (`IMPULSO_BENCH_RUNS`, default 3;
//! `IMPULSO_BENCH_WN`, the loop's natural frequency, default 0.1 rad/s).

use std::time::Instant;

use impulso_core::constants::{MU_EARTH, R_EARTH};
use impulso_core::control::{ControlSpec, Law, ModeKind, ModeSpec, TargetFrame};
use impulso_core::frames::{dcm_eci_from_b, Reference};
use impulso_core::spec::{AttitudeModel, CentralBody, IntegratorSpec, Method, Problem};
use impulso_core::{attitude, elements, propagate, propagate::Control, thrusters::cube8};

pub fn problem() -> Problem {
    let (m, x, y, z) = (4.0, 0.1, 0.1, 0.34);
    let inertia_b = [
        [m / 12.0 * (y * y + z * z), 0.0, 0.0],
        [0.0, m / 12.0 * (x * x + z * z), 0.0],
        [0.0, 0.0, m / 12.0 * (x * x + y * y)],
    ];
    let a = R_EARTH + 500e3;
    let (r, v) = elements::to_state(MU_EARTH, a, 0.0, 51.6f64.to_radians(), 0.0, 0.0, 0.0).unwrap();
    let q = attitude::quat_from_dcm(&dcm_eci_from_b(Reference::Lvlh, &r, &v, 0.0, 0.0, 0.0));
    let n = (MU_EARTH / (a * a * a)).sqrt();
    let hold = ModeSpec {
        reference: TargetFrame::Lvlh,
        ..ModeSpec::new(0.0, ModeKind::Hold)
    };
    Problem {
        duration: 2.0 * std::f64::consts::PI / n,
        output_step: 10.0,
        body: CentralBody::default(),
        zonal_degree: 2,
        gravity_gradient: true,
        mass: m,
        inertia_b,
        inertia_scales_with_mass: true,
        com_b: [0.0; 3],
        thrusters: cube8([x, y, z], 0.01, Some(60.0)),
        firings: vec![],
        r_eci: r.into(),
        v_eci: v.into(),
        q_eci_from_b: attitude::quat_to_array(&q),
        // Already turning with LVLH.
        omega_b: [0.0, -n, 0.0],
        model: AttitudeModel::Nonlinear,
        integrator: IntegratorSpec {
            method: Method::Dop853,
            step: None,
            rtol: 1e-10,
            max_step: None,
            max_steps: 50_000_000,
        },
        min_altitude: 0.0,
        control: Some(ControlSpec {
            period: 0.1,
            natural_frequency: std::env::var("IMPULSO_BENCH_WN")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(0.1),
            damping: 0.9,
            min_on_time: 0.01,
            modes: vec![hold],
            law: Law::Pd,
            ..Default::default()
        }),
        failures: vec![],
        valves: Default::default(),
        earth_orientation: None,
        output_times: None,
        environment: None,
        end_at_reentry: false,
    }
}

fn main() {
    let runs = std::env::var("IMPULSO_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3usize);
    let p = problem();
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..runs {
        let started = Instant::now();
        let out = propagate(&p, &mut Control::default()).expect("the hold runs");
        best = best.min(started.elapsed().as_secs_f64());
        last = Some(out);
    }
    let out = last.unwrap();
    let ticks = (p.duration / 0.1).ceil();
    let t = &out.table;
    let (roll, pitch, yaw) = (
        t.column("roll_deg").unwrap(),
        t.column("pitch_deg").unwrap(),
        t.column("yaw_deg").unwrap(),
    );
    let rms = (roll
        .iter()
        .zip(pitch)
        .zip(yaw)
        .map(|((r, p), y)| r * r + p * p + y * y)
        .sum::<f64>()
        / roll.len() as f64)
        .sqrt();
    let c = out.control.as_ref().unwrap();
    println!(
        "control/hold one orbit ({:.0} s) at 10 Hz: wall {:.3} s, {} steps ({:.0} ns/step), {:.0} control updates/s of wall time, {} pulses, propellant {:.3} g, attitude to LVLH {:.3} deg RMS",
        p.duration,
        best,
        out.stats.steps,
        best * 1e9 / out.stats.steps as f64,
        ticks / best,
        c.pulses.iter().sum::<u64>(),
        out.propellant * 1e3,
        rms,
    );
}

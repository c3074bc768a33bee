//! One orbit of LVLH hold under model predictive control at horizon 20 (issue: closed-loop
//! control): the vehicle and run of control_hold.rs with `law: mpc` (its defaults and a 1°/s
//! rate limit). Prints ms per solve (the run's thread CPU time less that of the same run under
//! PD, per period the programme was solved; the others had zero duties shown optimal without
//! it), and the propellant and pointing of both. `cargo bench -p impulso-core --bench
//! control_mpc` (`IMPULSO_BENCH_DURATION_S` to run less than the orbit;
//! `IMPULSO_BENCH_HORIZON`, default 20; `IMPULSO_BENCH_ROLL_DEG`, an initial roll from LVLH,
//! default 0, so that the start has an error to remove).

#[path = "control_hold.rs"]
#[allow(dead_code)]
mod hold;

use impulso_core::control::{Law, MpcSpec};
use impulso_core::{propagate, propagate::Control, Output};

fn cpu_time() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the struct it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn rms_deg(out: &Output) -> f64 {
    let t = &out.table;
    let (roll, pitch, yaw) = (
        t.column("roll_deg").unwrap(),
        t.column("pitch_deg").unwrap(),
        t.column("yaw_deg").unwrap(),
    );
    (roll
        .iter()
        .zip(pitch)
        .zip(yaw)
        .map(|((r, p), y)| r * r + p * p + y * y)
        .sum::<f64>()
        / roll.len() as f64)
        .sqrt()
}

fn main() {
    let env = |k: &str| std::env::var(k).ok().and_then(|s| s.parse::<f64>().ok());
    let mut pd = hold::problem();
    if let Some(d) = env("IMPULSO_BENCH_DURATION_S") {
        pd.duration = d.min(pd.duration);
    }
    let horizon = env("IMPULSO_BENCH_HORIZON").map_or(20, |h| h as usize);
    if let Some(roll) = env("IMPULSO_BENCH_ROLL_DEG") {
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            pd.q_eci_from_b[0],
            pd.q_eci_from_b[1],
            pd.q_eci_from_b[2],
            pd.q_eci_from_b[3],
        )) * nalgebra::UnitQuaternion::from_axis_angle(
            &nalgebra::Vector3::x_axis(),
            roll.to_radians(),
        );
        let q = q.into_inner();
        pd.q_eci_from_b = [q.w, q.i, q.j, q.k];
    }
    let mut mpc = pd.clone();
    let spec = MpcSpec {
        horizon,
        max_rate: Some(1f64.to_radians()),
        ..MpcSpec::default()
    };
    mpc.control.as_mut().unwrap().law = Law::Mpc(spec);
    let ticks = (pd.duration / 0.1).ceil();
    let t0 = cpu_time();
    let out_pd = propagate(&pd, &mut Control::default()).expect("the PD hold runs");
    let t_pd = cpu_time() - t0;
    let t0 = cpu_time();
    let out = propagate(&mpc, &mut Control::default()).expect("the MPC hold runs");
    let t_mpc = cpu_time() - t0;
    let c = out.control.as_ref().unwrap();
    println!(
        "control/mpc hold {:.0} s at 10 Hz, horizon {horizon}: {:.2} ms/solve, {} solves in {ticks} periods ({:.1} s CPU against PD's {:.2} s), {} fallbacks; \
         MPC {:.3} g, {:.3} deg RMS, {} pulses; PD {:.3} g, {:.3} deg RMS, {} pulses",
        pd.duration,
        (t_mpc - t_pd) / (c.mpc_solves.max(1) as f64) * 1e3,
        c.mpc_solves,
        t_mpc,
        t_pd,
        c.fallbacks,
        out.propellant * 1e3,
        rms_deg(&out),
        c.pulses.iter().sum::<u64>(),
        out_pd.propellant * 1e3,
        rms_deg(&out_pd),
        out_pd.control.as_ref().unwrap().pulses.iter().sum::<u64>(),
    );
}

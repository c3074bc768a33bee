//! The controller against what real hardware does (docs/control.md, "Real sensors and
//! thrusters"): sensor bias and noise, explicit gains, failed valves, the PWPF modulator. The
//! vehicle is control.rs's 3U with cube8 at 10 mN, held in ECI with no gravity gradient and a
//! point-mass field, so that each equilibrium has a closed form.

use impulso_core::control::modulation::ModulationSpec;
use impulso_core::control::sensors::SensorSpec;
use impulso_core::control::{ControlSpec, ModeKind, TargetFrame};
use impulso_core::failures::{FailureSpec, Stuck};
use impulso_core::spec::Problem;
use impulso_core::thrusters::{cube8, Thruster};
use nalgebra::{Matrix3, Vector3};

use crate::common::*;
use crate::control::{control, cubesat_3u, mode, ISP, SIZE, THRUST};
use impulso_core::constants::MU_EARTH;

const WN: f64 = 0.3;
const ZETA: f64 = 0.9;

/// A 3U at rest, holding its initial attitude in ECI with ideal valves.
fn held(duration: f64, tweak: impl FnOnce(&mut ControlSpec)) -> Problem {
    let mut hold = mode(0.0, ModeKind::Hold);
    let mut c = control(0.0, WN, vec![]);
    let mut p = cubesat_3u([0.0; 3], duration, c.clone());
    hold.reference = TargetFrame::Eci;
    hold.q_ref_from_target = p.q_eci_from_b;
    c.modes = vec![hold];
    tweak(&mut c);
    p.control = Some(c);
    p.zonal_degree = 0;
    p.gravity_gradient = false;
    p
}

fn error_deg(out: &impulso_core::Output, time: f64) -> f64 {
    at(&out.table, "attitude_error_deg", time)
}

/// A rate bias b is damped as if it were a real rate: the attitude settles where the PD's two
/// terms cancel, θ = 2ζ b / ωn, and stays (the body at rest, so no torque is needed).
#[test]
fn realism_a_rate_bias_offsets_the_hold_by_two_zeta_b_over_wn() {
    let b = 1e-4;
    let out = run(&held(120.0, |c| {
        c.sensors = SensorSpec {
            rate_bias: [0.0, 0.0, b],
            ..Default::default()
        }
    }));
    let expected = (2.0 * ZETA * b / WN).to_degrees();
    let got = error_deg(&out, 120.0);
    // The transient has decayed by e^(−ζωn·120) = e^(−32). What is left is the allocation's
    // floor: duties below 1e-9 are dropped, so a torque below 1e-9 of the strongest z couples
    // (2 × 2bF) goes undelivered, and the attitude may rest that far from the balance.
    let floor = 1e-9 * 4.0 * 0.05 * THRUST / (box_inertia(4.0, SIZE)[2][2] * WN * WN);
    assert!(
        (got - expected).abs() < floor.to_degrees(),
        "{got} vs {expected} deg"
    );
}

/// An attitude bias: the law aligns what it sees, so the body rests off the target by the bias.
#[test]
fn realism_an_attitude_bias_moves_the_body_by_the_bias() {
    let bias = [0.004, -0.003, 0.0]; // 0.005 rad
    let out = run(&held(120.0, |c| {
        c.sensors = SensorSpec {
            attitude_bias: bias,
            ..Default::default()
        }
    }));
    let expected = 0.005f64.to_degrees();
    assert!(
        (error_deg(&out, 120.0) - expected).abs() < 1e-6 * expected,
        "{}",
        error_deg(&out, 120.0)
    );
}

/// Noise is drawn from the seed: the same seed gives the same run, another seed another; the
/// hold's error is the size of the noise, not zero and not diverging.
#[test]
fn realism_noise_repeats_with_its_seed() {
    let noisy = |seed| {
        held(60.0, |c| {
            c.sensors = SensorSpec {
                attitude_noise: 1e-4,
                rate_noise: 1e-5,
                seed,
                ..Default::default()
            }
        })
    };
    let (a, b, c) = (run(&noisy(1)), run(&noisy(1)), run(&noisy(2)));
    let col_a = col(&a.table, "attitude_error_deg");
    assert_eq!(col_a, col(&b.table, "attitude_error_deg"));
    assert_ne!(col_a, col(&c.table, "attitude_error_deg"));
    let worst = col_a[10..].iter().cloned().fold(0.0, f64::max);
    assert!(worst > 1e-4 && worst < 0.1, "{worst} deg");
}

/// Explicit gains equal to the bandwidth form's I ωn² and 2 I ζ ωn fly the same run.
#[test]
fn realism_explicit_gains_equal_to_the_bandwidth_fly_the_same() {
    let w0 = 2f64.to_radians();
    let base = |tweak: fn(&mut ControlSpec)| {
        let mut p = held(30.0, tweak);
        p.omega_b = [w0, -w0, w0];
        p
    };
    let a = run(&base(|_| {}));
    let b = run(&base(|c| {
        let i = box_inertia(4.0, SIZE);
        let d = [i[0][0], i[1][1], i[2][2]];
        c.kp = Some(d.map(|x| x * WN * WN));
        c.kd = Some(d.map(|x| x * 2.0 * ZETA * WN));
    }));
    let (ea, eb) = (
        col(&a.table, "attitude_error_deg"),
        col(&b.table, "attitude_error_deg"),
    );
    // The bandwidth form's gains scale with the inertia as propellant is used, the explicit
    // ones stay: they part by the fraction of the mass burnt, of the error itself.
    let burnt = a.propellant / 4.0;
    assert!(burnt > 0.0);
    let largest = ea.iter().cloned().fold(0.0, f64::max);
    for (x, y) in ea.iter().zip(eb) {
        assert!((x - y).abs() < 2.0 * burnt * largest, "{x} vs {y}");
    }
    let mut unstable = a_problem_with_gains([50.0, 50.0, 50.0]);
    assert!(impulso_core::propagate(&unstable, &mut impulso_core::Control::default()).is_err());
    unstable.control.as_mut().unwrap().kp = Some([1e-3; 3]);
    assert!(impulso_core::propagate(&unstable, &mut impulso_core::Control::default()).is_ok());
}

fn a_problem_with_gains(kp: [f64; 3]) -> Problem {
    held(1.0, |c| {
        c.kp = Some(kp);
        c.kd = Some([1e-2; 3]);
    })
}

fn thruster_torque(k: usize) -> Vector3<f64> {
    Thruster::from_spec(&cube8(SIZE, THRUST, Some(ISP))[k], &Vector3::zeros()).torque_b
}

/// A valve stuck on that the allocation is not told of is a constant disturbance torque τ_d:
/// the PD holds where its restoring torque balances it, I ωn² · 2 sin(φ/2) n = τ_d (the
/// quaternion law's error is 2 sin(φ/2) about the axis n), with the inertia at the current mass.
/// Told, the allocation counters it and the hold stays on target.
#[test]
fn realism_a_stuck_on_valve_offsets_the_hold_unless_the_allocation_is_told() {
    let stuck = [FailureSpec {
        thruster: 0,
        at: 10.0,
        stuck: Stuck::On,
    }];
    let make = |knows| {
        let mut p = held(150.0, |c| c.knows_failures = knows);
        p.failures = stuck.to_vec();
        p
    };
    let out = run(&make(false));
    let mass = at(&out.table, "mass_kg", 150.0);
    let inertia = Matrix3::from(box_inertia(4.0, SIZE)) * (mass / 4.0);
    let e = inertia.try_inverse().unwrap() * thruster_torque(0) / (WN * WN);
    let expected = (2.0 * (0.5 * e.norm()).asin()).to_degrees();
    let got = error_deg(&out, 150.0);
    // The pulse that answers each period comes at its start while the stuck valve pushes
    // throughout: the attitude ripples by parts in 1e4 of the offset about the balance.
    assert!(
        (got - expected).abs() < 2e-3 * expected,
        "{got} vs {expected} deg"
    );
    assert!(
        out.propellant > 140.0 * THRUST / (ISP * impulso_core::constants::G0),
        "the valve fired throughout"
    );

    let told = run(&make(true));
    let worst = col(&told.table, "attitude_error_deg")[60..]
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    assert!(worst < 0.02, "told: {worst} deg");
}

/// PWPF fires whole control periods only, and still damps a tumble to its dead band.
#[test]
fn realism_pwpf_detumbles_in_whole_periods() {
    let w0 = 5f64.to_radians();
    let mut c = control(0.01, 1.0, vec![mode(0.0, ModeKind::Detumble)]);
    c.modulation = ModulationSpec::Pwpf {
        km: 4.5,
        tau: 0.4,
        u_on: 0.45,
        u_off: 0.15,
    };
    let out = run(&cubesat_3u([w0, -w0, w0], 120.0, c));
    let report = out.control.as_ref().unwrap();
    for &t in &report.on_time {
        let periods = t / 0.1;
        assert!(
            (periods - periods.round()).abs() < 1e-9,
            "{t} s is not whole periods"
        );
    }
    // The dead band: no valve fires on a duty below u_on/Km = 0.1 of the axis's largest pure
    // torque (2bF, 2(a+c)F, 2bF: docs/layouts/cube8.md), so the damping τ = 2ζωn I ω stops
    // once |ω| < 0.1 τ_max / (2ζωn I) on each axis, and no sooner.
    let (a, b, c) = (0.5 * SIZE[0], 0.5 * SIZE[1], 0.5 * SIZE[2]);
    let tau_max = [2.0 * b * THRUST, 2.0 * (a + c) * THRUST, 2.0 * b * THRUST];
    let i = box_inertia(4.0, SIZE);
    let w = [
        last(&out.table, "wx_rad_s"),
        last(&out.table, "wy_rad_s"),
        last(&out.table, "wz_rad_s"),
    ];
    for k in 0..3 {
        let band = 0.1 * tau_max[k] / (2.0 * ZETA * 1.0 * i[k][k]);
        assert!(
            w[k].abs() < band,
            "axis {k}: {} deg/s, dead band {} deg/s",
            w[k].to_degrees(),
            band.to_degrees()
        );
    }
}

/// A burn along the velocity from an LVLH-aligned start: the controller gives the asked Δv along
/// its axis (ideal valves: to rounding), the vehicle gets it (the attitude pulses are couples),
/// and the semi-major axis grows as Gauss's equation says for a tangential push,
/// Δa = 2 a² v Δv / μ (the 10 s burn is short against the 5 700 s orbit; a point-mass field).
#[test]
fn realism_a_burn_gives_its_dv_along_the_velocity() {
    let dv = 0.05;
    let mut burn = mode(0.0, ModeKind::Burn);
    burn.toward = impulso_core::control::Toward::Velocity;
    burn.dv = dv;
    burn.align = 2f64.to_radians();
    let n = mean_motion(500e3);
    let mut p = cubesat_3u([0.0, -n, 0.0], 60.0, control(0.0, 0.5, vec![burn]));
    p.zonal_degree = 0;
    p.gravity_gradient = false;
    let out = run(&p);
    let given = out.control.as_ref().unwrap().burn_dv[0];
    // The last period asks exactly what is left; the allocation meets it to its tolerance (1e-10).
    assert!((given - dv).abs() < 1e-9 * dv, "{given}");
    // The axis follows the velocity, which turns at n through the T = 10 s burn (2 × 10 mN on
    // 4 kg): the vector sum is shorter by the chord, |∫ e dt| = T sinc(nT/2) ≈ T (1 − (nT)²/24).
    // The controller counts with the mass at each tick, the propagation with the mass falling
    // through the period: parts in 1e7 more.
    let burn_time = dv * 4.0 / (2.0 * THRUST);
    let expected_dv = dv * (1.0 - (n * burn_time).powi(2) / 24.0);
    let dv_eci = out.delta_v_eci.norm();
    assert!(
        (dv_eci - expected_dv).abs() < 1e-6 * dv,
        "{dv_eci} vs {expected_dv}"
    );
    let (a0, a1) = (col(&out.table, "a_m")[0], last(&out.table, "a_m"));
    let v = col(&out.table, "speed_m_s")[0];
    let expected = 2.0 * a0 * a0 * v * dv / MU_EARTH;
    assert!(
        ((a1 - a0) - expected).abs() < 1e-3 * expected,
        "Δa {} vs {expected} m",
        a1 - a0
    );
    // The table's burn mode column reads 4.
    assert_eq!(last(&out.table, "mode"), 4.0);
}

/// Ramped valves: a 1 N central thruster (no torque) fired for 1 s with a 0.1 s opening and a
/// 0.2 s closing ramp gives 1 − 0.05 + 0.1 N·s, and a 0.05 s pulse, shorter than the opening
/// ramp, reaches half thrust and gives ½·0.05·0.5 + ½·0.5·0.1 N·s; the Δv is the impulse over
/// the mass (no Isp: constant mass) to the integrator's tolerance.
#[test]
fn realism_ramped_valves_deliver_the_closed_form_impulse() {
    for (on, expected) in [(1.0, 1.05), (0.05, 0.5 * 0.05 * 0.5 + 0.5 * 0.5 * 0.1)] {
        let mut p = thesis(&[]);
        p.thrusters = vec![central_thruster([1.0, 0.0, 0.0], 1.0, None)];
        p.firings = vec![impulso_core::spec::FiringSpec {
            thruster: 0,
            start: 2.0,
            end: 2.0 + on,
        }];
        p.valves = impulso_core::ramps::ValveSpec {
            ramp_up: 0.1,
            ramp_down: 0.2,
        };
        let out = run(&p);
        assert!(
            (out.impulse - expected).abs() < 1e-14,
            "{} vs {expected}",
            out.impulse
        );
        assert!(
            (out.delta_v - expected / 5.0).abs() < 1e-9 * expected,
            "{} vs {}",
            out.delta_v,
            expected / 5.0
        );
        // The valve shows as firing through its tail: until 2 + on + its ramp down.
        let tail_end = 2.0 + on + 0.2 * (on / 0.1).min(1.0);
        let t = col(&out.table, "t_s");
        let firing = |time: f64| out.table.thrusters_on[t.iter().position(|&x| x >= time).unwrap()];
        assert!(firing(tail_end - 0.02) == 1 && firing(tail_end + 0.02) == 0);
    }
}

/// What the thrusters gave, averaged over each period, is what was commanded when the layout
/// can give it (ideal valves: each duty is a pulse of u·T, and the allocation meets the torque
/// to its tolerance), with no net force (cube8's couples); and holding ECI, the rate error is
/// the body rate.
#[test]
fn realism_the_torque_given_is_the_torque_commanded() {
    let w0 = 0.5f64.to_radians();
    let mut p = held(20.0, |_| {});
    p.omega_b = [w0, -w0, w0];
    let out = run(&p);
    let t = &out.table;
    let most = 2.0 * (0.05 + 0.17) * THRUST; // the strongest pure torque, about y
    let mut compared = 0;
    for k in 0..t.len() {
        for (cmd, given) in [
            ("torque_cmd_x_N_m", "torque_given_x_N_m"),
            ("torque_cmd_y_N_m", "torque_given_y_N_m"),
            ("torque_cmd_z_N_m", "torque_given_z_N_m"),
        ] {
            let (c, g) = (col(t, cmd)[k], col(t, given)[k]);
            assert!(
                (c - g).abs() < 1e-9 * most,
                "row {k}: {cmd} {c} against {g}"
            );
            compared += (c != 0.0) as usize;
        }
        for f in ["force_given_x_N", "force_given_y_N", "force_given_z_N"] {
            assert!(
                col(t, f)[k].abs() < 1e-9 * THRUST,
                "row {k}: {f} = {}",
                col(t, f)[k]
            );
        }
        let w = (col(t, "wx_rad_s")[k].powi(2)
            + col(t, "wy_rad_s")[k].powi(2)
            + col(t, "wz_rad_s")[k].powi(2))
        .sqrt();
        assert!(
            (col(t, "rate_error_deg_s")[k] - w.to_degrees()).abs() < 1e-12,
            "row {k}"
        );
    }
    assert!(
        compared > 10,
        "the hold commanded torque in {compared} rows"
    );
}

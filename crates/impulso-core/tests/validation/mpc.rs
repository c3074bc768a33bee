//! Model predictive control (docs/control.md, "Model predictive control"): the 3U of control.rs
//! (cube8 at 10 mN, Isp 60 s, 10 ms minimum on-time, 10 Hz) on the same 90° yaw slew as the PD
//! law, against it.

use impulso_core::constants::{MU_EARTH, R_EARTH};
use impulso_core::control::mpc::Gains;
use impulso_core::control::mpc::Mpc;
use impulso_core::control::{ControlSpec, Law, ModeKind, ModeSpec, MpcSpec, TargetFrame};
use impulso_core::thrusters::{cube8, Thruster};
use impulso_core::{attitude, Output};
use nalgebra::{Matrix3, Vector3};

use crate::common::*;

const SIZE: [f64; 3] = [0.1, 0.1, 0.34];
const WN: f64 = 0.1;
const ZETA: f64 = 0.9;

/// The scenario's defaults (python/impulso/scenario/control.py).
pub fn mpc_spec() -> MpcSpec {
    MpcSpec::default()
}

/// The 90° yaw slew of control.rs (hold LVLH for 10 s, then slew at 1.5°/s for 60 s), for 220 s.
pub fn slew(law: Law) -> (impulso_core::spec::Problem, f64) {
    let n = (MU_EARTH / (R_EARTH + 500e3).powi(3)).sqrt();
    let (r, v) = circular(500e3, 51.6f64.to_radians(), 0.0);
    let mut p = thesis(&[]);
    p.mass = 4.0;
    p.inertia_b = box_inertia(4.0, SIZE);
    p.thrusters = cube8(SIZE, 0.01, Some(60.0));
    p.zonal_degree = 2;
    p.r_eci = r;
    p.v_eci = v;
    p.q_eci_from_b = q_lvlh(r, v, 0.0, 0.0, 0.0);
    p.omega_b = [0.0, -n, 0.0];
    p.duration = 220.0;
    p.output_step = 1.0;
    let target = attitude::quat_from_dcm(
        &attitude::dcm_from_euler321(90f64.to_radians(), 0.0, 0.0).transpose(),
    );
    let slew = ModeSpec {
        reference: TargetFrame::Lvlh,
        q_ref_from_target: attitude::quat_to_array(&target),
        max_rate: 1.5f64.to_radians(),
        ..ModeSpec::new(10.0, ModeKind::Slew)
    };
    let modes = vec![ModeSpec::new(0.0, ModeKind::Hold), slew];
    p.control = Some(ControlSpec {
        period: 0.1,
        natural_frequency: WN,
        damping: ZETA,
        min_on_time: 0.01,
        modes,
        law,
        ..Default::default()
    });
    // The loop's 1 % settling time after the reference stops (control.rs).
    (p, 10.0 + 60.0 + 100f64.ln() / (ZETA * WN))
}

/// What a slew run gives: the propellant, kg; the last time the error to the final target
/// exceeded 0.5°, s; the worst and RMS error from `settle` on, deg.
pub struct Figures {
    pub propellant: f64,
    pub settled_at: f64,
    pub worst: f64,
    pub rms: f64,
}

pub fn figures(out: &Output, settle: f64) -> Figures {
    let t = &out.table;
    let (ts, roll, pitch, yaw) = (
        col(t, "t_s"),
        col(t, "roll_deg"),
        col(t, "pitch_deg"),
        col(t, "yaw_deg"),
    );
    let (mut settled_at, mut worst, mut sum, mut count) = (0.0, 0.0f64, 0.0, 0.0);
    for k in 0..ts.len() {
        let err = (roll[k] * roll[k] + pitch[k] * pitch[k] + (yaw[k] - 90.0).powi(2)).sqrt();
        if err > 0.5 {
            settled_at = ts[k];
        }
        if ts[k] >= settle {
            worst = worst.max(err);
            sum += err * err;
            count += 1.0;
        }
    }
    Figures {
        propellant: out.propellant,
        settled_at,
        worst,
        rms: (sum / count).sqrt(),
    }
}

/// The same slew under MPC settles within 0.5° by the time the PD law must (its bandwidth's
/// 1 % settling time after the reference stops), on less propellant than the PD law.
#[test]
fn mpc_settles_the_slew_on_less_propellant_than_pd() {
    let (pd, settle) = slew(Law::Pd);
    let (mpc, _) = slew(Law::Mpc(mpc_spec()));
    let (pd, mpc) = (figures(&run(&pd), settle), figures(&run(&mpc), settle));
    eprintln!(
        "PD: {:.4} g, settled {:.0} s, worst {:.3} rms {:.3}; MPC: {:.4} g, settled {:.0} s, worst {:.3} rms {:.3}",
        pd.propellant * 1e3,
        pd.settled_at,
        pd.worst,
        pd.rms,
        mpc.propellant * 1e3,
        mpc.settled_at,
        mpc.worst,
        mpc.rms
    );
    assert!(
        mpc.worst < 0.5,
        "MPC: worst error after {settle} s: {} deg",
        mpc.worst
    );
    assert!(
        mpc.propellant < pd.propellant,
        "MPC {} kg, PD {} kg",
        mpc.propellant,
        pd.propellant
    );
}

/// Detumbling from 10°/s per axis with a 10 ms minimum on-time, the MPC ends each axis within the
/// rate change of one minimum pulse of its weakest couple, as the PD law does (control.rs). With
/// no attitude target the rate weighs `attitude_weight/ωn²` (ωn = 0.1 rad/s here): its deadband,
/// where a pulse's propellant outweighs the rate it removes, is then below that floor.
#[test]
fn mpc_detumbles_to_the_minimum_impulse_bit() {
    let (mut p, _) = slew(Law::Mpc(mpc_spec()));
    let w0 = 10f64.to_radians();
    p.omega_b = [w0, -w0, w0];
    p.duration = 120.0;
    let c = p.control.as_mut().unwrap();
    c.modes = vec![ModeSpec::new(0.0, ModeKind::Detumble)];
    let out = run(&p);
    let i = box_inertia(4.0, SIZE);
    let (b, cc) = (0.5 * SIZE[1], 0.5 * SIZE[2]);
    let floor = [
        2.0 * b * 0.01 * 0.01 / i[0][0],
        2.0 * cc * 0.01 * 0.01 / i[1][1],
        2.0 * b * 0.01 * 0.01 / i[2][2],
    ];
    let w = [
        last(&out.table, "wx_rad_s"),
        last(&out.table, "wy_rad_s"),
        last(&out.table, "wz_rad_s"),
    ];
    eprintln!(
        "MPC detumble: {w:?} rad/s, floor {floor:?}, {} g",
        out.propellant * 1e3
    );
    for k in 0..3 {
        assert!(
            w[k].abs() <= 1.5 * floor[k],
            "axis {k}: {} rad/s against a pulse of {} rad/s",
            w[k],
            floor[k]
        );
    }
}

fn cube8_mpc(spec: &MpcSpec) -> (Mpc, Vec<Thruster>, Matrix3<f64>) {
    let ts: Vec<Thruster> = cube8(SIZE, 0.01, Some(60.0))
        .iter()
        .map(|s| Thruster::from_spec(s, &Vector3::zeros()))
        .collect();
    let torques: Vec<_> = ts.iter().map(|t| t.torque_b).collect();
    let forces: Vec<_> = ts.iter().map(|t| t.force_b).collect();
    let flow: Vec<_> = ts.iter().map(|t| t.mdot).collect();
    let i = Matrix3::from(box_inertia(4.0, SIZE)).transpose();
    let gains = Gains::uniform(WN, ZETA);
    (
        Mpc::new(spec, &gains, 0.1, &torques, &forces, &flow, &i).unwrap(),
        ts,
        i,
    )
}

/// From errors of every size and sign, the programme's duties lie in [0, 1] (the solve refuses
/// an answer outside them by more than rounding), a large error saturates a valve (the bound is
/// active, not a clamp of an unbounded answer), and the torque they give turns the body back:
/// its projection on the error is negative.
#[test]
fn mpc_duties_stay_in_their_bounds_and_push_back() {
    let (mut mpc, ts, i) = cube8_mpc(&mpc_spec());
    let mut saturated = 0;
    for k in 0..40 {
        let s = (k as f64 * 0.7).sin();
        let c = (k as f64 * 1.3).cos();
        let size = 10f64.powf(-2.5 + 2.5 * (k as f64 / 40.0)); // 3 mrad to 1 rad
        let theta = Vector3::new(s, c, s * c).normalize() * size;
        let u = mpc
            .solve(
                &theta,
                &Vector3::zeros(),
                true,
                &Vector3::zeros(),
                &Vector3::zeros(),
                &i,
                |_| Vector3::zeros(),
            )
            .unwrap()
            .to_vec();
        assert!(u.iter().all(|d| (0.0..=1.0).contains(d)), "{u:?}");
        if u.iter().any(|&d| d == 1.0) {
            saturated += 1;
        }
        let tau = ts
            .iter()
            .zip(&u)
            .fold(Vector3::zeros(), |a, (t, &d)| a + d * t.torque_b);
        assert!(tau.dot(&theta) < 0.0, "error {theta}: torque {tau}");
    }
    assert!(saturated > 5, "{saturated} saturated");
}

/// Bad settings are refused by name.
#[test]
fn mpc_settings_are_checked() {
    for (spec, field) in [
        (
            MpcSpec {
                horizon: 0,
                ..mpc_spec()
            },
            "control.mpc.horizon",
        ),
        (
            MpcSpec {
                horizon: 201,
                ..mpc_spec()
            },
            "control.mpc.horizon",
        ),
        (
            MpcSpec {
                attitude_weight: 0.0,
                ..mpc_spec()
            },
            "control.mpc.attitude_weight",
        ),
        (
            MpcSpec {
                propellant_weight: f64::NAN,
                ..mpc_spec()
            },
            "control.mpc.propellant_weight",
        ),
        (
            MpcSpec {
                terminal_weight: -1.0,
                ..mpc_spec()
            },
            "control.mpc.terminal_weight",
        ),
    ] {
        let (p, _) = slew(Law::Mpc(spec));
        let e = p
            .control
            .as_ref()
            .unwrap()
            .validate(8, [1.0, 1.0, 1.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains(field), "{e}");
    }
}

#[test]
fn scratch_status() {
    let lim: f64 = std::env::var("LIM").unwrap().parse().unwrap();
    let spec = MpcSpec { max_rate: if lim > 0.0 { Some(lim.to_radians()) } else { None }, ..mpc_spec() };
    let (mut mpc, _ts, i) = cube8_mpc(&spec);
    let mut bad = 0;
    let mut total = 0;
    for a in 0..30 {
        for b in 0..30 {
            let th = -1.6 + 3.2 * a as f64 / 29.0;
            let w = (-3.0 + 6.0 * b as f64 / 29.0f64).to_radians();
            for axis in 0..3 {
                let mut t3 = Vector3::zeros(); t3[axis] = th;
                let mut w3 = Vector3::new(0.001, -0.002, 0.0005); w3[axis] = w;
                total += 1;
                if mpc.solve(&t3, &w3, true, &Vector3::zeros(), &Vector3::zeros(), &i, |_| Vector3::zeros()).is_err() { bad += 1; }
            }
        }
    }
    eprintln!("bad {bad} of {total}");
}

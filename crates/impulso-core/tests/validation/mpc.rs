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
        if u.contains(&1.0) {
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

/// Where the shortcut finds zero duties optimal without the solver, the solver agrees: over
/// errors and rates around the dead band (and across it), every period it skips is one where
/// Clarabel's duties are zero to its tolerance; and it does skip (most of the small errors).
#[test]
fn zero_duties_are_skipped_only_where_they_are_the_optimum() {
    for limit in [None, Some(1f64.to_radians())] {
        let spec = MpcSpec {
            max_rate: limit,
            ..mpc_spec()
        };
        let (mut fast, _, i) = cube8_mpc(&spec);
        let (mut slow, _, _) = cube8_mpc(&spec);
        slow.shortcut = false;
        let (mut skipped, mut total) = (0, 0);
        for k in 0..400 {
            let x = k as f64;
            let size = 10f64.powf(-4.5 + 2.5 * ((x * 0.618).fract())); // 0.002° to 0.6°
            let theta =
                Vector3::new((x * 0.7).sin(), (x * 1.3).cos(), (x * 2.1).sin()).normalize() * size;
            let rate = 10f64.powf(-6.0 + 2.5 * ((x * 0.414).fract()));
            let d_omega =
                Vector3::new((x * 0.9).cos(), (x * 0.5).sin(), (x * 1.7).cos()).normalize() * rate;
            let target = Vector3::new(0.0, -1.1e-3, 0.0);
            let accel = Vector3::new(1e-7, -2e-7, 5e-8) * (x * 0.3).sin();
            let before = fast.skipped;
            let a = fast
                .solve(
                    &theta,
                    &d_omega,
                    true,
                    &accel,
                    &Vector3::zeros(),
                    &i,
                    |_| target,
                )
                .unwrap()
                .to_vec();
            let b = slow
                .solve(
                    &theta,
                    &d_omega,
                    true,
                    &accel,
                    &Vector3::zeros(),
                    &i,
                    |_| target,
                )
                .unwrap()
                .to_vec();
            total += 1;
            if fast.skipped > before {
                skipped += 1;
                assert!(a.iter().all(|&d| d == 0.0));
                assert!(
                    b.iter().all(|&d| d < 1e-5),
                    "error {theta}, rate {d_omega}: the solver gives {b:?}"
                );
            } else {
                assert!(
                    a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-4),
                    "{a:?} against {b:?}"
                );
            }
        }
        eprintln!("limit {limit:?}: {skipped} of {total} skipped");
        assert!(skipped > total / 5, "{skipped} of {total} skipped");
    }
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

/// Basilisk's set-up (docs/control.md, "Beside Basilisk"): its MRP gains K = 8.206e-4 N·m and
/// P = 4.103e-3 N·m·s as `kp = K/4`, `kd = P` on every axis, point-mass gravity and the gravity
/// gradient, the 3U above, output every 0.1 s. `modes` from t = 0; the start at the 3-2-1
/// angles `angles_deg` from LVLH with the body rate `omega_b` (None: at rest in LVLH).
fn basilisk_case(
    law: Law,
    modes: Vec<ModeSpec>,
    duration: f64,
    angles_deg: [f64; 3],
    omega_b: Option<[f64; 3]>,
) -> impulso_core::spec::Problem {
    let (k, p_gain) = (8.206e-4, 4.103e-3);
    let (mut p, _) = slew(law);
    let n = (MU_EARTH / (R_EARTH + 500e3).powi(3)).sqrt();
    let [y, pi, r] = angles_deg.map(f64::to_radians);
    p.q_eci_from_b = q_lvlh(p.r_eci, p.v_eci, y, pi, r);
    p.omega_b = omega_b.unwrap_or([0.0, -n, 0.0]);
    p.zonal_degree = 0;
    p.gravity_gradient = true;
    p.duration = duration;
    p.output_step = 0.1;
    let c = p.control.as_mut().unwrap();
    c.kp = Some([k / 4.0; 3]);
    c.kd = Some([p_gain; 3]);
    c.modes = modes;
    p
}

/// The MPC beside PD: its defaults with a 1°/s rate limit (docs/control.md).
fn limited_mpc() -> Law {
    Law::Mpc(MpcSpec {
        max_rate: Some(1f64.to_radians()),
        ..mpc_spec()
    })
}

/// What a run of one of the four cases gives (docs/control.md, "MPC beside PD").
#[derive(Debug)]
struct Case {
    /// The time from which the test holds (error below 0.5°, or |ω| below 0.1°/s), s.
    settle: f64,
    /// Propellant by then and over the run, kg.
    to_settle: f64,
    total: f64,
    /// The largest |ω|, rad/s; the RMS attitude error over the run, deg.
    peak: f64,
    rms: f64,
    fallbacks: u64,
}

/// `error`: the error to the test (deg, or rad/s for the detumble) at each row.
fn case_figures(out: &Output, error: &[f64], bound: f64) -> Case {
    let t = &out.table;
    let ts = col(t, "t_s");
    let mass = col(t, "mass_kg");
    let k = error.iter().rposition(|&e| e > bound).map_or(0, |k| k + 1);
    let (wx, wy, wz) = (col(t, "wx_rad_s"), col(t, "wy_rad_s"), col(t, "wz_rad_s"));
    let peak = (0..ts.len())
        .map(|j| (wx[j] * wx[j] + wy[j] * wy[j] + wz[j] * wz[j]).sqrt())
        .fold(0.0, f64::max);
    let err = col(t, "attitude_error_deg");
    let rms = (err.iter().map(|e| e * e).sum::<f64>() / err.len() as f64).sqrt();
    Case {
        settle: if k < ts.len() { ts[k] } else { f64::NAN },
        to_settle: mass[0] - mass[k.min(ts.len() - 1)],
        total: out.propellant,
        peak,
        rms,
        fallbacks: out.control.as_ref().unwrap().fallbacks,
    }
}

/// The principal angle from the body to yaw 90° in LVLH at each row, deg (from the 3-2-1
/// angles: the rotation between them).
fn off_yaw_90(out: &Output) -> Vec<f64> {
    let t = &out.table;
    let (roll, pitch, yaw) = (col(t, "roll_deg"), col(t, "pitch_deg"), col(t, "yaw_deg"));
    let target = attitude::dcm_from_euler321(90f64.to_radians(), 0.0, 0.0);
    (0..roll.len())
        .map(|k| {
            let body = attitude::dcm_from_euler321(
                yaw[k].to_radians(),
                pitch[k].to_radians(),
                roll[k].to_radians(),
            );
            let c = ((body * target.transpose()).trace() - 1.0) / 2.0;
            c.clamp(-1.0, 1.0).acos().to_degrees()
        })
        .collect()
}

/// The rate change of one minimum pulse (10 ms) of the z couple (1+5 or 2+6: two 10 mN thrusters
/// 0.05 m off the axis) on the 3U, rad/s: the modulator's quantum, by which a rate can pass
/// the limit the plan keeps.
fn z_pulse() -> f64 {
    let i = box_inertia(4.0, SIZE);
    2.0 * 0.01 * 0.05 * 0.01 / i[2][2]
}

/// Runs PD and the MPC on one case and checks the MPC: no fallback, settled no later than PD
/// (10 % of PD's time: the test's own sampling and a pulse's timing move it by less), on less
/// propellant to settle and over the run.
fn mpc_beats_pd(
    name: &str,
    pd: &Output,
    mpc: &Output,
    error: impl Fn(&Output) -> Vec<f64>,
    bound: f64,
) -> (Case, Case) {
    let a = case_figures(pd, &error(pd), bound);
    let b = case_figures(mpc, &error(mpc), bound);
    eprintln!("{name}: PD {a:?}\n{name}: MPC {b:?}");
    assert_eq!(b.fallbacks, 0, "{name}: MPC fell back");
    assert!(
        b.settle <= 1.1 * a.settle,
        "{name}: MPC settles at {} s, PD at {} s",
        b.settle,
        a.settle
    );
    assert!(
        b.to_settle < a.to_settle,
        "{name}: MPC used {} kg to settle, PD {} kg",
        b.to_settle,
        a.to_settle
    );
    assert!(
        b.total < a.total,
        "{name}: MPC used {} kg over the run, PD {} kg",
        b.total,
        a.total
    );
    (a, b)
}

fn attitude_error(out: &Output) -> Vec<f64> {
    col(&out.table, "attitude_error_deg").to_vec()
}

/// The 90° yaw step (a hold of the target from LVLH): PD swings at 3.6°/s; the MPC keeps its
/// 1°/s limit (to one minimum pulse) and settles as soon on less propellant.
#[test]
fn mpc_step_slew_settles_with_pd_on_less_propellant() {
    let target = attitude::quat_from_dcm(
        &attitude::dcm_from_euler321(90f64.to_radians(), 0.0, 0.0).transpose(),
    );
    let hold = ModeSpec {
        reference: TargetFrame::Lvlh,
        q_ref_from_target: attitude::quat_to_array(&target),
        ..ModeSpec::new(0.0, ModeKind::Hold)
    };
    let run_with = |law| run(&basilisk_case(law, vec![hold], 150.0, [0.0; 3], None));
    let (_, b) = mpc_beats_pd(
        "step",
        &run_with(Law::Pd),
        &run_with(limited_mpc()),
        attitude_error,
        0.5,
    );
    assert!(
        b.peak <= 1f64.to_radians() + 1.5 * z_pulse(),
        "peak rate {} deg/s",
        b.peak.to_degrees()
    );
}

/// The 90° yaw slew whose reference turns at 1.5°/s: measured to the final target.
#[test]
fn mpc_ramped_slew_settles_with_pd_on_less_propellant() {
    let target = attitude::quat_from_dcm(
        &attitude::dcm_from_euler321(90f64.to_radians(), 0.0, 0.0).transpose(),
    );
    let slew = ModeSpec {
        reference: TargetFrame::Lvlh,
        q_ref_from_target: attitude::quat_to_array(&target),
        max_rate: 1.5f64.to_radians(),
        ..ModeSpec::new(0.0, ModeKind::Slew)
    };
    let run_with = |law| run(&basilisk_case(law, vec![slew], 150.0, [0.0; 3], None));
    let (_, b) = mpc_beats_pd(
        "ramp",
        &run_with(Law::Pd),
        &run_with(limited_mpc()),
        off_yaw_90,
        0.5,
    );
    assert!(
        b.peak <= 1f64.to_radians() + 1.5 * z_pulse(),
        "peak rate {} deg/s",
        b.peak.to_degrees()
    );
}

/// Without a rate limit the ramped slew's programme stalled short of its tolerances twice in
/// 70 s (near the dead band, at 2.3 s and 61.1 s) and PD answered; a second solve with looser
/// tolerances now answers those periods.
#[test]
fn mpc_ramped_slew_without_a_limit_never_falls_back() {
    let target = attitude::quat_from_dcm(
        &attitude::dcm_from_euler321(90f64.to_radians(), 0.0, 0.0).transpose(),
    );
    let slew = ModeSpec {
        reference: TargetFrame::Lvlh,
        q_ref_from_target: attitude::quat_to_array(&target),
        max_rate: 1.5f64.to_radians(),
        ..ModeSpec::new(0.0, ModeKind::Slew)
    };
    let out = run(&basilisk_case(
        Law::Mpc(mpc_spec()),
        vec![slew],
        70.0,
        [0.0; 3],
        None,
    ));
    assert_eq!(out.control.as_ref().unwrap().fallbacks, 0);
}

/// The detumble from (10, 10, 10)°/s to |ω| below 0.1°/s.
#[test]
fn mpc_detumbles_with_pd_on_less_propellant() {
    let w0 = 10f64.to_radians();
    let run_with = |law| {
        run(&basilisk_case(
            law,
            vec![ModeSpec::new(0.0, ModeKind::Detumble)],
            60.0,
            [0.0; 3],
            Some([w0; 3]),
        ))
    };
    let rate = |out: &Output| {
        let t = &out.table;
        let (wx, wy, wz) = (col(t, "wx_rad_s"), col(t, "wy_rad_s"), col(t, "wz_rad_s"));
        (0..wx.len())
            .map(|k| (wx[k] * wx[k] + wy[k] * wy[k] + wz[k] * wz[k]).sqrt())
            .collect()
    };
    mpc_beats_pd(
        "detumble",
        &run_with(Law::Pd),
        &run_with(limited_mpc()),
        rate,
        0.1f64.to_radians(),
    );
}

/// One orbit of LVLH hold from 1°/1°/1° (3-2-1 angles), with a 0.12°/s limit (about twice the
/// orbit rate): the MPC settles below 0.5° no later than PD, and spends less to settle and
/// over the orbit (PD answers every small error with a minimum pulse; the MPC only those worth
/// their propellant). The longest validation case: a solve most periods.
#[test]
fn mpc_holds_an_orbit_with_pd_on_less_propellant() {
    let n = (MU_EARTH / (R_EARTH + 500e3).powi(3)).sqrt();
    let hold = ModeSpec {
        reference: TargetFrame::Lvlh,
        ..ModeSpec::new(0.0, ModeKind::Hold)
    };
    let law = Law::Mpc(MpcSpec {
        max_rate: Some(0.12f64.to_radians()),
        ..mpc_spec()
    });
    let run_with = |law| {
        let mut p = basilisk_case(
            law,
            vec![hold],
            2.0 * std::f64::consts::PI / n,
            [1.0; 3],
            None,
        );
        p.output_step = 1.0;
        run(&p)
    };
    let (a, b) = mpc_beats_pd(
        "hold",
        &run_with(Law::Pd),
        &run_with(law),
        attitude_error,
        0.5,
    );
    eprintln!("hold RMS: PD {:.3} deg, MPC {:.3} deg", a.rms, b.rms);
}

//! The allocation's dual simplex against Clarabel (docs/control.md, "Allocation"): the same
//! optimum over many torques and several layouts, the torque delivered where it is reachable,
//! duties within [0, 1], and the fallback to Clarabel counted and equal.

use impulso_core::control::allocation::Allocator;
use impulso_core::spec::ThrusterSpec;
use impulso_core::thrusters::{cube8, Thruster};
use nalgebra::Vector3;

/// splitmix64: a seeded generator, so that a failure can be replayed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }
}

fn allocator(specs: &[ThrusterSpec]) -> (Allocator, Vec<Thruster>) {
    let ts: Vec<Thruster> = specs
        .iter()
        .map(|s| Thruster::from_spec(s, &Vector3::zeros()))
        .collect();
    let torques: Vec<_> = ts.iter().map(|t| t.torque_b).collect();
    let forces: Vec<_> = ts.iter().map(|t| t.force_b).collect();
    let flow: Vec<_> = ts
        .iter()
        .map(|t| {
            if t.mdot > 0.0 {
                t.mdot
            } else {
                t.force_b.norm()
            }
        })
        .collect();
    (Allocator::new(&torques, &forces, &flow).unwrap(), ts)
}

/// Twelve thrusters at random points of a 3U's faces, pointing anywhere, with random thrusts and Isp.
fn random12(rng: &mut Rng) -> Vec<ThrusterSpec> {
    (0..12)
        .map(|_| {
            let d = Vector3::new(rng.sym(), rng.sym(), rng.sym()).normalize();
            ThrusterSpec {
                position_b: [0.05 * rng.sym(), 0.05 * rng.sym(), 0.17 * rng.sym()],
                direction_b: d.into(),
                thrust: 0.005 + 0.01 * rng.next(),
                isp: Some(40.0 + 40.0 * rng.next()),
            }
        })
        .collect()
}

/// cube8 with thrusters 1 and 6 doubled at the same place (one copy with another Isp) and thruster
/// 3 doubled exactly: coincident columns, ties between optima, degenerate bases.
fn degenerate() -> Vec<ThrusterSpec> {
    let mut s = cube8([0.1, 0.1, 0.34], 0.01, Some(60.0));
    s.push(ThrusterSpec {
        isp: Some(40.0),
        ..s[0].clone()
    });
    s.push(s[5].clone());
    s.push(s[2].clone());
    s
}

fn layouts() -> Vec<(&'static str, Vec<ThrusterSpec>)> {
    let mut rng = Rng(9);
    vec![
        // The presets' vehicles: 1U (1 mN), 3U (10 mN), 6U (25 mN), all cube8.
        ("cube8 1U", cube8([0.1, 0.1, 0.1135], 0.001, Some(60.0))),
        ("cube8 3U", cube8([0.1, 0.1, 0.34], 0.01, Some(60.0))),
        ("cube8 6U", cube8([0.1, 0.2263, 0.366], 0.025, Some(40.0))),
        ("cube8 3U, no Isp", cube8([0.1, 0.1, 0.34], 0.01, None)),
        ("random 12", random12(&mut rng)),
        ("degenerate", degenerate()),
    ]
}

/// The largest torque about each axis the layout can make, N·m (a scale for the commands).
fn reach(ts: &[Thruster]) -> Vector3<f64> {
    let mut m = Vector3::zeros();
    for t in ts {
        m += t.torque_b.abs();
    }
    m * 0.5
}

/// Over 2 000 torques per layout (from a hundredth of the reach to twice it, so that about a
/// third saturate), in the order a run would meet them (each near the last, with jumps), the
/// simplex's objective equals Clarabel's to 1e-9 relative: Clarabel stops at a 1e-10 duality gap
/// and feasibility, so the two optima may differ by that times the weights, and a wrong basis
/// would be off by the cost of a pulse (order 1e-2 or more of the objective); and Clarabel's
/// duties, their torque error charged in full, never cost less. The duties lie in [0, 1], and a torque both deliver
/// exactly is delivered to 1e-11 of the reach (the simplex's primal tolerance on normalised data).
#[test]
fn allocation_simplex_gives_clarabels_optimum() {
    same_optimum_as_clarabel(None);
}

/// The same with Bland's smallest-index rule from the first pivot (the rule that cannot cycle,
/// which the solver otherwise takes only after 50 pivots in one solve).
#[test]
fn allocation_simplex_under_blands_rule_gives_clarabels_optimum() {
    same_optimum_as_clarabel(Some(0));
}

fn same_optimum_as_clarabel(bland_after: Option<usize>) {
    let mut rng = Rng(2026);
    for (name, specs) in layouts() {
        let (mut a, ts) = allocator(&specs);
        if let Some(b) = bland_after {
            a.set_bland_after(b);
        }
        let scale = reach(&ts);
        let mut tau = Vector3::zeros();
        for k in 0..2000 {
            let size = if rng.next() < 0.3 {
                2.0
            } else {
                10f64.powf(-2.0 + 2.0 * rng.next())
            };
            let fresh = Vector3::new(rng.sym(), rng.sym(), rng.sym()).component_mul(&scale) * size;
            // Mostly a small change from the last command, as between control periods.
            tau = if k % 10 == 0 {
                fresh
            } else {
                tau * 0.95 + fresh * 0.05
            };
            let u = a.solve(&tau).unwrap().to_vec();
            let reference = a.solve_reference(&tau).unwrap().to_vec();
            let (j, j_ref) = (a.objective(&tau, &u), a.reference_objective());
            assert!((j - j_ref).abs() <= 1e-9 * j_ref.abs(), "{name}, torque {k} {tau:?}: simplex {j}, Clarabel {j_ref} (its duties {}), {u:?} vs {reference:?}", a.objective(&tau, &reference));
            // Clarabel's duties, their torque error charged in full, never do better.
            assert!(
                j <= a.objective(&tau, &reference) * (1.0 + 1e-12),
                "{name}, torque {k}: simplex {j} above Clarabel's duties"
            );
            assert!(u.iter().all(|d| (0.0..=1.0).contains(d)), "{name}: {u:?}");
            let delivered = ts
                .iter()
                .zip(&u)
                .fold(Vector3::zeros(), |s, (t, &d)| s + d * t.torque_b);
            let delivered_ref = ts
                .iter()
                .zip(&reference)
                .fold(Vector3::zeros(), |s, (t, &d)| s + d * t.torque_b);
            if (delivered_ref - tau).amax() < 1e-8 * scale.amax() {
                assert!(
                    (delivered - tau).amax() < 1e-11 * scale.amax(),
                    "{name}: delivered {delivered} for {tau}"
                );
            }
        }
        assert_eq!(
            a.fallbacks, 0,
            "{name}: {} fallbacks in {} solves",
            a.fallbacks, a.solves
        );
    }
}

/// With the simplex allowed no pivot, every solve that needs one goes to Clarabel: counted, and
/// the same optimum.
#[test]
fn allocation_falls_back_to_clarabel_and_counts_it() {
    let (mut a, _) = allocator(&cube8([0.1, 0.1, 0.34], 0.01, Some(60.0)));
    a.set_max_pivots(0);
    let taus = [
        Vector3::new(1e-4, 0.0, 0.0),
        Vector3::new(0.0, -2e-4, 0.0),
        Vector3::new(0.0, 0.0, 3e-4),
    ];
    for tau in &taus {
        let u = a.solve(tau).unwrap().to_vec();
        a.solve_reference(tau).unwrap();
        let (j, j_ref) = (a.objective(tau, &u), a.reference_objective());
        assert!((j - j_ref).abs() <= 1e-9 * j_ref, "{j} vs {j_ref}");
    }
    assert_eq!(a.fallbacks, 3);
    // Allowed to pivot again, it answers on its own.
    a.set_max_pivots(500);
    a.solve(&taus[0]).unwrap();
    assert_eq!(a.fallbacks, 3);
}

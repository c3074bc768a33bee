//! Thrusters and their firing schedule. A schedule is cut into segments at every on/off edge;
//! within a segment the set of firing thrusters, and so the body force, torque and mass flow,
//! are constant, which is what lets the integrators treat every pulse exactly.

use nalgebra::Vector3;

use crate::constants::G0;
use crate::spec::{FiringSpec, ThrusterSpec};

/// Most thrusters a problem may have: one bit each in `thrusters_on`.
pub const MAX_THRUSTERS: usize = 64;

#[derive(Debug, Clone, Copy)]
pub struct Thruster {
    /// Force on the vehicle, body axes, N.
    pub force_b: Vector3<f64>,
    /// Torque about the centre of mass, body axes, N·m.
    pub torque_b: Vector3<f64>,
    /// Propellant mass flow, kg/s (0 without an Isp).
    pub mdot: f64,
}

impl Thruster {
    pub fn from_spec(spec: &ThrusterSpec, com_b: &Vector3<f64>) -> Self {
        let force_b = Vector3::from(spec.direction_b) * spec.thrust;
        let arm_b = Vector3::from(spec.position_b) - com_b;
        let mdot = spec.isp.map_or(0.0, |isp| spec.thrust / (isp * G0));
        Thruster {
            force_b,
            torque_b: arm_b.cross(&force_b),
            mdot,
        }
    }
}

/// What the firing thrusters apply together during one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads {
    pub force_b: Vector3<f64>,
    pub torque_b: Vector3<f64>,
    pub mdot: f64,
    /// Σ|F_i|, N: the rate of the scalar Δv budget times the mass.
    pub thrust_sum: f64,
}

impl Loads {
    pub const NONE: Loads = Loads {
        force_b: Vector3::new(0.0, 0.0, 0.0),
        torque_b: Vector3::new(0.0, 0.0, 0.0),
        mdot: 0.0,
        thrust_sum: 0.0,
    };

    pub fn of(thrusters: &[Thruster], mask: u64) -> Loads {
        let mut loads = Loads::NONE;
        for (k, t) in thrusters.iter().enumerate() {
            if mask & (1u64 << k) != 0 {
                loads.force_b += t.force_b;
                loads.torque_b += t.torque_b;
                loads.mdot += t.mdot;
                loads.thrust_sum += t.force_b.norm();
            }
        }
        loads
    }

    /// The thrusters at throttles `weights` (0..1 each; or their rates of change, per second).
    pub fn weighted(thrusters: &[Thruster], weights: &[f64]) -> Loads {
        let mut loads = Loads::NONE;
        for (t, &w) in thrusters.iter().zip(weights) {
            if w != 0.0 {
                loads.force_b += t.force_b * w;
                loads.torque_b += t.torque_b * w;
                loads.mdot += t.mdot * w;
                loads.thrust_sum += t.force_b.norm() * w;
            }
        }
        loads
    }

    pub fn is_none(&self) -> bool {
        self.thrust_sum == 0.0
    }
}

/// The thesis's 8-thruster layout (docs/conventions.md, "Thrusters") on a box of edges `size_b`: thruster k+1 at
/// index k, each at a corner, pushing along ±x or ±z.
pub fn cube8(size_b: [f64; 3], thrust: f64, isp: Option<f64>) -> Vec<ThrusterSpec> {
    let (a, b, c) = (0.5 * size_b[0], 0.5 * size_b[1], 0.5 * size_b[2]);
    let table: [([f64; 3], [f64; 3]); 8] = [
        ([-a, b, -c], [1.0, 0.0, 0.0]),
        ([-a, -b, c], [1.0, 0.0, 0.0]),
        ([-a, b, c], [0.0, 0.0, -1.0]),
        ([-a, -b, -c], [0.0, 0.0, 1.0]),
        ([a, -b, -c], [-1.0, 0.0, 0.0]),
        ([a, b, c], [-1.0, 0.0, 0.0]),
        ([a, -b, c], [0.0, 0.0, -1.0]),
        ([a, b, -c], [0.0, 0.0, 1.0]),
    ];
    table
        .iter()
        .map(|&(position_b, direction_b)| ThrusterSpec {
            position_b,
            direction_b,
            thrust,
            isp,
        })
        .collect()
}

/// A time interval with a constant set of firing thrusters (bit k for thruster index k).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub t0: f64,
    pub t1: f64,
    pub mask: u64,
}

/// Cuts [0, duration] at every firing edge. A thruster fires on `start ≤ t < end`; firings of
/// one thruster may overlap (they merge) and any number of thrusters may fire at once.
pub fn segments(firings: &[FiringSpec], duration: f64) -> Vec<Segment> {
    let mut edges: Vec<f64> = vec![0.0, duration];
    for f in firings {
        for t in [f.start, f.end] {
            if t > 0.0 && t < duration {
                edges.push(t);
            }
        }
    }
    edges.sort_by(f64::total_cmp);
    // Edges a few ulps apart would make a segment no step can resolve: merge them (the
    // sliver's impulse is below 1e-15 of a second's worth).
    edges.dedup_by(|b, a| *b - *a <= 8.0 * f64::EPSILON * b.abs().max(1.0));
    if edges.len() < 2 {
        edges = vec![0.0, duration];
    }
    let n = edges.len();
    edges[n - 1] = duration;
    edges
        .windows(2)
        .map(|w| {
            let mid = 0.5 * (w[0] + w[1]);
            let mask = firings
                .iter()
                .filter(|f| f.start <= mid && mid < f.end)
                .fold(0u64, |m, f| m | (1u64 << f.thruster));
            Segment {
                t0: w[0],
                t1: w[1],
                mask,
            }
        })
        .collect()
}

/// Total impulse of the schedule within [0, duration], N·s (overlaps of one thruster count once).
pub fn total_impulse(thrusters: &[Thruster], segs: &[Segment]) -> f64 {
    segs.iter()
        .map(|s| Loads::of(thrusters, s.mask).thrust_sum * (s.t1 - s.t0))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn firing(thruster: usize, start: f64, end: f64) -> FiringSpec {
        FiringSpec {
            thruster,
            start,
            end,
        }
    }

    #[test]
    fn overlapping_pulses_merge_and_edges_split() {
        let f = [
            firing(0, 1.0, 3.0),
            firing(0, 2.0, 4.0),
            firing(1, 2.5, 2.6),
        ];
        let s = segments(&f, 10.0);
        let masks: Vec<(f64, f64, u64)> = s.iter().map(|s| (s.t0, s.t1, s.mask)).collect();
        assert_eq!(
            masks,
            vec![
                (0.0, 1.0, 0),
                (1.0, 2.0, 1),
                (2.0, 2.5, 1),
                (2.5, 2.6, 3),
                (2.6, 3.0, 1),
                (3.0, 4.0, 1),
                (4.0, 10.0, 0)
            ]
        );
    }

    #[test]
    fn edges_closer_than_a_few_ulps_merge() {
        let s = segments(
            &[firing(0, 1.7e-288, 1.0), firing(1, 1.0 + 1e-16, 2.0)],
            10.0,
        );
        assert!(s.iter().all(|s| s.t1 - s.t0 > 1e-15), "{s:?}");
        assert_eq!(
            s[0],
            Segment {
                t0: 0.0,
                t1: 1.0,
                mask: 1
            }
        );
    }

    #[test]
    fn firings_past_the_end_are_clipped() {
        let s = segments(&[firing(2, 8.0, 12.0)], 10.0);
        assert_eq!(
            s.last().unwrap(),
            &Segment {
                t0: 8.0,
                t1: 10.0,
                mask: 4
            }
        );
    }
}

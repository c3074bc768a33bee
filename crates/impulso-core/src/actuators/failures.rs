//! Valve failures: from a given time a thruster stays shut whatever it is told (stuck off) or
//! fires at full thrust for the rest of the run (stuck on). They act on hand-written firings and
//! on the controller's pulses alike; a failure's time is a segment edge, so the impulse stays
//! exact.

use crate::actuators::thrusters::Segment;
pub use crate::spec::thrusters::{validate_failures as validate, FailureSpec, Stuck};

/// The masks of thrusters failed by `t`: (stuck off, stuck on).
pub fn masks_at(failures: &[FailureSpec], t: f64) -> (u64, u64) {
    failures
        .iter()
        .filter(|f| f.at <= t)
        .fold((0, 0), |(off, on), f| match f.stuck {
            Stuck::Off => (off | 1 << f.thruster, on),
            Stuck::On => (off, on | 1 << f.thruster),
        })
}

/// What the valves do in a segment whose commanded set is `mask`, at the segment's midpoint.
pub fn delivered(failures: &[FailureSpec], mask: u64, mid: f64) -> u64 {
    let (off, on) = masks_at(failures, mid);
    (mask & !off) | on
}

/// The schedule's segments as the failed valves deliver them, cut at each failure time.
pub fn apply(failures: &[FailureSpec], segs: Vec<Segment>) -> Vec<Segment> {
    if failures.is_empty() {
        return segs;
    }
    let mut out = Vec::with_capacity(segs.len() + failures.len());
    for s in segs {
        let mut cuts: Vec<f64> = failures
            .iter()
            .map(|f| f.at)
            .filter(|&t| t > s.t0 && t < s.t1)
            .collect();
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let mut t0 = s.t0;
        for t1 in cuts.into_iter().chain(std::iter::once(s.t1)) {
            out.push(Segment {
                t0,
                t1,
                mask: delivered(failures, s.mask, 0.5 * (t0 + t1)),
            });
            t0 = t1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stuck_valve_overrides_the_schedule_from_its_time() {
        let failures = [
            FailureSpec {
                thruster: 0,
                at: 2.0,
                stuck: Stuck::Off,
            },
            FailureSpec {
                thruster: 1,
                at: 5.0,
                stuck: Stuck::On,
            },
        ];
        let segs = vec![
            Segment {
                t0: 0.0,
                t1: 3.0,
                mask: 0b01,
            },
            Segment {
                t0: 3.0,
                t1: 10.0,
                mask: 0b01,
            },
        ];
        let got: Vec<_> = apply(&failures, segs)
            .iter()
            .map(|s| (s.t0, s.t1, s.mask))
            .collect();
        assert_eq!(
            got,
            vec![
                (0.0, 2.0, 0b01),
                (2.0, 3.0, 0b00),
                (3.0, 5.0, 0b00),
                (5.0, 10.0, 0b10)
            ]
        );
    }

    #[test]
    fn a_thruster_fails_once_and_exists() {
        let f = |thruster| FailureSpec {
            thruster,
            at: 1.0,
            stuck: Stuck::Off,
        };
        assert!(validate(&[f(0), f(1)], 2).is_ok());
        assert!(validate(&[f(0), f(0)], 2).is_err());
        assert!(validate(&[f(2)], 2).is_err());
    }
}

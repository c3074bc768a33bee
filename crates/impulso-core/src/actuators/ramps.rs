//! Valve opening and closing ramps: a valve's thrust does not jump. Told to open, its throttle
//! (0..1 of the thrust) rises at `1/ramp_up` until full; told to close, it falls at
//! `1/ramp_down` from wherever it got to. A pulse shorter than the opening ramp never reaches
//! full thrust, and every pulse leaves a tail after its command ends.
//!
//! Between command edges and the instants a throttle reaches 0 or 1, every throttle is linear
//! in time: the run is cut there, and each piece is integrated with loads that vary linearly
//! (coupled.rs, `Burn`), so the delivered impulse stays exact under any integrator. A pulse of
//! length D ≥ ramp_up delivers F (D − ramp_up/2 + ramp_down/2).
//!
//! Time is a double: at t a stretch shorter than 8 ε t (ε the machine epsilon) is below what
//! `t + stretch` resolves (the segments' edges are merged at the same width, thrusters.rs). A
//! ramp is therefore 0 or at least [`shortest_ramp`] of the run (refused otherwise, naming the
//! bound), and a throttle whose remaining ramp falls below that width reaches its end at once:
//! every stretch but a segment's last completes a ramp, so a segment takes at most 2n + 1
//! stretches for n valves, however the edges round.

use crate::error::{Error, Result};
pub use crate::spec::thrusters::{shortest_ramp, ValveSpec};

/// Below this a stretch starting at `t` does not advance `t` reliably.
fn resolution(t: f64) -> f64 {
    8.0 * f64::EPSILON * t.abs().max(1.0)
}

/// The throttles of every valve, carried across the run.
pub struct Valves {
    spec: ValveSpec,
    level: Vec<f64>,
    slope: Vec<f64>,
}

impl Valves {
    pub fn new(spec: ValveSpec, thrusters: usize) -> Self {
        Valves {
            spec,
            level: vec![0.0; thrusters],
            slope: vec![0.0; thrusters],
        }
    }

    /// Runs [t0, t1] with the valves in `mask` told to be open: `piece(a, b, levels at a,
    /// slopes)` for each stretch over which every throttle is linear, in order.
    pub fn run(
        &mut self,
        t0: f64,
        t1: f64,
        mask: u64,
        mut piece: impl FnMut(f64, f64, &[f64], &[f64]) -> Result<()>,
    ) -> Result<()> {
        let (up, down) = (self.spec.ramp_up, self.spec.ramp_down);
        let mut a = t0;
        // At most 2n + 1 stretches (the module's documentation); past that, a defect of ours.
        for _ in 0..2 * self.level.len() + 4 {
            let mut until = t1;
            let width = resolution(a);
            for (i, (level, slope)) in self.level.iter_mut().zip(&mut self.slope).enumerate() {
                let open = mask & (1u64 << i) != 0;
                *slope = 0.0;
                if open && *level < 1.0 {
                    let left = (1.0 - *level) * up;
                    if left <= width {
                        *level = 1.0;
                    } else {
                        *slope = 1.0 / up;
                        until = until.min(a + left);
                    }
                } else if !open && *level > 0.0 {
                    let left = *level * down;
                    if left <= width {
                        *level = 0.0;
                    } else {
                        *slope = -1.0 / down;
                        until = until.min(a + left);
                    }
                }
            }
            // A stretch a few ulps long would give the integrator nothing to resolve.
            let b = if t1 - until <= 8.0 * f64::EPSILON * t1.abs().max(1.0) {
                t1
            } else {
                until
            };
            piece(a, b, &self.level, &self.slope)?;
            for (level, slope) in self.level.iter_mut().zip(&self.slope) {
                // Landing on 0 or 1 exactly: no drift across many pulses.
                *level = (*level + slope * (b - a)).clamp(0.0, 1.0);
                if (*level - 1.0).abs() < 1e-12 {
                    *level = 1.0;
                } else if *level < 1e-12 {
                    *level = 0.0;
                }
            }
            if b >= t1 {
                return Ok(());
            }
            a = b;
        }
        Err(Error::Internal {
            reason: format!("the valve ramps did not advance past t = {a} s"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫ throttle over a command: full pulses give D − up/2 + down/2; one shorter than the
    /// opening ramp rises to D/up and falls from there.
    fn impulse(spec: ValveSpec, on: f64, end: f64) -> f64 {
        let mut v = Valves::new(spec, 1);
        let mut total = 0.0;
        let mut add = |a: f64, b: f64, l: &[f64], s: &[f64]| {
            total += (l[0] + 0.5 * s[0] * (b - a)) * (b - a);
            Ok(())
        };
        v.run(0.0, on, 1, &mut add).unwrap();
        v.run(on, end, 0, &mut add).unwrap();
        total
    }

    #[test]
    fn a_ramped_pulse_delivers_its_closed_form() {
        let spec = ValveSpec {
            ramp_up: 0.1,
            ramp_down: 0.2,
        };
        assert!((impulse(spec, 1.0, 3.0) - (1.0 - 0.05 + 0.1)).abs() < 1e-15);
        // 0.05 s: up to 0.5, then down from 0.5 over 0.1 s
        assert!((impulse(spec, 0.05, 3.0) - (0.5 * 0.05 * 0.5 + 0.5 * 0.5 * 0.1)).abs() < 1e-15);
        assert_eq!(impulse(ValveSpec::default(), 0.3, 1.0), 0.3);
    }

    /// Ramps a few ulps of their time long, or below one (not a valid spec: the run refuses
    /// them, but the loop must end whatever it is given): each segment ends in at most 2n + 1
    /// stretches, every stretch advances, and the throttles end at 0 or 1.
    #[test]
    fn ramps_at_or_below_the_resolution_of_their_time_end_in_few_stretches() {
        for (t0, up, down) in [
            (2e6, 1e-10, 1e-300),
            (2e6, 7.1e-9, 7.3e-9),
            (1e3, 1e-15, 2.3e-13),
            (0.0, 1e-300, 1e-16),
        ] {
            let mut v = Valves::new(
                ValveSpec {
                    ramp_up: up,
                    ramp_down: down,
                },
                3,
            );
            let mut t = t0;
            for (k, mask) in [0b011u64, 0b110, 0b000, 0b101, 0b000]
                .into_iter()
                .enumerate()
            {
                let end = t0 + 0.25 * (k + 1) as f64;
                let mut stretches = 0;
                v.run(t, end, mask, |a, b, _, _| {
                    stretches += 1;
                    assert!(b > a, "{a} {b}");
                    Ok(())
                })
                .unwrap();
                assert!(
                    stretches <= 2 * 3 + 1,
                    "{stretches} stretches at {t0}, {up}, {down}"
                );
                t = end;
            }
            assert!(v.level.iter().all(|&l| l == 0.0), "{:?}", v.level);
        }
    }
}

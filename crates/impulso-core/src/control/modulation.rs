//! Pulse-width modulation with a minimum on-time (the valve's minimum impulse bit).
//!
//! Each control period a thruster's duty `u` asks for `u·T` seconds of thrust. A valve cannot
//! open for less than `min_on`: the asked time is added to a remainder, and the valve fires for
//! the whole remainder (at most the period) once it reaches `min_on`. Over many periods the
//! delivered on-time follows the asked one to within `min_on`, and no pulse is ever shorter
//! than the minimum (the "remainder" trigger; a plain threshold would drop every small request,
//! and the attitude would never settle below the deadband it creates).
//! Pulses start at the period's start, so every valve edge is a known segment edge.

pub struct Modulator {
    min_on: f64,
    remainder: Vec<f64>,
}

impl Modulator {
    pub fn new(thrusters: usize, min_on: f64) -> Self {
        Modulator { min_on, remainder: vec![0.0; thrusters] }
    }

    /// Forget what was owed (a new mode asks for a new kind of motion).
    pub fn reset(&mut self) {
        self.remainder.fill(0.0);
    }

    /// The on-time asked and not yet given, s, per thruster (each below the minimum).
    pub fn owed(&self) -> &[f64] {
        &self.remainder
    }

    /// On-times, s, for duties `duty` over a period `period`, written into `on`.
    pub fn on_times(&mut self, duty: &[f64], period: f64, on: &mut [f64]) {
        for ((o, r), &u) in on.iter_mut().zip(&mut self.remainder).zip(duty) {
            *r += u * period;
            if *r >= self.min_on && *r > 0.0 {
                *o = r.min(period);
                *r -= *o;
            } else {
                *o = 0.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_pulse_is_shorter_than_the_minimum_and_the_time_asked_is_delivered() {
        let (period, min_on) = (0.1, 0.01);
        let mut m = Modulator::new(1, min_on);
        let mut on = [0.0];
        let (mut asked, mut given) = (0.0, 0.0);
        for k in 0..1000 {
            let duty = 0.013 * (1.0 + (k as f64 * 0.37).sin()); // 0..2.6 ms asked a period
            m.on_times(&[duty], period, &mut on);
            assert!(on[0] == 0.0 || on[0] >= min_on - 1e-15, "{}", on[0]);
            asked += duty * period;
            given += on[0];
        }
        assert!((asked - given).abs() <= min_on, "asked {asked}, given {given}");
    }

    #[test]
    fn without_a_minimum_the_duty_is_the_pulse() {
        let mut m = Modulator::new(2, 0.0);
        let mut on = [0.0; 2];
        m.on_times(&[0.25, 0.0], 0.1, &mut on);
        assert_eq!(on, [0.025, 0.0]);
    }
}

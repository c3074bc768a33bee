//! Pulse-width modulation with a minimum on-time (the valve's minimum impulse bit).
//!
//! Each control period a thruster's duty `u` asks for `u·T` seconds of thrust. A valve cannot
//! open for less than `min_on`: the asked time is added to a remainder, and the valve fires for
//! the whole remainder (at most the period) once it reaches `min_on`. Over many periods the
//! delivered on-time follows the asked one to within `min_on`, and no pulse is ever shorter
//! than the minimum (the "remainder" trigger; a plain threshold would drop every small request,
//! and the attitude would never settle below the deadband it creates).
//! Pulses start at the period's start, so every valve edge is a known segment edge.
//!
//! The pulse-width pulse-frequency modulator (PWPF: a first-order filter ahead of a Schmitt
//! trigger; Wie, *Space Vehicle Dynamics and Control*, §7.4) is the other choice. Sampled at the
//! control rate, each valve is on or off for whole periods: its filter state follows
//! `τ ḟ = Km (u − y) − f` exactly over the period (`y` the valve, 0 or 1), the valve opens once
//! `f ≥ u_on` and closes once `f ≤ u_off`. Duties below `u_on / Km` never fire (its dead band).

pub use crate::spec::control::ModulationSpec;

pub struct Modulator {
    spec: ModulationSpec,
    min_on: f64,
    /// Remainder: the on-time owed, s; PWPF: the filter state.
    state: Vec<f64>,
    /// PWPF: the valve's state over the last period.
    open: Vec<bool>,
}

impl Modulator {
    pub fn new(thrusters: usize, min_on: f64, spec: ModulationSpec) -> Self {
        Modulator {
            spec,
            min_on,
            state: vec![0.0; thrusters],
            open: vec![false; thrusters],
        }
    }

    /// Forget what was owed (a new mode asks for a new kind of motion).
    pub fn reset(&mut self) {
        self.state.fill(0.0);
        self.open.fill(false);
    }

    /// The remainder trigger's on-time asked and not yet given, s, per thruster (each below
    /// the minimum); the model predictive control counts it as given (it uses no PWPF).
    pub fn owed(&self) -> &[f64] {
        &self.state
    }

    /// On-times, s, for duties `duty` over a period `period`, written into `on`.
    pub fn on_times(&mut self, duty: &[f64], period: f64, on: &mut [f64]) {
        match self.spec {
            ModulationSpec::Remainder => self.remainder(duty, period, on),
            ModulationSpec::Pwpf {
                km,
                tau,
                u_on,
                u_off,
            } => {
                let a = (-period / tau).exp();
                for (((o, f), y), &u) in on
                    .iter_mut()
                    .zip(&mut self.state)
                    .zip(&mut self.open)
                    .zip(duty)
                {
                    let held = if *y { 1.0 } else { 0.0 };
                    *f = a * *f + (1.0 - a) * km * (u - held);
                    *y = if *f >= u_on {
                        true
                    } else if *f <= u_off {
                        false
                    } else {
                        *y
                    };
                    *o = if *y { period } else { 0.0 };
                }
            }
        }
    }

    fn remainder(&mut self, duty: &[f64], period: f64, on: &mut [f64]) {
        for ((o, r), &u) in on.iter_mut().zip(&mut self.state).zip(duty) {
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
        let mut m = Modulator::new(1, min_on, ModulationSpec::Remainder);
        let mut on = [0.0];
        let (mut asked, mut given) = (0.0, 0.0);
        for k in 0..1000 {
            let duty = 0.013 * (1.0 + (k as f64 * 0.37).sin()); // 0..2.6 ms asked a period
            m.on_times(&[duty], period, &mut on);
            assert!(on[0] == 0.0 || on[0] >= min_on - 1e-15, "{}", on[0]);
            asked += duty * period;
            given += on[0];
        }
        assert!(
            (asked - given).abs() <= min_on,
            "asked {asked}, given {given}"
        );
    }

    #[test]
    fn without_a_minimum_the_duty_is_the_pulse() {
        let mut m = Modulator::new(2, 0.0, ModulationSpec::Remainder);
        let mut on = [0.0; 2];
        m.on_times(&[0.25, 0.0], 0.1, &mut on);
        assert_eq!(on, [0.025, 0.0]);
    }

    /// A steady duty above the dead band is delivered on average (to the quantisation of whole
    /// periods over the window), one below it never fires, and every pulse is whole periods.
    #[test]
    fn pwpf_follows_a_steady_duty_above_its_dead_band() {
        let spec = ModulationSpec::Pwpf {
            km: 4.5,
            tau: 0.4,
            u_on: 0.45,
            u_off: 0.15,
        };
        let period = 0.1;
        for (duty, fires) in [(0.3, true), (0.6, true), (0.09, false)] {
            let mut m = Modulator::new(1, 0.01, spec);
            let mut on = [0.0];
            let n = 2000;
            let mut given = 0.0;
            for _ in 0..n {
                m.on_times(&[duty], period, &mut on);
                assert!(on[0] == 0.0 || on[0] == period);
                given += on[0];
            }
            let mean = given / (n as f64 * period);
            if fires {
                // The filter's steady mean f̄ = Km (u − ȳ) lies between the trigger levels.
                assert!(
                    (mean - duty).abs() <= 0.45 / 4.5 + 1e-3,
                    "duty {duty}: {mean}"
                );
            } else {
                assert_eq!(mean, 0.0);
            }
        }
    }
}

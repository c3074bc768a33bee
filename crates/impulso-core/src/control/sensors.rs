//! What the controller sees: the true attitude and rate, off by a constant bias and a white
//! noise drawn afresh at every control tick, from a seeded generator (the same seed gives the
//! same run on any machine: ChaCha8 from `rand_chacha`, normal draws from `rand_distr`).
//!
//! The attitude error is a small rotation applied in body axes, `q_meas = q ⊗ exp(δθ / 2)`,
//! `δθ = bias + σ n`; the rate is `ω_meas = ω + bias + σ n`, `n ~ N(0, 1)` per axis.

pub use crate::spec::control::SensorSpec;
use nalgebra::{UnitQuaternion, Vector3};
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

pub struct Sensors {
    spec: SensorSpec,
    perfect: bool,
    rng: ChaCha8Rng,
}

impl Sensors {
    pub fn new(spec: &SensorSpec) -> Self {
        Sensors {
            spec: *spec,
            perfect: spec.is_perfect(),
            rng: ChaCha8Rng::seed_from_u64(spec.seed),
        }
    }

    fn draw(&mut self, sigma: f64) -> Vector3<f64> {
        if sigma == 0.0 {
            return Vector3::zeros();
        }
        let mut n = || -> f64 { StandardNormal.sample(&mut self.rng) };
        Vector3::new(n(), n(), n()) * sigma
    }

    /// The measured attitude and body rate for the true ones.
    pub fn measure(
        &mut self,
        q_eci_from_b: &UnitQuaternion<f64>,
        omega_b: &Vector3<f64>,
    ) -> (UnitQuaternion<f64>, Vector3<f64>) {
        if self.perfect {
            return (*q_eci_from_b, *omega_b);
        }
        let d_theta = Vector3::from(self.spec.attitude_bias) + self.draw(self.spec.attitude_noise);
        let d_omega = Vector3::from(self.spec.rate_bias) + self.draw(self.spec.rate_noise);
        (
            q_eci_from_b * UnitQuaternion::from_scaled_axis(d_theta),
            omega_b + d_omega,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perfect_sensors_see_the_truth_and_noisy_ones_repeat_with_their_seed() {
        let q = UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3);
        let w = Vector3::new(0.01, -0.02, 0.03);
        let mut perfect = Sensors::new(&SensorSpec {
            seed: 7,
            ..Default::default()
        });
        assert_eq!(perfect.measure(&q, &w), (q, w));
        let spec = SensorSpec {
            attitude_noise: 1e-3,
            rate_noise: 1e-4,
            seed: 42,
            ..Default::default()
        };
        let (mut a, mut b) = (Sensors::new(&spec), Sensors::new(&spec));
        let mut c = Sensors::new(&SensorSpec { seed: 43, ..spec });
        let (qa, wa) = a.measure(&q, &w);
        assert_eq!((qa, wa), b.measure(&q, &w));
        assert_ne!(wa, c.measure(&q, &w).1);
    }

    /// The sample statistics of many draws match the asked bias and σ (to 4 standard errors).
    #[test]
    fn the_rate_error_has_the_asked_bias_and_sigma() {
        let spec = SensorSpec {
            rate_noise: 2e-3,
            rate_bias: [1e-3, 0.0, -5e-4],
            seed: 1,
            ..Default::default()
        };
        let mut s = Sensors::new(&spec);
        let n = 20_000;
        let (mut sum, mut sq) = (Vector3::zeros(), Vector3::zeros());
        for _ in 0..n {
            let e = s.measure(&UnitQuaternion::identity(), &Vector3::zeros()).1;
            sum += e;
            sq += e.component_mul(&e);
        }
        let mean = sum / n as f64;
        for k in 0..3 {
            let var = sq[k] / n as f64 - mean[k] * mean[k];
            assert!(
                (mean[k] - spec.rate_bias[k]).abs() < 4.0 * 2e-3 / (n as f64).sqrt(),
                "{mean}"
            );
            assert!(
                (var.sqrt() / 2e-3 - 1.0).abs() < 4.0 / (2.0 * n as f64).sqrt(),
                "{var}"
            );
        }
    }
}

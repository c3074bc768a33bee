//! The day scenario of benches/README.md as the core's problem, for the benches that run it
//! (`day.rs`, and `batch.rs` over one orbit): included with `#[path]`, not a bench of its own.

use impulso_core::constants::{MU_EARTH, R_EARTH};
use impulso_core::frames::{dcm_eci_from_b, Reference};
use impulso_core::spec::{AttitudeModel, CentralBody, FiringSpec, IntegratorSpec, Method, Problem};
use impulso_core::{attitude, elements, thrusters::cube8};

/// The day scenario over `duration` s (86 400 for the day itself), a row every 10 s.
pub fn day_problem(method: Method, duration: f64) -> Problem {
    let (m, x, y, z) = (4.0, 0.1, 0.1, 0.34);
    let inertia_b = [
        [m / 12.0 * (y * y + z * z), 0.0, 0.0],
        [0.0, m / 12.0 * (x * x + z * z), 0.0],
        [0.0, 0.0, m / 12.0 * (x * x + y * y)],
    ];
    let (r, v) = elements::to_state(
        MU_EARTH,
        R_EARTH + 500e3,
        0.0,
        51.6f64.to_radians(),
        0.0,
        0.0,
        0.0,
    )
    .unwrap();
    let q = attitude::quat_from_dcm(&dcm_eci_from_b(Reference::Lvlh, &r, &v, 0.0, 0.0, 0.0));
    // Zero inertial rate: the body holds its initial inertial attitude until the pulses act.
    let mut firings = Vec::new();
    let mut t = 0.0;
    while t < duration {
        firings.push(FiringSpec {
            thruster: 0,
            start: t,
            end: t + 0.5,
        });
        firings.push(FiringSpec {
            thruster: 5,
            start: t,
            end: t + 0.5,
        });
        firings.push(FiringSpec {
            thruster: 1,
            start: t + 60.0,
            end: t + 60.5,
        });
        firings.push(FiringSpec {
            thruster: 4,
            start: t + 60.0,
            end: t + 60.5,
        });
        t += 600.0;
    }
    let (step, rtol) = match method {
        Method::Rk4 => (Some(0.1), 0.0),
        _ => (None, 1e-10),
    };
    Problem {
        duration,
        output_step: 10.0,
        body: CentralBody::default(),
        zonal_degree: 2,
        gravity_gradient: true,
        mass: m,
        inertia_b,
        inertia_scales_with_mass: true,
        com_b: [0.0; 3],
        thrusters: cube8([x, y, z], 0.01, None),
        firings,
        r_eci: r.into(),
        v_eci: v.into(),
        q_eci_from_b: attitude::quat_to_array(&q),
        omega_b: [0.0; 3],
        model: AttitudeModel::Nonlinear,
        integrator: IntegratorSpec {
            method,
            step,
            rtol,
            max_step: None,
            max_steps: 50_000_000,
        },
        min_altitude: 0.0,
        control: None,
        failures: vec![],
        valves: Default::default(),
        earth_orientation: None,
        output_times: None,
        environment: None,
        end_at_reentry: false,
    }
}

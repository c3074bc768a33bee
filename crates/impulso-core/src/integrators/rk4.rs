//! The classic fixed-step Runge–Kutta method of order 4 (Kutta 1901; HNW I, Table II.1.2),
//! with cubic Hermite dense output.

use super::tableau::{Controller, DenseKind, ErrorEstimate, Scheme, Tableau};

pub(crate) const RK4: Tableau = Tableau {
    stages: 4,
    c: &[0.0, 0.5, 0.5, 1.0],
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    order: 4.0,
    error: ErrorEstimate::None,
    dense: DenseKind::Hermite,
    // Unused: every rk4 step is accepted.
    control: Controller {
        safety: 1.0,
        fac_min: 1.0,
        fac_max: 1.0,
        beta: 0.0,
        expo: 0.0,
    },
};

/// RK4 as a type, for the engine's per-method monomorphisation.
pub(crate) struct Rk4;

impl Scheme for Rk4 {
    const TAB: &'static Tableau = &RK4;
}

//! Dormand–Prince 5(4) (Dormand & Prince 1980), as in Hairer's DOPRI5 (HNW I, Table II.5.2):
//! 5th-order solution, embedded 4th-order error estimate using the FSAL stage, and Shampine's
//! 4th-order continuous extension (coefficients `d1..d7` of Hairer's code).

use super::tableau::{Controller, DenseKind, ErrorEstimate, Scheme, Tableau};

pub(crate) const DOPRI5: Tableau = Tableau {
    stages: 6,
    c: &[0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0],
    a: &[
        &[],
        &[1.0 / 5.0],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
    ],
    b: &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
    order: 5.0,
    // e = b - b̂ (5th minus 4th order), over k1..k7 (k7 = f(t1, y1)).
    error: ErrorEstimate::Embedded(&[
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ]),
    dense: DenseKind::Quartic(&[
        -12715105075.0 / 11282082432.0,
        0.0,
        87487479700.0 / 32700410799.0,
        -10690763975.0 / 1880347072.0,
        701980252875.0 / 199316789632.0,
        -1453857185.0 / 822651844.0,
        69997945.0 / 29380423.0,
    ]),
    // Hairer's DOPRI5 defaults: safety 0.9, step ratio in [0.2, 10], beta = 0.04
    // (expo1 = 0.2 - 0.75·beta), which damps the step-size oscillation of plain control.
    control: Controller {
        safety: 0.9,
        fac_min: 0.2,
        fac_max: 10.0,
        beta: 0.04,
        expo: 0.2 - 0.75 * 0.04,
    },
};

/// DOPRI5 as a type, for the engine's per-method monomorphisation.
pub(crate) struct Dopri5;

impl Scheme for Dopri5 {
    const TAB: &'static Tableau = &DOPRI5;
}

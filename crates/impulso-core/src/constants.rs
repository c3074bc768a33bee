//! Default physical constants (docs/conventions.md, "Units and constants"). A problem carries its own copies.

/// Earth's gravitational parameter, m³/s² (EGM96).
pub const MU_EARTH: f64 = 3.986004418e14;
/// Earth's equatorial radius, m.
pub const R_EARTH: f64 = 6378137.0;
/// Unnormalised zonal coefficients J2..J6 (EGM96).
pub const J_EARTH: [f64; 5] = [
    1.08262668e-3,
    -2.53265649e-6,
    -1.61962159e-6,
    -2.27296083e-7,
    5.40681239e-7,
];
/// Earth's rotation rate, rad/s.
pub const OMEGA_EARTH: f64 = 7.2921159e-5;
/// Standard gravity for specific impulse, m/s².
pub const G0: f64 = 9.80665;

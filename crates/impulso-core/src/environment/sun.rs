//! The Sun's direction from the Earth, in GCRF, from the low-precision analytic series of
//! Montenbruck & Gill, *Satellite Orbits* (2000), §3.3.2: the Sun's mean anomaly and ecliptic
//! longitude, turned to the equator by the J2000 obliquity. The longitude of perihelion is
//! taken in the J2000 frame, where it advances 0.3225° a century (its 1.7195° in the equinox of
//! date less the 1.3970° of precession): without that the direction drifts by 12″ a year. Good
//! to 0.6′ over 1950–2050 (tests/validation/test_sun.py, against ERFA's epv00).

use nalgebra::Vector3;

/// Obliquity of the ecliptic at J2000, rad (23.43929111°).
const OBLIQUITY_J2000: f64 = 0.409_092_600_600_582_9;
/// The unit vector from the Earth to the Sun in GCRF, and the distance, m, at `t_tt_centuries`
/// Julian centuries of TT since J2000.0.
pub fn sun_gcrf(t_tt_centuries: f64) -> (Vector3<f64>, f64) {
    let t = t_tt_centuries;
    let m = (357.525_6_f64 + 35_999.049 * t).to_radians();
    let arcsec = |x: f64| (x / 3600.0).to_radians();
    // Ω + ω, the longitude of perihelion; then the equation of the centre to second order in e.
    let lambda = (282.94_f64 + 0.3225 * t).to_radians()
        + m
        + arcsec(6892.0) * m.sin()
        + arcsec(72.0) * (2.0 * m).sin();
    let distance = 149.619e9 - 2.499e9 * m.cos() - 0.021e9 * (2.0 * m).cos();
    let (s, c) = lambda.sin_cos();
    let (se, ce) = OBLIQUITY_J2000.sin_cos();
    (Vector3::new(c, s * ce, s * se), distance)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the March equinox of 2000 (20 March, 07:35 UT) the Sun crosses the equator at
    /// right ascension 0; at the June solstice (21 June, 01:48 UT) it stands at +23.44°.
    #[test]
    fn the_sun_is_on_the_equator_at_the_equinox_and_at_the_obliquity_at_the_solstice() {
        let days = |d: f64| d / 36_525.0;
        // 2000-03-20 07:35 UT is J2000 + 78.816 days (TT ≈ UT + 64 s)
        let (u, _) = sun_gcrf(days(78.816 + 64.0 / 86_400.0));
        assert!(u.z.abs() < 2e-4 && u.x > 0.999, "{u}");
        let (u, r) = sun_gcrf(days(172.575 + 64.0 / 86_400.0));
        assert!(
            (u.z.asin() - OBLIQUITY_J2000).abs() < 3e-4,
            "{}",
            u.z.asin().to_degrees()
        );
        assert!((r / 1.52e11 - 1.0).abs() < 3e-3, "aphelion is near: {r}");
    }
}

//! The Moon's position from the Earth, in GCRF, from the low-precision series of Montenbruck &
//! Gill, *Satellite Orbits* (2000), §3.3.2 (eqs. 3.47–3.49, after Brown's lunar theory as
//! abridged in the *Astronomical Almanac*): the mean longitude, the mean anomalies of the Moon and
//! the Sun, the argument of latitude and the elongation, the main periodic terms of the
//! ecliptic longitude, latitude and distance, turned to the equator by the J2000 obliquity as
//! `sun` does. The mean longitude's −1.3972° a century takes it from the equinox of date to J2000.
//! Accuracy against ERFA's moon98: tests/validation/test_moon.py.

use nalgebra::Vector3;

/// Obliquity of the ecliptic at J2000, rad (23.43929111°).
const OBLIQUITY_J2000: f64 = 0.409_092_600_600_582_9;

/// The Moon's geocentric position in GCRF, m, at `t_tt_centuries` Julian centuries of TT since
/// J2000.0.
pub fn moon_gcrf(t_tt_centuries: f64) -> Vector3<f64> {
    let t = t_tt_centuries;
    let deg = |x: f64| x.to_radians();
    let arcsec = |x: f64| (x / 3600.0).to_radians();
    let l0 = deg(218.316_17 + 481_267.880_88 * t - 1.3972 * t);
    let l = deg(134.962_92 + 477_198.867_53 * t);
    let lp = deg(357.525_43 + 35_999.049_44 * t);
    let f = deg(93.272_83 + 483_202.018_73 * t);
    let d = deg(297.850_27 + 445_267.111_35 * t);
    let lambda = l0
        + arcsec(
            22_640.0 * l.sin() + 769.0 * (2.0 * l).sin() - 4_586.0 * (l - 2.0 * d).sin()
                + 2_370.0 * (2.0 * d).sin()
                - 668.0 * lp.sin()
                - 412.0 * (2.0 * f).sin()
                - 212.0 * (2.0 * l - 2.0 * d).sin()
                - 206.0 * (l + lp - 2.0 * d).sin()
                + 192.0 * (l + 2.0 * d).sin()
                - 165.0 * (lp - 2.0 * d).sin()
                + 148.0 * (l - lp).sin()
                - 125.0 * d.sin()
                - 110.0 * (l + lp).sin()
                - 55.0 * (2.0 * f - 2.0 * d).sin(),
        );
    let beta = arcsec(
        18_520.0 * (f + lambda - l0 + arcsec(412.0 * (2.0 * f).sin() + 541.0 * lp.sin())).sin()
            - 526.0 * (f - 2.0 * d).sin()
            + 44.0 * (l + f - 2.0 * d).sin()
            - 31.0 * (-l + f - 2.0 * d).sin()
            - 25.0 * (-2.0 * l + f).sin()
            - 23.0 * (lp + f - 2.0 * d).sin()
            + 21.0 * (-l + f).sin()
            + 11.0 * (-lp + f - 2.0 * d).sin(),
    );
    let distance = 1e3
        * (385_000.0
            - 20_905.0 * l.cos()
            - 3_699.0 * (2.0 * d - l).cos()
            - 2_956.0 * (2.0 * d).cos()
            - 570.0 * (2.0 * l).cos()
            + 246.0 * (2.0 * l - 2.0 * d).cos()
            - 205.0 * (lp - 2.0 * d).cos()
            - 171.0 * (l + 2.0 * d).cos()
            - 152.0 * (l + lp - 2.0 * d).cos());
    let (sl, cl) = lambda.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let (se, ce) = OBLIQUITY_J2000.sin_cos();
    let ecl = Vector3::new(cl * cb, sl * cb, sb);
    Vector3::new(ecl.x, ce * ecl.y - se * ecl.z, se * ecl.y + ce * ecl.z) * distance
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_moon_stays_between_perigee_and_apogee_and_near_the_ecliptic() {
        // over 19 years (a nodal cycle): 356 000 to 407 000 km, within 5.3° of the ecliptic
        let pole = Vector3::new(0.0, -OBLIQUITY_J2000.sin(), OBLIQUITY_J2000.cos());
        let (mut near, mut far, mut lat) = (f64::INFINITY, 0.0f64, 0.0f64);
        for k in 0..7000 {
            let r = moon_gcrf(k as f64 / 36_525.0);
            near = near.min(r.norm());
            far = far.max(r.norm());
            lat = lat.max((r.dot(&pole) / r.norm()).asin().abs());
        }
        assert!(
            near > 355.5e6 && near < 357.5e6 && far > 406.0e6 && far < 407.5e6,
            "{near} {far}"
        );
        assert!(
            lat.to_degrees() > 5.0 && lat.to_degrees() < 5.35,
            "{}",
            lat.to_degrees()
        );
    }
}

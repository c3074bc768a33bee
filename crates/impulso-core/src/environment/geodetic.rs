//! WGS84 geodetic coordinates (docs/models.md, "Geodetic latitude, longitude and height").
//!
//! From an Earth-fixed (ITRF) position by Vermeille's closed form (H. Vermeille, "Direct
//! transformation from geocentric coordinates to geodetic coordinates", Journal of Geodesy 76,
//! 451–454, 2002): exact, no iteration, valid at the poles and everywhere outside the
//! ellipsoid's evolute (within ~43 km of the Earth's centre), which no orbit reaches.

use nalgebra::Vector3;

/// WGS84 semi-major axis, m (NIMA TR8350.2).
pub const WGS84_A: f64 = 6378137.0;
/// WGS84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257223563;
/// First eccentricity squared, `f (2 − f)`.
pub const WGS84_E2: f64 = WGS84_F * (2.0 - WGS84_F);

/// Geodetic latitude (rad), longitude (rad, −π..π) and height above the ellipsoid (m) of an
/// ITRF position (m).
pub fn geodetic_from_itrf(r_itrf: &Vector3<f64>) -> (f64, f64, f64) {
    let (x, y, z) = (r_itrf.x, r_itrf.y, r_itrf.z);
    let a2 = WGS84_A * WGS84_A;
    let e4 = WGS84_E2 * WGS84_E2;
    // Plain square roots, not hypot (five times slower): positions are far below overflow.
    let rho2 = x * x + y * y;
    let rho = rho2.sqrt();
    let p = rho2 / a2;
    let q = (1.0 - WGS84_E2) / a2 * z * z;
    let r = (p + q - e4) / 6.0;
    let s = e4 * p * q / (4.0 * r * r * r);
    let t = (1.0 + s + (s * (2.0 + s)).sqrt()).cbrt();
    let u = r * (1.0 + t + 1.0 / t);
    let v = (u * u + e4 * q).sqrt();
    let w = WGS84_E2 * (u + v - q) / (2.0 * v);
    let k = (u + v + w * w).sqrt() - w;
    let d = k * rho / (k + WGS84_E2);
    let dz = (d * d + z * z).sqrt();
    // Half-angle forms: no loss of precision at the poles or the equator.
    let lat = 2.0 * z.atan2(d + dz);
    let lon = y.atan2(x);
    let height = (k + WGS84_E2 - 1.0) / k * dz;
    (lat, lon, height)
}

/// The ITRF position (m) of a point at geodetic latitude and longitude (rad) and height (m).
pub fn itrf_from_geodetic(lat: f64, lon: f64, height: f64) -> Vector3<f64> {
    let (sl, cl) = lat.sin_cos();
    let (so, co) = lon.sin_cos();
    // Radius of curvature in the prime vertical.
    let n = WGS84_A / (1.0 - WGS84_E2 * sl * sl).sqrt();
    Vector3::new(
        (n + height) * cl * co,
        (n + height) * cl * so,
        (n * (1.0 - WGS84_E2) + height) * sl,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip(lat_deg: f64, lon_deg: f64, h: f64) {
        let r = itrf_from_geodetic(lat_deg.to_radians(), lon_deg.to_radians(), h);
        let (lat, lon, h2) = geodetic_from_itrf(&r);
        assert!(
            (lat.to_degrees() - lat_deg).abs() < 1e-9,
            "lat {lat_deg} {lon_deg} {h}: {}",
            lat.to_degrees()
        );
        if lat_deg.abs() < 90.0 {
            let dl = (lon.to_degrees() - lon_deg + 540.0).rem_euclid(360.0) - 180.0;
            assert!(
                dl.abs() < 1e-9,
                "lon {lat_deg} {lon_deg} {h}: {}",
                lon.to_degrees()
            );
        }
        assert!(
            (h2 - h).abs() < 1e-6,
            "height {lat_deg} {lon_deg} {h}: {h2}"
        );
    }

    #[test]
    fn round_trips_at_the_poles_the_equator_and_random_points() {
        for &h in &[-1000.0, 0.0, 400e3, 36000e3, 1e9] {
            for &lat in &[90.0, -90.0, 0.0, 89.999999, -45.0, 1e-9] {
                for &lon in &[0.0, 179.999, -120.0, 45.0] {
                    round_trip(lat, lon, h);
                }
            }
        }
        // A fixed-seed linear congruential generator: random points, reproducibly.
        let mut s: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..10_000 {
            let lat = (2.0 * next() - 1.0).asin().to_degrees();
            round_trip(lat, 360.0 * next() - 180.0, -5e3 + 2e6 * next());
        }
    }

    #[test]
    fn a_point_on_the_pole_and_on_the_equator() {
        let (lat, _, h) = geodetic_from_itrf(&Vector3::new(0.0, 0.0, 6356752.314245 + 100.0));
        assert!(
            (lat - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && (h - 100.0).abs() < 1e-6,
            "{h}"
        );
        let (lat, lon, h) = geodetic_from_itrf(&Vector3::new(0.0, -(WGS84_A + 5.0), 0.0));
        assert!(
            lat.abs() < 1e-15
                && (lon + std::f64::consts::FRAC_PI_2).abs() < 1e-15
                && (h - 5.0).abs() < 1e-8
        );
    }

    #[test]
    fn vallado_example_3_3() {
        // Vallado, Fundamentals of Astrodynamics and Applications (4th ed.), Example 3-3:
        // r = (6524.834, 6862.875, 6448.296) km gives φ_gd = 34.352496°, λ = 46.4464°,
        // h_ellp = 5085.22 km, to within one unit of each printed last digit (the book's
        // iteration stops there: the exact latitude is 34.35249515°, which ERFA's gc2gd gives too).
        let (lat, lon, h) = geodetic_from_itrf(&Vector3::new(6524.834e3, 6862.875e3, 6448.296e3));
        assert!(
            (lat.to_degrees() - 34.352496).abs() < 1e-6,
            "{}",
            lat.to_degrees()
        );
        assert!(
            (lon.to_degrees() - 46.4464).abs() < 5e-5,
            "{}",
            lon.to_degrees()
        );
        assert!((h / 1e3 - 5085.22).abs() < 5e-3, "{}", h / 1e3);
    }
}

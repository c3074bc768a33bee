//! The Harris-Priester atmosphere as Montenbruck & Gill, *Satellite Orbits* (2000), §3.5.2 give
//! it: the minimum (night) and maximum (day) densities of their Table 3.8 (mean solar activity,
//! 100 to 1000 km), interpolated exponentially in height, and blended by the angle ψ between the
//! satellite and the apex of the diurnal bulge, which lags the Sun by 30° in right ascension:
//!
//!   ρ = ρ_min + (ρ_max − ρ_min) cosⁿ(ψ/2),  cosⁿ(ψ/2) = ((1 + cos ψ)/2)^(n/2)   (eq. 3.104)
//!
//! The book takes r and the Sun in the true-of-date frame; we take both in GCRF. cos ψ is a dot
//! product, unchanged by any rotation applied to both; only the 30° turn about the pole depends
//! on the frame, and GCRF's pole is within 0.4° (precession since 2000) of the true pole, which
//! moves the bulge's apex by less than that: far below the model's own error of tens of percent.

use nalgebra::Vector3;

/// Table 3.8: height, km; ρ_min and ρ_max, g/km³ (= 1e-12 kg/m³).
const TABLE: [(f64, f64, f64); 50] = [
    (100.0, 497_400.0, 497_400.0),
    (120.0, 24_900.0, 24_900.0),
    (130.0, 8_377.0, 8_710.0),
    (140.0, 3_899.0, 4_059.0),
    (150.0, 2_122.0, 2_215.0),
    (160.0, 1_263.0, 1_344.0),
    (170.0, 800.8, 875.8),
    (180.0, 528.3, 601.0),
    (190.0, 361.7, 429.7),
    (200.0, 255.7, 316.2),
    (210.0, 183.9, 239.6),
    (220.0, 134.1, 185.3),
    (230.0, 99.49, 145.5),
    (240.0, 74.88, 115.7),
    (250.0, 57.09, 93.08),
    (260.0, 44.03, 75.55),
    (270.0, 34.30, 61.82),
    (280.0, 26.97, 50.95),
    (290.0, 21.39, 42.26),
    (300.0, 17.08, 35.26),
    (320.0, 10.99, 25.11),
    (340.0, 7.214, 18.19),
    (360.0, 4.824, 13.37),
    (380.0, 3.274, 9.955),
    (400.0, 2.249, 7.492),
    (420.0, 1.558, 5.684),
    (440.0, 1.091, 4.355),
    (460.0, 0.7701, 3.362),
    (480.0, 0.5474, 2.612),
    (500.0, 0.3916, 2.042),
    (520.0, 0.2819, 1.605),
    (540.0, 0.2042, 1.267),
    (560.0, 0.1488, 1.005),
    (580.0, 0.1092, 0.7997),
    (600.0, 0.08070, 0.6390),
    (620.0, 0.06012, 0.5123),
    (640.0, 0.04519, 0.4121),
    (660.0, 0.03430, 0.3325),
    (680.0, 0.02632, 0.2691),
    (700.0, 0.02043, 0.2185),
    (720.0, 0.01607, 0.1779),
    (740.0, 0.01281, 0.1452),
    (760.0, 0.01036, 0.1190),
    (780.0, 0.008496, 0.09776),
    (800.0, 0.007069, 0.08059),
    (840.0, 0.004680, 0.05741),
    (880.0, 0.003200, 0.04210),
    (920.0, 0.002210, 0.03130),
    (960.0, 0.001560, 0.02360),
    (1000.0, 0.001150, 0.01810),
];

/// The bulge's lag behind the Sun in right ascension, rad (30°).
const LAG: f64 = std::f64::consts::PI / 6.0;
/// The exponent n for low-inclination orbits; Montenbruck & Gill suggest 6 for polar ones.
pub const N_LOW_INCLINATION: f64 = 2.0;
pub const N_POLAR: f64 = 6.0;

/// The night and day densities, kg/m³, at geodetic height `height`, m, inside the table
/// (100 to 1000 km); None outside it.
pub fn harris_priester_bounds(height: f64) -> Option<(f64, f64)> {
    let h_km = height * 1e-3;
    // NaN fails both comparisons and is refused here
    if !(h_km >= TABLE[0].0 && h_km <= TABLE[TABLE.len() - 1].0) {
        return None;
    }
    // the band [h_k, h_k+1] holding h (the last one for 1000 km)
    let k = TABLE[1..TABLE.len() - 1].partition_point(|row| row.0 <= h_km);
    let (h0, min0, max0) = TABLE[k];
    // exponential interpolation, ρ = ρ₀ exp(−(h − h₀)/H) with the band's scale height
    // H = (h₁ − h₀)/ln(ρ₀/ρ₁) (the book's eq. 3.101), here as its inverse, worked out once
    let [inv_min, inv_max] = inverse_scale_heights()[k];
    let dh = h_km - h0;
    Some((
        min0 * (-dh * inv_min).exp() * 1e-12,
        max0 * (-dh * inv_max).exp() * 1e-12,
    ))
}

/// 1/H of each band for ρ_min and ρ_max, km⁻¹.
fn inverse_scale_heights() -> &'static [[f64; 2]; 49] {
    static INVERSE: std::sync::OnceLock<[[f64; 2]; 49]> = std::sync::OnceLock::new();
    INVERSE.get_or_init(|| {
        std::array::from_fn(|k| {
            let ((h0, min0, max0), (h1, min1, max1)) = (TABLE[k], TABLE[k + 1]);
            [
                (min0 / min1).ln() / (h1 - h0),
                (max0 / max1).ln() / (h1 - h0),
            ]
        })
    })
}

/// Density, kg/m³, at `r_gcrf` (m, GCRF), geodetic height `height` (m), with `sun_gcrf` the unit
/// vector to the Sun in the same frame and `n` the exponent of the bulge's cosine (2 for low
/// inclinations to 6 for polar orbits). 0 outside the table's 100 to 1000 km, as in the book.
pub fn harris_priester_density(
    r_gcrf: &Vector3<f64>,
    sun_gcrf: &Vector3<f64>,
    height: f64,
    n: f64,
) -> f64 {
    let Some((rho_min, rho_max)) = harris_priester_bounds(height) else {
        return 0.0;
    };
    // the bulge's apex: the Sun's direction turned by the lag about the pole (same declination)
    let (s, c) = LAG.sin_cos();
    let apex = Vector3::new(
        c * sun_gcrf.x - s * sun_gcrf.y,
        s * sun_gcrf.x + c * sun_gcrf.y,
        sun_gcrf.z,
    );
    let r_norm = r_gcrf.norm();
    let cos_psi = if r_norm > 0.0 {
        (apex.dot(r_gcrf) / r_norm).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let half = 0.5 * (1.0 + cos_psi);
    // the book's two exponents by multiplication, any other by powf
    let blend = if n == 2.0 {
        half
    } else if n == 6.0 {
        half * half * half
    } else {
        half.powf(0.5 * n)
    };
    rho_min + (rho_max - rho_min) * blend
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sun_at_ra(ra: f64) -> Vector3<f64> {
        Vector3::new(ra.cos(), ra.sin(), 0.0)
    }

    #[test]
    fn at_the_table_heights_night_and_day_are_the_tabulated_values() {
        let sun = sun_at_ra(0.0);
        for &(h, min, max) in &TABLE {
            let apex = Vector3::new(LAG.cos(), LAG.sin(), 0.0) * 7e6;
            let day = harris_priester_density(&apex, &sun, h * 1e3, 2.0);
            let night = harris_priester_density(&(-apex), &sun, h * 1e3, 6.0);
            assert!((day / (max * 1e-12) - 1.0).abs() < 1e-12, "{h} km: {day:e}");
            assert!(
                (night / (min * 1e-12) - 1.0).abs() < 1e-12,
                "{h} km: {night:e}"
            );
        }
    }

    #[test]
    fn between_the_heights_the_density_is_log_linear() {
        // halfway from 400 to 420 km: the geometric means
        let (min, max) = harris_priester_bounds(410e3).unwrap();
        assert!((min / ((2.249f64 * 1.558).sqrt() * 1e-12) - 1.0).abs() < 1e-12);
        assert!((max / ((7.492f64 * 5.684).sqrt() * 1e-12) - 1.0).abs() < 1e-12);
        assert!(harris_priester_bounds(99e3).is_none() && harris_priester_bounds(1001e3).is_none());
        assert!(harris_priester_bounds(f64::NAN).is_none());
        assert_eq!(
            harris_priester_density(&Vector3::new(7e6, 0.0, 0.0), &sun_at_ra(0.0), 1200e3, 2.0),
            0.0
        );
    }

    #[test]
    fn the_bulge_peaks_thirty_degrees_east_of_the_sun_and_n_narrows_it() {
        let sun = sun_at_ra(1.0);
        let at =
            |ra: f64, n: f64| harris_priester_density(&(sun_at_ra(ra) * 6.9e6), &sun, 500e3, n);
        let best = (0..3600)
            .map(|i| i as f64 * std::f64::consts::TAU / 3600.0)
            .max_by(|a, b| at(*a, 2.0).total_cmp(&at(*b, 2.0)))
            .unwrap();
        assert!((best - (1.0 + LAG)).abs() < 2e-3, "peak at {best}");
        // 90° from the apex: cos²(45°)=1/2 of the way from min to max for n = 2, 1/8 for n = 6
        let (min, max) = harris_priester_bounds(500e3).unwrap();
        let side = 1.0 + LAG + std::f64::consts::FRAC_PI_2;
        assert!(((at(side, 2.0) - min) / (max - min) - 0.5).abs() < 1e-12);
        assert!(((at(side, 6.0) - min) / (max - min) - 0.125).abs() < 1e-12);
    }
}

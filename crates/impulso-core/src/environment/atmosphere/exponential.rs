//! The piecewise exponential atmosphere of Vallado, *Fundamentals of Astrodynamics and
//! Applications* (4th ed., 2013), §8.6.2, Table 8-4: from each tabulated base altitude h₀ up to
//! the next, ρ = ρ₀ exp(−(h − h₀)/H) with that band's nominal density ρ₀ and scale height H. A
//! static, spherically symmetric model: no diurnal bulge, no solar cycle.

/// Table 8-4: base altitude, km; nominal density, kg/m³; scale height, km.
const BANDS: [(f64, f64, f64); 28] = [
    (0.0, 1.225, 7.249),
    (25.0, 3.899e-2, 6.349),
    (30.0, 1.774e-2, 6.682),
    (40.0, 3.972e-3, 7.554),
    (50.0, 1.057e-3, 8.382),
    (60.0, 3.206e-4, 7.714),
    (70.0, 8.770e-5, 6.549),
    (80.0, 1.905e-5, 5.799),
    (90.0, 3.396e-6, 5.382),
    (100.0, 5.297e-7, 5.877),
    (110.0, 9.661e-8, 7.263),
    (120.0, 2.438e-8, 9.473),
    (130.0, 8.484e-9, 12.636),
    (140.0, 3.845e-9, 16.149),
    (150.0, 2.070e-9, 22.523),
    (180.0, 5.464e-10, 29.740),
    (200.0, 2.789e-10, 37.105),
    (250.0, 7.248e-11, 45.546),
    (300.0, 2.418e-11, 53.628),
    (350.0, 9.518e-12, 53.298),
    (400.0, 3.725e-12, 58.515),
    (450.0, 1.585e-12, 60.828),
    (500.0, 6.967e-13, 63.822),
    (600.0, 1.454e-13, 71.835),
    (700.0, 3.614e-14, 88.667),
    (800.0, 1.170e-14, 124.64),
    (900.0, 5.245e-15, 181.05),
    (1000.0, 3.019e-15, 268.00),
];

/// Density, kg/m³, at geodetic height `height`, m. Above 1000 km the last band goes on (Vallado:
/// "> 1000 km"); below the surface the first band does, so the density stays finite and
/// monotonic for an integrator that steps a little under the ground before a re-entry stops it.
/// A NaN height gives NaN.
pub fn exponential_density(height: f64) -> f64 {
    let h_km = height * 1e-3;
    // the last band whose base is at or below h (the first one for h < 0 or NaN)
    let mut k = 0;
    while k + 1 < BANDS.len() && BANDS[k + 1].0 <= h_km {
        k += 1;
    }
    let (h0, rho0, scale) = BANDS[k];
    rho0 * (-(h_km - h0) / scale).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_ordered_and_its_bands_nearly_meet() {
        // Each band's exponential, carried to the next base, lands within 8 % of that base's
        // tabulated density (Vallado's bands are fitted separately, so they step a little; a
        // mistyped digit would show as a step of tens of percent).
        for w in BANDS.windows(2) {
            let (h0, rho0, scale) = w[0];
            let (h1, rho1, _) = w[1];
            assert!(h1 > h0 && rho1 < rho0 && scale > 0.0);
            let carried = rho0 * (-(h1 - h0) / scale).exp();
            assert!(
                (carried / rho1 - 1.0).abs() < 0.08,
                "{h0} km band reaches {carried:e} at {h1} km, table {rho1:e}"
            );
        }
    }

    #[test]
    fn at_the_base_altitudes_the_tabulated_densities() {
        for &(h0, rho0, _) in &BANDS {
            assert_eq!(exponential_density(h0 * 1e3), rho0);
        }
        // 450 km, between the 400 km base (3.725e-12, H = 58.515 km): 3.725e-12 e^(−50/58.515)
        let expect = 3.725e-12 * (-50.0f64 / 58.515).exp();
        assert!((exponential_density(450e3 - 1e-6) / expect - 1.0).abs() < 1e-9);
        assert!(
            (exponential_density(2000e3) - 3.019e-15 * (-1000.0f64 / 268.0).exp()).abs() < 1e-25
        );
        assert!(exponential_density(-100.0) > 1.225 && exponential_density(f64::NAN).is_nan());
    }

    #[test]
    fn density_falls_with_height_everywhere() {
        let mut last = f64::INFINITY;
        for i in 0..=1200 {
            let rho = exponential_density(i as f64 * 1e3);
            // the bands' small steps at their bases never reverse the fall
            assert!(rho < last, "{i} km");
            last = rho;
        }
    }
}

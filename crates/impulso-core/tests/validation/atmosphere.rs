//! The three atmospheres (environment/atmosphere/) against one another and NRLMSISE-00 through
//! the space-weather table (environment/space_weather.rs): at moderate solar activity the
//! global means of the three agree as far as the models are said to (Vallado §8.6.2, Montenbruck
//! & Gill §3.5: tens of percent); NRLMSISE-00 follows the solar flux and a storm's Ap history.

use impulso_core::environment::atmosphere::{
    exponential::exponential_density, harris_priester::harris_priester_density,
    nrlmsise::Nrlmsise00,
};
use impulso_core::environment::space_weather::{
    SolarActivity, SpaceWeather, SpaceWeatherSpec, SpaceWeatherTable,
};
use nalgebra::Vector3;

/// Means over the sphere (a grid of latitudes weighted by cos φ and of local times) at `height`.
fn global_means(height: f64, activity: &SolarActivity) -> (f64, f64) {
    let msis = Nrlmsise00::new();
    let sun = Vector3::x(); // at the equinox: the Sun on the equator, ut = 12 h at longitude 0
    let (mut sum_msis, mut sum_hp, mut weights) = (0.0, 0.0, 0.0);
    for i in 0..18 {
        let lat = (-85.0 + 10.0 * i as f64).to_radians();
        for j in 0..24 {
            let lon = (j as f64 * 15.0 - 180.0).to_radians();
            let w = lat.cos();
            // the Sun is over longitude 0 at 12 h UT: local solar time = 12 h + lon/15°
            sum_msis += w * msis.density(80, 43200.0, height, lat, lon, activity);
            let r = Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin())
                * (6.378e6 + height);
            sum_hp += w * harris_priester_density(&r, &sun, height, 2.0);
            weights += w;
        }
    }
    (sum_msis / weights, sum_hp / weights)
}

/// Measured (F10.7 = F10.7a = 150, Ap = 15, equinox): Harris-Priester over NRLMSISE-00 0.88 at
/// 300 km to 2.0 at 800 km, the exponential table 0.53 to 0.88. The models are of different
/// activity (Harris-Priester's "mean", Vallado's CIRA-72 moderate) and fitted to different data;
/// a unit slip (g against kg, km against m) or a bulge on the night side would be far outside.
#[test]
fn at_moderate_activity_the_three_models_agree_within_their_spread() {
    let moderate = SolarActivity::daily(150.0, 150.0, 15.0);
    for h_km in [200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0] {
        let (msis, hp) = global_means(h_km * 1e3, &moderate);
        let exp = exponential_density(h_km * 1e3);
        for (name, ratio) in [("Harris-Priester", hp / msis), ("exponential", exp / msis)] {
            assert!(
                (0.45..2.2).contains(&ratio),
                "{h_km} km: {name} / NRLMSISE-00 = {ratio:.2}"
            );
        }
    }
}

/// NRLMSISE-00's day side is denser than its night side, by about the factor of Harris-Priester's
/// table at 400 km (3.3): the two models put the bulge in the same place.
#[test]
fn the_day_side_bulge_is_where_harris_priester_puts_it() {
    let msis = Nrlmsise00::new();
    let a = SolarActivity::daily(150.0, 150.0, 15.0);
    // local times 14 h (the bulge's apex, 30° after noon) and 4 h, on the equator at the equinox
    let lst = |h: f64| msis.density(80, 0.0, 400e3, 0.0, (h * 15.0f64).to_radians(), &a);
    let msis_ratio = lst(14.0) / lst(4.0);
    let sun = Vector3::x();
    let at = |h: f64| {
        // local solar time h: the hour angle from the Sun (RA 0) is (h − 12) × 15°
        let ra = ((h - 12.0) * 15.0f64).to_radians();
        harris_priester_density(
            &(Vector3::new(ra.cos(), ra.sin(), 0.0) * 6.778e6),
            &sun,
            400e3,
            2.0,
        )
    };
    let hp_ratio = at(14.0) / at(2.0);
    assert!(
        msis_ratio > 1.5 && msis_ratio < hp_ratio * 1.5,
        "NRLMSISE-00 day/night {msis_ratio:.2}, Harris-Priester {hp_ratio:.2}"
    );
    // and NRLMSISE-00's densest local time is in the afternoon, as the 30° lag says
    let best = (0..48)
        .map(|k| k as f64 * 0.5)
        .max_by(|x, y| lst(*x).total_cmp(&lst(*y)))
        .unwrap();
    assert!((12.0..=17.0).contains(&best), "densest at {best} h");
}

/// A storm's Ap history from the table reaches the density: during and for hours after three
/// intervals of ap 207 (Kp 8) the thermosphere at 400 km is denser than at the same hour of the
/// quiet day before (measured: ×1.27 two hours in, ×1.42 at its end, ×1.32 five hours after), and
/// the next day, when only the 12–57 h means remember it, less so but still.
#[test]
fn a_storm_in_the_table_raises_the_density_and_its_history_lingers() {
    let days = 7;
    let mut ap_3h = vec![[4.0; 8]; days];
    ap_3h[4][2..5].copy_from_slice(&[207.0; 3]); // day 4, 06:00 to 15:00 UTC
    let ap = ap_3h.iter().map(|d| d.iter().sum::<f64>() / 8.0).collect();
    let spec = SpaceWeatherSpec::Table(SpaceWeatherTable {
        first_mjd: 60000.0,
        f107: vec![150.0; days],
        f107a: vec![150.0; days],
        ap,
        ap_3h,
    });
    let weather = SpaceWeather::new(&spec, 60003.0, 3.0 * 86400.0).unwrap();
    let msis = Nrlmsise00::new();
    let rho = |day: f64, hour: f64| {
        let t = day * 86400.0 + hour * 3600.0;
        let a = weather.at(t);
        assert!(a.history);
        msis.density(100, hour * 3600.0, 400e3, 0.3, 0.5, &a)
    };
    let mut at_20 = 0.0;
    for h in [8.0, 14.0, 20.0] {
        let ratio = rho(1.0, h) / rho(0.0, h);
        assert!(ratio > 1.2, "{h} h: ×{ratio:.3}");
        at_20 = ratio;
    }
    let next_day = rho(2.0, 20.0) / rho(0.0, 20.0);
    assert!(
        next_day > 1.0 && next_day < at_20,
        "the next day ×{next_day:.3}, against ×{at_20:.3} the evening of the storm"
    );
}

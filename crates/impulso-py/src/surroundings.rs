//! Test bindings of the environment's pure models (atmosphere densities, space weather, the
//! Moon, the Earth's shadow), for the Python validation against reference implementations
//! (tests/validation/test_nrlmsise00.py, test_moon.py, tests/unit/test_space_weather.py).

use impulso_core::environment::atmosphere::{exponential, harris_priester, nrlmsise::Nrlmsise00};
use impulso_core::environment::space_weather::{
    self, SolarActivity, SpaceWeather, SpaceWeatherSpec,
};
use impulso_core::environment::{moon, shadow};
use nalgebra::Vector3;
use pyo3::prelude::*;

use crate::errors::to_py;

/// Vallado's piecewise exponential density, kg/m³, at geodetic `height` (m).
#[pyfunction]
fn exponential_density(height: f64) -> f64 {
    exponential::exponential_density(height)
}

/// The Harris-Priester density, kg/m³ (Montenbruck & Gill §3.5.2).
#[pyfunction]
fn harris_priester_density(r_gcrf: [f64; 3], sun_unit_gcrf: [f64; 3], height: f64, n: f64) -> f64 {
    harris_priester::harris_priester_density(
        &Vector3::from(r_gcrf),
        &Vector3::from(sun_unit_gcrf),
        height,
        n,
    )
}

/// NRLMSISE-00's whole answer in SI, in the C code's order: number densities of He, O, N2, O2,
/// Ar (m⁻³), the total mass density with anomalous oxygen (kg/m³), H, N, anomalous O (m⁻³), the
/// exospheric and local temperatures (K). `ap_history` (7 values) selects the history mode.
#[pyfunction]
#[pyo3(signature = (day_of_year, ut_seconds, height, lat, lon, lst_hours, f107a, f107, ap, ap_history=None))]
#[allow(clippy::too_many_arguments)]
fn nrlmsise00(
    day_of_year: i32,
    ut_seconds: f64,
    height: f64,
    lat: f64,
    lon: f64,
    lst_hours: f64,
    f107a: f64,
    f107: f64,
    ap: f64,
    ap_history: Option<[f64; 7]>,
) -> [f64; 11] {
    let activity = match ap_history {
        Some(h) => SolarActivity {
            f107,
            f107a,
            ap: h,
            history: true,
        },
        None => SolarActivity::daily(f107, f107a, ap),
    };
    let o = Nrlmsise00::new().evaluate(
        day_of_year,
        ut_seconds,
        height,
        lat,
        lon,
        lst_hours,
        &activity,
    );
    [
        o.helium,
        o.atomic_oxygen,
        o.molecular_nitrogen,
        o.molecular_oxygen,
        o.argon,
        o.total_mass,
        o.hydrogen,
        o.atomic_nitrogen,
        o.anomalous_oxygen,
        o.exospheric_temperature,
        o.temperature,
    ]
}

/// NRLMSISE-00's total mass density, kg/m³, local solar time from UT and longitude.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn nrlmsise00_density(
    day_of_year: i32,
    ut_seconds: f64,
    height: f64,
    lat: f64,
    lon: f64,
    f107a: f64,
    f107: f64,
    ap: f64,
) -> f64 {
    Nrlmsise00::new().density(
        day_of_year,
        ut_seconds,
        height,
        lat,
        lon,
        &SolarActivity::daily(f107, f107a, ap),
    )
}

/// What a `space_weather` spec (JSON) gives NRLMSISE-00 at run time `t` (s) of a run from
/// `epoch_mjd_utc` of `duration` s: (previous day's F10.7, F10.7a, the 7 Ap, history?).
#[pyfunction]
fn space_weather_at(
    spec_json: &str,
    epoch_mjd_utc: f64,
    duration: f64,
    t: f64,
) -> PyResult<(f64, f64, [f64; 7], bool)> {
    let spec: SpaceWeatherSpec = serde_json::from_str(spec_json)
        .map_err(|e| to_py(impulso_core::Error::invalid("space_weather", e.to_string())))?;
    let a = SpaceWeather::new(&spec, epoch_mjd_utc, duration)
        .map_err(to_py)?
        .at(t);
    Ok((a.f107, a.f107a, a.ap, a.history))
}

/// (day of the year, seconds of the day) of a UTC MJD.
#[pyfunction]
fn day_of_year_and_seconds(mjd_utc: f64) -> (i32, f64) {
    space_weather::day_of_year_and_seconds(mjd_utc)
}

/// The Moon from the Earth in GCRF, m, at `t_tt_centuries` Julian centuries of TT since J2000.
#[pyfunction]
fn moon_gcrf(t_tt_centuries: f64) -> [f64; 3] {
    moon::moon_gcrf(t_tt_centuries).into()
}

/// The lit fraction of the Sun's disc at `r_sat` with the Sun at `r_sun` (m, geocentric).
#[pyfunction]
fn shadow_conical(r_sat: [f64; 3], r_sun: [f64; 3]) -> f64 {
    shadow::shadow_conical(&Vector3::from(r_sat), &Vector3::from(r_sun))
}

/// 0 in the Earth's cylindrical shadow, 1 elsewhere (`sun_unit` towards the Sun).
#[pyfunction]
fn shadow_cylindrical(r_sat: [f64; 3], sun_unit: [f64; 3]) -> f64 {
    shadow::shadow_cylindrical(&Vector3::from(r_sat), &Vector3::from(sun_unit))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(exponential_density, m)?)?;
    m.add_function(wrap_pyfunction!(harris_priester_density, m)?)?;
    m.add_function(wrap_pyfunction!(nrlmsise00, m)?)?;
    m.add_function(wrap_pyfunction!(nrlmsise00_density, m)?)?;
    m.add_function(wrap_pyfunction!(space_weather_at, m)?)?;
    m.add_function(wrap_pyfunction!(day_of_year_and_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(moon_gcrf, m)?)?;
    m.add_function(wrap_pyfunction!(shadow_conical, m)?)?;
    m.add_function(wrap_pyfunction!(shadow_cylindrical, m)?)?;
    Ok(())
}

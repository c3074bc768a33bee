//! NRLMSISE-00 (Picone, Hedin, Drob & Aikin, "NRLMSISE-00 empirical model of the atmosphere",
//! J. Geophys. Res. 107(A12), 2002) through the `nrlmsise00` crate, a port that reproduces the
//! reference C code (Brodowski's translation of NRL's Fortran) to the bit
//! (tests/validation/test_nrlmsise00.py checks that against the C code itself). The total mass
//! density is `gtd7d`'s, which counts the anomalous oxygen, as the model's notes ask for drag.

use nrlmsise00::{Input, MagneticActivity, Model, Output};

use crate::environment::space_weather::{SolarActivity, SpaceWeather};

/// The model with every variation switched on, answering in SI. Building one is cheap (a few
/// hundred bytes of switches); an evaluation allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct Nrlmsise00 {
    model: Model,
}

impl Nrlmsise00 {
    pub fn new() -> Self {
        Nrlmsise00 {
            model: Model::new(),
        }
    }

    /// The model's whole answer (number densities, m⁻³; `total_mass`, kg/m³; the exospheric
    /// and local temperatures, K) on `day_of_year` (1..366) at `ut_seconds` of UT, geodetic
    /// `height` (m), `lat` and `lon` (rad, east), local solar time `lst_hours`.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &self,
        day_of_year: i32,
        ut_seconds: f64,
        height: f64,
        lat: f64,
        lon: f64,
        lst_hours: f64,
        activity: &SolarActivity,
    ) -> Output<f64> {
        let magnetic = if activity.history {
            MagneticActivity::History { ap: activity.ap }
        } else {
            MagneticActivity::Daily { ap: activity.ap[0] }
        };
        let input = Input {
            day_of_year,
            seconds_of_day: ut_seconds,
            altitude_km: height * 1e-3,
            latitude_deg: lat.to_degrees(),
            longitude_deg: lon.to_degrees(),
            local_solar_time_h: lst_hours,
            f107_average: activity.f107a,
            f107: activity.f107,
            magnetic,
        };
        self.model.gtd7d(&input)
    }

    /// Total mass density, kg/m³, with the local solar time the model's notes prescribe,
    /// UT + longitude/15° (mean solar time; the apparent one differs by the equation of time,
    /// at most 16 minutes, which the model's fit does not resolve).
    pub fn density(
        &self,
        day_of_year: i32,
        ut_seconds: f64,
        height: f64,
        lat: f64,
        lon: f64,
        activity: &SolarActivity,
    ) -> f64 {
        let lst_hours = ut_seconds / 3600.0 + lon.to_degrees() / 15.0;
        self.evaluate(
            day_of_year,
            ut_seconds,
            height,
            lat,
            lon,
            lst_hours,
            activity,
        )
        .total_mass
    }

    /// Total mass density, kg/m³, `t` s into a run whose activity and epoch `weather` holds, at
    /// geodetic `height` (m), `lat`, `lon` (rad): what a right-hand side calls.
    pub fn density_at(
        &self,
        weather: &SpaceWeather,
        t: f64,
        height: f64,
        lat: f64,
        lon: f64,
    ) -> f64 {
        let (day_of_year, ut_seconds) = weather.day_and_seconds(t);
        self.density(day_of_year, ut_seconds, height, lat, lon, &weather.at(t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cases 1, 2, 4 and 16 of the reference C distribution's test program (nrlmsise-00_test.c),
    /// as the C code itself gives them (tests/data/reference/nrlmsise00_cases.csv, from
    /// `gtd7d` in cm⁻³, g/cm³ and K); the Python suite compares the whole table.
    #[test]
    fn the_reference_test_program_s_cases() {
        let m = Nrlmsise00::new();
        let base = SolarActivity::daily(150.0, 150.0, 4.0);
        let run = |doy, alt_km: f64, a: &SolarActivity| {
            m.evaluate(
                doy,
                29000.0,
                alt_km * 1e3,
                60f64.to_radians(),
                (-70f64).to_radians(),
                16.0,
                a,
            )
        };
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        let history = SolarActivity {
            ap: [100.0; 7],
            history: true,
            ..base
        };
        // (case, output, He, O, N2, anomalous O in cm⁻³, total in g/cm³, T_exo, T)
        let cases = [
            (
                1,
                run(172, 400.0, &base),
                666517.690495152,
                113880555.97522168,
                19982109.255734544,
                26672.73209335869,
                4.0754219605216216e-15,
                1250.5399435607994,
                1241.4161300191206,
            ),
            (
                2,
                run(81, 400.0, &base),
                3407293.223160913,
                158633336.9569168,
                13911173.65461115,
                6956.681955942268,
                5.002030498544994e-15,
                1166.7543837572089,
                1161.7104518870424,
            ),
            (
                4,
                run(172, 100.0, &base),
                54115543.79936674,
                191889344393.9309,
                6115825598224.634,
                2.8198793559283335e-42,
                3.5844263041133343e-10,
                1027.3184649,
                206.8877764036055,
            ),
            (
                16,
                run(172, 400.0, &history),
                519647.740297288,
                127449407.29604626,
                48504498.69853357,
                26672.732093358678,
                5.882648876416032e-15,
                1426.4116622824247,
                1408.607795553264,
            ),
        ];
        for (k, o, he, ox, n2, anomalous, total, t_exo, t) in cases {
            for (name, ours, c) in [
                ("He", o.helium, he * 1e6),
                ("O", o.atomic_oxygen, ox * 1e6),
                ("N2", o.molecular_nitrogen, n2 * 1e6),
                ("anomalous O", o.anomalous_oxygen, anomalous * 1e6),
                ("total", o.total_mass, total * 1e3),
                ("T_exo", o.exospheric_temperature, t_exo),
                ("T", o.temperature, t),
            ] {
                assert!(
                    rel(ours, c) < 1e-12,
                    "case {k} {name}: {ours:e} against the C code's {c:e}"
                );
            }
        }
    }

    #[test]
    fn the_consistent_local_time_and_units() {
        let m = Nrlmsise00::new();
        let a = SolarActivity::daily(150.0, 150.0, 4.0);
        // the crate's documented figure: 400 km, 60°N, 70°W, doy 172, 29000 s, lst from UT: 2.400e-12 kg/m³
        let rho = m.density(
            172,
            29000.0,
            400e3,
            60f64.to_radians(),
            (-70f64).to_radians(),
            &a,
        );
        assert!((rho - 2.400e-12).abs() < 0.001e-12, "{rho:e}");
        // falls with height through the thermosphere, and rises with the flux
        let high = SolarActivity::daily(250.0, 250.0, 4.0);
        assert!(
            m.density(172, 29000.0, 500e3, 0.0, 0.0, &a)
                < m.density(172, 29000.0, 400e3, 0.0, 0.0, &a)
        );
        assert!(
            m.density(172, 29000.0, 500e3, 0.0, 0.0, &high)
                > 3.0 * m.density(172, 29000.0, 500e3, 0.0, 0.0, &a)
        );
        // through a run's weather: 2015-06-21 (MJD 57194, day 172) from 08:03:20 UTC (29000 s)
        let spec = crate::environment::space_weather::SpaceWeatherSpec::Constant {
            f107: 150.0,
            f107a: 150.0,
            ap: 4.0,
        };
        let weather = SpaceWeather::new(&spec, 57194.0, 86400.0).unwrap();
        let (lat, lon) = (60f64.to_radians(), (-70f64).to_radians());
        // (the MJD in f64 carries the time to a microsecond, so equal to 1e-9 rather than to the bit)
        assert!((m.density_at(&weather, 29000.0, 400e3, lat, lon) / rho - 1.0).abs() < 1e-9);
        assert_eq!(weather.day_and_seconds(29000.0).0, 172);
    }
}

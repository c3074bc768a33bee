//! The solar and geomagnetic activity NRLMSISE-00 reads (Picone et al. 2002; the model's own
//! input notes): the previous day's F10.7 solar flux, its 81-day average centred on the day, and
//! the Ap index, either as a daily value or as the seven-element history (daily, the current
//! 3-hour interval, 3, 6 and 9 hours before, the means of the eight intervals 12–33 and 36–57
//! hours before). Either constants or a daily table (the Python layer reads one from CelesTrak's
//! CSSI file, `impulso.environment.space_weather`).
//!
//! Days are UTC days of MJD; a run time t is `epoch_mjd_utc + t / 86400` (a leap second inside
//! a run shifts the interval boundaries by one second, far below the index's 3-hour resolution).

use crate::error::{Error, Result};
pub use crate::spec::environment::{SpaceWeatherSpec, SpaceWeatherTable};

/// Seconds per day.
const DAY: f64 = 86400.0;
/// The 3-hour intervals before the current one that the history reads (36 to 57 hours before).
const HISTORY_INTERVALS: usize = 19;
/// Days of table the history and the previous day's flux need before the run's first day.
pub const DAYS_BEFORE: f64 = 3.0;
/// Bounds on the inputs: Ap is at most 400 by its definition (Kp 9o); F10.7 has never reached
/// 500 sfu (its record is 457 in 1947), so 1000 catches values in the wrong unit.
const MAX_AP: f64 = 400.0;
const MAX_F107: f64 = 1000.0;
/// At most 300 years of days.
const MAX_DAYS: usize = 110_000;

/// What NRLMSISE-00 reads at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolarActivity {
    /// F10.7 of the previous day, sfu.
    pub f107: f64,
    /// The 81-day centred average of F10.7, sfu.
    pub f107a: f64,
    /// The Ap history (daily, current 3 h, 3 h, 6 h, 9 h before, means of 12–33 h and 36–57 h
    /// before); with `history` false only `ap[0]`, the daily Ap, is read.
    pub ap: [f64; 7],
    pub history: bool,
}

impl SolarActivity {
    /// Constant activity with the daily Ap (the 17 standard cases' F10.7 = F10.7a = 150, Ap = 4
    /// are what the model asks for below 80 km).
    pub fn daily(f107: f64, f107a: f64, ap: f64) -> Self {
        SolarActivity {
            f107,
            f107a,
            ap: [ap; 7],
            history: false,
        }
    }
}

/// The lookup a run evaluates: no allocation, a plain match.
#[derive(Debug, Clone)]
pub struct SpaceWeather {
    epoch_mjd: f64,
    source: Source,
}

#[derive(Debug, Clone)]
enum Source {
    Constant(SolarActivity),
    Table {
        first_mjd: f64,
        f107: Vec<f64>,
        f107a: Vec<f64>,
        ap: Vec<f64>,
        ap_3h: Vec<f64>,
    },
}

impl SpaceWeather {
    /// Checks `spec` for a run of `duration` s from `epoch_mjd_utc` and prepares the lookup.
    pub fn new(spec: &SpaceWeatherSpec, epoch_mjd_utc: f64, duration: f64) -> Result<Self> {
        spec.validate(epoch_mjd_utc, duration)?;
        let source = match spec {
            SpaceWeatherSpec::Constant { f107, f107a, ap } => {
                Source::Constant(SolarActivity::daily(*f107, *f107a, *ap))
            }
            SpaceWeatherSpec::Table(t) => Source::Table {
                first_mjd: t.first_mjd,
                f107: t.f107.clone(),
                f107a: t.f107a.clone(),
                ap: t.ap.clone(),
                ap_3h: t.ap_3h.iter().flatten().copied().collect(),
            },
        };
        Ok(SpaceWeather {
            epoch_mjd: epoch_mjd_utc,
            source,
        })
    }

    /// Day of the year and seconds of the day, UTC, `t` s after the epoch (NRLMSISE-00's time).
    pub fn day_and_seconds(&self, t: f64) -> (i32, f64) {
        day_of_year_and_seconds(self.epoch_mjd + t / DAY)
    }

    /// The activity `t` s after the epoch. Outside the validated span (an integrator's trial
    /// step past the end) the nearest covered day is used.
    pub fn at(&self, t: f64) -> SolarActivity {
        match &self.source {
            Source::Constant(a) => *a,
            Source::Table {
                first_mjd,
                f107,
                f107a,
                ap,
                ap_3h,
            } => {
                let days = self.epoch_mjd - first_mjd + t / DAY;
                let last = ap.len() - 1;
                // the current 3-hour interval, counted from the table's first; the history needs 19 before it
                let slot_f = (days * 8.0).floor();
                // (f64::max takes the other operand for NaN: a NaN time reads the first covered interval)
                let slot = (slot_f.max(HISTORY_INTERVALS as f64) as usize).min(8 * last + 7);
                let day = slot / 8;
                let mean8 = |from: usize| ap_3h[from - 7..=from].iter().sum::<f64>() / 8.0;
                SolarActivity {
                    f107: f107[day.max(1) - 1],
                    f107a: f107a[day],
                    ap: [
                        ap[day],
                        ap_3h[slot],
                        ap_3h[slot - 1],
                        ap_3h[slot - 2],
                        ap_3h[slot - 3],
                        mean8(slot - 4),
                        mean8(slot - 12),
                    ],
                    history: true,
                }
            }
        }
    }
}

fn check(field: &str, x: f64, low: f64, high: f64, low_open: bool) -> Result<()> {
    let above = if low_open { x > low } else { x >= low };
    if x.is_finite() && above && x <= high {
        Ok(())
    } else {
        let bracket = if low_open { "(" } else { "[" };
        Err(Error::invalid(
            field,
            format!("must be a finite number in {bracket}{low}, {high}] (got {x})"),
        ))
    }
}

impl SpaceWeatherSpec {
    /// Finite values in their physical ranges; a table covers the run and the three days before
    /// it (the previous day's flux, the 57 hours of Ap history).
    pub fn validate(&self, epoch_mjd_utc: f64, duration: f64) -> Result<()> {
        let f = "space_weather";
        match self {
            SpaceWeatherSpec::Constant { f107, f107a, ap } => {
                check(&format!("{f}.constant.f107"), *f107, 0.0, MAX_F107, true)?;
                check(&format!("{f}.constant.f107a"), *f107a, 0.0, MAX_F107, true)?;
                check(&format!("{f}.constant.ap"), *ap, 0.0, MAX_AP, false)
            }
            SpaceWeatherSpec::Table(t) => {
                let f = format!("{f}.table");
                let n = t.ap.len();
                if !(1..=MAX_DAYS).contains(&n) {
                    return Err(Error::invalid(
                        format!("{f}.ap"),
                        format!("needs 1 to {MAX_DAYS} days (got {n})"),
                    ));
                }
                for (name, len) in [
                    ("f107", t.f107.len()),
                    ("f107a", t.f107a.len()),
                    ("ap_3h", t.ap_3h.len()),
                ] {
                    if len != n {
                        return Err(Error::invalid(
                            format!("{f}.{name}"),
                            format!("must have as many days as ap ({n}; got {len})"),
                        ));
                    }
                }
                for k in 0..n {
                    check(&format!("{f}.f107[{k}]"), t.f107[k], 0.0, MAX_F107, true)?;
                    check(&format!("{f}.f107a[{k}]"), t.f107a[k], 0.0, MAX_F107, true)?;
                    check(&format!("{f}.ap[{k}]"), t.ap[k], 0.0, MAX_AP, false)?;
                    for (j, &a) in t.ap_3h[k].iter().enumerate() {
                        check(&format!("{f}.ap_3h[{k}][{j}]"), a, 0.0, MAX_AP, false)?;
                    }
                }
                if !(t.first_mjd.is_finite()
                    && t.first_mjd.fract() == 0.0
                    && t.first_mjd.abs() < 1e6)
                {
                    return Err(Error::invalid(
                        format!("{f}.first_mjd"),
                        format!("must be a whole MJD (0 h UTC; got {})", t.first_mjd),
                    ));
                }
                if !(epoch_mjd_utc.is_finite() && duration.is_finite() && duration >= 0.0) {
                    return Err(Error::invalid(f, format!("needs a finite epoch and duration (got MJD {epoch_mjd_utc}, {duration} s)")));
                }
                let first_needed = epoch_mjd_utc.floor() - DAYS_BEFORE;
                let last_needed = (epoch_mjd_utc + duration / DAY).floor();
                let last = t.first_mjd + (n - 1) as f64;
                if t.first_mjd > first_needed || last < last_needed {
                    return Err(Error::invalid(
                        f,
                        format!(
                            "covers MJD {} to {last}; the run needs MJD {first_needed} to {last_needed} (from {DAYS_BEFORE} days before its start, for the previous day's F10.7 and the 57 hours of Ap history)",
                            t.first_mjd
                        ),
                    ));
                }
                Ok(())
            }
        }
    }
}

/// Day of the year (1 on 1 January) and seconds of the day, UTC, at `mjd_utc` (the proleptic
/// Gregorian calendar; days from civil dates as in Richards' algorithms, *Explanatory Supplement
/// to the Astronomical Almanac*, 3rd ed., §15.11).
pub fn day_of_year_and_seconds(mjd_utc: f64) -> (i32, f64) {
    let whole = mjd_utc.floor();
    let seconds = (mjd_utc - whole) * DAY;
    // days since 0000-03-01 in the proleptic Gregorian calendar (MJD 0 = 1858-11-17)
    let z = whole as i64 + 678_881;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy_from_march = doe - (365 * yoe + yoe / 4 - yoe / 100);
    // March-based day to January-based: January and February belong to the next year
    let year = yoe + era * 400 + if doy_from_march >= 306 { 1 } else { 0 };
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let doy = if doy_from_march >= 306 {
        doy_from_march - 306 + 1
    } else {
        doy_from_march + 59 + 1 + i64::from(leap)
    };
    (doy as i32, seconds)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(days: usize) -> SpaceWeatherTable {
        // ap_3h of day d, interval j = 10 d + j: every interval distinct, to see which is read
        SpaceWeatherTable {
            first_mjd: 60000.0,
            f107: (0..days).map(|d| 100.0 + d as f64).collect(),
            f107a: (0..days).map(|d| 150.0 + d as f64).collect(),
            ap: (0..days).map(|d| 5.0 + d as f64).collect(),
            ap_3h: (0..days)
                .map(|d| std::array::from_fn(|j| (10 * d + j) as f64))
                .collect(),
        }
    }

    #[test]
    fn the_history_reads_the_intervals_nrlmsise_names() {
        let spec = SpaceWeatherSpec::Table(table(10));
        // epoch: day 5 (MJD 60005) at 04:30 UTC, interval 1 of that day
        let w = SpaceWeather::new(&spec, 60005.0 + 4.5 / 24.0, 86400.0).unwrap();
        let a = w.at(0.0);
        assert!(a.history);
        assert_eq!((a.f107, a.f107a, a.ap[0]), (104.0, 155.0, 10.0));
        assert_eq!(a.ap[1..5], [51.0, 50.0, 47.0, 46.0]);
        // 12–33 h before: day 4 intervals 0..=5 (40..45) and day 3 intervals 6, 7 (36, 37)
        assert_eq!(
            a.ap[5],
            (40.0 + 41.0 + 42.0 + 43.0 + 44.0 + 45.0 + 36.0 + 37.0) / 8.0
        );
        // 36–57 h before: day 3 intervals 0..=5 and day 2 intervals 6, 7
        assert_eq!(
            a.ap[6],
            (30.0 + 31.0 + 32.0 + 33.0 + 34.0 + 35.0 + 26.0 + 27.0) / 8.0
        );
        // a day later, at 23:59: day 6, interval 7
        let b = w.at((6.0 + 23.98 / 24.0 - 5.1875) * 86400.0);
        assert_eq!((b.f107, b.ap[1]), (105.0, 67.0));
        assert_eq!(
            SpaceWeather::new(
                &SpaceWeatherSpec::Constant {
                    f107: 70.0,
                    f107a: 80.0,
                    ap: 4.0
                },
                0.0,
                1.0
            )
            .unwrap()
            .at(5.0),
            SolarActivity::daily(70.0, 80.0, 4.0)
        );
    }

    #[test]
    fn a_table_must_cover_the_run_and_three_days_before() {
        let spec = SpaceWeatherSpec::Table(table(10));
        assert!(SpaceWeather::new(&spec, 60003.0, 6.0 * 86400.0 + 86399.0).is_ok());
        let before = SpaceWeather::new(&spec, 60002.9, 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            before.contains("space_weather.table") && before.contains("covers MJD 60000 to 60009"),
            "{before}"
        );
        assert!(SpaceWeather::new(&spec, 60003.0, 7.0 * 86400.0).is_err());
        // out of span at run time: clamped, never a panic
        let w = SpaceWeather::new(&spec, 60003.0, 0.0).unwrap();
        for t in [-1e9, 1e9, f64::NAN, f64::INFINITY] {
            assert!(w.at(t).f107 > 0.0);
        }
    }

    #[test]
    fn bad_values_are_named() {
        let mut t = table(10);
        t.ap_3h[4][2] = -1.0;
        let e = SpaceWeatherSpec::Table(t)
            .validate(60005.0, 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("space_weather.table.ap_3h[4][2]: must be a finite number in [0, 400]"),
            "{e}"
        );
        let mut t = table(10);
        t.f107.pop();
        assert!(SpaceWeatherSpec::Table(t)
            .validate(60005.0, 0.0)
            .unwrap_err()
            .to_string()
            .contains("f107: must have as many days"));
        let e = SpaceWeatherSpec::Constant {
            f107: f64::NAN,
            f107a: 1.0,
            ap: 1.0,
        }
        .validate(0.0, 0.0)
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("space_weather.constant.f107:"), "{e}");
        let mut t = table(10);
        t.first_mjd = 60000.5;
        assert!(SpaceWeatherSpec::Table(t).validate(60005.0, 0.0).is_err());
        let json = r#"{"constant": {"f107": 150, "f107a": 150, "ap": 4}}"#;
        assert_eq!(
            serde_json::from_str::<SpaceWeatherSpec>(json).unwrap(),
            SpaceWeatherSpec::Constant {
                f107: 150.0,
                f107a: 150.0,
                ap: 4.0
            }
        );
    }

    #[test]
    fn days_of_the_year() {
        // MJD 51544 = 2000-01-01; 51604 = 2000-03-01 (a leap year: day 61); 51910 = 2001-01-01; 60310 = 2024-01-01;
        // 15020 = 1900-01-01; 60675 = 2024-12-31 (day 366)
        for (mjd, doy) in [
            (51544.0, 1),
            (51603.0, 60),
            (51604.0, 61),
            (51909.0, 366),
            (51910.0, 1),
            (51969.0, 60),
            (60310.0, 1),
            (15020.0, 1),
            (15079.0, 60),
            (60675.0, 366),
            (0.0, 321),
        ] {
            assert_eq!(day_of_year_and_seconds(mjd).0, doy, "MJD {mjd}");
        }
        let (d, s) = day_of_year_and_seconds(51544.75);
        assert_eq!((d, s), (1, 64800.0));
    }
}

//! The geodetic columns of a run in closed form: with the pole at the CIP (X = Y = s = 0, no polar
//! motion) the ITRF is the GCRF turned by the Earth rotation angle alone, so an equatorial circular
//! orbit has latitude 0, height r − a, and longitude u(t) − ERA(t) (docs/models.md, "Time and
//! Earth orientation").

use std::f64::consts::TAU;

use impulso_core::constants::{MU_EARTH, R_EARTH};
use impulso_core::environment::earth_orientation::{earth_rotation_angle, ERA_RATE};
use impulso_core::spec::EarthOrientationSpec;

use crate::common::{circular, col, run, thesis};

fn pole_at_cip(nodes: usize, ut1_minus_tt: f64) -> EarthOrientationSpec {
    EarthOrientationSpec {
        tt0_days: [9496.0, 0.25],
        t_first: -4.0 * 43200.0,
        step: 43200.0,
        x: vec![0.0; nodes],
        y: vec![0.0; nodes],
        s: vec![0.0; nodes],
        ut1_minus_tt: vec![ut1_minus_tt; nodes],
        xp: vec![0.0; nodes],
        yp: vec![0.0; nodes],
    }
}

#[test]
fn earth_orientation_equatorial_orbit_longitude_is_u_minus_era() {
    let altitude = 700e3;
    let (r, v) = circular(altitude, 0.0, 0.3);
    let mut p = thesis(&[]);
    p.r_eci = r;
    p.v_eci = v;
    p.duration = 6000.0;
    p.output_step = 100.0;
    p.integrator = crate::common::dop853(1e-12);
    p.earth_orientation = Some(pole_at_cip(10, -69.184));
    let out = run(&p);
    let t = &out.table;
    let n = (MU_EARTH / (R_EARTH + altitude).powi(3)).sqrt();
    for k in 0..t.len() {
        let time = col(t, "t_s")[k];
        let era = earth_rotation_angle(9496.0, 0.25 + (time - 69.184) / 86400.0);
        let lon = (0.3 + n * time - era).rem_euclid(TAU);
        let got = col(t, "lon_deg")[k].to_radians().rem_euclid(TAU);
        let d = (got - lon + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0;
        assert!(d.abs() < 1e-9, "t = {time}: longitude off by {d:e} rad");
        assert!(col(t, "lat_deg")[k].abs() < 1e-9);
        assert!((col(t, "height_m")[k] - altitude).abs() < 1e-3);
    }
    // Over the run the longitude gains n − ω_E per second (the ERA's rate, UT1 at TT's).
    let (lon0, lon1) = (
        col(t, "lon_deg")[0].to_radians(),
        col(t, "lon_deg")[t.len() - 1].to_radians(),
    );
    let gained =
        (lon1 - lon0 - (n - ERA_RATE) * p.duration + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0;
    assert!(gained.abs() < 1e-9, "{gained:e}");
}

#[test]
fn earth_orientation_a_table_that_misses_the_run_is_an_error() {
    let mut p = thesis(&[]);
    p.duration = 40.0 * 86400.0;
    p.output_step = 86400.0;
    p.earth_orientation = Some(pole_at_cip(10, 0.0));
    let err = impulso_core::propagate(&p, &mut Default::default()).unwrap_err();
    assert!(
        err.to_string().contains("earth_orientation.t_first"),
        "{err}"
    );
    p.duration = 10.0;
    let mut spec = pole_at_cip(10, 0.0);
    spec.x[3] = f64::NAN;
    p.earth_orientation = Some(spec);
    let err = impulso_core::propagate(&p, &mut Default::default()).unwrap_err();
    assert!(err.to_string().contains("earth_orientation.x[3]"), "{err}");
}

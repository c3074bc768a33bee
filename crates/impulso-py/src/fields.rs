//! Test bindings of the core's gravity field and geomagnetic field (environment/gravity_field.rs,
//! environment/magnetic.rs): tests/validation/test_igrf.py compares them with independent code.

use impulso_core::environment::gravity_field::GravityField;
use impulso_core::environment::magnetic::Igrf;
use nalgebra::Vector3;
use pyo3::prelude::*;

use crate::errors::to_py;

/// The acceleration, m/s², Earth-fixed axes, of the shipped gravity field `field` ("egm2008")
/// to `degree` and `order` at `r_itrf` (m).
#[pyfunction]
fn gravity_field_accel(
    field: &str,
    degree: usize,
    order: usize,
    r_itrf: [f64; 3],
) -> PyResult<[f64; 3]> {
    let f = GravityField::named(field, degree, order).map_err(to_py)?;
    Ok(f.accel(&Vector3::from(r_itrf)).into())
}

/// The potential energy per unit mass, J/kg (negative), of the same field at `r_itrf` (m).
#[pyfunction]
fn gravity_field_potential(
    field: &str,
    degree: usize,
    order: usize,
    r_itrf: [f64; 3],
) -> PyResult<f64> {
    let f = GravityField::named(field, degree, order).map_err(to_py)?;
    Ok(f.potential(&Vector3::from(r_itrf)))
}

/// IGRF-14's B, tesla, Earth-fixed Cartesian axes, at each of `r_itrf` (geocentric, m) at the
/// decimal year `year`.
#[pyfunction]
fn igrf_b_itrf(year: f64, r_itrf: Vec<[f64; 3]>) -> PyResult<Vec<[f64; 3]>> {
    let field = Igrf::igrf14().at_year(year).map_err(to_py)?;
    Ok(r_itrf
        .iter()
        .map(|r| field.b_itrf(&Vector3::from(*r)).into())
        .collect())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(gravity_field_accel, m)?)?;
    m.add_function(wrap_pyfunction!(gravity_field_potential, m)?)?;
    m.add_function(wrap_pyfunction!(igrf_b_itrf, m)?)?;
    Ok(())
}

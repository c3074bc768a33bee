//! Many problems as one base problem and, per problem, the numbers that differ from it: a
//! campaign's samples without a JSON text each (docs/campaigns.md, "Performance").

use impulso_core::Problem;
use numpy::PyReadonlyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use serde_json::{Number, Value};

/// The problems of `base_json` with row k of `values` written at `pointers` (JSON pointers to
/// numbers of the base, `/thrusters/0/thrust`), one problem per row.
pub fn patched(
    base_json: &str,
    pointers: &[String],
    values: &PyReadonlyArray2<f64>,
) -> PyResult<Vec<Problem>> {
    let base: Value = serde_json::from_str(base_json)
        .map_err(|e| PyValueError::new_err(format!("problem: {e}")))?;
    let values = values.as_array();
    if values.ncols() != pointers.len() {
        return Err(PyValueError::new_err(format!(
            "values: {} columns for {} pointers",
            values.ncols(),
            pointers.len()
        )));
    }
    for p in pointers {
        if !base.pointer(p).is_some_and(Value::is_number) {
            return Err(PyValueError::new_err(format!(
                "pointers: {p} is not a number of the problem"
            )));
        }
    }
    values
        .rows()
        .into_iter()
        .map(|row| {
            let mut problem = base.clone();
            for (p, &x) in pointers.iter().zip(row) {
                let n = Number::from_f64(x).ok_or_else(|| {
                    PyValueError::new_err(format!("values: {p} is {x}, not finite"))
                })?;
                *problem.pointer_mut(p).expect("checked above") = Value::Number(n);
            }
            serde_json::from_value(problem)
                .map_err(|e| PyValueError::new_err(format!("problem: {e}")))
        })
        .collect()
}

//! `impulso._core.linprog`: the core's small linear programmes (impulso_core::linprog), for the
//! layout analysis (impulso.layout), so that it needs no optimisation package of its own.

use impulso_core::linprog::{LinearProgramme, LpError, Outcome};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// min cᵀx s.t. A_eq x = b_eq, A_ub x ≤ b_ub, lower ≤ x ≤ upper (upper may be inf); matrices
/// row-major and flattened. Returns `{"status": "optimal", "x": [...], "fun": f}`, or
/// `{"status": "infeasible"}` / `{"status": "unbounded"}`; malformed data raise ValueError, a solver that cannot
/// verify an answer RuntimeError.
#[pyfunction]
#[pyo3(signature = (c, a_eq, b_eq, a_ub, b_ub, lower, upper))]
#[allow(clippy::too_many_arguments)]
fn linprog<'py>(
    py: Python<'py>,
    c: Vec<f64>,
    a_eq: Vec<f64>,
    b_eq: Vec<f64>,
    a_ub: Vec<f64>,
    b_ub: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let lp = LinearProgramme {
        c,
        a_eq,
        b_eq,
        a_ub,
        b_ub,
        lower,
        upper,
    };
    let outcome = py
        .detach(|| {
            std::panic::catch_unwind(|| lp.solve())
                .unwrap_or_else(|_| Err(LpError::Solver("a panic in the solver".into())))
        })
        .map_err(|e| match e {
            LpError::Invalid(_) => PyValueError::new_err(e.to_string()),
            LpError::Solver(_) => PyRuntimeError::new_err(e.to_string()),
        })?;
    let out = PyDict::new(py);
    match outcome {
        Outcome::Optimal { x, objective } => {
            out.set_item("status", "optimal")?;
            out.set_item("x", x)?;
            out.set_item("fun", objective)?;
        }
        Outcome::Infeasible => out.set_item("status", "infeasible")?,
        Outcome::Unbounded => out.set_item("status", "unbounded")?,
    }
    Ok(out)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(linprog, m)?)
}

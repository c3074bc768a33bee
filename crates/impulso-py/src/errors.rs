//! The core's structured errors as a Python exception hierarchy.

use impulso_core::Error;
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::IntoPyObjectExt;

create_exception!(
    _core,
    ImpulsoError,
    PyException,
    "Base class of impulso's errors."
);
create_exception!(
    _core,
    SpecError,
    ImpulsoError,
    "The problem breaks a rule; `.field` names it."
);
create_exception!(
    _core,
    IntegrationError,
    ImpulsoError,
    "The propagation could not go on; `.t` is when."
);
create_exception!(
    _core,
    ReentryError,
    IntegrationError,
    "The vehicle went below the surface; `.t`, `.altitude_m`."
);
create_exception!(
    _core,
    CancelledError,
    ImpulsoError,
    "The run was cancelled; `.t` is when."
);

/// A Python object of a plain value (the conversions of floats and strings cannot fail; a
/// failure would only leave the attribute out).
fn any<'py, T: IntoPyObjectExt<'py>>(py: Python<'py>, v: T) -> Option<Py<PyAny>> {
    v.into_py_any(py).ok()
}

/// An exception's attributes: each name with its value (None leaves the attribute out).
type Attrs<'a> = Vec<(&'a str, Option<Py<PyAny>>)>;

/// A Python exception carrying the error's fields as attributes.
pub fn to_py(err: Error) -> PyErr {
    Python::attach(|py| {
        let msg = err.to_string();
        let (exc, attrs): (PyErr, Attrs) = match &err {
            Error::InvalidSpec { field, reason } => (
                SpecError::new_err(msg),
                vec![
                    ("field", any(py, field.clone())),
                    ("reason", any(py, reason.clone())),
                ],
            ),
            Error::IntegrationFailed { t, reason } => (
                IntegrationError::new_err(msg),
                vec![("t", any(py, t)), ("reason", any(py, reason.clone()))],
            ),
            Error::Reentry { t, altitude } => (
                ReentryError::new_err(msg),
                vec![("t", any(py, t)), ("altitude_m", any(py, altitude))],
            ),
            Error::Cancelled { t } => (CancelledError::new_err(msg), vec![("t", any(py, t))]),
            Error::Internal { reason } => (
                ImpulsoError::new_err(msg),
                vec![("reason", any(py, reason.clone()))],
            ),
        };
        let value = exc.value(py);
        for (name, v) in attrs {
            if let Some(v) = v {
                let _ = value.setattr(name, v);
            }
        }
        exc
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ImpulsoError", py.get_type::<ImpulsoError>())?;
    m.add("SpecError", py.get_type::<SpecError>())?;
    m.add("IntegrationError", py.get_type::<IntegrationError>())?;
    m.add("ReentryError", py.get_type::<ReentryError>())?;
    m.add("CancelledError", py.get_type::<CancelledError>())?;
    Ok(())
}

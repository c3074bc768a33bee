//! `impulso._core`: a thin layer over impulso-core. Arrays in and out through numpy; the GIL
//! is released while propagating; progress comes back through a callback; a cancel token and
//! Ctrl-C stop a run.

// The input checks write `!(x > 0.0)` on purpose: the negation rejects NaN along with zero,
// where `x <= 0.0` would let a NaN through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod allocation;
mod convert;
mod errors;
mod fields;
mod linprog;
mod patches;
mod surroundings;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use impulso_core::environment::earth_orientation::EarthOrientation;
use impulso_core::environment::geodetic;
use impulso_core::frames::{self, Reference};
use impulso_core::spec::EarthOrientationSpec;
use impulso_core::{attitude, batch, elements, propagate::Control, Problem};
use nalgebra::Vector3;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use errors::to_py;

/// A flag another thread raises to stop a running propagation.
#[pyclass(module = "impulso._core", frozen)]
#[derive(Default)]
struct CancelToken {
    flag: Arc<AtomicBool>,
}

#[pymethods]
impl CancelToken {
    #[new]
    fn new() -> Self {
        Self::default()
    }

    fn cancel(&self) {
        self.flag.store(true, Ordering::Relaxed);
    }

    #[getter]
    fn cancelled(&self) -> bool {
        self.flag.load(Ordering::Relaxed)
    }
}

/// Reports progress to Python, and turns Ctrl-C or an exception in the callback into a
/// cancel of the run; the Python error is kept to be raised instead of `CancelledError`.
struct Reporter<'a> {
    callback: Option<&'a Py<PyAny>>,
    flag: &'a AtomicBool,
    error: &'a Mutex<Option<PyErr>>,
}

impl Reporter<'_> {
    fn report(&self, fraction: f64) {
        Python::attach(|py| {
            let outcome = py.check_signals().and_then(|_| match self.callback {
                Some(cb) => cb.call1(py, (fraction,)).map(|_| ()),
                None => Ok(()),
            });
            if let Err(e) = outcome {
                self.flag.store(true, Ordering::Relaxed);
                self.error
                    .lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .get_or_insert(e);
            }
        });
    }
}

fn parse(problem_json: &str) -> PyResult<Problem> {
    Problem::from_json(problem_json).map_err(to_py)
}

/// Propagates one problem (JSON of `impulso_core::spec::Problem`).
/// Returns `(columns, stats)`: a dict of numpy arrays named as the time-series columns (docs/scenario.md, "Results"), and
/// the solver's figures.
#[pyfunction]
#[pyo3(signature = (problem_json, progress=None, cancel=None))]
fn propagate<'py>(
    py: Python<'py>,
    problem_json: &str,
    progress: Option<Py<PyAny>>,
    cancel: Option<PyRef<'py, CancelToken>>,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let problem = parse(problem_json)?;
    let flag = cancel.map(|c| c.flag.clone()).unwrap_or_default();
    let error = Mutex::new(None);
    let result = py.detach(|| {
        let reporter = Reporter {
            callback: progress.as_ref(),
            flag: &flag,
            error: &error,
        };
        let mut report = |f: f64| reporter.report(f);
        let mut ctl = Control {
            cancel: Some(&flag),
            progress: Some(&mut report),
        };
        // A panic is a defect of ours: it reaches Python as an ImpulsoError, not as PyO3's
        // PanicException (a BaseException that `except Exception` lets through).
        impulso_core::error::catch_panic(|| impulso_core::propagate(&problem, &mut ctl))
    });
    if let Some(e) = error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    convert::output_to_py(py, result.map_err(to_py)?)
}

/// Propagates many problems in parallel (rayon). Returns a list of `(columns, stats)` or of
/// exception instances, one per problem, in order. `progress(fraction)` follows the count done.
#[pyfunction]
#[pyo3(signature = (problem_jsons, progress=None, cancel=None))]
fn propagate_many<'py>(
    py: Python<'py>,
    problem_jsons: Vec<String>,
    progress: Option<Py<PyAny>>,
    cancel: Option<PyRef<'py, CancelToken>>,
) -> PyResult<Bound<'py, PyList>> {
    let problems = problem_jsons
        .iter()
        .map(|s| parse(s))
        .collect::<PyResult<Vec<_>>>()?;
    run_many(py, &problems, progress, cancel)
}

/// `propagate_many` of the problems `base_json` with row k of `values` (a 2-D float array)
/// written at the JSON `pointers` of the base (`/omega_b/0`): one problem per row, parsed once.
#[pyfunction]
#[pyo3(signature = (base_json, pointers, values, progress=None, cancel=None))]
fn propagate_patched<'py>(
    py: Python<'py>,
    base_json: &str,
    pointers: Vec<String>,
    values: numpy::PyReadonlyArray2<'py, f64>,
    progress: Option<Py<PyAny>>,
    cancel: Option<PyRef<'py, CancelToken>>,
) -> PyResult<Bound<'py, PyList>> {
    let problems = patches::patched(base_json, &pointers, &values)?;
    run_many(py, &problems, progress, cancel)
}

fn run_many<'py>(
    py: Python<'py>,
    problems: &[Problem],
    progress: Option<Py<PyAny>>,
    cancel: Option<PyRef<'py, CancelToken>>,
) -> PyResult<Bound<'py, PyList>> {
    let flag = cancel.map(|c| c.flag.clone()).unwrap_or_default();
    let error = Mutex::new(None);
    let total = problems.len().max(1) as f64;
    let results = py.detach(|| {
        let reporter = Reporter {
            callback: progress.as_ref(),
            flag: &flag,
            error: &error,
        };
        let on_done = |n: usize| reporter.report(n as f64 / total);
        batch::propagate_many(problems, Some(&flag), &on_done)
    });
    if let Some(e) = error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let list = PyList::empty(py);
    for r in results {
        match r {
            Ok(out) => list.append(convert::output_to_py(py, out)?)?,
            Err(e) => list.append(to_py(e).into_value(py))?,
        }
    }
    Ok(list)
}

/// `(r_eci, v_eci)` from classical elements (SI, radians).
#[pyfunction]
fn keplerian_to_state(
    mu: f64,
    a: f64,
    e: f64,
    i: f64,
    raan: f64,
    argp: f64,
    nu: f64,
) -> PyResult<([f64; 3], [f64; 3])> {
    let (r, v) = elements::to_state(mu, a, e, i, raan, argp, nu).map_err(to_py)?;
    Ok((r.into(), v.into()))
}

/// Osculating elements of a state (SI, radians), defined at e → 0, i → 0 and e ≥ 1.
#[pyfunction]
fn state_to_elements<'py>(
    py: Python<'py>,
    mu: f64,
    r_eci: [f64; 3],
    v_eci: [f64; 3],
) -> PyResult<Bound<'py, PyDict>> {
    let r = Vector3::from(r_eci);
    let v = Vector3::from(v_eci);
    if !(r.norm() > 0.0) || !(r.cross(&v).norm() > 0.0) {
        return Err(PyValueError::new_err(
            "the state must have a non-zero position and angular momentum",
        ));
    }
    convert::elements_to_py(py, &elements::from_state(mu, &r, &v))
}

/// The mean semi-major axis (impulso_core::mean_elements): the osculating a averaged over two
/// revolutions of the argument of latitude of the unforced motion in the zonal field `j`
/// (J2.., up to J6) to `degree`, m; NaN when the state is no ellipse or the motion meets the
/// surface. The GIL is released (a few milliseconds).
#[pyfunction]
fn mean_semi_major_axis(
    py: Python<'_>,
    mu: f64,
    radius: f64,
    j: Vec<f64>,
    degree: usize,
    r_eci: [f64; 3],
    v_eci: [f64; 3],
) -> PyResult<f64> {
    let r = Vector3::from(r_eci);
    let v = Vector3::from(v_eci);
    if !(r.norm() > 0.0) || !(r.cross(&v).norm() > 0.0) {
        return Err(PyValueError::new_err(
            "the state must have a non-zero position and angular momentum",
        ));
    }
    Ok(py.detach(|| {
        impulso_core::mean_elements::mean_semi_major_axis(mu, radius, &j, degree, &r, &v)
    }))
}

/// `q_eci_from_b` `[w, x, y, z]` of a body at 3-2-1 angles (radians) relative to
/// `reference` ("lvlh" or "eci") for the state (r, v).
#[pyfunction]
fn q_eci_from_b(
    r_eci: [f64; 3],
    v_eci: [f64; 3],
    reference: &str,
    yaw: f64,
    pitch: f64,
    roll: f64,
) -> PyResult<[f64; 4]> {
    let reference = match reference {
        "lvlh" => Reference::Lvlh,
        "eci" => Reference::Eci,
        other => {
            return Err(PyValueError::new_err(format!(
                "reference: must be 'lvlh' or 'eci', not {other:?}"
            )))
        }
    };
    let dcm = frames::dcm_eci_from_b(
        reference,
        &Vector3::from(r_eci),
        &Vector3::from(v_eci),
        yaw,
        pitch,
        roll,
    );
    Ok(attitude::quat_to_array(&attitude::quat_from_dcm(&dcm)))
}

/// 3-2-1 angles `(yaw, pitch, roll)` (radians) of the body relative to LVLH.
#[pyfunction]
fn euler321_lvlh(r_eci: [f64; 3], v_eci: [f64; 3], q_eci_from_b: [f64; 4]) -> (f64, f64, f64) {
    let dcm = attitude::quat_from_array(&q_eci_from_b)
        .to_rotation_matrix()
        .into_inner();
    impulso_core::output::Sample::euler_lvlh(&Vector3::from(r_eci), &Vector3::from(v_eci), &dcm)
}

/// The thesis's 8-thruster layout (docs/conventions.md, "Thrusters") on a box of edges `size_m`: a list of
/// `{position_b, direction_b, thrust, isp}` dicts, thruster k at index k − 1.
#[pyfunction]
#[pyo3(signature = (size_m, thrust, isp=None))]
fn cube8<'py>(
    py: Python<'py>,
    size_m: [f64; 3],
    thrust: f64,
    isp: Option<f64>,
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for t in impulso_core::thrusters::cube8(size_m, thrust, isp) {
        let d = PyDict::new(py);
        d.set_item("position_b", t.position_b)?;
        d.set_item("direction_b", t.direction_b)?;
        d.set_item("thrust", t.thrust)?;
        d.set_item("isp", t.isp)?;
        list.append(d)?;
    }
    Ok(list)
}

fn earth_orientation_of(spec_json: &str, duration: f64) -> PyResult<EarthOrientation> {
    let spec: EarthOrientationSpec = serde_json::from_str(spec_json).map_err(|e| {
        to_py(impulso_core::Error::invalid(
            "earth_orientation",
            e.to_string(),
        ))
    })?;
    EarthOrientation::new(&spec, duration).map_err(to_py)
}

/// `C_itrf←gcrf` (row-major 3x3) at run time `t` (s) of an `earth_orientation` spec (JSON)
/// that covers `duration` (docs/models.md, "Time and Earth orientation").
#[pyfunction]
fn dcm_itrf_from_gcrf(spec_json: &str, duration: f64, t: f64) -> PyResult<[[f64; 3]; 3]> {
    let m = earth_orientation_of(spec_json, duration)?
        .at(t)
        .dcm_itrf_from_gcrf;
    Ok([
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ])
}

/// An ITRF state (m, m/s relative to the rotating Earth) in GCRF at run time `t` (s).
#[pyfunction]
fn state_gcrf_from_itrf(
    spec_json: &str,
    duration: f64,
    t: f64,
    r_itrf: [f64; 3],
    v_itrf: [f64; 3],
) -> PyResult<([f64; 3], [f64; 3])> {
    let o = earth_orientation_of(spec_json, duration)?.at(t);
    let (r, v) = o.state_gcrf(&Vector3::from(r_itrf), &Vector3::from(v_itrf));
    Ok((r.into(), v.into()))
}

/// WGS84 `(lat, lon, height)` (rad, rad, m) of an ITRF position (m).
#[pyfunction]
fn geodetic_from_itrf(r_itrf: [f64; 3]) -> (f64, f64, f64) {
    geodetic::geodetic_from_itrf(&Vector3::from(r_itrf))
}

/// The ITRF position (m) of WGS84 `(lat, lon, height)` (rad, rad, m).
#[pyfunction]
fn itrf_from_geodetic(lat: f64, lon: f64, height: f64) -> [f64; 3] {
    geodetic::itrf_from_geodetic(lat, lon, height).into()
}

/// Raises what a panic in the core becomes (for the tests of that path: the core has no
/// panic left to trigger on purpose).
/// The Sun from the Earth in GCRF: (unit vector, distance m) at `t_tt_centuries` Julian
/// centuries of TT since J2000 (the core's analytic series, environment/sun.rs).
#[pyfunction]
fn sun_gcrf(t_tt_centuries: f64) -> ([f64; 3], f64) {
    let (u, r) = impulso_core::environment::sun::sun_gcrf(t_tt_centuries);
    (u.into(), r)
}

#[pyfunction]
fn _panic_probe() -> PyResult<()> {
    impulso_core::error::catch_panic(|| -> impulso_core::Result<()> { panic!("probe") })
        .map_err(to_py)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("COLUMNS", impulso_core::output::COLUMNS.to_vec())?;
    m.add_class::<CancelToken>()?;
    m.add_class::<allocation::Allocator>()?;
    m.add_function(wrap_pyfunction!(propagate, m)?)?;
    m.add_function(wrap_pyfunction!(propagate_many, m)?)?;
    m.add_function(wrap_pyfunction!(propagate_patched, m)?)?;
    m.add_function(wrap_pyfunction!(keplerian_to_state, m)?)?;
    m.add_function(wrap_pyfunction!(state_to_elements, m)?)?;
    m.add_function(wrap_pyfunction!(mean_semi_major_axis, m)?)?;
    m.add_function(wrap_pyfunction!(q_eci_from_b, m)?)?;
    m.add_function(wrap_pyfunction!(euler321_lvlh, m)?)?;
    m.add_function(wrap_pyfunction!(cube8, m)?)?;
    m.add_function(wrap_pyfunction!(dcm_itrf_from_gcrf, m)?)?;
    m.add_function(wrap_pyfunction!(state_gcrf_from_itrf, m)?)?;
    m.add_function(wrap_pyfunction!(geodetic_from_itrf, m)?)?;
    m.add_function(wrap_pyfunction!(itrf_from_geodetic, m)?)?;
    m.add_function(wrap_pyfunction!(sun_gcrf, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_probe, m)?)?;
    m.add("MU_EARTH", impulso_core::constants::MU_EARTH)?;
    m.add("R_EARTH", impulso_core::constants::R_EARTH)?;
    m.add("J_EARTH", impulso_core::constants::J_EARTH.to_vec())?;
    m.add("OMEGA_EARTH", impulso_core::constants::OMEGA_EARTH)?;
    m.add("G0", impulso_core::constants::G0)?;
    errors::register(m)?;
    surroundings::register(m)?;
    fields::register(m)?;
    linprog::register(m)?;
    Ok(())
}

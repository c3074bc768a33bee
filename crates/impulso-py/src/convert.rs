//! Results into Python objects: numpy arrays (moved, not copied) and plain dicts.

use impulso_core::elements::Elements;
use impulso_core::output::COLUMNS;
use impulso_core::Output;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `(columns, stats)` as `_core.propagate` returns them.
pub fn output_to_py<'py>(
    py: Python<'py>,
    out: Output,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let columns = PyDict::new(py);
    for (name, col) in COLUMNS.iter().zip(out.table.columns) {
        columns.set_item(*name, col.into_pyarray(py))?;
    }
    columns.set_item("thrusters_on", out.table.thrusters_on.into_pyarray(py))?;
    if let Some(control) = out.table.control {
        for (name, col) in impulso_core::output::CONTROL_COLUMNS.iter().zip(control) {
            columns.set_item(*name, col.into_pyarray(py))?;
        }
    }
    for (name, col) in out
        .table
        .environment_names
        .iter()
        .zip(out.table.environment)
    {
        columns.set_item(name.as_str(), col.into_pyarray(py))?;
    }
    let stats = PyDict::new(py);
    stats.set_item("method", out.method.name())?;
    stats.set_item("steps", out.stats.steps)?;
    stats.set_item("rejected", out.stats.rejected)?;
    stats.set_item("evaluations", out.stats.evaluations)?;
    stats.set_item("wall_time_s", out.wall_time)?;
    stats.set_item("delta_v_m_s", out.delta_v)?;
    stats.set_item(
        "delta_v_eci_m_s",
        [out.delta_v_eci.x, out.delta_v_eci.y, out.delta_v_eci.z],
    )?;
    stats.set_item("impulse_N_s", out.impulse)?;
    stats.set_item("propellant_kg", out.propellant)?;
    stats.set_item("reentry_s", out.reentry)?;
    // rk4: the first step that turned the body past a hundredth of a turn (integrators/rk4.rs).
    match out.stats.fast_turn {
        Some(f) => {
            let d = PyDict::new(py);
            d.set_item("t_s", f.t)?;
            d.set_item("rate_rad_s", f.rate)?;
            d.set_item("step_s", f.step)?;
            stats.set_item("fast_turn", d)?;
        }
        None => stats.set_item("fast_turn", py.None())?,
    }
    if let Some(c) = &out.control {
        let d = PyDict::new(py);
        d.set_item("pulses", c.pulses.clone())?;
        d.set_item("on_time_s", c.on_time.clone())?;
        d.set_item("last_attitude_error_deg", c.last_error.to_degrees())?;
        d.set_item("burn_dv_m_s", c.burn_dv.clone())?;
        if let Some(x) = &c.external {
            let e = PyDict::new(py);
            e.set_item("exchanges", x.exchanges)?;
            e.set_item("late", x.late)?;
            d.set_item("external", e)?;
        }
        d.set_item("solver_fallbacks", c.fallbacks)?;
        stats.set_item("control", d)?;
    }
    Ok((columns, stats))
}

pub fn elements_to_py<'py>(py: Python<'py>, el: &Elements) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("a", el.a)?;
    d.set_item("e", el.e)?;
    d.set_item("i", el.i)?;
    d.set_item("raan", el.raan)?;
    d.set_item("argp", el.argp)?;
    d.set_item("nu", el.nu)?;
    d.set_item("arg_latitude", el.arg_latitude)?;
    d.set_item("true_longitude", el.true_longitude)?;
    d.set_item("p", el.p)?;
    d.set_item("energy", el.energy)?;
    d.set_item("period", el.period)?;
    d.set_item("apoapsis", el.apoapsis)?;
    d.set_item("periapsis", el.periapsis)?;
    d.set_item("kind", el.conic.name())?;
    d.set_item("circular", el.circular)?;
    d.set_item("equatorial", el.equatorial)?;
    Ok(d)
}

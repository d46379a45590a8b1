//! `plate_impact`, the Python module: the solver of the main crate with NumPy arrays out.
//!
//! - [`run`]: `plate_impact.run(...) -> Run`, one impact (the CLI's `run`);
//! - [`inputs`]: keyword arguments -> validated `Case` and `Numerics` (the CLI's flags);
//! - [`errors`]: `plate_impact.InputError`, a ValueError naming field, value and range;
//! - [`convert`]: serde_json values -> Python objects (the report's fields as attributes);
//! - [`arrays`]: f64 slices -> NumPy arrays (through `numpy.frombuffer`);
//! - [`sweep`]: `plate_impact.sweep(spec) -> Sweep`, `sweep_shard`, `merge` (the library's
//!   sweep driver); [`spec`]: a dict, a path or a shipped name -> validated plan;
//!   [`map`]: the `Sweep` (the map document); [`interrupt`]: Ctrl-C during a sweep.

mod arrays;
mod convert;
mod errors;
mod inputs;
mod interrupt;
mod map;
mod run;
mod spec;
mod sweep;

use pyo3::prelude::*;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_class::<run::Run>()?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_shard, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::merge, m)?)?;
    m.add_function(wrap_pyfunction!(inputs::check_map, m)?)?;
    m.add_class::<map::Sweep>()?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("SpecError", py.get_type::<errors::SpecError>())?;
    m.add("SweepError", py.get_type::<errors::SweepError>())?;
    m.add("CLASS_COLOURS", class_colours(py)?)?;
    m.add("FIELDS", fields(py)?)?;
    m.add("PRESETS", plate_impact::Plate::PRESETS.to_vec())?;
    m.add(
        "TERMINATIONS",
        plate_impact::Termination::ALL
            .iter()
            .map(|t| t.name())
            .collect::<Vec<_>>(),
    )?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

/// The class of every termination and its colour on the CLI's maps ("#rrggbb", Okabe-Ito).
fn class_colours(py: Python<'_>) -> PyResult<Bound<'_, pyo3::types::PyDict>> {
    use plate_impact::plot::palette::{class_colour, hex};
    let d = pyo3::types::PyDict::new(py);
    for t in plate_impact::Termination::ALL {
        d.set_item(t.name(), hex(class_colour(t)))?;
    }
    Ok(d)
}

/// The continuous fields of a sweep's cells and their words with unit (the CLI's colour bars).
fn fields(py: Python<'_>) -> PyResult<Bound<'_, pyo3::types::PyDict>> {
    let d = pyo3::types::PyDict::new(py);
    for f in plate_impact::sweep::fields::Field::ALL {
        d.set_item(f.name(), f.words())?;
    }
    Ok(d)
}

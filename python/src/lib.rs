//! `plate_impact`, the Python module: the solver of the main crate with NumPy arrays out.
//!
//! - [`run`]: `plate_impact.run(...) -> Run`, one impact (the CLI's `run`);
//! - [`inputs`]: keyword arguments -> validated `Case` and `Numerics` (the CLI's flags);
//! - [`errors`]: `plate_impact.InputError`, a ValueError naming field, value and range;
//! - [`convert`]: serde_json values -> Python objects (the report's fields as attributes);
//! - [`arrays`]: f64 slices -> NumPy arrays (through `numpy.frombuffer`).
//!
//! The sweeps (`plate_impact.sweep -> Sweep`, phase 2 of issue 12) go in a `sweep` module of
//! their own, registered below beside `run`.

mod arrays;
mod convert;
mod errors;
mod inputs;
mod run;

use pyo3::prelude::*;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_class::<run::Run>()?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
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

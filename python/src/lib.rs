//! `plate_impact`, the Python module: the solver of the main crate with NumPy arrays out.
//!
//! - [`solve`]: `plate_impact.run(...) -> Run`, one impact (the CLI's `run`); [`run`]: the
//!   `Run` (its report, arrays, state, pickling);
//! - [`inputs`]: keyword arguments -> validated `Case` and `Numerics` (the CLI's flags);
//! - [`errors`]: `plate_impact.InputError`, a ValueError naming field, value and range;
//! - [`convert`]: serde_json values -> Python objects (the report's fields as attributes);
//! - [`arrays`]: f64 slices -> NumPy arrays (through `numpy.frombuffer`);
//! - [`sweep`]: `plate_impact.sweep(spec) -> Sweep`, `sweep_shard`, `merge` (the library's
//!   sweep driver); [`spec`]: a dict, a path or a shipped name -> validated plan;
//!   [`map`]: the `Sweep` (the map document); [`interrupt`]: Ctrl-C during a sweep;
//! - [`compare`]: `plate_impact.compare(a, b) -> Comparison`, the CLI's `compare`.

mod arrays;
mod compare;
mod convert;
mod errors;
mod inputs;
mod interrupt;
mod map;
mod run;
mod solve;
mod spec;
mod sweep;

use pyo3::prelude::*;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(solve::run, m)?)?;
    m.add_class::<run::Run>()?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_shard, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::merge, m)?)?;
    m.add_function(wrap_pyfunction!(inputs::check_map, m)?)?;
    m.add_class::<map::Sweep>()?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    m.add_class::<compare::Comparison>()?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("SpecError", py.get_type::<errors::SpecError>())?;
    m.add("SweepError", py.get_type::<errors::SweepError>())?;
    m.add("CLASS_COLOURS", class_colours(py)?)?;
    m.add("FIELDS", fields(py)?)?;
    m.add("PRESETS", presets(py)?)?;
    m.add("FIELD_UNITS", field_units(py)?)?;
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

/// Every preset by name, with its values: the plate presets (`run(plate=...)`, a sweep file's
/// `"plate"`) under `"plate"` and the materials (`run(material=...)`, a sweep file's
/// `{"preset": ...}` with a size) under `"material"`.
fn presets(py: Python<'_>) -> PyResult<Bound<'_, pyo3::types::PyDict>> {
    use plate_impact::material::Material;
    let d = pyo3::types::PyDict::new(py);
    for name in plate_impact::Plate::PRESETS {
        let p = plate_impact::Plate::preset(name).expect("a listed preset");
        let v = pyo3::types::PyDict::new(py);
        v.set_item("kind", "plate")?;
        v.set_item("length_m", p.length_m)?;
        v.set_item("thickness_m", p.thickness_m)?;
        v.set_item("density_kg_m3", p.density_kg_m3)?;
        v.set_item("rigidity_n_m", p.rigidity_n_m)?;
        d.set_item(*name, v)?;
    }
    for name in Material::PRESETS {
        let m = Material::preset(name).expect("a listed material");
        let v = pyo3::types::PyDict::new(py);
        v.set_item("kind", "material")?;
        v.set_item("youngs_modulus_pa", m.youngs_modulus_pa)?;
        v.set_item("poisson_ratio", m.poisson_ratio)?;
        v.set_item("density_kg_m3", m.density_kg_m3)?;
        v.set_item("yield_stress_pa", m.yield_stress_pa)?;
        d.set_item(*name, v)?;
    }
    Ok(d)
}

/// The unit of each field of `FIELDS` ("" for a ratio), as in the map's hover text.
fn field_units(py: Python<'_>) -> PyResult<Bound<'_, pyo3::types::PyDict>> {
    let d = pyo3::types::PyDict::new(py);
    for f in plate_impact::sweep::fields::Field::ALL {
        d.set_item(f.name(), f.unit())?;
    }
    Ok(d)
}

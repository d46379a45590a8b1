//! The sweep a caller names: a dict (the JSON of a sweep file, validated by the library's
//! `sweep::spec::parse` of its `json.dumps` text, as a file is), a path to a sweep file, or the
//! name of a shipped sweep (`plate-impact sweeps` lists them), the way the CLI's `sweep FILE`
//! reads its argument.

use crate::errors::spec_error;
use plate_impact::sweep::plan::SweepPlan;
use plate_impact::sweep::{shipped, spec};
use pyo3::exceptions::{PyFileNotFoundError, PyTypeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use std::path::PathBuf;

/// What the messages call a spec given as a dict.
pub const DICT_NAME: &str = "sweep spec (dict)";

/// The validated plan and the file no output may overwrite (the spec file; for a shipped sweep
/// its source `sweeps/<name>.json`, as the CLI). What validation passed over (a byte-order
/// mark) is a UserWarning.
pub fn load(py: Python<'_>, spec: &Bound<'_, PyAny>) -> PyResult<(SweepPlan, Option<PathBuf>)> {
    let (plan, input) = if spec.cast::<PyDict>().is_ok() {
        let text: String = py
            .import("json")?
            .call_method1("dumps", (spec,))?
            .extract()?;
        let plan = spec::parse(&text, DICT_NAME).map_err(|e| spec_error(py, &e))?;
        (plan, None)
    } else if spec.cast::<PyString>().is_ok() || spec.hasattr("__fspath__")? {
        let path: PathBuf = spec.extract()?;
        path_or_shipped(py, path)?
    } else {
        return Err(PyTypeError::new_err(format!(
            "spec: expected a dict (a sweep file's JSON), a path or a shipped sweep's name, got {}",
            spec.get_type().name()?
        )));
    };
    for n in &plan.notes {
        PyErr::warn(
            py,
            &py.get_type::<PyUserWarning>(),
            &std::ffi::CString::new(n.as_str())?,
            1,
        )?;
    }
    Ok((plan, input))
}

/// The file at `path` if there is one, else the shipped sweep of that name.
fn path_or_shipped(py: Python<'_>, path: PathBuf) -> PyResult<(SweepPlan, Option<PathBuf>)> {
    if std::fs::symlink_metadata(&path).is_ok() {
        let plan = spec::load(&path).map_err(|e| spec_error(py, &e))?;
        return Ok((plan, Some(path)));
    }
    let name = path.to_string_lossy();
    let Some(s) = shipped::find(&name) else {
        return Err(PyFileNotFoundError::new_err(format!(
            "{name}: no such file, and no shipped sweep of that name (shipped: {})",
            shipped::SHIPPED.map(|s| s.name).join(", ")
        )));
    };
    let plan =
        spec::parse(s.text, &format!("{} (shipped)", s.name)).map_err(|e| spec_error(py, &e))?;
    Ok((plan, Some(PathBuf::from(s.source))))
}

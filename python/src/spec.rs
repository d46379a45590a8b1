//! The sweep a caller names: a dict (the JSON of a sweep file, validated by the library's
//! `sweep::spec::parse` of its `json.dumps` text, as a file is), a path to a sweep file, or the
//! name of a shipped sweep (`plate-impact sweeps` lists them), the way the CLI's `sweep FILE`
//! reads its argument.

use crate::errors::spec_error;
use plate_impact::sweep::plan::SweepPlan;
use plate_impact::sweep::{shipped, spec};
use pyo3::exceptions::{PyFileNotFoundError, PyTypeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyString, PyTuple};
use serde_json::Value;
use std::path::PathBuf;

/// What the messages call a spec given as a dict.
pub const DICT_NAME: &str = "sweep spec (dict)";

/// The validated plan and the file no output may overwrite (the spec file; for a shipped sweep
/// its source `sweeps/<name>.json`, as the CLI). What validation passed over (a byte-order
/// mark) is a UserWarning.
pub fn load(py: Python<'_>, spec: &Bound<'_, PyAny>) -> PyResult<(SweepPlan, Option<PathBuf>)> {
    let (plan, input) = if spec.cast::<PyDict>().is_ok() {
        let text = to_json(py, spec, "")?.to_string();
        let plan = spec::parse(&text, DICT_NAME).map_err(|e| spec_error(py, &unplaced(e)))?;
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

/// A dict's error without serde's " at line 1 column N": a place in a text the caller never
/// saw (the field's path says where).
fn unplaced(e: spec::SpecError) -> spec::SpecError {
    let spec::SpecError::Invalid { file, mut message } = e else {
        return e;
    };
    if let Some(i) = message.rfind(" at line ") {
        let tail = &message[i + " at line ".len()..];
        let placed = tail
            .split_once(" column ")
            .is_some_and(|(l, c)| l.parse::<u64>().is_ok() && c.parse::<u64>().is_ok());
        if placed {
            message.truncate(i);
        }
    }
    spec::SpecError::Invalid { file, message }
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

/// A spec dict as JSON, checked on the way: keys are str; values dicts, lists or tuples, str,
/// bool, None, ints and finite floats (NumPy scalars too). What JSON cannot hold is an error
/// naming its place (`field `u_m_s` = nan: ...`), where a file would have failed to parse.
fn to_json(py: Python<'_>, v: &Bound<'_, PyAny>, at: &str) -> PyResult<Value> {
    let place = |k: &str| {
        if at.is_empty() {
            k.to_string()
        } else {
            format!("{at}.{k}")
        }
    };
    if let Ok(d) = v.cast::<PyDict>() {
        let mut m = serde_json::Map::new();
        for (k, x) in d.iter() {
            let Ok(k) = k.extract::<String>() else {
                return Err(PyTypeError::new_err(format!(
                    "spec: a key of `{}` is {}, not a str",
                    if at.is_empty() { "." } else { at },
                    k.repr()?
                )));
            };
            let value = to_json(py, &x, &place(&k))?;
            m.insert(k, value);
        }
        return Ok(Value::Object(m));
    }
    if v.cast::<PyList>().is_ok() || v.cast::<PyTuple>().is_ok() {
        let items = v
            .try_iter()?
            .enumerate()
            .map(|(i, x)| to_json(py, &x?, &place(&i.to_string())))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(Value::Array(items));
    }
    if v.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = v.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(Value::String(s.extract()?));
    }
    if v.cast::<PyFloat>().is_err() {
        if let Ok(i) = v.extract::<i64>() {
            return Ok(Value::from(i));
        }
        if let Ok(u) = v.extract::<u64>() {
            return Ok(Value::from(u));
        }
        if v.is_instance_of::<pyo3::types::PyInt>() && v.extract::<f64>().is_err() {
            return Err(huge_int(py, v, at));
        }
    }
    let Ok(x) = v.extract::<f64>() else {
        return Err(PyTypeError::new_err(format!(
            "spec: field `{at}` = {}: a {} is not a JSON value (numbers, str, bool, None, \
             lists and dicts are)",
            v.repr()?,
            v.get_type().name()?
        )));
    };
    serde_json::Number::from_f64(x)
        .map(Value::Number)
        .ok_or_else(|| {
            spec_error(
                py,
                &spec::SpecError::Invalid {
                    file: DICT_NAME.to_string(),
                    message: format!("field `{at}` = {x}: must be a finite number"),
                },
            )
        })
}

/// An int beyond a float (10**400) in a spec dict: named by its size, not printed whole.
fn huge_int(py: Python<'_>, v: &Bound<'_, PyAny>, at: &str) -> PyErr {
    let digits = v
        .str()
        .map_or(0, |s| s.to_string().trim_start_matches('-').len());
    spec_error(
        py,
        &spec::SpecError::Invalid {
            file: DICT_NAME.to_string(),
            message: format!(
                "field `{at}` = an integer of {digits} digits: must be a finite number (at most about 1.8e308)"
            ),
        },
    )
}

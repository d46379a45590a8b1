//! Bad input as Python sees it: `plate_impact.InputError`, a `ValueError` whose message is the
//! library's `InputError` ("field = value: allowed"), the CLI's wording without the `--` flag.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

pyo3::create_exception!(
    plate_impact,
    InputError,
    PyValueError,
    "An input outside its allowed range. A ValueError whose message reads \
     \"field = value: allowed\"; the parts are in the attributes `field`, `value` (as text) and \
     `allowed`."
);

/// The Python exception for a library input error, with `field`, `value` and `allowed` set.
pub fn input_error(py: Python<'_>, e: &plate_impact::error::InputError) -> PyErr {
    let err = InputError::new_err(e.to_string());
    let v = err.value(py);
    // Setting attributes on a fresh exception instance cannot fail short of memory exhaustion;
    // the message alone still says everything if it does.
    let _ = v.setattr("field", &e.field);
    let _ = v.setattr("value", &e.value);
    let _ = v.setattr("allowed", &e.allowed);
    err
}

/// An input error built here (for inputs the library's validation never sees: the plate preset,
/// a plate dict's keys, negative counts, snapshot times).
pub fn bad(
    py: Python<'_>,
    field: &str,
    value: impl plate_impact::error::Shown,
    allowed: impl Into<String>,
) -> PyErr {
    input_error(
        py,
        &plate_impact::error::InputError::new(field, value, allowed),
    )
}

pyo3::create_exception!(
    plate_impact,
    SpecError,
    PyValueError,
    "A sweep spec (a dict, a file or a shipped sweep) that validation refuses. A ValueError \
     whose message is the CLI's: \"FILE: field `name` = value: allowed range\"; `file` names \
     the spec (\"sweep spec (dict)\" for a dict) and `message` is the rest."
);

pyo3::create_exception!(
    plate_impact,
    SweepError,
    pyo3::exceptions::PyRuntimeError,
    "A sweep that could not run to its end: another sweep writing the same files, a \
     checkpoint of an interrupted sweep in `out_dir` (pass resume=True or fresh=True), shards \
     that do not merge. The message is the CLI's."
);

/// The Python exception for a sweep spec the library refuses: [`SpecError`] for its content,
/// OSError for a file that cannot be read.
pub fn spec_error(py: Python<'_>, e: &plate_impact::sweep::spec::SpecError) -> PyErr {
    use plate_impact::sweep::spec::SpecError as E;
    match e {
        E::Invalid { file, message } => {
            let err = SpecError::new_err(e.to_string());
            let v = err.value(py);
            // As in `input_error`: the message alone says everything if this fails.
            let _ = v.setattr("file", file);
            let _ = v.setattr("message", message);
            err
        }
        E::Read(io) => pyo3::exceptions::PyOSError::new_err(io.to_string()),
    }
}

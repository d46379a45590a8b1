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

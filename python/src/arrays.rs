//! NumPy arrays of f64 without a compile-time binding to NumPy: the values are copied once into
//! a Python bytes (read-only array) or bytearray (writable array) and viewed with
//! `numpy.frombuffer`. This keeps the extension independent of NumPy's C API version (any NumPy
//! >= 1.16 works) and the build free of the `numpy`/`ndarray` crates.

use crate::convert::Json;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes};

/// Whether the caller may write into the array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// A view the `Run` hands out again and again (its series): never changed behind its back.
    ReadOnly,
    /// A fresh result (pressure, shape) that belongs to the caller.
    Writable,
}

fn bytes_into(buf: &mut [u8], data: &[f64]) {
    for (chunk, x) in buf.chunks_exact_mut(8).zip(data) {
        chunk.copy_from_slice(&x.to_ne_bytes());
    }
}

/// A 1-D float64 array with the values of `data`.
pub fn array1<'py>(py: Python<'py>, data: &[f64], access: Access) -> PyResult<Bound<'py, PyAny>> {
    let buffer = match access {
        Access::ReadOnly => PyBytes::new_with(py, data.len() * 8, |b| {
            bytes_into(b, data);
            Ok(())
        })?
        .into_any(),
        Access::Writable => PyByteArray::new_with(py, data.len() * 8, |b| {
            bytes_into(b, data);
            Ok(())
        })?
        .into_any(),
    };
    let np = py.import("numpy")?;
    np.getattr("frombuffer")?
        .call1((buffer, np.getattr("float64")?))
}

/// A 2-D float64 array of shape (rows, cols) from `data` in row-major order.
pub fn array2<'py>(
    py: Python<'py>,
    data: &[f64],
    rows: usize,
    cols: usize,
    access: Access,
) -> PyResult<Bound<'py, PyAny>> {
    debug_assert_eq!(data.len(), rows * cols);
    array1(py, data, access)?.call_method1("reshape", ((rows, cols),))
}

/// A JSON array of numbers as a 1-D array, or of equally long arrays of numbers as a 2-D array
/// (row-major); `null` entries (non-finite numbers in the JSON) become NaN. `None` for any
/// other value.
pub fn from_json<'py>(
    py: Python<'py>,
    v: &Json,
    access: Access,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Json::Array(items) = v else {
        return Ok(None);
    };
    if let Some(flat) = items
        .iter()
        .map(Json::as_f64_or_nan)
        .collect::<Option<Vec<f64>>>()
    {
        return array1(py, &flat, access).map(Some);
    }
    let Some(Json::Array(first)) = items.first() else {
        return Ok(None);
    };
    let cols = first.len();
    let mut flat = Vec::with_capacity(items.len() * cols);
    for row in items {
        let Json::Array(r) = row else { return Ok(None) };
        if r.len() != cols {
            return Ok(None);
        }
        for x in r {
            let Some(x) = x.as_f64_or_nan() else {
                return Ok(None);
            };
            flat.push(x);
        }
    }
    array2(py, &flat, items.len(), cols, access).map(Some)
}

//! `plate_impact.Sweep`: the map document of a sweep (`SweepResult`, what the CLI writes to
//! `DIR/<name>.json`), its cells as dicts, a field as a 2-D NumPy array, the same JSON and CSV
//! as the CLI, and a pandas DataFrame when pandas is installed.

use crate::arrays::{array1, array2, Access};
use crate::convert::{to_py, Json};
use crate::errors::bad;
use plate_impact::sweep::fields::Field;
use plate_impact::sweep::result::SweepResult;
use plate_impact::sweep::spec::SpecError;
use plate_impact::sweep::table;
use plate_impact::sweep::verify::verify;
use plate_impact::Termination;
use pyo3::exceptions::PyAttributeError;
use pyo3::prelude::*;
use std::path::PathBuf;

/// The result of a sweep (`plate_impact.sweep`, `plate_impact.merge`): a regime map over two
/// inputs, first x, second y, cells in grid order (x outer, y inner).
///
/// - `cells`: one dict per grid point with the JSON's field names (the two coordinates under
///   the axes' names, `termination`, `failure` (a failed cell's: a dict of `kind`, `stage`, `t`,
///   `c`, `message`), `t_end`, `peak_force_kn_per_m`, ...);
/// - `boundaries` (None without refinement), `counts` (cells per class), `axes` (the two
///   inputs' names), `axis_units`, `x` and `y` (their values, NumPy arrays), `shape` =
///   (len(y), len(x));
/// - `field(name)`: a field as an array of that shape, rows along y and columns along x, the
///   orientation of matplotlib's `pcolormesh(x, y, C)` and `imshow(C, origin="lower")`;
///   `classes`: the class names, nested the same way (over y, then x);
/// - `to_json()` / `to_csv()`: exactly the CLI's `DIR/<name>.json` and `.csv`;
///   `to_pandas()`: the CSV as a DataFrame (needs pandas); `to_xarray()`: the fields on the
///   grid as an `xarray.Dataset` (needs xarray);
/// - every other field of the JSON as an attribute (`name`, `spec`, `plate`, `modes`,
///   `solves`, `fixed`, `criteria`, ...); `files`: the files written (with `out_dir`).
#[pyclass(module = "plate_impact", frozen)]
pub struct Sweep {
    pub(crate) result: SweepResult,
    /// The JSON's fields but `cells` and `boundaries`, in the JSON's order.
    summary: Vec<(String, Json)>,
    files: Vec<PathBuf>,
}

impl Sweep {
    pub fn new(mut result: SweepResult, files: Vec<PathBuf>) -> Self {
        // The summary without the cells: not a copy of a million of them.
        let cells = std::mem::take(&mut result.cells);
        let summary = Json::of(&result)
            .into_fields()
            .into_iter()
            .filter(|(k, _)| k != "cells" && k != "boundaries")
            .collect();
        result.cells = cells;
        Self {
            result,
            summary,
            files,
        }
    }

    fn shape(&self) -> (usize, usize) {
        (self.result.grid.x.len(), self.result.grid.y.len())
    }
}

/// The name of the helper module of pure-Python conversions.
const FRAMES: &str = "plate_impact._frames";

#[pymethods]
impl Sweep {
    /// One dict per grid point, in grid order (x outer, y inner), as in the JSON's `cells`.
    #[getter]
    fn cells<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &Json::of(&self.result.cells))
    }

    /// The refined boundaries (a list of dicts: the two coordinates, `lower`, `upper`,
    /// `bracket`), or None for a sweep without refinement.
    #[getter]
    fn boundaries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &Json::of(&self.result.boundaries))
    }

    /// Number of cells per class (classes with none are absent), as in the JSON.
    #[getter]
    fn counts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &Json::of(&self.result.counts))
    }

    /// The values of the first axis (x), a NumPy array.
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        array1(py, &self.result.grid.x.values, Access::Writable)
    }

    /// The values of the second axis (y), a NumPy array.
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        array1(py, &self.result.grid.y.values, Access::Writable)
    }

    /// (len(y), len(x)): the shape of `field()`, rows along y.
    #[getter(shape)]
    fn grid_shape(&self) -> (usize, usize) {
        let (nx, ny) = self.shape();
        (ny, nx)
    }

    /// The axes' units ("deg", "m/s", ...; "" for v0).
    #[getter]
    fn axis_units(&self) -> Vec<String> {
        self.result
            .axes
            .iter()
            .map(|a| a.unit().text().into())
            .collect()
    }

    /// The axes' titles as the CLI's maps write them ("initial angle of attack α (deg)", ...).
    #[getter]
    fn axis_titles(&self) -> Vec<&'static str> {
        self.result.axes.iter().map(|a| a.title()).collect()
    }

    /// The class name of every cell, a list (over y) of lists (over x), as `field()`.
    #[getter]
    fn classes(&self) -> Vec<Vec<&'static str>> {
        let (nx, ny) = self.shape();
        (0..ny)
            .map(|j| {
                (0..nx)
                    .map(|i| self.result.cell(i, j).termination.name())
                    .collect()
            })
            .collect()
    }

    /// The files written (JSON, SVGs, CSV) when the sweep was given `out_dir`; else empty.
    #[getter]
    fn files(&self) -> Vec<PathBuf> {
        self.files.clone()
    }

    /// A continuous field of the cells (a name of `plate_impact.FIELDS`: `t_end`,
    /// `peak_force_kn_per_m`, ...) as a float array of shape (len(y), len(x)): row j is
    /// y[j], column i is x[i], as `matplotlib.pyplot.pcolormesh(m.x, m.y, C)` expects; the JSON's
    /// values (NaN for a null; a failed cell holds the values at its failure). With
    /// `converged_only`, NaN where the value is no result: a failed cell, and the force and
    /// pressure of a wetting jump (not converged), the cells the CLI's field maps grey out.
    #[pyo3(signature = (name, converged_only = false))]
    fn field<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        converged_only: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let Some(f) = Field::from_name(name) else {
            let names: Vec<&str> = Field::ALL.iter().map(|f| f.name()).collect();
            return Err(bad(
                py,
                "field",
                name,
                format!("must be one of {}", names.join(", ")),
            ));
        };
        let value = |c: &plate_impact::sweep::cell::Cell| {
            let no_result = c.termination == Termination::Failed || !f.converged(c);
            if converged_only && no_result {
                f64::NAN
            } else {
                f.of(c)
            }
        };
        let (nx, ny) = self.shape();
        let values: Vec<f64> = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| (i, j)))
            .map(|(i, j)| value(self.result.cell(i, j)))
            .collect();
        array2(py, &values, ny, nx, Access::Writable)
    }

    /// A map document read back: the text of a `DIR/<name>.json` the CLI (or `to_json`) wrote,
    /// checked as `plate-impact plot` checks it (the map its own spec defines). Raises
    /// `plate_impact.SpecError` for a document that is not one.
    #[staticmethod]
    #[pyo3(signature = (text, file = "<text>"))]
    fn from_json(py: Python<'_>, text: &str, file: &str) -> PyResult<Sweep> {
        let result = SweepResult::from_json(text).map_err(|e| {
            crate::errors::spec_error(
                py,
                &SpecError::Invalid {
                    file: file.to_string(),
                    message: format!("not a sweep result: {e}"),
                },
            )
        })?;
        verify(&result, file).map_err(|e| crate::errors::spec_error(py, &e))?;
        Ok(Sweep::new(result, Vec::new()))
    }

    /// Pickling (multiprocessing, Dask): the JSON, read back by `from_json`; exact, as the JSON
    /// holds every float to the last digit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let from_json = slf.get_type().getattr("from_json")?;
        Ok((from_json, (slf.get().to_json(),)))
    }

    /// The map document exactly as `plate-impact sweep` writes it to `DIR/<name>.json`.
    fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.result).expect("result serialises")
    }

    /// The flat table exactly as `plate-impact sweep` writes it to `DIR/<name>.csv`.
    fn to_csv(&self) -> String {
        table::csv(&self.result)
    }

    /// The CSV (`to_csv()`, the CLI's `DIR/<name>.csv`) as a pandas DataFrame: one row per
    /// cell in grid order, the CSV's columns (`failure_kind`, `failure_stage`, `failure_t`,
    /// `failure_c`, `failure_message` among them, empty but for a failed cell), an empty field
    /// NaN. Needs pandas (not a dependency).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import(FRAMES)?
            .call_method1("csv_frame", (self.to_csv(), "Sweep.to_pandas()"))
    }

    /// The map as an `xarray.Dataset`: dimensions and coordinates named after the axes (units
    /// and titles in their attrs), one variable per field of `plate_impact.FIELDS` (units in
    /// attrs) and `termination`; the document's name, model and counts in the Dataset's attrs.
    /// Needs xarray (not a dependency: `pip install xarray`).
    fn to_xarray<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        slf.py()
            .import(FRAMES)?
            .call_method1("sweep_to_xarray", (slf,))
    }

    fn __len__(&self) -> usize {
        self.result.cells.len()
    }

    fn __repr__(&self) -> String {
        let r = &self.result;
        let (nx, ny) = self.shape();
        let counts: Vec<String> = r.counts.iter().map(|(t, n)| format!("{t} {n}")).collect();
        format!(
            "<plate_impact.Sweep {} ({}): {} x {} over {} x {}: {}>",
            r.name,
            r.kind(),
            nx,
            ny,
            r.axes[0].name(),
            r.axes[1].name(),
            counts.join(", ")
        )
    }

    /// The JSON's other fields as attributes (looked up only when no method has the name).
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        match self.summary.iter().find(|(k, _)| k == name) {
            Some((_, v)) => to_py(py, v),
            None => Err(PyAttributeError::new_err(format!(
                "'plate_impact.Sweep' object has no attribute '{name}'"
            ))),
        }
    }

    /// The methods and the JSON fields (for tab completion).
    fn __dir__<'py>(slf: &Bound<'py, Self>) -> PyResult<Vec<String>> {
        let mut names: Vec<String> = slf.get_type().dir()?.extract()?;
        names.extend(slf.get().summary.iter().map(|(k, _)| k.clone()));
        names.sort();
        names.dedup();
        Ok(names)
    }
}

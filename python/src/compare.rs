//! `plate_impact.compare(a, b) -> Comparison`: map B's classes against map A's, cell by cell,
//! as `plate-impact compare` does (the library's `sweep::compare`), with the overlay figure
//! (`to_svg`) of the CLI's `--svg`.

use crate::convert::{to_py, Json};
use crate::map::Sweep;
use plate_impact::plot::compare::compare_svg;
use plate_impact::plot::map::MapOptions;
use plate_impact::sweep::compare::{compare as compare_maps, MapComparison};
use plate_impact::sweep::result::SweepResult;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The comparison of map B against map A (`plate_impact.compare`).
///
/// - `equal`: no cell changes class; `status`: the CLI's exit status, 0 equal, 1 different;
/// - `cells`: cells in each map; `labels`: what tells A and B apart ("rigid", "elastic, 7
///   modes", "trailing edge", "Brillouin-Villat", or the sweeps' names);
/// - `differences`: one dict per differing cell, in grid order: the two coordinates under the
///   axes' names, `a` and `b` (the classes);
/// - `pairs`: {(class in A, class in B): number of cells};
/// - `summary`: the lines the CLI prints; `to_svg(labels=False)`: the CLI's `--svg` figure.
#[pyclass(module = "plate_impact", frozen)]
pub struct Comparison {
    a: SweepResult,
    b: SweepResult,
    cmp: MapComparison,
}

#[pymethods]
impl Comparison {
    #[getter]
    fn equal(&self) -> bool {
        self.cmp.equal()
    }

    #[getter]
    fn status(&self) -> i32 {
        if self.cmp.equal() {
            0
        } else {
            1
        }
    }

    #[getter]
    fn cells(&self) -> usize {
        self.cmp.cells
    }

    #[getter]
    fn labels(&self) -> (String, String) {
        let [a, b] = &self.cmp.labels;
        (a.clone(), b.clone())
    }

    #[getter]
    fn differences<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.cmp
            .differences
            .iter()
            .map(|d| {
                let v = serde_json::json!({
                    d.at.x.0.name(): d.at.x.1,
                    d.at.y.0.name(): d.at.y.1,
                    "a": d.a.name(),
                    "b": d.b.name(),
                });
                to_py(py, &Json::of(&v))
            })
            .collect()
    }

    #[getter]
    fn pairs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for p in self.cmp.pairs() {
            d.set_item((p.a.name(), p.b.name()), p.cells.len())?;
        }
        Ok(d)
    }

    #[getter]
    fn summary(&self) -> Vec<String> {
        self.cmp.summary([&self.a.name, &self.b.name])
    }

    /// The comparison figure as SVG text: A in its class colours, B's class boundaries dashed
    /// over it, the differing cells marked; with `labels`, A's regions named.
    #[pyo3(signature = (labels = false))]
    fn to_svg(&self, labels: bool) -> PyResult<String> {
        compare_svg(&self.a, &self.b, &self.cmp, MapOptions { labels })
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    fn __repr__(&self) -> String {
        format!(
            "Comparison({} cells, {} differ)",
            self.cmp.cells,
            self.cmp.differences.len()
        )
    }
}

/// Compares map `b` against map `a` (two `Sweep`s of one grid), as `plate-impact compare`:
/// raises ValueError ("the maps are not comparable: ...") for other axes or another grid, the
/// CLI's exit status 2.
#[pyfunction]
pub fn compare(a: &Sweep, b: &Sweep) -> PyResult<Comparison> {
    let cmp =
        compare_maps(&a.result, &b.result).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(Comparison {
        a: a.result.clone(),
        b: b.result.clone(),
        cmp,
    })
}

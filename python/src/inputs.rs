//! The inputs of one impact from Python keyword arguments: the names, units and defaults of the
//! CLI's `run` flags (`CaseArgs`, `NumericsArgs` in the main crate's `cli`), validated by the
//! library's own `Case::validate` and `Numerics::validate`, once, before anything is solved.

use crate::errors::{bad, input_error};
use plate_impact::params::{Environment, MODES_MAX};
use plate_impact::{Case, Numerics, Plate};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

/// The four fields of a plate object, as in a sweep file.
const PLATE_FIELDS: [&str; 4] = ["length_m", "thickness_m", "density_kg_m3", "rigidity_n_m"];

/// The keyword arguments of `plate_impact.run` that describe the impact, in SI.
pub struct CaseKw<'py> {
    pub plate: Bound<'py, PyAny>,
    pub length_m: Option<f64>,
    pub thickness_m: Option<f64>,
    pub density_kg_m3: Option<f64>,
    pub rigidity_n_m: Option<f64>,
    pub u_m_s: f64,
    pub alpha_deg: f64,
    pub v_m_s: f64,
    pub water_density_kg_m3: f64,
    pub gravity_m_s2: f64,
    pub modes: i64,
}

/// The numerical keyword arguments (units L/U for times).
pub struct NumericsKw {
    pub tolerance: f64,
    pub dt: Option<f64>,
    pub t_max: f64,
    pub quadrature: i64,
    pub sine_terms: Option<i64>,
}

/// `plate`: a preset name, or a dict with exactly the four plate fields (a sweep file's plate
/// object: unknown and missing fields are errors).
fn base_plate(py: Python<'_>, plate: &Bound<'_, PyAny>) -> PyResult<Plate> {
    if let Ok(name) = plate.cast::<PyString>() {
        let name: String = name.extract()?;
        return Plate::preset(&name).ok_or_else(|| {
            bad(
                py,
                "plate",
                &name,
                format!(
                    "must be one of {} or a dict with {}",
                    Plate::PRESETS.join(", "),
                    PLATE_FIELDS.join(", ")
                ),
            )
        });
    }
    let Ok(d) = plate.cast::<PyDict>() else {
        return Err(PyTypeError::new_err(format!(
            "plate: expected a preset name (str) or a dict, got {}",
            plate.get_type().name()?
        )));
    };
    let expected = PLATE_FIELDS
        .iter()
        .map(|f| format!("`{f}`"))
        .collect::<Vec<_>>()
        .join(", ");
    for k in d.keys() {
        let key: String = k.str()?.extract()?;
        if !PLATE_FIELDS.contains(&key.as_str()) {
            return Err(bad(
                py,
                "plate",
                format!("{{..., {key:?}: ...}}"),
                format!("unknown field `{key}`, expected one of {expected}"),
            ));
        }
    }
    let mut v = [0.0; 4];
    for (slot, f) in v.iter_mut().zip(PLATE_FIELDS) {
        let x = d
            .get_item(f)?
            .ok_or_else(|| bad(py, "plate", "{...}", format!("missing field `{f}`")))?;
        *slot = x
            .extract::<f64>()
            .map_err(|_| PyTypeError::new_err(format!("plate[{f:?}]: expected a number")))?;
    }
    Ok(Plate {
        length_m: v[0],
        thickness_m: v[1],
        density_kg_m3: v[2],
        rigidity_n_m: v[3],
    })
}

/// A count from Python (an int, possibly negative) for a usize field: a negative value is
/// checked as 0 by the library's validation, and the error then reports the value given.
fn count(n: i64) -> usize {
    usize::try_from(n).unwrap_or(0)
}

/// A validation error, with the value the caller gave if `field` held a negative count.
fn with_given(py: Python<'_>, e: plate_impact::error::InputError, given: &[(&str, i64)]) -> PyErr {
    let mut e = e;
    if let Some((_, n)) = given.iter().find(|(f, n)| *f == e.field && *n < 0) {
        e.value = n.to_string();
    }
    input_error(py, &e)
}

impl CaseKw<'_> {
    pub fn to_case(&self, py: Python<'_>) -> PyResult<Case> {
        let base = base_plate(py, &self.plate)?;
        if self.modes < 0 {
            // As the CLI: the library's range, with the value given.
            return Err(bad(
                py,
                "modes",
                self.modes,
                format!("must be an integer in [2, {MODES_MAX}]"),
            ));
        }
        let case = Case {
            plate: Plate {
                length_m: self.length_m.unwrap_or(base.length_m),
                thickness_m: self.thickness_m.unwrap_or(base.thickness_m),
                density_kg_m3: self.density_kg_m3.unwrap_or(base.density_kg_m3),
                rigidity_n_m: self.rigidity_n_m.unwrap_or(base.rigidity_n_m),
            },
            u_m_s: self.u_m_s,
            alpha_deg: self.alpha_deg,
            v_m_s: self.v_m_s,
            environment: Environment {
                water_density_kg_m3: self.water_density_kg_m3,
                gravity_m_s2: self.gravity_m_s2,
            },
            modes: count(self.modes),
            separation: plate_impact::Separation::TrailingEdge,
        };
        case.validate().map_err(|e| input_error(py, &e))?;
        Ok(case)
    }
}

impl NumericsKw {
    /// The numerics, validated.
    pub fn to_numerics(&self, py: Python<'_>) -> PyResult<Numerics> {
        let n = Numerics {
            tolerance: self.tolerance,
            dt: self.dt,
            t_max: self.t_max,
            quadrature: count(self.quadrature),
            sine_terms: self.sine_terms.map(count),
            ..Numerics::default()
        };
        let given = [
            ("quadrature", self.quadrature),
            ("sine_terms", self.sine_terms.unwrap_or(0)),
        ];
        n.validate().map_err(|e| with_given(py, e, &given))?;
        Ok(n)
    }
}

/// Snapshot times (units L/U): finite, >= 0; sorted, without repeats (as the CLI's
/// `--snapshots`).
pub fn snapshot_times(py: Python<'_>, times: Vec<f64>) -> PyResult<Vec<f64>> {
    let mut out = Vec::with_capacity(times.len());
    for t in times {
        if !t.is_finite() || t < 0.0 {
            return Err(bad(
                py,
                "snapshots",
                t,
                "must be finite times >= 0 (units L/U), e.g. [0.45, 0.48]",
            ));
        }
        out.push(t);
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    Ok(out)
}

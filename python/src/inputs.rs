//! The inputs of one impact from Python keyword arguments: the names, units and defaults of the
//! CLI's `run` flags (`CaseArgs`, `NumericsArgs` in the main crate's `cli`), validated by the
//! library's own `Case::validate` and `Numerics::validate`, once, before anything is solved.

use crate::errors::{bad, input_error};
use plate_impact::params::MODES_MAX;
use plate_impact::{Case, Numerics, Plate};
use pyo3::exceptions::{PyOverflowError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict, PyFloat, PyInt, PyString};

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
        *slot = named(real_of(&x), &format!("plate[{f:?}]"))?;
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
        let named = plate_impact::inputs::NamedCase {
            preset: base,
            length_m: self.length_m,
            thickness_m: self.thickness_m,
            density_kg_m3: self.density_kg_m3,
            rigidity_n_m: self.rigidity_n_m,
            u_m_s: self.u_m_s,
            alpha_deg: self.alpha_deg,
            v_m_s: self.v_m_s,
            water_density_kg_m3: self.water_density_kg_m3,
            gravity_m_s2: self.gravity_m_s2,
            modes: count(self.modes),
        };
        named.case().map_err(|e| input_error(py, &e))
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

/// A real number from Python: an int or a float (NumPy scalars too), never a bool (`True` is
/// no angle) or a str. An int too large for a float becomes +-inf, which the field's range
/// check then refuses by name and range (`alpha_deg = inf: must be in (0, 20]`), instead of an
/// OverflowError that names nothing. A wrong type is kept, not raised, by the extraction (which
/// does not know the argument's name): [`Real::get`] raises it as a TypeError naming the field.
#[derive(Debug, Clone)]
pub struct Real(Result<f64, String>);

/// An integer from Python: an int, never a bool or a float (`modes=2.0`); one beyond 64 bits is
/// refused naming its size. Raised, by name, by [`Int::get`].
#[derive(Debug, Clone)]
pub struct Int(Result<i64, String>);

/// Times from Python: a list or tuple (or array) of real numbers, never a str ("0.1,0.2" is
/// the CLI's spelling, not Python's). Raised, by name, by [`Times::get`].
#[derive(Debug, Clone)]
pub struct Times(Result<Vec<f64>, String>);

/// The value, or a TypeError "field: expected ..., got ...".
fn named<T>(r: Result<T, String>, field: &str) -> PyResult<T> {
    r.map_err(|why| PyTypeError::new_err(format!("{field}: {why}")))
}

impl Real {
    pub const fn of(x: f64) -> Self {
        Real(Ok(x))
    }
    pub fn get(self, field: &str) -> PyResult<f64> {
        named(self.0, field)
    }
    /// An optional real: None stays None.
    pub fn opt(x: Option<Real>, field: &str) -> PyResult<Option<f64>> {
        x.map(|r| r.get(field)).transpose()
    }
}

impl Int {
    pub const fn of(n: i64) -> Self {
        Int(Ok(n))
    }
    pub fn get(self, field: &str) -> PyResult<i64> {
        named(self.0, field)
    }
    pub fn opt(x: Option<Int>, field: &str) -> PyResult<Option<i64>> {
        x.map(|r| r.get(field)).transpose()
    }
}

impl Times {
    pub fn get(self, field: &str) -> PyResult<Vec<f64>> {
        named(self.0, field)
    }
}

/// "str '8.6'", "bool True": what was given instead, for a TypeError.
fn given(obj: &Bound<'_, PyAny>) -> String {
    let ty = obj
        .get_type()
        .name()
        .map_or("object".to_string(), |n| n.to_string());
    let repr = obj.repr().map_or(String::new(), |r| r.to_string());
    let repr: String = match repr.chars().count() > 40 {
        true => repr.chars().take(37).collect::<String>() + "...",
        false => repr,
    };
    format!("{ty} {repr}")
}

/// The f64 of a Python number (see [`Real`]).
fn real_of(obj: &Bound<'_, PyAny>) -> Result<f64, String> {
    let wrong = || format!("expected a real number (int or float), got {}", given(obj));
    if obj.is_instance_of::<PyBool>()
        || obj.is_instance_of::<PyString>()
        || obj.is_instance_of::<PyBytes>()
    {
        return Err(wrong());
    }
    if obj.is_instance_of::<PyInt>() {
        return match obj.extract::<f64>() {
            Ok(x) => Ok(x),
            Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => {
                Ok(match obj.lt(0).unwrap_or(false) {
                    true => f64::NEG_INFINITY,
                    false => f64::INFINITY,
                })
            }
            Err(_) => Err(wrong()),
        };
    }
    obj.extract::<f64>().map_err(|_| wrong())
}

/// The i64 of a Python int (see [`Int`]).
fn int_of(obj: &Bound<'_, PyAny>) -> Result<i64, String> {
    let wrong = || format!("expected an integer, got {}", given(obj));
    if obj.is_instance_of::<PyBool>() || obj.is_instance_of::<PyFloat>() {
        return Err(wrong());
    }
    // An int, or what indexes like one (NumPy integers).
    let index = match obj.is_instance_of::<PyInt>() {
        true => obj.clone(),
        false => obj.call_method0("__index__").map_err(|_| wrong())?,
    };
    index.extract::<i64>().map_err(|_| {
        let digits = index
            .str()
            .map_or(0, |s| s.to_string().trim_start_matches('-').len());
        format!("expected an integer, got an int of {digits} digits, beyond every allowed range")
    })
}

/// The times of a Python sequence (see [`Times`]).
fn times_of(obj: &Bound<'_, PyAny>) -> Result<Vec<f64>, String> {
    let wrong = |why: String| {
        format!("expected a list of times (real numbers, units L/U), e.g. [0.45, 0.48], got {why}")
    };
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(wrong(given(obj)));
    }
    let items = obj.try_iter().map_err(|_| wrong(given(obj)))?;
    let mut out = Vec::new();
    for x in items {
        let x = x.map_err(|e| wrong(e.to_string()))?;
        out.push(real_of(&x).map_err(|_| wrong(format!("an item {}", given(&x))))?);
    }
    Ok(out)
}

impl<'py> FromPyObject<'_, 'py> for Real {
    type Error = PyErr;
    fn extract(obj: pyo3::Borrowed<'_, 'py, PyAny>) -> PyResult<Self> {
        Ok(Real(real_of(&obj.to_owned())))
    }
}

impl<'py> FromPyObject<'_, 'py> for Int {
    type Error = PyErr;
    fn extract(obj: pyo3::Borrowed<'_, 'py, PyAny>) -> PyResult<Self> {
        Ok(Int(int_of(&obj.to_owned())))
    }
}

impl<'py> FromPyObject<'_, 'py> for Times {
    type Error = PyErr;
    fn extract(obj: pyo3::Borrowed<'_, 'py, PyAny>) -> PyResult<Self> {
        Ok(Times(times_of(&obj.to_owned())))
    }
}

/// The CLI's refusal of `--dt` with `--tolerance`, shared with the sweep file's `numerics`
/// ([`plate_impact::inputs::fixed_step_or_tolerance`]).
pub fn dt_or_tolerance(py: Python<'_>, dt: Option<f64>, tolerance: Option<f64>) -> PyResult<()> {
    plate_impact::inputs::fixed_step_or_tolerance(dt, tolerance.is_some())
        .map_err(|e| input_error(py, &e))
}

/// `plot_map`'s `field` and `log` checked as the CLI's `plot --field --log` checks them, for
/// the map `sweep_json` (a `Sweep.to_json()`): returns the field to draw, None for the class
/// map (`None` or "termination"); a field this map cannot draw, or a log scale it cannot take,
/// is a ValueError naming `field` or `log` and what is allowed.
#[pyfunction]
#[pyo3(name = "_check_map", signature = (sweep_json, field, log))]
pub fn check_map(
    py: Python<'_>,
    sweep_json: &str,
    field: Option<String>,
    log: &Bound<'_, PyAny>,
) -> PyResult<Option<String>> {
    use plate_impact::sweep::fields::{Field, CLASS_MAP};
    let Ok(log) = log.cast::<PyBool>().map(|b| b.is_true()) else {
        return Err(PyTypeError::new_err(format!(
            "log: expected True or False, got {}",
            given(log)
        )));
    };
    let r = plate_impact::sweep::result::SweepResult::from_json(sweep_json)
        .map_err(|e| PyTypeError::new_err(format!("sweep: not a map document: {e}")))?;
    let name = field.as_deref().unwrap_or(CLASS_MAP);
    if name == CLASS_MAP {
        if log {
            return Err(bad(
                py,
                "log",
                "True",
                "the class map (field None or \"termination\") takes no log scale: give a field",
            ));
        }
        return Ok(None);
    }
    let f = Field::from_name(name).ok_or_else(|| {
        bad(
            py,
            "field",
            format!("'{name}'"),
            format!("must be None or one of {}", Field::map_names()),
        )
    })?;
    let has_yield = r.criteria.yield_stress_pa.is_some();
    f.unavailable(has_yield, r.plate.is_none(), r.modes, log)
        .map_err(|why| bad(py, "field", format!("'{name}'"), why))?;
    Ok(Some(name.to_string()))
}

//! `plate_impact.Run`: the report the CLI's `run --json` writes, its series as NumPy arrays,
//! and the recorded state for pressure and shape at any time. A `Run` pickles (multiprocessing,
//! Dask) as its JSON, CSV and summary texts with the keywords it was solved with: unpickled, it
//! has every field and array bit for bit, and solves the case again (the same bytes) only when
//! `pressure(t)` or `shape(t)` first needs the recorded state.

use crate::arrays::{array1, from_json, Access};
use crate::convert::{to_py, Json};
use crate::errors::bad;
use plate_impact::analysis::Analysis;
use plate_impact::params::Scales;
use plate_impact::snapshots::{self, PLATE_POINTS};
use plate_impact::{Model, Solution};
use pyo3::exceptions::PyAttributeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use std::sync::{Arc, OnceLock};

/// The result of one impact (`plate_impact.run`).
///
/// Every field of the run JSON (`run --json`) except the time series is an attribute under its
/// JSON name: `termination` (str), `failure` (None, or a dict: `kind`, `stage` for a failed
/// evaluation, `t`, `c`, `message`), `t_end`, `t_end_s`,
/// `peak_force_kn_per_m`, `peak_force_converged` (False at a wetting jump, whose force spike is
/// singular), `t_peak`, `min_pressure_kpa`, `min_pressure_converged`, `impulse_kn_s_per_m`,
/// `max_bending_stress_mpa`, `wagner_residual_max`, `steps`, `rejected_steps`, `dt` (None under
/// error control), and the dicts `nondimensional`, `scales`, `energy`,
/// `case`, `numerics`; `summary` holds them all in one dict. A value the JSON writes as null
/// (a non-finite number) is None.
///
/// The JSON's time series (`series`) are attributes too, as read-only NumPy arrays with one
/// entry per recorded step: `t` (units L/U), `t_s` (s), `c` (wetted length, units L), `c_dot`,
/// `force_kn_per_m`, and `a`, the modal amplitudes, of shape (steps, modes) (deflection
/// alpha L sum_k a_k psi_k(s)); `series_names` lists them; `to_pandas()` is the same table as
/// the CSV, one row per time. A `Run` pickles, so it can come back from a process pool.
#[pyclass(module = "plate_impact", frozen)]
pub struct Run {
    /// The JSON, the CSV, the summary text and the repr, rendered once.
    texts: Texts,
    /// The report's JSON fields but `series` and `snapshots`, in the JSON's order.
    summary: Vec<(String, Json)>,
    /// The report's `series`, each as a read-only array, in the JSON's order.
    series: Vec<(String, Py<PyAny>)>,
    /// The report's `snapshots` (null without them).
    snapshots: Json,
    /// The keywords `plate_impact.run` was called with (for pickling and a solve again).
    kwargs: Py<PyDict>,
    /// The recorded state: from the solve, or solved again on first need after unpickling.
    state: OnceLock<Arc<State>>,
}

/// What `pressure(t)` and `shape(t)` read: the model and the recorded solution.
pub struct State {
    model: Arc<Model>,
    solution: Solution,
    scales: Scales,
}

#[derive(Clone)]
struct Texts {
    json: String,
    csv: String,
    text: String,
    repr: String,
}

impl Run {
    /// The `Run` of a solved case, called with `kwargs`.
    pub fn new(py: Python<'_>, s: Analysis, kwargs: Py<PyDict>) -> PyResult<Self> {
        let r = &s.report;
        let c = &r.case;
        let f = r.printed();
        let texts = Texts {
            json: serde_json::to_string_pretty(r).expect("report serialises"),
            csv: r.csv(),
            text: r.summary(),
            repr: format!(
                "<plate_impact.Run alpha_deg={} v_m_s={} modes={}: {} at t_end={}, peak {} kN/m>",
                c.alpha_deg, c.v_m_s, c.modes, r.termination, f.t_end, f.peak_force
            ),
        };
        let state = State {
            scales: r.scales,
            model: s.model,
            solution: s.solution,
        };
        let run = Self::from_texts(py, texts, kwargs)?;
        let _ = run.state.set(Arc::new(state));
        Ok(run)
    }

    /// A `Run` from its rendered texts (the fields and arrays are the JSON's), state unsolved.
    fn from_texts(py: Python<'_>, texts: Texts, kwargs: Py<PyDict>) -> PyResult<Self> {
        let doc: Json = serde_json::from_str(&texts.json)
            .map_err(|e| PyAttributeError::new_err(format!("not a run JSON: {e}")))?;
        let mut summary = Vec::new();
        let mut series = Vec::new();
        let mut snaps = Json::Null;
        for (k, v) in doc.into_fields() {
            match k.as_str() {
                "series" => {
                    for (name, x) in v.into_fields() {
                        let a = match from_json(py, &x, Access::ReadOnly)? {
                            Some(a) => a,
                            None => to_py(py, &x)?,
                        };
                        series.push((name, a.unbind()));
                    }
                }
                "snapshots" => snaps = v,
                _ => summary.push((k, v)),
            }
        }
        Ok(Self {
            texts,
            summary,
            series,
            snapshots: snaps,
            kwargs,
            state: OnceLock::new(),
        })
    }

    /// The recorded state, solving the case again with its keywords if this `Run` was
    /// unpickled (deterministic: the same solution to the last bit).
    fn state(&self, py: Python<'_>) -> PyResult<Arc<State>> {
        if let Some(s) = self.state.get() {
            return Ok(s.clone());
        }
        let again = py
            .import("plate_impact._frames")?
            .call_method1("solve_again", (self.kwargs.bind(py),))?;
        let again = again.cast::<Run>()?.get();
        let s = again
            .state
            .get()
            .expect("a solved run has its state")
            .clone();
        Ok(self.state.get_or_init(|| s).clone())
    }

    /// Checks that t lies in the recorded run, [0, t_last].
    fn check_t(&self, py: Python<'_>, state: &State, t: f64) -> PyResult<()> {
        let last = state
            .solution
            .history
            .as_ref()
            .and_then(|h| h.t.last().copied())
            .unwrap_or(0.0);
        if t.is_finite() && (0.0..=last).contains(&t) {
            Ok(())
        } else {
            Err(bad(
                py,
                "t",
                t,
                format!("must be in [0, {last}] (units L/U: the recorded run)"),
            ))
        }
    }
}

#[pymethods]
impl Run {
    /// The names of the time series (the fields of the JSON's `series`).
    #[getter]
    fn series_names(&self) -> Vec<String> {
        self.series.iter().map(|(k, _)| k.clone()).collect()
    }

    /// Every field of the run JSON except `series` and `snapshots`, as a new dict.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in &self.summary {
            d.set_item(k, to_py(py, v)?)?;
        }
        Ok(d)
    }

    /// The pressure snapshots of the run JSON (at the `snapshots` times given to `run`, by
    /// default the time of peak force and the end): a list of dicts with `t`, `c` (and `d`
    /// with the Brillouin-Villat model) and the arrays `s` (units L from the trailing edge)
    /// and `p_kpa`.
    #[getter]
    fn snapshots<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let Json::Array(snaps) = &self.snapshots else {
            return Ok(PyList::empty(py));
        };
        let items = snaps
            .iter()
            .map(|s| {
                let d = PyDict::new(py);
                for (k, v) in s.clone().into_fields() {
                    match from_json(py, &v, Access::Writable)? {
                        Some(a) => d.set_item(k, a)?,
                        None => d.set_item(k, to_py(py, &v)?)?,
                    }
                }
                Ok(d)
            })
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py, items)
    }

    /// The pressure along the wetted part at time `t` (units L/U, within the recorded run):
    /// `(s, p_kpa)`, s in units L from the trailing edge (0 < s < c; d < s < c, the wetted
    /// patch, with `separation="brillouin_villat"`), gauge pressure in kPa.
    /// Between two recorded steps the state is interpolated linearly in time, as for the
    /// snapshots of the run JSON, which this reproduces exactly at their times.
    fn pressure<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyTuple>> {
        let st = self.state(py)?;
        self.check_t(py, &st, t)?;
        let (snaps, skipped) =
            snapshots::pressure_snapshots(&st.model, &st.solution, &st.scales, &[t]);
        match (snaps.first(), skipped.first()) {
            (Some(s), _) => PyTuple::new(
                py,
                [
                    array1(py, &s.s, Access::Writable)?,
                    array1(py, &s.p_kpa, Access::Writable)?,
                ],
            ),
            (None, Some(k)) => Err(bad(py, "t", t, k.why.clone())),
            (None, None) => unreachable!("one time in, one snapshot or one skip out"),
        }
    }

    /// The plate's shape at time `t` (units L/U, within the recorded run): `(s, zeta)` at 201
    /// points 0 <= s <= 1 (units L from the trailing edge), zeta = sum_k a_k psi_k(s) in units
    /// alpha L (deflection alpha L zeta; in the fluid frame the plate is at x = t + s).
    fn shape<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyTuple>> {
        let st = self.state(py)?;
        self.check_t(py, &st, t)?;
        let h = st
            .solution
            .history
            .as_ref()
            .expect("Record::Full keeps the history");
        let shapes = snapshots::plate_shapes(&st.model, h, &[t]);
        let Some(p) = shapes.first() else {
            // Only a run that failed before recording any state has none at t.
            return Err(bad(
                py,
                "t",
                t,
                "no recorded state (the run recorded no step)",
            ));
        };
        let s: Vec<f64> = (0..PLATE_POINTS)
            .map(|j| j as f64 / (PLATE_POINTS - 1) as f64)
            .collect();
        debug_assert_eq!(s.len(), p.zeta.len());
        PyTuple::new(
            py,
            [
                array1(py, &s, Access::Writable)?,
                array1(py, &p.zeta, Access::Writable)?,
            ],
        )
    }

    /// The run JSON exactly as `plate-impact run --json FILE` writes it (with `--snapshots` if
    /// `snapshots` was given to `run`).
    fn to_json(&self) -> String {
        self.texts.json.clone()
    }

    /// The time series as CSV exactly as `plate-impact run --csv FILE` writes it.
    fn to_csv(&self) -> String {
        self.texts.csv.clone()
    }

    /// The time series as a pandas DataFrame, one row per recorded time, the columns named as
    /// the CSV's (`t`, `t_s`, `c`, `c_dot`, `force_kn_per_m`, `a0`, ...). Needs pandas.
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        slf.py()
            .import("plate_impact._frames")?
            .call_method1("csv_frame", (slf.get().to_csv(), "Run.to_pandas()"))
    }

    /// Pickling: the texts and the keywords; see the module's doc.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let t = &me.texts;
        let args = PyTuple::new(
            py,
            [
                t.json.clone().into_pyobject(py)?.into_any(),
                t.csv.clone().into_pyobject(py)?.into_any(),
                t.text.clone().into_pyobject(py)?.into_any(),
                t.repr.clone().into_pyobject(py)?.into_any(),
                me.kwargs.bind(py).clone().into_any(),
            ],
        )?;
        Ok((slf.get_type().getattr("_restore")?, args))
    }

    /// The inverse of `__reduce__`.
    #[staticmethod]
    fn _restore(
        py: Python<'_>,
        json: String,
        csv: String,
        text: String,
        repr: String,
        kwargs: Bound<'_, PyDict>,
    ) -> PyResult<Run> {
        let texts = Texts {
            json,
            csv,
            text,
            repr,
        };
        Run::from_texts(py, texts, kwargs.unbind())
    }

    /// The summary the CLI prints for `run`.
    fn __str__(&self) -> String {
        self.texts.text.clone()
    }

    /// t_end and the peak force to the digits the summary prints (the attributes keep every
    /// digit).
    fn __repr__(&self) -> String {
        self.texts.repr.clone()
    }

    /// The JSON's series and fields as attributes (looked up only when no method has the name).
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        if let Some((_, a)) = self.series.iter().find(|(k, _)| k == name) {
            return Ok(a.bind(py).clone());
        }
        match self.summary.iter().find(|(k, _)| k == name) {
            Some((_, v)) => to_py(py, v),
            None => Err(PyAttributeError::new_err(format!(
                "'plate_impact.Run' object has no attribute '{name}'"
            ))),
        }
    }

    /// The methods, the series and the JSON fields (for tab completion).
    fn __dir__<'py>(slf: &Bound<'py, Self>) -> PyResult<Vec<String>> {
        let mut names: Vec<String> = slf.get_type().dir()?.extract()?;
        let me = slf.get();
        names.extend(me.series.iter().map(|(k, _)| k.clone()));
        names.extend(me.summary.iter().map(|(k, _)| k.clone()));
        names.sort();
        names.dedup();
        Ok(names)
    }
}

//! `plate_impact.run(...) -> Run`: one impact, solved with the GIL released, with the report the
//! CLI's `run --json` writes and the recorded state for pressure and shape at any time.

use crate::arrays::{array1, from_json, Access};
use crate::convert::{to_py, Json};
use crate::errors::{bad, input_error};
use crate::inputs::{dt_or_tolerance, snapshot_times, CaseKw, Int, NumericsKw, Real, Times};
use plate_impact::analysis::{self, Analysis};
use plate_impact::criteria::Criteria;
use plate_impact::material::MaterialInputs;
use plate_impact::params::Scales;
use plate_impact::report::RunReport;
use plate_impact::snapshots::{self, PLATE_POINTS};
use plate_impact::{Model, Record, Solution};
use pyo3::exceptions::{PyAttributeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

/// The result of one impact (`plate_impact.run`).
///
/// Every field of the run JSON (`run --json`) except the time series is an attribute under its
/// JSON name: `termination` (str), `failure` (str or None), `t_end`, `t_end_s`,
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
/// alpha L sum_k a_k psi_k(s)); `series_names` lists them.
#[pyclass(module = "plate_impact", frozen)]
pub struct Run {
    report: RunReport,
    /// The report's JSON fields but `series` and `snapshots`, in the JSON's order.
    summary: Vec<(String, Json)>,
    /// The report's `series`, each as a read-only array, in the JSON's order.
    series: Vec<(String, Py<PyAny>)>,
    model: std::sync::Arc<Model>,
    solution: Solution,
    scales: Scales,
}

impl Run {
    fn new(py: Python<'_>, s: Analysis) -> PyResult<Self> {
        let fields = Json::of(&RunReport {
            series: None,
            snapshots: None,
            ..s.report.clone()
        })
        .into_fields();
        let summary: Vec<(String, Json)> = fields
            .into_iter()
            .filter(|(k, _)| k != "series" && k != "snapshots")
            .collect();
        let mut series = Vec::new();
        if let Some(x) = &s.report.series {
            for (k, v) in Json::of(x).into_fields() {
                let a = match from_json(py, &v, Access::ReadOnly)? {
                    Some(a) => a,
                    None => to_py(py, &v)?,
                };
                series.push((k, a.unbind()));
            }
        }
        Ok(Self {
            scales: s.report.scales,
            report: s.report,
            summary,
            series,
            model: s.model,
            solution: s.solution,
        })
    }

    /// The last recorded time (the event's point; at a wetting jump, whose pressure is singular
    /// there, the last point before it).
    fn t_last(&self) -> f64 {
        self.solution
            .history
            .as_ref()
            .and_then(|h| h.t.last().copied())
            .unwrap_or(0.0)
    }

    /// Checks that t lies in the recorded run, [0, t_last].
    fn check_t(&self, py: Python<'_>, t: f64) -> PyResult<()> {
        let last = self.t_last();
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
    /// default the time of peak force and the end): a list of dicts with `t`, `c` and the
    /// arrays `s` (units L from the trailing edge) and `p_kpa`.
    #[getter]
    fn snapshots<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let snaps = self.report.snapshots.as_deref().unwrap_or(&[]);
        let items = snaps
            .iter()
            .map(|s| {
                let d = PyDict::new(py);
                d.set_item("t", s.t)?;
                d.set_item("c", s.c)?;
                d.set_item("s", array1(py, &s.s, Access::Writable)?)?;
                d.set_item("p_kpa", array1(py, &s.p_kpa, Access::Writable)?)?;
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
        self.check_t(py, t)?;
        let (snaps, skipped) =
            snapshots::pressure_snapshots(&self.model, &self.solution, &self.scales, &[t]);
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
        self.check_t(py, t)?;
        let h = self
            .solution
            .history
            .as_ref()
            .expect("Record::Full keeps the history");
        let shapes = snapshots::plate_shapes(&self.model, h, &[t]);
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
        serde_json::to_string_pretty(&self.report).expect("report serialises")
    }

    /// The time series as CSV exactly as `plate-impact run --csv FILE` writes it.
    fn to_csv(&self) -> String {
        self.report.csv()
    }

    /// The summary the CLI prints for `run`.
    fn __str__(&self) -> String {
        self.report.summary()
    }

    /// t_end and the peak force to the digits the summary prints (the attributes keep every
    /// digit).
    fn __repr__(&self) -> String {
        let c = &self.report.case;
        let f = self.report.printed();
        format!(
            "<plate_impact.Run alpha_deg={} v_m_s={} modes={}: {} at t_end={}, peak {} kN/m>",
            c.alpha_deg, c.v_m_s, c.modes, self.report.termination, f.t_end, f.peak_force
        )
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

/// Solves one impact from first touch to termination and returns its `Run`.
///
/// The names, units and defaults are the CLI's `plate-impact run` flags (without `--`, with
/// `_`); the defaults are the paper's case: the steel plate, U = 24 m/s, alpha = 8.6 deg,
/// V = 6 m/s, 7 modes.
///
/// - `alpha_deg`: initial angle of attack, degrees, in (0, 20].
/// - `v_m_s`: initial descent speed V, m/s.
/// - `plate`: a preset name (`"paper-steel"`: L = 2.4 m, h = 0.054 m, rho_S = 7850 kg/m3,
///   D = 2860 kN m) or a dict with `length_m`, `thickness_m`, `density_kg_m3`, `rigidity_n_m`.
/// - `modes`: number of dry modes, 2 = rigid plate, up to 12 (the paper: 7).
/// - `u_m_s`: horizontal speed U, m/s.
/// - `length_m`, `thickness_m`, `density_kg_m3`, `rigidity_n_m`: override the plate's values
///   (m, m, kg/m3, N m).
/// - `water_density_kg_m3`: rho_F, kg/m3. `gravity_m_s2`: g, m/s2 (acts on the plate only).
/// - `tolerance`: local error tolerance of the error-controlled time stepping, in [1e-9, 1e-3]
///   (None: the default 2e-6, at which every reported number is converged; not with `dt`, as
///   the CLI). `dt`: a fixed time step, units
///   L/U, in [1e-7, 0.01], for convergence studies (None: error control). `t_max`: largest
///   time, units L/U, in [1e-4, 100]. `quadrature`: Gauss-Legendre points. `sine_terms`: sine terms (None:
///   ceil(lambda_max) + 16).
/// - `snapshots`: times (units L/U) of the pressure snapshots of the JSON (None: the time of
///   peak force and the end); a time after the end, or t = 0, is dropped with a warning.
/// - `separation`: `"trailing_edge"` (default, [P]'s Kutta condition) or `"brillouin_villat"`
///   (the free rear point d of issue 13, as the CLI's `--separation brillouin-villat`; its
///   snapshots lie on the wetted patch d < s < c; tolerance at most 1e-4).
///
/// Bad input raises `plate_impact.InputError` (a ValueError) naming the field, the value and
/// the allowed range. A numerical failure is not an exception: the run ends with termination
/// "failed" and says why in `failure`. The GIL is released while solving.
#[pyfunction]
#[pyo3(signature = (
    *,
    alpha_deg = Real::of(8.6),
    v_m_s = Real::of(6.0),
    plate = None,
    modes = Int::of(7),
    u_m_s = Real::of(24.0),
    length_m = None,
    thickness_m = None,
    density_kg_m3 = None,
    rigidity_n_m = None,
    material = None,
    youngs_modulus_pa = None,
    poisson_ratio = None,
    yield_stress_pa = None,
    ambient_pressure_kpa = Real::of(plate_impact::criteria::AMBIENT_PRESSURE_KPA),
    vapour_pressure_kpa = Real::of(plate_impact::criteria::VAPOUR_PRESSURE_KPA),
    water_density_kg_m3 = Real::of(1000.0),
    gravity_m_s2 = Real::of(9.81),
    tolerance = None,
    dt = None,
    t_max = Real::of(3.0),
    quadrature = Int::of(128),
    sine_terms = None,
    snapshots = None,
    separation = None,
),
text_signature = "(*, alpha_deg=8.6, v_m_s=6.0, plate='paper-steel', modes=7, u_m_s=24.0, \
    length_m=None, thickness_m=None, density_kg_m3=None, rigidity_n_m=None, \
    material=None, youngs_modulus_pa=None, poisson_ratio=None, yield_stress_pa=None, \
    ambient_pressure_kpa=101.325, vapour_pressure_kpa=2.34, \
    water_density_kg_m3=1000.0, gravity_m_s2=9.81, tolerance=None, \
    dt=None, t_max=3.0, quadrature=128, \
    sine_terms=None, snapshots=None, separation=None)")]
#[allow(clippy::too_many_arguments)]
pub fn run<'py>(
    py: Python<'py>,
    alpha_deg: Real,
    v_m_s: Real,
    plate: Option<Bound<'py, PyAny>>,
    modes: Int,
    u_m_s: Real,
    length_m: Option<Real>,
    thickness_m: Option<Real>,
    density_kg_m3: Option<Real>,
    rigidity_n_m: Option<Real>,
    material: Option<String>,
    youngs_modulus_pa: Option<Real>,
    poisson_ratio: Option<Real>,
    yield_stress_pa: Option<Real>,
    ambient_pressure_kpa: Real,
    vapour_pressure_kpa: Real,
    water_density_kg_m3: Real,
    gravity_m_s2: Real,
    tolerance: Option<Real>,
    dt: Option<Real>,
    t_max: Real,
    quadrature: Int,
    sine_terms: Option<Int>,
    snapshots: Option<Times>,
    separation: Option<String>,
) -> PyResult<Run> {
    // Numbers checked for their type by `Real` and `Int` (bool and str refused, by name).
    let real = Real::opt;
    let alpha_deg = alpha_deg.get("alpha_deg")?;
    let (v_m_s, u_m_s, modes) = (
        v_m_s.get("v_m_s")?,
        u_m_s.get("u_m_s")?,
        modes.get("modes")?,
    );
    let (length_m, thickness_m) = (
        real(length_m, "length_m")?,
        real(thickness_m, "thickness_m")?,
    );
    let density_kg_m3 = real(density_kg_m3, "density_kg_m3")?;
    let rigidity_n_m = real(rigidity_n_m, "rigidity_n_m")?;
    let youngs_modulus_pa = real(youngs_modulus_pa, "youngs_modulus_pa")?;
    let poisson_ratio = real(poisson_ratio, "poisson_ratio")?;
    let yield_stress_pa = real(yield_stress_pa, "yield_stress_pa")?;
    let ambient_pressure_kpa = ambient_pressure_kpa.get("ambient_pressure_kpa")?;
    let vapour_pressure_kpa = vapour_pressure_kpa.get("vapour_pressure_kpa")?;
    let water_density_kg_m3 = water_density_kg_m3.get("water_density_kg_m3")?;
    let gravity_m_s2 = gravity_m_s2.get("gravity_m_s2")?;
    let (dt, t_max) = (real(dt, "dt")?, t_max.get("t_max")?);
    let quadrature = quadrature.get("quadrature")?;
    let sine_terms = Int::opt(sine_terms, "sine_terms")?;
    let tolerance = real(tolerance, "tolerance")?;
    // As the CLI refuses --dt with --tolerance.
    dt_or_tolerance(py, dt, tolerance)?;
    let tolerance = tolerance.unwrap_or(plate_impact::Numerics::TOLERANCE);
    let snapshots = snapshots.map(|t| t.get("snapshots")).transpose()?;
    let plate = match plate {
        Some(p) => p,
        None => pyo3::types::PyString::new(py, "paper-steel").into_any(),
    };
    let case = CaseKw {
        plate,
        length_m,
        thickness_m,
        density_kg_m3,
        rigidity_n_m,
        u_m_s,
        alpha_deg,
        v_m_s,
        water_density_kg_m3,
        gravity_m_s2,
        modes,
    }
    .to_case(py)?;
    // A plate from a material, as the CLI's --material / --youngs-modulus-pa / --poisson-ratio:
    // D = E h^3 / (12 (1 - nu^2)) with the plate's length and thickness.
    let (case, material) = {
        let given = MaterialInputs {
            material: material.as_deref(),
            youngs_modulus_pa,
            poisson_ratio,
            density_kg_m3,
            yield_stress_pa,
            rigidity_given: rigidity_n_m.is_some(),
        };
        let mut case = case;
        let m = given
            .resolve(case.plate.density_kg_m3)
            .map_err(|e| input_error(py, &e))?;
        if let Some(m) = &m {
            case.plate = m.plate(case.plate.length_m, case.plate.thickness_m);
            case.validate().map_err(|e| input_error(py, &e))?;
        }
        (case, m)
    };
    let criteria = Criteria {
        yield_stress_pa: yield_stress_pa.or(material.and_then(|m| m.yield_stress_pa)),
        ambient_pressure_kpa,
        vapour_pressure_kpa,
    };
    criteria.validate().map_err(|e| input_error(py, &e))?;
    let case = plate_impact::Case {
        separation: separation_of(py, separation.as_deref())?,
        ..case
    };
    let numerics = NumericsKw {
        tolerance,
        dt,
        t_max,
        quadrature,
        sine_terms,
    }
    .to_numerics(py)?;
    let times = snapshots.map(|t| snapshot_times(py, t)).transpose()?;
    // The CLI's path (analysis::analyse): the same validation, solve, report and snapshots.
    let mut solved = py
        .detach(|| analysis::analyse(&case, &numerics, Record::Full, times.as_deref()))
        .map_err(|e| input_error(py, &e))?;
    solved.report.assess(&criteria, material);
    for msg in solved.notes() {
        PyErr::warn(
            py,
            &py.get_type::<PyUserWarning>(),
            &std::ffi::CString::new(msg)?,
            1,
        )?;
    }
    Run::new(py, solved)
}

/// The separation model from its JSON name (the sweep files' `"separation"`).
fn separation_of(py: Python<'_>, name: Option<&str>) -> PyResult<plate_impact::Separation> {
    use plate_impact::Separation;
    match name {
        None | Some("trailing_edge") => Ok(Separation::TrailingEdge),
        Some("brillouin_villat") => Ok(Separation::BrillouinVillat),
        Some(other) => Err(input_error(
            py,
            &plate_impact::error::InputError {
                field: "separation".into(),
                value: format!("{other:?}"),
                allowed: "\"trailing_edge\" or \"brillouin_villat\"".into(),
            },
        )),
    }
}

//! `plate_impact.run(...) -> Run`: one impact from keyword arguments (the CLI's `run` flags),
//! solved with the GIL released, warning as `sweep` does about settings whose figures the
//! convergence study does not check.

use crate::errors::input_error;
use crate::inputs::{dt_or_tolerance, snapshot_times, CaseKw, Int, NumericsKw, Real, Times};
use crate::run::Run;
use plate_impact::analysis;
use plate_impact::criteria::Criteria;
use plate_impact::material::MaterialInputs;
use plate_impact::Record;
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The keywords of a call, for pickling its `Run` and solving it again.
macro_rules! keywords {
    ($py:expr; $($name:ident),* $(,)?) => {{
        let d = PyDict::new($py);
        $( d.set_item(stringify!($name), &$name)?; )*
        d
    }};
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
/// - `modes`: number of dry modes, 2 = rigid plate, up to 16 (the paper: 7); `"auto"`: the
///   count chosen by the run (7 to 12, the CLI's `--modes auto`), the choice and whether it is
///   converged in the report's `modes_auto`.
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
///   (the rear point d set free by the Brillouin-Villat condition, as the CLI's `--separation
///   brillouin-villat`, which spelling is accepted too; its snapshots lie on the wetted patch
///   d < s < c; tolerance at most 1e-4).
/// - `damping_ratio`: modal structural damping of the elastic modes, fraction of critical, in
///   [0, 0.2] (as the CLI's `--damping-ratio`; 0, the default: [P]'s undamped plate).
///
/// A fixed `dt`, or a `tolerance` looser than the default, warns (UserWarning) as `sweep`
/// does: the convergence study checks the default only. The `Run` pickles, so
/// `ProcessPoolExecutor().submit(plate_impact.run, ...)` returns it from another process.
///
/// Bad input raises `plate_impact.InputError` (a ValueError) naming the field, the value and
/// the allowed range. A numerical failure is not an exception: the run ends with termination
/// "failed" and says why in `failure` (a dict: `kind`, `stage`, `t`, `c`, `message`). The GIL is released while solving.
#[pyfunction]
#[pyo3(signature = (
    *,
    alpha_deg = Real::of(8.6),
    v_m_s = Real::of(6.0),
    plate = None,
    modes = None,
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
    damping_ratio = Real::of(0.0),
),
text_signature = "(*, alpha_deg=8.6, v_m_s=6.0, plate='paper-steel', modes=7, u_m_s=24.0, \
    length_m=None, thickness_m=None, density_kg_m3=None, rigidity_n_m=None, \
    material=None, youngs_modulus_pa=None, poisson_ratio=None, yield_stress_pa=None, \
    ambient_pressure_kpa=101.325, vapour_pressure_kpa=2.34, \
    water_density_kg_m3=1000.0, gravity_m_s2=9.81, tolerance=None, \
    dt=None, t_max=3.0, quadrature=128, \
    sine_terms=None, snapshots=None, separation=None, damping_ratio=0.0)")]
#[allow(clippy::too_many_arguments)]
pub fn run<'py>(
    py: Python<'py>,
    alpha_deg: Real,
    v_m_s: Real,
    plate: Option<Bound<'py, PyAny>>,
    modes: Option<Bound<'py, PyAny>>,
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
    damping_ratio: Real,
) -> PyResult<Run> {
    // Numbers checked for their type by `Real` and `Int` (bool and str refused, by name).
    let real = Real::opt;
    let alpha_deg = alpha_deg.get("alpha_deg")?;
    let (v_m_s, u_m_s, modes) = (
        v_m_s.get("v_m_s")?,
        u_m_s.get("u_m_s")?,
        modes_of(modes.as_ref())?,
    );
    let (modes, auto) = modes;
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
    let snapshots = snapshots.map(|t| t.get("snapshots")).transpose()?;
    let damping_ratio = damping_ratio.get("damping_ratio")?;
    // The keywords as checked, for pickling the `Run` and solving it again.
    // The keyword as given: "auto" solves again as "auto".
    let count = modes;
    let modes = match auto {
        true => "auto".into_pyobject(py)?.into_any(),
        false => count.into_pyobject(py)?.into_any(),
    };
    let kwargs = keywords!(py; alpha_deg, v_m_s, plate, modes, u_m_s, length_m, thickness_m,
        density_kg_m3, rigidity_n_m, material, youngs_modulus_pa, poisson_ratio,
        yield_stress_pa, ambient_pressure_kpa, vapour_pressure_kpa, water_density_kg_m3,
        gravity_m_s2, tolerance, dt, t_max, quadrature, sine_terms, snapshots, separation,
        damping_ratio);
    let tolerance = tolerance.unwrap_or(plate_impact::Numerics::TOLERANCE);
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
        modes: count,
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
        damping_ratio,
        ..case
    };
    case.validate().map_err(|e| input_error(py, &e))?;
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
    let solve = match auto {
        true => analysis::analyse_auto,
        false => analysis::analyse,
    };
    let mut solved = py
        .detach(|| solve(&case, &numerics, Record::Full, times.as_deref()))
        .map_err(|e| input_error(py, &e))?;
    solved.report.assess(&criteria, material);
    let note = solved.report.convergence_note();
    let note = note.trim().strip_prefix("note: ").unwrap_or(note.trim());
    for msg in solved.notes().iter().map(String::as_str).chain([note]) {
        if !msg.is_empty() {
            let warning = py.get_type::<PyUserWarning>();
            PyErr::warn(py, &warning, &std::ffi::CString::new(msg)?, 1)?;
        }
    }
    Run::new(py, solved, kwargs.unbind())
}

/// `modes`: an int (default 7) or `"auto"`, as (count, auto); `auto` validates with the
/// fewest modes it chooses.
fn modes_of(modes: Option<&Bound<'_, PyAny>>) -> PyResult<(i64, bool)> {
    let Some(m) = modes else {
        return Ok((7, false));
    };
    if m.extract::<String>().is_ok_and(|s| s == "auto") {
        return Ok((plate_impact::modes_rule::AUTO_MIN as i64, true));
    }
    Ok((m.extract::<Int>()?.get("modes")?, false))
}

/// The separation model from its JSON name (the sweep files' `"separation"`).
fn separation_of(py: Python<'_>, name: Option<&str>) -> PyResult<plate_impact::Separation> {
    use plate_impact::Separation;
    match name {
        None | Some("trailing_edge" | "trailing-edge") => Ok(Separation::TrailingEdge),
        Some("brillouin_villat" | "brillouin-villat") => Ok(Separation::BrillouinVillat),
        Some(other) => Err(input_error(
            py,
            &plate_impact::error::InputError {
                field: "separation".into(),
                value: format!("{other:?}"),
                allowed: "\"trailing_edge\" or \"brillouin_villat\" (or as the CLI spells them, \
                          \"trailing-edge\", \"brillouin-villat\")"
                    .into(),
            },
        )),
    }
}

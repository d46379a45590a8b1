//! The result of one run in SI and nondimensional form, as written by `run --json` and
//! `run --csv` and printed as a summary.

#![deny(clippy::float_cmp)]

use crate::criteria::Criteria;
use crate::failure::FailureRecord;
use crate::material::Material;
use crate::numerics::Numerics;
use crate::params::{Case, Groups, Scales};
use crate::snapshots::PressureSnapshot;
use crate::solver::Solution;
use crate::termination::Termination;
use serde::Serialize;

pub mod digits;
mod separation;
mod summary;
pub use separation::SeparationReport;
pub use summary::Printed;

/// The plate model in words, from its number of modes: 2 is the rigid plate (heave and pitch),
/// more is elastic. The one source of the label of the run summary, the figures and the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelLabel(pub usize);

impl ModelLabel {
    fn kind(self) -> &'static str {
        if self.0 == 2 {
            "rigid"
        } else {
            "elastic"
        }
    }

    /// "rigid, 2 modes" or "elastic, N modes" (the figures).
    pub fn long(self) -> String {
        format!("{}, {} modes", self.kind(), self.0)
    }

    /// "rigid" or "elastic, N modes" (the run summary and the map's title).
    pub fn short(self) -> String {
        if self.0 == 2 {
            self.kind().to_string()
        } else {
            self.long()
        }
    }
}

/// The energy budget of the solver (t, plate_initial, towing, jet, fluid, plate_final,
/// residual_rel; nondimensional) with the SI value of its unit.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct EnergyReport {
    /// All terms in units of rho alpha^2 U^2 L^2 = `unit_kj_per_m`.
    pub unit_kj_per_m: f64,
    #[serde(flatten)]
    pub budget: crate::solver::EnergyBudget,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct Series {
    /// Nondimensional time, units L/U.
    pub t: Vec<f64>,
    pub t_s: Vec<f64>,
    pub c: Vec<f64>,
    pub c_dot: Vec<f64>,
    pub force_kn_per_m: Vec<f64>,
    /// Modal amplitudes a_k at each time (zeta = sum a_k psi_k, deflection alpha L zeta).
    pub a: Vec<Vec<f64>>,
    /// The separation point d (the wetted patch is d < s < c), Brillouin-Villat runs only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub d: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct RunReport {
    /// The layout of this document ([`crate::provenance`]).
    pub format_version: u32,
    /// "plate-impact X.Y.Z".
    pub generator: String,
    pub termination: Termination,
    /// The numerical failure of a `failed` run (null otherwise).
    pub failure: Option<FailureRecord>,
    /// End time, units L/U, and in seconds.
    pub t_end: f64,
    pub t_end_s: f64,
    pub peak_force_kn_per_m: f64,
    /// False when the peak is the rising end of a wetting jump, whose force is singular
    /// (model.md 2.6): then `peak_force_kn_per_m` depends on the numerics and is no load to
    /// design for; `impulse_kn_s_per_m` is converged.
    pub peak_force_converged: bool,
    pub t_peak: f64,
    pub t_peak_s: f64,
    pub c_at_peak: f64,
    /// c_dot at t = 0 (the self-similar lambda of model.md 2.10).
    pub c_dot_initial: f64,
    pub nondimensional: Groups,
    /// SI values of the units.
    pub scales: Scales,
    pub energy: EnergyReport,
    /// Lowest gauge pressure on the wetted part over the run, with its time and place
    /// (s nondimensional from the trailing edge).
    pub min_pressure_kpa: f64,
    pub min_pressure_t: f64,
    pub min_pressure_s: f64,
    /// False when the lowest pressure is the singular end of a wetting jump (as for the force).
    pub min_pressure_converged: bool,
    /// The impulse of the hydrodynamic force over the run, int F dt, kN s per metre span.
    pub impulse_kn_s_per_m: f64,
    /// Largest bending stress 6 D |kappa| / h^2 along the plate over the run.
    pub max_bending_stress_mpa: f64,
    pub max_bending_stress_t: f64,
    pub max_bending_stress_s: f64,
    /// max_bending_stress over the yield stress, when one is known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stress_to_yield: Option<f64>,
    /// Whether ambient + min_pressure falls below the vapour pressure (`criteria`): there the
    /// model's suction is not physical.
    pub cavitation: Option<bool>,
    /// The limits `stress_to_yield` and `cavitation` are judged against.
    pub criteria: Criteria,
    /// The plate's material, when D follows from E, nu and h.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub material: Option<Material>,
    /// The same case with 2 modes (`run --compare-rigid`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rigid_comparison: Option<RigidComparison>,
    /// With `--compare-separation`: the same case under the other separation model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub separation_comparison: Option<SeparationComparison>,
    /// Largest |residual of \[P\] eq. (11)| over the run: a drift monitor.
    pub wagner_residual_max: f64,
    /// Accepted steps and rejected attempts.
    pub steps: usize,
    pub rejected_steps: usize,
    /// The fixed time step (`--dt`), units L/U; null under error control (`--tolerance`).
    pub dt: Option<f64>,
    /// With `modes: "auto"`: the mode counts tried and whether the chosen one (`case.modes`)
    /// is converged ([`crate::modes_rule`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modes_auto: Option<crate::modes_rule::ModesChoice>,
    pub case: Case,
    pub numerics: Numerics,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub series: Option<Series>,
    /// Pressure along the wetted part at chosen times (`run --snapshots`; by default the time of
    /// peak force and the end), with the full time series only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub snapshots: Option<Vec<PressureSnapshot>>,
    /// The separation point of the Brillouin-Villat variant (absent for the trailing edge).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub separation: Option<SeparationReport>,
}

/// The rigid plate's run beside an elastic one: its class, peak and lowest pressure.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct RigidComparison {
    pub termination: Termination,
    pub t_end: f64,
    pub peak_force_kn_per_m: f64,
    pub t_peak: f64,
    pub min_pressure_kpa: f64,
    pub min_pressure_t: f64,
    pub min_pressure_s: f64,
    pub cavitation: Option<bool>,
}

/// The run of the other separation model beside this one: the model, its class, peak and
/// lowest pressure.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SeparationComparison {
    pub separation: crate::params::Separation,
    #[serde(flatten)]
    pub run: RigidComparison,
}

impl RigidComparison {
    pub fn of(r: &RunReport) -> Self {
        Self {
            termination: r.termination,
            t_end: r.t_end,
            peak_force_kn_per_m: r.peak_force_kn_per_m,
            t_peak: r.t_peak,
            min_pressure_kpa: r.min_pressure_kpa,
            min_pressure_t: r.min_pressure_t,
            min_pressure_s: r.min_pressure_s,
            cavitation: r.cavitation,
        }
    }
}

impl RunReport {
    /// Judges the run against `criteria` (yield stress, ambient and vapour pressure) and
    /// records the plate's material.
    pub fn assess(&mut self, criteria: &Criteria, material: Option<Material>) {
        self.criteria = *criteria;
        self.material = material;
        self.stress_to_yield =
            criteria.stress_to_yield(self.max_bending_stress_mpa, self.case.modes > 2);
        self.cavitation = criteria.cavitation(self.min_pressure_kpa, self.termination);
    }

    /// The report of a solved run, judged against the default criteria (no yield stress,
    /// standard atmosphere, water at 20 C); see [`RunReport::assess`].
    pub fn new(case: &Case, numerics: &Numerics, s: &Solution) -> Self {
        let sc = case.scales();
        let kn = sc.force_n_per_m / 1e3;
        let series = s.history.as_ref().map(|h| Series {
            t: h.t.clone(),
            t_s: h.t.iter().map(|t| t * sc.time_s).collect(),
            c: h.c.clone(),
            c_dot: h.c_dot.clone(),
            force_kn_per_m: h.force.iter().map(|f| f * kn).collect(),
            a: (0..h.len()).map(|i| h.a_at(i).to_vec()).collect(),
            d: (!case.separation.is_trailing_edge()).then(|| h.d.clone()),
        });

        RunReport {
            format_version: crate::provenance::FORMAT_VERSION,
            generator: crate::provenance::generator(),
            termination: s.termination,
            failure: s.failure.as_ref().map(FailureRecord::new),
            t_end: s.t_end,
            t_end_s: sc.seconds(s.t_end),
            peak_force_kn_per_m: sc.force_kn_per_m(s.peak.force),
            peak_force_converged: s.peak.converged,
            t_peak: s.peak.t,
            t_peak_s: s.peak.t * sc.time_s,
            c_at_peak: s.peak.c,
            c_dot_initial: s.c_dot_initial,
            nondimensional: case.groups(),
            scales: sc,
            energy: EnergyReport {
                unit_kj_per_m: sc.energy_j_per_m / 1e3,
                budget: s.energy,
            },
            min_pressure_kpa: sc.pressure_kpa(s.min_pressure.value),
            min_pressure_t: s.min_pressure.t,
            min_pressure_s: s.min_pressure.s,
            min_pressure_converged: s.min_pressure_converged,
            impulse_kn_s_per_m: sc.force_kn_per_m(s.impulse) * sc.time_s,
            max_bending_stress_mpa: sc.stress_mpa(s.max_curvature.value),
            max_bending_stress_t: s.max_curvature.t,
            max_bending_stress_s: s.max_curvature.s,
            stress_to_yield: None,
            cavitation: Criteria::default()
                .cavitation(sc.pressure_kpa(s.min_pressure.value), s.termination),
            criteria: Criteria::default(),
            material: None,
            rigid_comparison: None,
            separation_comparison: None,
            wagner_residual_max: s.wagner_residual_max,
            steps: s.steps,
            rejected_steps: s.rejected,
            dt: s.dt,
            modes_auto: None,
            case: *case,
            numerics: *numerics,
            separation: s.separation.map(|p| SeparationReport::new(case, &p)),
            series,
            snapshots: None,
        }
    }

    /// The time series as CSV: t, t_s, c, c_dot, force_kn_per_m, a0..a{N-1} (and d with the
    /// Brillouin-Villat variant).
    pub fn csv(&self) -> String {
        let mut out = String::new();
        let Some(s) = &self.series else {
            return out;
        };
        let n = s.a.first().map_or(0, |a| a.len());
        out.push_str("t,t_s,c,c_dot,force_kn_per_m");
        for k in 0..n {
            out.push_str(&format!(",a{k}"));
        }
        if s.d.is_some() {
            out.push_str(",d");
        }
        out.push('\n');
        for i in 0..s.t.len() {
            out.push_str(&format!(
                "{:.10e},{:.10e},{:.10e},{:.10e},{:.10e}",
                s.t[i], s.t_s[i], s.c[i], s.c_dot[i], s.force_kn_per_m[i]
            ));
            for a in &s.a[i] {
                out.push_str(&format!(",{a:.10e}"));
            }
            if let Some(d) = &s.d {
                out.push_str(&format!(",{:.10e}", d[i]));
            }
            out.push('\n');
        }
        out
    }
}

//! One grid point of a map: the case at (x, y) solved once, reduced to its class, a few numbers
//! and the design criteria ([`Cell`]).

use super::grid::At;
use super::plan::SweepPlan;
use crate::criteria::Criteria;
use crate::failure::FailureRecord;
use crate::model::Model;
use crate::nan_serde::{nan_as_null, opt_nan_as_null};
use crate::params::Case;
use crate::solver::{solve_with, Record, Solution};
use crate::termination::Termination;
use serde::{Deserialize, Serialize};

/// One grid point's result. Its coordinates come first, under the axes' names
/// (`"alpha_deg": 8.6, "v_m_s": 6.0`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Cell {
    #[serde(flatten)]
    pub at: At,
    pub termination: Termination,
    /// The numerical failure of a `failed` cell (absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<FailureRecord>,
    /// End time, units L/U, and in seconds.
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub t_end: f64,
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub t_end_s: f64,
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub peak_force_kn_per_m: f64,
    /// False when the peak is the singular spike of a wetting jump (model.md 2.6), the run
    /// failed, or the tolerance does not resolve it (a spike narrower than the steps, or one
    /// conditioned by a near-miss of a jump; docs/numerics.md, "Located extremes"): then the
    /// number depends on the numerics and is no load to design for.
    pub peak_force_converged: bool,
    /// Lowest gauge pressure on the wetted part over the run.
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub min_pressure_kpa: f64,
    /// False when the lowest pressure is the singular end of a wetting jump, the run failed,
    /// the tolerance does not resolve it, or it is a small difference (below 500 tol of the
    /// run's largest |p|) whose relative digits are not earned.
    pub min_pressure_converged: bool,
    /// Largest bending stress 6 D |zeta_ss| alpha / (h^2 L) over the run (0 for a rigid plate).
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub max_bending_stress_mpa: f64,
    /// max_bending_stress over the yield stress, when one is known.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        with = "opt_nan_as_null"
    )]
    #[schemars(with = "Option<f64>")]
    pub stress_to_yield: Option<f64>,
    /// Ambient + lowest gauge pressure below the vapour pressure (null: not known, for a
    /// failed cell or a wetting jump; see [`Criteria::cavitation`]).
    pub cavitation: Option<bool>,
    /// The plate's D and mass per area rho_S h, when a plate input is on an axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plate_rigidity_n_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plate_mass_kg_m2: Option<f64>,
    /// On an elastic map with a plate input on an axis: whether the map's mode count is
    /// converged at this cell, the last mode carrying at most 0.8 % of the curvature
    /// ([`crate::modes_rule::SHARE_MAX`]; docs/convergence.md, "Mode count"). False: the class
    /// and the figures may change with more modes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes_converged: Option<bool>,
}

impl Cell {
    /// The cell of a solved run: the one place a [`Solution`] becomes a map cell.
    pub fn from_solution(
        at: At,
        case: &Case,
        s: &Solution,
        criteria: &Criteria,
        plate_varies: bool,
    ) -> Self {
        let sc = case.scales();
        let stress = sc.stress_mpa(s.max_curvature.value);
        let min_pressure = sc.pressure_kpa(s.min_pressure.value);
        Cell {
            at,
            termination: s.termination,
            failure: s.failure.as_ref().map(FailureRecord::new),
            t_end: s.t_end,
            t_end_s: sc.seconds(s.t_end),
            peak_force_kn_per_m: sc.force_kn_per_m(s.peak.force),
            peak_force_converged: s.peak.converged,
            min_pressure_kpa: min_pressure,
            min_pressure_converged: s.min_pressure_converged,
            max_bending_stress_mpa: stress,
            stress_to_yield: criteria.stress_to_yield(stress, case.modes > 2),
            cavitation: criteria.cavitation(min_pressure, s.termination),
            plate_rigidity_n_m: plate_varies.then_some(case.plate.rigidity_n_m),
            plate_mass_kg_m2: plate_varies.then(|| case.plate.mass_kg_m2()),
            // A failed cell's share says nothing: not converged.
            modes_converged: (plate_varies && case.modes > 2).then_some(
                s.termination != Termination::Failed
                    && s.last_mode_share <= crate::modes_rule::SHARE_MAX,
            ),
        }
    }

    /// A failed cell with no numbers (the solver panicked).
    fn failed(at: At, case: &Case, why: String, criteria: &Criteria, plate_varies: bool) -> Self {
        Cell {
            at,
            termination: Termination::Failed,
            failure: Some(FailureRecord::panic(why)),
            t_end: f64::NAN,
            t_end_s: f64::NAN,
            peak_force_kn_per_m: f64::NAN,
            peak_force_converged: false,
            min_pressure_kpa: f64::NAN,
            min_pressure_converged: false,
            max_bending_stress_mpa: f64::NAN,
            stress_to_yield: criteria.stress_to_yield(f64::NAN, true),
            cavitation: None,
            plate_rigidity_n_m: plate_varies.then_some(case.plate.rigidity_n_m),
            plate_mass_kg_m2: plate_varies.then(|| case.plate.mass_kg_m2()),
            modes_converged: (plate_varies && case.modes > 2).then_some(false),
        }
    }
}

/// Solves the case at (x, y). A panic inside the solver becomes a `failed` cell, so one bad
/// cell never stops a sweep.
pub fn solve_cell(plan: &SweepPlan, model: &Model, x: f64, y: f64) -> Cell {
    let case = plan.case_at(x, y);
    let at = At::new(plan.axes(), x, y);
    let varies = plan.plate_varies();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        solve_with(
            case.groups(),
            case.separation,
            model,
            &plan.numerics,
            Record::Regime,
        )
    }));
    match result {
        Ok(s) => Cell::from_solution(at, &case, &s, &plan.criteria, varies),
        Err(p) => {
            let why = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            let why = format!("solver panicked: {why}");
            Cell::failed(at, &case, why, &plan.criteria, varies)
        }
    }
}

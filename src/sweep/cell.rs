//! One grid point of a map: the case at (alpha, V) solved once, reduced to its class and a few
//! numbers ([`Cell`]); the grid in order.

use super::spec::SweepPlan;
use crate::model::Model;
use crate::params::Case;
use crate::solver::{solve, Record, Solution};
use crate::termination::Termination;
use serde::{Deserialize, Serialize};

/// One grid point's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Cell {
    pub alpha_deg: f64,
    pub v_m_s: f64,
    pub termination: Termination,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub t_end: f64,
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub peak_force_kn_per_m: f64,
    /// False when the peak is the singular end spike of a wetting jump (model.md 2.6).
    pub peak_force_converged: bool,
    #[serde(with = "nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub min_pressure_kpa: f64,
    /// False when the lowest pressure is the singular end of a wetting jump.
    pub min_pressure_converged: bool,
}

impl Cell {
    /// The cell of a solved run: the one place a [`Solution`] becomes a map cell.
    pub fn from_solution(case: &Case, s: Solution) -> Self {
        let sc = case.scales();
        Cell {
            alpha_deg: case.alpha_deg,
            v_m_s: case.v_m_s,
            termination: s.termination,
            failure: s.failure.map(|f| f.to_string()),
            t_end: s.t_end,
            peak_force_kn_per_m: s.peak.force * sc.force_n_per_m / 1e3,
            peak_force_converged: s.peak.converged,
            min_pressure_kpa: s.min_pressure.value * sc.pressure_pa / 1e3,
            min_pressure_converged: s.min_pressure_converged,
        }
    }

    /// A failed cell with no numbers (the solver panicked).
    fn failed(alpha_deg: f64, v_m_s: f64, why: String) -> Self {
        Cell {
            alpha_deg,
            v_m_s,
            termination: Termination::Failed,
            failure: Some(why),
            t_end: f64::NAN,
            peak_force_kn_per_m: f64::NAN,
            peak_force_converged: false,
            min_pressure_kpa: f64::NAN,
            min_pressure_converged: false,
        }
    }
}

/// Solves one case. A panic inside the solver becomes a `failed` cell, so one bad cell never
/// stops a sweep.
pub fn solve_cell(plan: &SweepPlan, model: &Model, alpha_deg: f64, v_m_s: f64) -> Cell {
    let case = plan.case_at(alpha_deg, v_m_s);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        solve(case.groups(), model, &plan.numerics, Record::Regime)
    }));
    match result {
        Ok(s) => Cell::from_solution(&case, s),
        Err(p) => {
            let why = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Cell::failed(alpha_deg, v_m_s, format!("solver panicked: {why}"))
        }
    }
}

/// The grid points in order: alpha outer, V inner.
pub fn grid_points(plan: &SweepPlan) -> Vec<(f64, f64)> {
    plan.alpha_deg
        .iter()
        .flat_map(|a| plan.v_m_s.iter().map(move |v| (*a, *v)))
        .collect()
}

/// Serde for f64 fields that may be NaN (a failed cell has no end time or peak): written as
/// JSON `null`, read back as NaN, so that results round-trip byte for byte.
pub mod nan_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        if x.is_finite() {
            s.serialize_f64(*x)
        } else {
            s.serialize_none()
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
    }
}

//! The parallel driver: an ordered list of cases, a pure parallel map of solves, ordered
//! results. Boundary refinement bisects each change of class along V.

use super::spec::{SweepFile, SweepPlan};
use crate::model::Model;
use crate::params::Plate;
use crate::solver::{solve, Record};
use crate::termination::Termination;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One grid point's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    pub alpha_deg: f64,
    pub v_m_s: f64,
    pub termination: Termination,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    #[serde(with = "crate::output::nan_as_null")]
    pub t_end: f64,
    #[serde(with = "crate::output::nan_as_null")]
    pub peak_force_kn_per_m: f64,
    #[serde(with = "crate::output::nan_as_null")]
    pub min_pressure_kpa: f64,
}

/// A refined boundary: at alpha, going up in V, `lower` changes to `upper` inside `bracket`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Boundary {
    pub alpha_deg: f64,
    /// Midpoint of the final bracket.
    pub v_m_s: f64,
    pub lower: Termination,
    pub upper: Termination,
    pub bracket: [f64; 2],
}

/// How many solves the map took, and how many a uniform grid as fine as the refinement
/// tolerance would have taken.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Solves {
    pub grid: usize,
    pub refine: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dense_equivalent: Option<usize>,
}

/// The document written to `DIR/<name>.json`: spec, axes, cells in order (alpha outer, V inner).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepResult {
    pub name: String,
    pub spec: SweepFile,
    pub plate_name: String,
    pub plate: Plate,
    pub u_m_s: f64,
    pub modes: usize,
    pub alpha_deg: Vec<f64>,
    pub v_m_s: Vec<f64>,
    pub cells: Vec<Cell>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundaries: Option<Vec<Boundary>>,
    pub solves: Solves,
    /// Number of cells in each class.
    pub counts: BTreeMap<Termination, usize>,
}

impl SweepResult {
    pub fn cell(&self, i_alpha: usize, j_v: usize) -> &Cell {
        &self.cells[i_alpha * self.v_m_s.len() + j_v]
    }

    /// "rigid" or "elastic, N modes".
    pub fn kind(&self) -> String {
        if self.modes == 2 {
            "rigid".into()
        } else {
            format!("elastic, {} modes", self.modes)
        }
    }
}

/// Solves one case. A panic inside the solver becomes a `failed` cell, so one bad cell never
/// stops a sweep.
pub fn solve_cell(plan: &SweepPlan, model: &Model, alpha_deg: f64, v_m_s: f64) -> Cell {
    let case = plan.case_at(alpha_deg, v_m_s);
    let sc = case.scales();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        solve(case.groups(), model, &plan.numerics, Record::Regime)
    }));
    match result {
        Ok(s) => Cell {
            alpha_deg,
            v_m_s,
            termination: s.termination,
            failure: s.failure.map(|f| f.to_string()),
            t_end: s.t_end,
            peak_force_kn_per_m: s.peak.force * sc.force_n_per_m / 1e3,
            min_pressure_kpa: s.min_pressure.value * sc.pressure_pa / 1e3,
        },
        Err(p) => {
            let why = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Cell {
                alpha_deg,
                v_m_s,
                termination: Termination::Failed,
                failure: Some(format!("solver panicked: {why}")),
                t_end: f64::NAN,
                peak_force_kn_per_m: f64::NAN,
                min_pressure_kpa: f64::NAN,
            }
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

/// Solves the given points in parallel, results in the same order.
pub fn solve_points(
    plan: &SweepPlan,
    model: &Model,
    points: &[(f64, f64)],
    progress: &indicatif::ProgressBar,
) -> Vec<Cell> {
    use indicatif::ParallelProgressIterator;
    points
        .par_iter()
        .progress_with(progress.clone())
        .map(|(a, v)| solve_cell(plan, model, *a, *v))
        .collect()
}

/// Bisects the change of class between (v_lo, lower) and (v_hi, upper) at alpha down to a
/// bracket of width `tol`. Returns the boundary and the number of solves. If a third class
/// appears inside, the bisection follows the first change above v_lo.
pub fn bisect(
    plan: &SweepPlan,
    model: &Model,
    alpha_deg: f64,
    (mut lo, lower): (f64, Termination),
    (mut hi, mut upper): (f64, Termination),
    tol: f64,
) -> (Boundary, usize) {
    let mut solves = 0;
    while hi - lo > tol {
        let mid = 0.5 * (lo + hi);
        let c = solve_cell(plan, model, alpha_deg, mid).termination;
        solves += 1;
        if c == lower {
            lo = mid;
        } else {
            hi = mid;
            upper = c;
        }
    }
    (
        Boundary {
            alpha_deg,
            v_m_s: 0.5 * (lo + hi),
            lower,
            upper,
            bracket: [lo, hi],
        },
        solves,
    )
}

/// Refines every change of class between neighbouring grid points along V, in parallel over
/// the changes. Returns the boundaries (alpha outer, V inner) and the number of solves.
pub fn refine(plan: &SweepPlan, model: &Model, cells: &[Cell], tol: f64) -> (Vec<Boundary>, usize) {
    let nv = plan.v_m_s.len();
    let mut brackets = Vec::new();
    for (i, a) in plan.alpha_deg.iter().enumerate() {
        for j in 0..nv.saturating_sub(1) {
            let (c0, c1) = (&cells[i * nv + j], &cells[i * nv + j + 1]);
            // A failed cell is no region: there is no boundary to refine next to it.
            let failed =
                c0.termination == Termination::Failed || c1.termination == Termination::Failed;
            if c0.termination != c1.termination && !failed {
                brackets.push((*a, (c0.v_m_s, c0.termination), (c1.v_m_s, c1.termination)));
            }
        }
    }
    let found: Vec<(Boundary, usize)> = brackets
        .par_iter()
        .map(|(a, lo, hi)| bisect(plan, model, *a, *lo, *hi, tol))
        .collect();
    let solves = found.iter().map(|(_, n)| n).sum();
    (found.into_iter().map(|(b, _)| b).collect(), solves)
}

/// Assembles the result document.
pub fn assemble(
    plan: &SweepPlan,
    cells: Vec<Cell>,
    boundaries: Option<(Vec<Boundary>, usize, f64)>,
) -> SweepResult {
    let mut counts = BTreeMap::new();
    for c in &cells {
        *counts.entry(c.termination).or_insert(0) += 1;
    }
    let (boundaries, refine_solves, dense) = match boundaries {
        Some((b, n, tol)) => {
            let span = plan.file.v_m_s.to - plan.file.v_m_s.from;
            let per_alpha = (span / tol).ceil() as usize + 1;
            (Some(b), n, Some(per_alpha * plan.alpha_deg.len()))
        }
        None => (None, 0, None),
    };
    SweepResult {
        name: plan.file.name.clone(),
        spec: plan.file.clone(),
        plate_name: plan.plate_name.clone(),
        plate: plan.template.plate,
        u_m_s: plan.template.u_m_s,
        modes: plan.template.modes,
        alpha_deg: plan.alpha_deg.clone(),
        v_m_s: plan.v_m_s.clone(),
        solves: Solves {
            grid: cells.len(),
            refine: refine_solves,
            dense_equivalent: dense,
        },
        cells,
        boundaries,
        counts,
    }
}

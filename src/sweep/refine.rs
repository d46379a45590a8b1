//! Boundary refinement: every change of class between neighbouring grid points along V is
//! bisected down to the tolerance, in parallel over the changes.

use super::cancel::Cancel;
use super::cell::{solve_cell, Cell};
use super::driver::{Observer, Quiet};
use super::result::{Boundary, Refined};
use super::spec::SweepPlan;
use crate::model::Model;
use crate::termination::Termination;
use rayon::prelude::*;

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

/// A change of class along V at one alpha: (alpha, (V, class) below, (V, class) above).
type Bracket = (f64, (f64, Termination), (f64, Termination));

/// The changes of class between neighbouring cells along V, alpha outer, V inner. A failed
/// cell is no region: there is no boundary to refine next to it.
fn brackets(plan: &SweepPlan, cells: &[Cell]) -> Vec<Bracket> {
    let nv = plan.v_m_s.len();
    let mut out = Vec::new();
    for (i, a) in plan.alpha_deg.iter().enumerate() {
        for j in 0..nv.saturating_sub(1) {
            let (c0, c1) = (&cells[i * nv + j], &cells[i * nv + j + 1]);
            let failed =
                c0.termination == Termination::Failed || c1.termination == Termination::Failed;
            if c0.termination != c1.termination && !failed {
                out.push((*a, (c0.v_m_s, c0.termination), (c1.v_m_s, c1.termination)));
            }
        }
    }
    out
}

/// Refines every change of class between neighbouring grid points along V, in parallel over
/// the changes (on the current rayon pool). The boundaries come alpha outer, V inner.
pub fn refine(plan: &SweepPlan, model: &Model, cells: &[Cell], tol: f64) -> Refined {
    refine_observed(plan, model, cells, tol, &Quiet, &Cancel::default())
        .expect("a flag nobody sets never stops the refinement")
}

/// As [`refine`], telling `observer` how many boundaries there are and when each is found.
/// Once `cancel` is set, bisections in flight finish, the others are skipped, and the result
/// is `None`.
pub fn refine_observed(
    plan: &SweepPlan,
    model: &Model,
    cells: &[Cell],
    tol: f64,
    observer: &dyn Observer,
    cancel: &Cancel,
) -> Option<Refined> {
    let todo = brackets(plan, cells);
    observer.refining(todo.len());
    let found: Vec<Option<(Boundary, usize)>> = todo
        .par_iter()
        .map(|(a, lo, hi)| {
            if cancel.is_cancelled() {
                return None;
            }
            let found = bisect(plan, model, *a, *lo, *hi, tol);
            observer.refined();
            Some(found)
        })
        .collect();
    let found: Vec<(Boundary, usize)> = found.into_iter().collect::<Option<_>>()?;
    Some(Refined {
        solves: found.iter().map(|(_, n)| n).sum(),
        boundaries: found.into_iter().map(|(b, _)| b).collect(),
        tolerance_m_s: tol,
    })
}

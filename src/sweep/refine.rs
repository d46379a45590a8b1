//! Boundary refinement: every change of class between neighbouring grid points along the
//! second axis is bisected down to the tolerance, in parallel over the changes.

use super::cancel::Cancel;
use super::cell::{solve_cell, Cell};
use super::driver::{Observer, Quiet};
use super::grid::At;
use super::plan::SweepPlan;
use super::result::{Boundary, Refined};
use crate::model::Model;
use crate::termination::Termination;
use rayon::prelude::*;

/// Most bisection steps of one boundary: 64 halvings take any bracket of f64 values below its
/// resolution (52 bits), so the bound only stops a bisection that the tolerance would not.
pub const MAX_BISECTIONS: usize = 64;

/// Bisects, at x, the change of class between (y_lo, lower) and (y_hi, upper) along the
/// second axis down to a bracket of width `tol`, or until the midpoint is no longer strictly
/// inside the bracket (float resolution), or [`MAX_BISECTIONS`] steps. Returns the boundary
/// and the number of solves. If a third class appears inside, the bisection follows the first
/// change above y_lo.
pub fn bisect(
    plan: &SweepPlan,
    model: &Model,
    x: f64,
    (mut lo, lower): (f64, Termination),
    (mut hi, mut upper): (f64, Termination),
    tol: f64,
) -> (Boundary, usize) {
    let mut solves = 0;
    while hi - lo > tol && solves < MAX_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let c = solve_cell(plan, model, x, mid).termination;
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
            at: At::new(plan.axes(), x, 0.5 * (lo + hi)),
            lower,
            upper,
            bracket: [lo, hi],
        },
        solves,
    )
}

/// A change of class along the second axis at one x: (x, (y, class) below, (y, class) above).
type Bracket = (f64, (f64, Termination), (f64, Termination));

/// The changes of class between neighbouring cells along y, x outer, y inner. A failed cell is
/// no region: there is no boundary to refine next to it.
fn brackets(plan: &SweepPlan, cells: &[Cell]) -> Vec<Bracket> {
    let g = &plan.grid;
    let mut out = Vec::new();
    for (i, x) in g.x.values.iter().enumerate() {
        for j in 0..g.y.len().saturating_sub(1) {
            let (c0, c1) = (&cells[g.index(i, j)], &cells[g.index(i, j + 1)]);
            let failed =
                c0.termination == Termination::Failed || c1.termination == Termination::Failed;
            if c0.termination != c1.termination && !failed {
                out.push((*x, (c0.at.y.1, c0.termination), (c1.at.y.1, c1.termination)));
            }
        }
    }
    out
}

/// Refines every change of class between neighbouring grid points along y, in parallel over
/// the changes (on the current rayon pool). The boundaries come x outer, y inner.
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
        .map(|(x, lo, hi)| {
            if cancel.is_cancelled() {
                return None;
            }
            let found = bisect(plan, model, *x, *lo, *hi, tol);
            observer.refined();
            Some(found)
        })
        .collect();
    let found: Vec<(Boundary, usize)> = found.into_iter().collect::<Option<_>>()?;
    Some(Refined {
        solves: found.iter().map(|(_, n)| n).sum(),
        boundaries: found.into_iter().map(|(b, _)| b).collect(),
        tolerance: tol,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::result::dense_per_x;

    #[test]
    fn a_bisection_ends_at_the_float_resolution_whatever_the_tolerance() {
        // A tolerance of 0 (which validation refuses) once bisected for ever: the midpoint of
        // two neighbouring floats is one of them. Now the bracket stops at their spacing.
        let plan = crate::sweep::spec::parse(
            r#"{"name": "b", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
            "alpha_deg": {"from": 10.0, "to": 10.0, "count": 1},
            "v_m_s": {"from": 4.9, "to": 5.7, "count": 2}}"#,
            "b.json",
        )
        .unwrap();
        let model = plan.model();
        let lo = (4.9, Termination::ZeroAngle);
        let hi = (5.7, Termination::FullyWetted);
        let (b, solves) = bisect(&plan, &model, 10.0, lo, hi, 0.0);
        assert!(solves <= MAX_BISECTIONS, "{solves}");
        let [a, z] = b.bracket;
        // Two neighbouring f64 near 5.3 are 8.9e-16 apart.
        assert!(z - a <= 2.0 * f64::EPSILON * z, "[{a}, {z}]");
        assert_eq!((b.lower, b.upper), (lo.1, hi.1));
    }

    #[test]
    fn the_dense_equivalent_saturates_instead_of_wrapping() {
        // A tolerance of 1e-300 once printed "a dense grid ... needs 0" (usize overflow).
        assert_eq!(dense_per_x(9.5, 1e-300), usize::MAX);
        assert_eq!(dense_per_x(9.5, 0.005), 1901);
        assert_eq!(dense_per_x(9.5, 0.0), usize::MAX);
    }
}

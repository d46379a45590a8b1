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
/// second axis down to brackets of width `tol`, or until a midpoint is no longer strictly
/// inside its bracket (float resolution), or [`MAX_BISECTIONS`] halvings. Returns the
/// boundaries in increasing y and the number of solves. A third class at a midpoint means two
/// changes at least: each side is bisected in turn, so none is dropped (rigid, alpha 7.25 deg:
/// exit at V = 1.9 and contact reversal at 2.0 have a zero-angle band between, 1.93 to 1.985).
/// A failed midpoint is no region: the bisection follows it as the upper class.
pub fn bisect(
    plan: &SweepPlan,
    model: &Model,
    x: f64,
    lo: (f64, Termination),
    hi: (f64, Termination),
    tol: f64,
) -> (Vec<Boundary>, usize) {
    let mut out = Vec::new();
    let solves = bisect_into(plan, model, x, (lo, hi), tol, MAX_BISECTIONS, &mut out);
    (out, solves)
}

/// [`bisect`] with at most `halvings` halvings on each path, appending to `out`.
fn bisect_into(
    plan: &SweepPlan,
    model: &Model,
    x: f64,
    ((mut lo, lower), (mut hi, mut upper)): ((f64, Termination), (f64, Termination)),
    tol: f64,
    halvings: usize,
    out: &mut Vec<Boundary>,
) -> usize {
    let mut solves = 0;
    while hi - lo > tol && solves < halvings {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let c = solve_cell(plan, model, x, mid).termination;
        solves += 1;
        if c == lower {
            lo = mid;
        } else if c == upper || c == Termination::Failed {
            hi = mid;
            upper = c;
        } else {
            let left = halvings - solves;
            solves += bisect_into(plan, model, x, ((lo, lower), (mid, c)), tol, left, out);
            solves += bisect_into(plan, model, x, ((mid, c), (hi, upper)), tol, left, out);
            return solves;
        }
    }
    out.push(Boundary {
        at: At::new(plan.axes(), x, 0.5 * (lo + hi)),
        lower,
        upper,
        bracket: [lo, hi],
    });
    solves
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
    let found: Vec<Option<(Vec<Boundary>, usize)>> = todo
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
    let found: Vec<(Vec<Boundary>, usize)> = found.into_iter().collect::<Option<_>>()?;
    Some(Refined {
        solves: found.iter().map(|(_, n)| n).sum(),
        boundaries: found.into_iter().flat_map(|(b, _)| b).collect(),
        tolerance: tol,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::result::dense_per_x;

    /// A rigid paper-plate sweep of one alpha and the two V ends of a bracket, and its model.
    fn rigid_column(alpha: f64, v_lo: f64, v_hi: f64) -> (SweepPlan, Model) {
        let plan = crate::sweep::spec::parse(
            &format!(
                r#"{{"name": "b", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
                "alpha_deg": {{"from": {alpha}, "to": {alpha}, "count": 1}},
                "v_m_s": {{"from": {v_lo}, "to": {v_hi}, "count": 2}}}}"#
            ),
            "b.json",
        )
        .unwrap();
        let model = plan.model();
        (plan, model)
    }

    #[test]
    fn a_bisection_ends_at_the_float_resolution_whatever_the_tolerance() {
        // A tolerance of 0 (which validation refuses) once bisected for ever: the midpoint of
        // two neighbouring floats is one of them. Now the bracket stops at their spacing.
        let (plan, model) = rigid_column(10.0, 4.9, 5.7);
        let lo = (4.9, Termination::ZeroAngle);
        let hi = (5.7, Termination::FullyWetted);
        let (found, solves) = bisect(&plan, &model, 10.0, lo, hi, 0.0);
        assert!(solves <= MAX_BISECTIONS, "{solves}");
        assert_eq!(found.len(), 1, "{found:?}");
        let b = &found[0];
        let [a, z] = b.bracket;
        // Two neighbouring f64 near 5.3 are 8.9e-16 apart.
        assert!(z - a <= 2.0 * f64::EPSILON * z, "[{a}, {z}]");
        assert_eq!((b.lower, b.upper), (lo.1, hi.1));
    }

    #[test]
    fn a_third_class_inside_a_bracket_gives_both_boundaries() {
        // Rigid plate, alpha 7.25 deg: exit at V = 1.9, contact reversal at 2.0, and a band of
        // zero angle between (1.93 to 1.985, single runs). The bisection once followed the
        // first change only and reported exit -> zero_angle, dropping the second.
        let (plan, model) = rigid_column(7.25, 1.9, 2.0);
        let lo = (1.9, Termination::Exit);
        let hi = (2.0, Termination::ContactReversal);
        let (found, _) = bisect(&plan, &model, 7.25, lo, hi, 1e-3);
        let classes: Vec<_> = found.iter().map(|b| (b.lower, b.upper)).collect();
        assert_eq!(
            classes,
            [
                (Termination::Exit, Termination::ZeroAngle),
                (Termination::ZeroAngle, Termination::ContactReversal)
            ],
            "{found:?}"
        );
        // Where the single runs put them, to the bisection's 1e-3.
        assert!((found[0].at.y.1 - 1.93).abs() < 3e-3, "{found:?}");
        assert!((found[1].at.y.1 - 1.985).abs() < 8e-3, "{found:?}");
        assert!(found[0].bracket[1] <= found[1].bracket[0]);
    }

    #[test]
    fn the_dense_equivalent_saturates_instead_of_wrapping() {
        // A tolerance of 1e-300 once printed "a dense grid ... needs 0" (usize overflow).
        assert_eq!(dense_per_x(9.5, 1e-300), usize::MAX);
        assert_eq!(dense_per_x(9.5, 0.005), 1901);
        assert_eq!(dense_per_x(9.5, 0.0), usize::MAX);
    }
}

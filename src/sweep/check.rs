//! `check`: evaluates a sweep file's `expect` list. Points are solved directly; a boundary is
//! located by bisection along the second axis inside its bracket (not read off the grid),
//! after checking on evenly spaced samples that the class changes exactly once there, from
//! `lower` to `upper`.

use super::cell::solve_cell;
use super::plan::{Expect, SweepPlan};
use super::refine::bisect;
use crate::model::Model;
use crate::termination::Termination;
use rayon::prelude::*;

/// Samples across a boundary bracket used to check that the class changes only once.
pub const BRACKET_SAMPLES: usize = 9;

/// The outcome of one expectation: whether it holds and a line saying expected and found.
#[derive(Debug, Clone)]
pub struct CheckLine {
    pub ok: bool,
    pub text: String,
}

fn mark(ok: bool) -> &'static str {
    if ok {
        "ok  "
    } else {
        "FAIL"
    }
}

/// Evaluates one expectation; boundaries are bisected to `tol` (unit of the second axis).
pub fn evaluate(plan: &SweepPlan, model: &Model, e: &Expect, tol: f64) -> CheckLine {
    match e {
        Expect::Point { at, termination } => {
            let c = solve_cell(plan, model, at.x.1, at.y.1);
            let ok = c.termination == *termination;
            CheckLine {
                ok,
                text: format!(
                    "{} {}: expected {termination}, found {}{}",
                    mark(ok),
                    at.describe(),
                    c.termination,
                    c.failure
                        .map(|f| format!(" ({})", f.message))
                        .unwrap_or_default()
                ),
            }
        }
        Expect::Boundary {
            x,
            lower,
            upper,
            within,
        } => boundary(plan, model, *x, (*lower, *upper), *within, tol),
    }
}

fn boundary(
    plan: &SweepPlan,
    model: &Model,
    (xi, x): (crate::sweep::input::Input, f64),
    (lower, upper): (Termination, Termination),
    [a, b]: [f64; 2],
    tol: f64,
) -> CheckLine {
    let yi = plan.grid.y.input;
    let unit = match yi.unit().text() {
        "" => String::new(),
        u => format!(" {u}"),
    };
    let ys: Vec<f64> = (0..BRACKET_SAMPLES)
        .map(|i| a + (b - a) * i as f64 / (BRACKET_SAMPLES - 1) as f64)
        .collect();
    let classes: Vec<Termination> = ys
        .par_iter()
        .map(|y| solve_cell(plan, model, x, *y).termination)
        .collect();
    let head = format!(
        "{}: expected {lower} -> {upper} within {} in [{a}, {b}]{unit}",
        xi.describe(x),
        yi.symbol(),
    );
    let changes = classes.windows(2).filter(|w| w[0] != w[1]).count();
    let shape_ok = classes[0] == lower && classes[BRACKET_SAMPLES - 1] == upper && changes == 1;
    if !shape_ok {
        let found: Vec<String> = ys
            .iter()
            .zip(&classes)
            .map(|(y, c)| format!("{y:.3}:{c}"))
            .collect();
        return CheckLine {
            ok: false,
            text: format!("FAIL {head}; found {}", found.join(" ")),
        };
    }
    let k = classes.iter().position(|c| *c == upper).unwrap_or(1);
    let (found, _) = bisect(plan, model, x, (ys[k - 1], lower), (ys[k], upper), tol);
    if let [bd] = found.as_slice() {
        let ok = bd.upper == upper;
        return CheckLine {
            ok,
            text: format!(
                "{} {head}; found {} -> {} at {} = {:.4}{unit} (bracket [{:.4}, {:.4}])",
                mark(ok),
                bd.lower,
                bd.upper,
                yi.symbol(),
                bd.at.y.1,
                bd.bracket[0],
                bd.bracket[1]
            ),
        };
    }
    // A class between the samples: more than the one change the expectation allows.
    let changes: Vec<String> = found
        .iter()
        .map(|b| format!("{} -> {} at {:.4}", b.lower, b.upper, b.at.y.1))
        .collect();
    CheckLine {
        ok: false,
        text: format!(
            "FAIL {head}; found {} changes: {}",
            found.len(),
            changes.join(", ")
        ),
    }
}

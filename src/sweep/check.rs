//! `check`: evaluates a sweep file's `expect` list. Points are solved directly; a boundary is
//! located by bisection inside its bracket (not read off the grid), after checking on evenly
//! spaced samples that the class changes exactly once there, from `lower` to `upper`.

use super::cell::solve_cell;
use super::refine::bisect;
use super::spec::{Expect, SweepPlan};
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

pub fn evaluate(plan: &SweepPlan, model: &Model, e: &Expect, tol: f64) -> CheckLine {
    match e {
        Expect::Point {
            alpha_deg,
            v_m_s,
            termination,
        } => {
            let c = solve_cell(plan, model, *alpha_deg, *v_m_s);
            let ok = c.termination == *termination;
            CheckLine {
                ok,
                text: format!(
                    "{} alpha = {alpha_deg} deg, V = {v_m_s} m/s: expected {termination}, found {}{}",
                    if ok { "ok  " } else { "FAIL" },
                    c.termination,
                    c.failure.map(|f| format!(" ({f})")).unwrap_or_default()
                ),
            }
        }
        Expect::Boundary {
            alpha_deg,
            lower,
            upper,
            within,
        } => {
            let [a, b] = *within;
            let vs: Vec<f64> = (0..BRACKET_SAMPLES)
                .map(|i| a + (b - a) * i as f64 / (BRACKET_SAMPLES - 1) as f64)
                .collect();
            let classes: Vec<Termination> = vs
                .par_iter()
                .map(|v| solve_cell(plan, model, *alpha_deg, *v).termination)
                .collect();
            let head = format!(
                "alpha = {alpha_deg} deg: expected {lower} -> {upper} within V in [{a}, {b}] m/s",
            );
            let changes = classes.windows(2).filter(|w| w[0] != w[1]).count();
            let shape_ok =
                classes[0] == *lower && classes[BRACKET_SAMPLES - 1] == *upper && changes == 1;
            if !shape_ok {
                let found: Vec<String> = vs
                    .iter()
                    .zip(&classes)
                    .map(|(v, c)| format!("{v:.3}:{c}"))
                    .collect();
                return CheckLine {
                    ok: false,
                    text: format!("FAIL {head}; found {}", found.join(" ")),
                };
            }
            let k = classes.iter().position(|c| c == upper).unwrap_or(1);
            let (bd, _) = bisect(
                plan,
                model,
                *alpha_deg,
                (vs[k - 1], *lower),
                (vs[k], *upper),
                tol,
            );
            let ok = bd.upper == *upper;
            CheckLine {
                ok,
                text: format!(
                    "{} {head}; found {} -> {} at V = {:.4} m/s (bracket [{:.4}, {:.4}])",
                    if ok { "ok  " } else { "FAIL" },
                    bd.lower,
                    bd.upper,
                    bd.v_m_s,
                    bd.bracket[0],
                    bd.bracket[1]
                ),
            }
        }
    }
}

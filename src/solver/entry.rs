//! The solver's entry points: [`solve`] (the trailing edge) and `integrate`, the loop under any
//! rear-point law (`crate::rear::solve_with` chooses it). The validating entry point,
//! `simulate`, is the request's (`crate::analysis`): the solver takes its inputs as valid and
//! depends on nothing above it.

use super::{oscillator, Record, Run, Solution};
use crate::dynamics::System;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::{Groups, Separation};
use crate::rear::{solve_with, RearLaw};

/// The relative residual the oscillator's eigen-decompositions are taken to: 1 % of the
/// tolerance under error control (the operator is then exact to far below the step's error; a
/// second Jacobi sweep for 1e-12, at 2e-6, cost 15 % of an elastic run's time), 1e-12 with a
/// fixed step (whose error falls like dt^2 or faster below any tolerance).
pub(super) fn decomposition_accuracy(numerics: &Numerics) -> f64 {
    if numerics.dt.is_some() {
        oscillator::OFF_TIGHT
    } else {
        0.01 * numerics.tolerance
    }
}

/// Integrates one impact from first touch to termination with the flow leaving the trailing
/// edge. The inputs are taken as valid (see [`crate::simulate`] for the validating entry point,
/// [`solve_with`] for the separation model's choice).
pub fn solve(groups: Groups, model: &Model, numerics: &Numerics, record: Record) -> Solution {
    solve_with(groups, Separation::TrailingEdge, model, numerics, record)
}

/// Integrates one impact under the rear-point law `flow`: the loop from the start to its
/// ending (the laws' registration, [`solve_with`], calls it).
pub(crate) fn integrate<F: RearLaw>(
    sys: System<'_>,
    flow: F,
    numerics: &Numerics,
    record: Record,
) -> Solution {
    let mut run = Run::new(sys, flow, numerics, record);
    let ending = match run.begin() {
        Some(ending) => ending,
        None => loop {
            if let Some(ending) = run.step() {
                break ending;
            }
        },
    };
    run.finish(ending)
}

//! How a failed or rejected attempt goes on: the step shrinks, or the run ends (failed after
//! too many attempts, on the step bound, or on a rear reversal of the separation variant).

use super::events::{Ending, FailureKind, Stage};
use super::flow::Flow;
use super::{Run, REJECTIONS};
use crate::dynamics::EvalError;
use crate::termination::Termination;

/// Attempts in a row, each a quarter of the last, that must meet a rear reversal before the run
/// ends on it: by then the step is 1/64 of the one that first met it, and a reversal that is an
/// artefact of a long predictor step has gone (near a real one the root moves at 1 + d_dot < 0,
/// so that no step length avoids it).
const REVERSAL_TRIES: usize = 3;

impl<F: Flow> Run<'_, F> {
    /// A failed or rejected attempt: the step shrinks by `factor`; the run fails when
    /// `REJECTIONS` attempts in a row fail, or when the step no longer changes t or c in
    /// floating point (relative to the state).
    pub(super) fn retry(&mut self, factor: f64) -> Option<Ending> {
        self.rejected += 1;
        self.streak += 1;
        self.sigma *= factor;
        if let Some(e) = self.rear_ending() {
            return Some(e);
        }
        let p = &self.p;
        let (t, c) = (p.y.t, p.y.c);
        let change = self.sigma * (p.tau.abs() + p.dc.abs());
        if change <= 16.0 * f64::EPSILON * (t.abs() + c.abs()) {
            return Some(Ending::failed(FailureKind::StepUnderflow, t, c));
        }
        (self.streak >= REJECTIONS).then(|| self.rejected_ending())
    }

    /// A rejected attempt with error `err` > 1.
    pub(super) fn retry_after(&mut self, err: f64) -> Option<Ending> {
        let factor = self.control.shrunk(1.0, err, self.int.exponent());
        self.retry(factor)
    }

    /// The step bound, counting every attempt.
    pub(super) fn step_guard(&self) -> Option<Ending> {
        let bound = self.numerics.step_bound();
        let y = &self.p.y;
        (self.steps + self.rejected >= bound)
            .then(|| Ending::failed(FailureKind::StepBound(bound), y.t, y.c))
    }

    /// After a failed attempt (the streak counted): the run ends in a rear reversal at the last
    /// accepted point if `REVERSAL_TRIES` attempts in a row met one.
    fn rear_ending(&self) -> Option<Ending> {
        let reversal = matches!(self.last_error, Some(EvalError::RearReversal { .. }));
        (reversal && self.streak >= REVERSAL_TRIES)
            .then(|| Ending::regime(Termination::RearReversal, self.p.y.t))
    }

    /// The failure after `REJECTIONS` attempts in a row: the rear point's own failure where it
    /// was one (its reason in the failure), else the rejections.
    fn rejected_ending(&self) -> Ending {
        let (t, c) = (self.p.y.t, self.p.y.c);
        match &self.last_error {
            Some(error @ EvalError::RearPoint { .. }) => {
                let stage = Stage::Step;
                let kind = FailureKind::Evaluation {
                    stage,
                    error: error.clone(),
                };
                Ending::failed(kind, t, c)
            }
            _ => Ending::failed(FailureKind::Rejected(REJECTIONS), t, c),
        }
    }
}

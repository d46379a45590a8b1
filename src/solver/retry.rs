//! How a failed or rejected attempt goes on: the step shrinks, or the run ends (failed after
//! too many attempts, or on the step bound).

use super::events::{Ending, FailureKind, Stage};
use super::{Run, REJECTIONS};
use crate::dynamics::EvalError;
use crate::rear::RearLaw;

impl<F: RearLaw> Run<'_, F> {
    /// A failed or rejected attempt: the step shrinks by `factor`; the run fails when
    /// `REJECTIONS` attempts in a row fail, or when the step no longer changes t or c in
    /// floating point (relative to the state).
    pub(super) fn retry(&mut self, factor: f64) -> Option<Ending> {
        self.rejected += 1;
        self.streak += 1;
        self.sigma *= factor;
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

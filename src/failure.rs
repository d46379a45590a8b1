//! A numerical failure as data ([`FailureRecord`]): what went wrong (`kind`, and for a failed
//! evaluation its `stage`), the time `t` and wetted length `c` where it did, and the message a
//! person reads. The one form of [`crate::solver::Failure`] in the run JSON, every sweep cell,
//! the sweep CSV (its `failure_*` columns) and Python.

use crate::solver::{Failure, FailureKind, Stage};
use serde::{Deserialize, Serialize};

/// What went wrong, a stable name for each of the solver's failures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FailureCode {
    /// The self-similar start has no solution: (11) has no root for this v0 (model.md 2.10);
    /// t and c are 0.
    NoSelfSimilarRoot,
    /// The coupled system could not be evaluated (a singular mass matrix, a non-finite state,
    /// the rear point not found); `stage` says where.
    Evaluation,
    /// The step bound (`numerics.max_steps`, or room for t_max / dt) was reached.
    StepBound,
    /// Every attempt failed or was rejected until the step no longer changed the state.
    StepUnderflow,
    /// Too many attempts in a row failed or were rejected.
    Rejected,
    /// The plate holds more energy than it was given (model.md 2.11): the run went numerically
    /// wrong.
    Instability,
    /// The solver panicked (a sweep cell only): no time or wetted length is known.
    Panic,
}

impl FailureCode {
    /// The code of a solver failure.
    pub fn of(kind: &FailureKind) -> Self {
        match kind {
            FailureKind::NoSelfSimilarRoot => Self::NoSelfSimilarRoot,
            FailureKind::Evaluation { .. } => Self::Evaluation,
            FailureKind::StepBound(_) => Self::StepBound,
            FailureKind::StepUnderflow => Self::StepUnderflow,
            FailureKind::Rejected(_) => Self::Rejected,
            FailureKind::Instability { .. } => Self::Instability,
        }
    }

    /// Its name in the JSON and the CSV (`"step_bound"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::NoSelfSimilarRoot => "no_self_similar_root",
            Self::Evaluation => "evaluation",
            Self::StepBound => "step_bound",
            Self::StepUnderflow => "step_underflow",
            Self::Rejected => "rejected",
            Self::Instability => "instability",
            Self::Panic => "panic",
        }
    }
}

impl Stage {
    /// Its name in the JSON and the CSV (`"event"`).
    pub fn name(self) -> &'static str {
        match self {
            Stage::Start => "start",
            Stage::Event => "event",
            Stage::Step => "step",
        }
    }
}

/// A numerical failure: its kind, where it happened and why, in words.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct FailureRecord {
    pub kind: FailureCode,
    /// For `kind` "evaluation": the stage of the run at which the evaluation failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stage: Option<Stage>,
    /// Time of the failure, units L/U (the run's `t_end`); null when not known (a panic).
    pub t: Option<f64>,
    /// Wetted length c at the failure, units L; null when not known (a panic).
    pub c: Option<f64>,
    /// The failure in words, with its time ("step bound 120 reached at t = 0.291000").
    pub message: String,
}

impl FailureRecord {
    /// The record of a solver failure.
    pub fn new(f: &Failure) -> Self {
        let finite = |x: f64| x.is_finite().then_some(x);
        Self {
            kind: FailureCode::of(&f.kind),
            stage: match f.kind {
                FailureKind::Evaluation { stage, .. } => Some(stage),
                _ => None,
            },
            t: finite(f.t),
            c: finite(f.c),
            message: f.to_string(),
        }
    }

    /// The record of a solver that panicked, with what it said.
    pub fn panic(message: String) -> Self {
        Self {
            kind: FailureCode::Panic,
            stage: None,
            t: None,
            c: None,
            message,
        }
    }
}

impl From<&Failure> for FailureRecord {
    fn from(f: &Failure) -> Self {
        Self::new(f)
    }
}

impl std::fmt::Display for FailureRecord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::EvalError;

    #[test]
    fn a_record_names_its_kind_stage_time_and_message() {
        let f = Failure {
            t: 0.29,
            c: 0.43,
            kind: FailureKind::StepBound(120),
        };
        let v = serde_json::to_value(FailureRecord::new(&f)).unwrap();
        assert_eq!(
            v,
            serde_json::json!({"kind": "step_bound", "t": 0.29, "c": 0.43,
                "message": "step bound 120 reached at t = 0.290000"})
        );
        let back: FailureRecord = serde_json::from_value(v).unwrap();
        assert_eq!(back, FailureRecord::new(&f));
    }

    #[test]
    fn every_name_is_the_serialised_one() {
        for code in [
            FailureCode::NoSelfSimilarRoot,
            FailureCode::Evaluation,
            FailureCode::StepBound,
            FailureCode::StepUnderflow,
            FailureCode::Rejected,
            FailureCode::Instability,
            FailureCode::Panic,
        ] {
            assert_eq!(serde_json::to_value(code).unwrap(), code.name());
        }
        for s in [Stage::Start, Stage::Event, Stage::Step] {
            assert_eq!(serde_json::to_value(s).unwrap(), s.name());
        }
    }

    #[test]
    fn an_evaluation_carries_its_stage_and_a_panic_no_time() {
        let f = Failure {
            t: 0.0,
            c: 0.0,
            kind: FailureKind::Evaluation {
                stage: Stage::Start,
                error: EvalError::NonFinite("state"),
            },
        };
        let r = FailureRecord::new(&f);
        assert_eq!(
            (r.kind, r.stage),
            (FailureCode::Evaluation, Some(Stage::Start))
        );
        assert_eq!(r.message, f.to_string());
        let p = serde_json::to_value(FailureRecord::panic("solver panicked: x".into())).unwrap();
        assert_eq!(p["kind"], "panic");
        assert!(p["t"].is_null() && p["c"].is_null() && p.get("stage").is_none());
    }
}

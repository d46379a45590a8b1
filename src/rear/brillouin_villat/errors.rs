//! A failed stage or rear-point root of the Brillouin-Villat law as the loop's
//! [`EvalError`] (a numerical failure, reported with its reason and d).

use super::root::RearFailure;
use crate::dynamics::EvalError;
use crate::separation::stage::StageError;

/// A failed stage as an evaluation error.
pub(super) fn stage_error(e: StageError, d: f64) -> EvalError {
    match e {
        StageError::PatchOutOfRange { d, .. } => EvalError::RearPoint {
            reason: "wetted patch out of the table's range",
            d,
        },
        StageError::RearBehindWake { .. } => EvalError::RearPoint {
            reason: "rear point behind the wake's end",
            d,
        },
        StageError::MassNotPositive => EvalError::MassNotPositive,
        StageError::NonFinite(w) => EvalError::NonFinite(w),
    }
}

/// A failed root as an evaluation error (a reversal is not one: the law's event, where the
/// evaluation holds the rear point at the lowest forward position).
pub(super) fn root_error(e: RearFailure<EvalError>) -> EvalError {
    match e {
        RearFailure::Reversal { lo, .. } => EvalError::RearPoint {
            reason: "rear reversal outside an evaluation",
            d: lo,
        },
        RearFailure::NoRoot { hi, .. } => EvalError::RearPoint {
            reason: "no sign change of P1 below c",
            d: hi,
        },
        RearFailure::NotConverged => EvalError::RearPoint {
            reason: "Brent's method did not converge",
            d: f64::NAN,
        },
        RearFailure::Evaluation(e) => e,
        RearFailure::NonFinite { d } => EvalError::RearPoint {
            reason: "P1 not finite",
            d,
        },
    }
}

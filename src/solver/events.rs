//! Every way a run ends, physical or numerical, as an [`Ending`]: the regimes of [P] Figure
//! 2(a) and the two failures of 1 + c_dot > 0 (model.md 2.6) found by sign changes between
//! steps (`first_event`), the checks on the predictor and the corrector within a step, the
//! step guards, and numerical failure as a typed [`Failure`] that carries its time.

use super::step::State;
use crate::dynamics::{EvalError, Rates};
use crate::numerics::Numerics;
use crate::termination::Termination;

/// The stage of a step at which an evaluation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// The first evaluation, at the end of the self-similar stage.
    Start,
    Predictor,
    Corrector,
}

/// What went wrong numerically.
#[derive(Debug, Clone, PartialEq)]
pub enum FailureKind {
    /// (11) has no root for the self-similar start (model.md 2.10).
    NoSelfSimilarRoot,
    /// The coupled system could not be evaluated.
    Evaluation { stage: Stage, error: EvalError },
    /// The corrected wetted length is not a number.
    NonFiniteWettedLength,
    /// `Numerics::max_steps` steps were taken.
    StepBound(usize),
    /// The step shrank below 1e-9 of the nominal step.
    StepUnderflow,
    /// The plate holds more energy than it was given (model.md 2.11): an unstable step.
    Instability { plate_energy: f64, supplied: f64 },
}

impl std::fmt::Display for FailureKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FailureKind::NoSelfSimilarRoot => f.write_str(
                "self-similar start: (11) has no root for this v0 (model.md 2.10)",
            ),
            FailureKind::Evaluation { stage, error } => match stage {
                Stage::Start => write!(f, "{error}"),
                Stage::Predictor => write!(f, "predictor: {error}"),
                Stage::Corrector => write!(f, "corrector: {error}"),
            },
            FailureKind::NonFiniteWettedLength => f.write_str("non-finite wetted length"),
            FailureKind::StepBound(n) => write!(f, "step bound {n} reached"),
            FailureKind::StepUnderflow => f.write_str("step size underflow"),
            FailureKind::Instability {
                plate_energy,
                supplied,
            } => write!(
                f,
                "numerical instability: plate energy {plate_energy:.4} exceeds the {supplied:.4} supplied"
            ),
        }
    }
}

/// A numerical failure: what, and the time t and wetted length c where it happened.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub t: f64,
    pub c: f64,
    pub kind: FailureKind,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} at t = {:.6}", self.kind, self.t)
    }
}

impl std::error::Error for Failure {}

/// How a run ended: its class, the end time, and for `failed` the failure.
#[derive(Debug, Clone, PartialEq)]
pub struct Ending {
    pub class: Termination,
    pub t_end: f64,
    pub failure: Option<Failure>,
}

impl Ending {
    /// A regime (or the time limit) reached at t_end.
    pub fn regime(class: Termination, t_end: f64) -> Self {
        Self {
            class,
            t_end,
            failure: None,
        }
    }

    /// A numerical failure of kind `kind` at the state y; the run's t_end is `t_end`.
    pub fn failed(kind: FailureKind, y: &State, t_end: f64) -> Self {
        Self::failed_at(kind, y.t, y.c, t_end)
    }

    /// A numerical failure at (t, c).
    pub fn failed_at(kind: FailureKind, t: f64, c: f64, t_end: f64) -> Self {
        Self {
            class: Termination::Failed,
            t_end,
            failure: Some(Failure { t, c, kind }),
        }
    }
}

/// Fraction of a step at which a linear interpolant from e0 to e1 crosses zero.
fn crossing(e0: f64, e1: f64) -> f64 {
    (e0 / (e0 - e1)).clamp(0.0, 1.0)
}

/// Nothing happened by t_max: the run ends `time_limit` at the current state.
pub fn time_limit(numerics: &Numerics, y: &State) -> Option<Ending> {
    (y.t >= numerics.t_max * (1.0 - 1e-12)).then(|| Ending::regime(Termination::TimeLimit, y.t))
}

/// Guards before a step of size h: the step bound and step-size underflow.
pub fn step_guard(numerics: &Numerics, steps: usize, h: f64, dt: f64, y: &State) -> Option<Ending> {
    if steps >= numerics.max_steps {
        return Some(Ending::failed(
            FailureKind::StepBound(numerics.max_steps),
            y,
            y.t,
        ));
    }
    (h < 1e-9 * dt).then(|| Ending::failed(FailureKind::StepUnderflow, y, y.t))
}

/// The predictor crossed the zero of the bracket (model.md 2.6): the contact point jumps within
/// this step, unless c reaches 1 first. The corrector would average through the singularity
/// (c could even move backwards), so the step ends here.
pub fn predictor_jump(
    y: &State,
    f: &Rates,
    y_star: &State,
    f_star: &Rates,
    h: f64,
) -> Option<Ending> {
    if !(f.bracket > 0.0 && f_star.bracket <= 0.0) {
        return None;
    }
    let x = crossing(f.bracket, f_star.bracket);
    let c_jump = y.c + x * (y_star.c - y.c);
    Some(if c_jump >= 1.0 {
        let to_one = ((1.0 - y.c) / (y_star.c - y.c)).clamp(0.0, 1.0);
        Ending::regime(Termination::FullyWetted, y.t + h * to_one)
    } else {
        Ending::regime(Termination::WettingJump, y.t + x * h)
    })
}

/// Checks the corrected wetted length before it is evaluated: not a number (failed), at or
/// below `c_exit` (the plate left the water), or beyond the modal table's end `c_hi` (the
/// contact point jumped past the leading edge within one step).
pub fn corrected_length(
    numerics: &Numerics,
    c_hi: f64,
    y: &State,
    y_new: &State,
    f_star: &Rates,
    h: f64,
) -> Option<Ending> {
    if !y_new.c.is_finite() {
        return Some(Ending::failed(
            FailureKind::NonFiniteWettedLength,
            y_new,
            y.t,
        ));
    }
    if y_new.c <= numerics.c_exit {
        let x = ((y.c - numerics.c_exit) / (y.c - y_new.c)).clamp(0.0, 1.0);
        return Some(Ending::regime(Termination::Exit, y.t + x * h));
    }
    if y_new.c > c_hi {
        let x = ((1.0 - y.c) / (y_new.c - y.c)).clamp(0.0, 1.0);
        let class = if 1.0 + f_star.c_dot >= numerics.jump_speed || f_star.bracket <= 0.0 {
            Termination::WettingJump
        } else {
            Termination::FullyWetted
        };
        return Some(Ending::regime(class, y.t + x * h));
    }
    None
}

/// The health check of an accepted state: the plate can never hold more than it was given
/// (model.md 2.11: jet and bulk fluid energy are non-negative), E_p <= E_p(0) + towing work. A
/// run that breaks this by a quarter is numerically unstable (a step too long for its stiffest
/// mode).
pub fn instability(plate_energy: f64, supplied: f64, y: &State) -> Option<Ending> {
    (plate_energy > 1.25 * supplied.abs() + 1e-12).then(|| {
        Ending::failed(
            FailureKind::Instability {
                plate_energy,
                supplied,
            },
            y,
            y.t,
        )
    })
}

/// Where the bracket of model.md 2.6 vanishes, from two states near it: the bracket is nearly
/// linear in c there, so 1/(1 + c_dot) = -bracket/H falls linearly in c to zero at c*.
pub fn wetting_point(c0: f64, s0: f64, c1: f64, s1: f64) -> f64 {
    let (r0, r1) = (1.0 / s0, 1.0 / s1);
    if r0 > r1 && c1 > c0 {
        c1 + r1 * (c1 - c0) / (r0 - r1)
    } else {
        c1
    }
}

/// First event in a step from (y_n, f_n) to (y_{n+1}, f_{n+1}): class and fraction of the step,
/// the time interpolated linearly in the event function.
pub fn first_event(
    numerics: &Numerics,
    y0: &State,
    f0: &Rates,
    y1: &State,
    f1: &Rates,
) -> Option<(Termination, f64)> {
    // The bracket of model.md 2.6 fell through zero within the step: c_dot went through
    // infinity, and whatever else the corrected state shows was computed from that singular
    // c_dot, so this takes precedence (a sign change of 1 + c_dot here is not a reversal).
    if f0.bracket > 0.0 && f1.bracket <= 0.0 {
        return Some((Termination::WettingJump, crossing(f0.bracket, f1.bracket)));
    }
    let mut best: Option<(Termination, f64)> = None;
    let mut consider = |t: Termination, x: f64| {
        if best.is_none_or(|(_, b)| x < b) {
            best = Some((t, x));
        }
    };
    if y1.c >= 1.0 {
        consider(Termination::FullyWetted, crossing(y0.c - 1.0, y1.c - 1.0));
    }
    if y1.a[1] <= 0.0 {
        consider(Termination::ZeroAngle, crossing(y0.a[1], y1.a[1]));
    }
    let (s0, s1) = (1.0 + f0.c_dot, 1.0 + f1.c_dot);
    if s1 <= 0.0 {
        consider(Termination::ContactReversal, crossing(s0, s1));
    }
    // The contact point runs away: a wetting jump if the bracket's zero c* lies on the plate;
    // if c* >= 1 the run goes on and becomes fully wetted first (with a hard stop at 100 times
    // the threshold). Interpolated in 1/(1 + c_dot), which is linear near the jump.
    let threshold = if wetting_point(y0.c, s0, y1.c, s1) < 1.0 {
        numerics.jump_speed
    } else {
        100.0 * numerics.jump_speed
    };
    if s1 >= threshold {
        let x = if s0 < threshold {
            crossing(1.0 / s0 - 1.0 / threshold, 1.0 / s1 - 1.0 / threshold)
        } else {
            1.0
        };
        consider(Termination::WettingJump, x);
    }
    best
}

#[cfg(test)]
mod tests;

//! Every way a run ends, physical or numerical, as an [`Ending`]: the regimes of \[P\] Figure
//! 2(a), the two failures of 1 + c_dot > 0 (model.md 2.6) and the rear-point law's own events
//! (`crate::rear`) as sign changes of event functions between accepted points, located by `super::locate` so that the last step lands
//! on the event; numerical failure as a typed [`Failure`] that carries its time.

use super::point::Point;
use crate::dynamics::EvalError;
use crate::rear::LAW_EVENTS;
use crate::termination::Termination;

/// c at which the plate has left the water, as a fraction of the run's largest c: the limit
/// c -> 0 is singular (1 + c_dot ~ a + b ln c, model.md 2.10 in reverse), so exit is declared
/// where c has fallen by three orders of magnitude; the time left to c = 0 is ~1e-3 c_max /
/// |c_dot|, about 1e-4 (docs/numerics.md, "Events").
pub const EXIT_FRACTION: f64 = 1e-3;

/// The stage of a run at which an evaluation failed.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The first evaluation, at the end of the self-similar stage.
    Start,
    /// The point on which the run ends (an event).
    Event,
    /// The attempts of a step (the rear point of the separation variant, issue 13).
    Step,
}

/// What went wrong numerically.
#[derive(Debug, Clone, PartialEq)]
pub enum FailureKind {
    /// (11) has no root for the self-similar start (model.md 2.10).
    NoSelfSimilarRoot,
    /// The coupled system could not be evaluated.
    Evaluation { stage: Stage, error: EvalError },
    /// The step bound (`Numerics::max_steps`, or room for t_max / dt) was reached.
    StepBound(usize),
    /// Every attempt failed or was rejected until the step no longer changed the state.
    StepUnderflow,
    /// This many attempts in a row failed or were rejected.
    Rejected(usize),
    /// The plate holds more energy than it was given (model.md 2.11).
    Instability { plate_energy: f64, supplied: f64 },
}

impl std::fmt::Display for FailureKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FailureKind::NoSelfSimilarRoot => f.write_str(
                "self-similar start: (11) has no root for this v0 (model.md 2.10)",
            ),
            FailureKind::Evaluation { stage, error } => match stage {
                Stage::Start => write!(f, "start: {error}"),
                Stage::Event => write!(f, "event: {error}"),
                Stage::Step => write!(f, "step: {error}"),
            },
            FailureKind::StepBound(n) => write!(f, "step bound {n} reached"),
            FailureKind::StepUnderflow => f.write_str("step size underflow"),
            FailureKind::Rejected(n) => write!(f, "{n} attempts in a row rejected"),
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
        // Six decimals, or six digits where t is below 1e-3 (a failure at the start).
        if self.t.abs() >= 1e-3 || self.t.abs() <= 0.0 {
            write!(f, "{} at t = {:.6}", self.kind, self.t)
        } else {
            write!(f, "{} at t = {:.5e}", self.kind, self.t)
        }
    }
}

impl std::error::Error for Failure {}

/// How a run ended: its class, the end time, and for `failed` the failure (whose time is the
/// end time).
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

    /// A numerical failure at (t, c): the run ends there.
    pub fn failed(kind: FailureKind, t: f64, c: f64) -> Self {
        Self {
            class: Termination::Failed,
            t_end: t,
            failure: Some(Failure { t, c, kind }),
        }
    }
}

/// The events of every run in the order of their functions; the rear-point law's follow.
pub const EVENTS: [Termination; 6] = [
    Termination::FullyWetted,
    Termination::ZeroAngle,
    Termination::TimeLimit,
    Termination::ContactReversal,
    Termination::WettingJump,
    Termination::Exit,
];

/// Event functions at a point: the six of every run, then the law's [`LAW_EVENTS`].
pub const N_EVENTS: usize = 6 + LAW_EVENTS;

/// The class event i ends a run in, `law` the rear-point law's classes (`RearLaw::EVENTS`).
pub fn class(i: usize, law: &[Termination]) -> Termination {
    EVENTS
        .get(i)
        .copied()
        .unwrap_or_else(|| law[i - EVENTS.len()])
}

/// The event functions at a point, each an event where it changes from < 0 to >= 0:
///
/// | event | function |
/// |---|---|
/// | fully wetted | c - 1 |
/// | zero angle | -a_1 |
/// | time limit | t - t_max |
/// | contact reversal | H (1 + c_dot = -H/B falls through 0 with B > 0) |
/// | wetting jump | -B (the bracket of model.md 2.6 falls through 0, c_dot -> infinity) |
/// | exit | EXIT_FRACTION l_max - l (l = c - d the wetted width, c at the trailing edge) |
/// | the law's | `Rear::events` (NaN where the law has none) |
///
/// Those that need the evaluation are NaN (never crossed) if the point is not evaluated.
/// `c_max` is the run's largest wetted width.
pub fn functions(p: &Point, evaluated: bool, t_max: f64, c_max: f64) -> [f64; N_EVENTS] {
    let (h, b) = if evaluated {
        (p.sp.h, -p.sp.bracket)
    } else {
        (f64::NAN, f64::NAN)
    };
    let mut g = [f64::NAN; N_EVENTS];
    g[..6].copy_from_slice(&[
        p.y.c - 1.0,
        -p.y.a[1],
        p.y.t - t_max,
        h,
        b,
        EXIT_FRACTION * c_max - p.width(),
    ]);
    if evaluated {
        g[6..].copy_from_slice(&p.rear.events);
    }
    g
}

/// Whether event i changed from < 0 at g0 to >= 0 at g1.
pub fn crossed(g0: &[f64; N_EVENTS], g1: &[f64; N_EVENTS], i: usize) -> bool {
    g0[i] < 0.0 && g1[i] >= 0.0
}

/// The earliest event that crossed between g0 and g1, by linear interpolation of the event
/// functions (a first guess for the root finder).
pub fn earliest(g0: &[f64; N_EVENTS], g1: &[f64; N_EVENTS]) -> Option<usize> {
    let mut pick: Option<(usize, f64)> = None;
    for i in 0..N_EVENTS {
        if crossed(g0, g1, i) {
            let x = if g1[i].is_finite() {
                g0[i] / (g0[i] - g1[i])
            } else {
                1.0
            };
            if pick.is_none_or(|(_, b)| x < b) {
                pick = Some((i, x));
            }
        }
    }
    pick.map(|(i, _)| i)
}

/// The health check of an accepted point: the plate can never hold more than it was given
/// (model.md 2.11: jet and bulk fluid energy are non-negative), E_p <= E_p(0) + towing work; a
/// run that breaks this by a quarter has gone numerically wrong.
pub fn instability(plate_energy: f64, supplied: f64, p: &Point) -> Option<Ending> {
    (plate_energy > 1.25 * supplied.abs() + 1e-12).then(|| {
        Ending::failed(
            FailureKind::Instability {
                plate_energy,
                supplied,
            },
            p.y.t,
            p.y.c,
        )
    })
}

#[cfg(test)]
mod tests;

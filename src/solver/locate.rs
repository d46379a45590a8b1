//! Landing on an event (docs/numerics.md, "Events"): when an event function changed sign within
//! the attempt, the step length x at which it vanishes is found by the Illinois method, each
//! trial redoing the attempt and its end-point evaluation from the last accepted point (no
//! trial freezes a wake cell), and the run's last step is the one of length x, on the side
//! where the event has happened. If another event changed sign before it, that one is located
//! next. The end point is evaluated there: end state, end loads and end spike are the event's.

use super::events::{self, Ending, FailureKind, Stage, N_EVENTS};
use super::Run;
use crate::dynamics::EvalError;
use crate::rear::RearLaw;
use crate::termination::Termination;

/// Root-finder trials at most (the Illinois method takes ~6-10 to 1e-13 of the step).
const TRIALS: usize = 80;
/// Relative width of the final bracket.
const WIDTH: f64 = 1e-13;
/// Events located within one step at most (each one earlier than the last).
const NESTED: usize = 5;

impl<F: RearLaw> Run<'_, F> {
    /// The run ends on the earliest event that changed sign between the point p (event values
    /// g0) and the attempt of length sigma (values g1).
    pub(super) fn land(&mut self, g0: [f64; N_EVENTS], g1: [f64; N_EVENTS], sigma: f64) -> Ending {
        let (mut xb, mut gb) = (sigma, g1);
        let mut landed = None;
        for _ in 0..NESTED {
            let Some(i) = events::earliest(&g0, &gb) else {
                break;
            };
            let x = self.root(i, g0[i], xb, gb[i]);
            let gx = self.event_values_nx();
            landed = Some((i, x));
            let other = (0..N_EVENTS).any(|j| j != i && events::crossed(&g0, &gx, j));
            if !other {
                break;
            }
            (xb, gb) = (x, gx);
            gb[i] = -1.0; // this one has not happened within (0, x)
        }
        let Some((i, x)) = landed.filter(|_| self.nx_ok) else {
            let error = EvalError::NonFinite("state at the event");
            let kind = FailureKind::Evaluation {
                stage: Stage::Event,
                error,
            };
            return Ending::failed(kind, self.p.y.t, self.p.y.c);
        };
        let class = events::class(i, F::EVENTS);
        self.advance_to_nx(x);
        if class != Termination::WettingJump {
            self.observe();
        }
        Ending::regime(class, self.p.y.t)
    }

    /// The step length in (0, xb] at which event i (value ga at 0, gb >= 0 at xb) vanishes;
    /// leaves the attempt of that length, evaluated, in `nx`. Where the trials that fail (an
    /// evaluation that cannot be made) close the bracket onto the accepted point, the shortest
    /// trial past the event is the landing: a rear-point law's event function may jump where
    /// a step starts (its value at the accepted point is its last step's, while past it the
    /// rear point's root says the event has happened), and the event is then at the point
    /// itself, within the trials' resolution.
    fn root(&mut self, i: usize, ga: f64, xb: f64, gb: f64) -> f64 {
        let (mut xa, mut fa, mut xb, mut fb) = (0.0, ga, xb, gb);
        let mut side = 0i32;
        let mut x = xb;
        let mut past = xb;
        for _ in 0..TRIALS {
            x = if fb.is_finite() {
                (xa * fb - xb * fa) / (fb - fa)
            } else {
                0.5 * (xa + xb)
            };
            if !(x > xa && x < xb) {
                x = 0.5 * (xa + xb);
            }
            let fx = self.trial(x, i);
            if !fx.is_finite() {
                (xb, fb) = (x, f64::NAN);
                continue;
            }
            if fx < 0.0 {
                (xa, fa) = (x, fx);
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                (xb, fb) = (x, fx);
                past = x;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
            if fx.abs().partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
                || xb - xa <= WIDTH * xb
            {
                break;
            }
        }
        if x.to_bits() != xb.to_bits() || !self.nx_ok {
            x = xb;
            if !self.trial(x, i).is_finite() && past.to_bits() != x.to_bits() {
                x = past;
                self.trial(x, i);
            }
        }
        x
    }

    /// Event i at the end of an attempt of length x (NaN if it could not be made or evaluated).
    fn trial(&mut self, x: f64, i: usize) -> f64 {
        if self.attempt(x).is_err() {
            return f64::NAN;
        }
        self.evaluate_nx();
        if self.nx_ok {
            self.event_values_nx()[i]
        } else {
            f64::NAN
        }
    }
}

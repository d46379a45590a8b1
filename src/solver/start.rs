//! The start of a run: the initial state of model.md 1.5 and the self-similar first stage of
//! model.md 2.10 (c = lambda t, the plate at its initial velocity but for gravity) up to t_1,
//! with t_1 chosen from the tolerance, not fixed: the self-similar solution is exact as t -> 0,
//! and its error at t_1 is the change of the acceleration from its self-similar value times
//! t_1 / 2, held below tolerance / 10.

use super::control::Control;
use super::events::{Ending, FailureKind, Stage};
use super::point::{Point, Variable};
use super::step::State;
use crate::fluid::self_similar::SelfSimilar;
use crate::params::Groups;
use crate::rear::RearLaw;
use nalgebra::DVector;

/// The first t_1 tried.
const T1_MAX: f64 = 1e-3;
/// Tries of t_1 (each shrinks it by at least 0.9).
const T1_TRIES: usize = 30;
/// The start's share of the tolerance.
const START_SHARE: f64 = 0.1;
/// Smallest c at the first point: below ~1e-6 the table's round-off (1e-16 of its largest
/// entries) is no longer small against the entries that vanish like c^2 (the added mass), and
/// the start would be noise; a start that cannot meet its tolerance above this is taken here.
const C1_MIN: f64 = 1e-6;

/// The state at t = 0 (model.md 1.5): the plate line zeta = s moving down at zeta_t = -v0,
/// so a_0 = 1/2, a_1 = 1/(2 sqrt 3), a_dot_0 = -v0, all else 0; c = 0.
pub fn initial_state(groups: &Groups, n: usize) -> State {
    let mut a = DVector::zeros(n);
    a[0] = 0.5;
    a[1] = 1.0 / (2.0 * 3f64.sqrt());
    let mut a_dot = DVector::zeros(n);
    a_dot[0] = -groups.v0;
    State {
        t: 0.0,
        c: 0.0,
        a,
        a_dot,
    }
}

/// The state at t1 after the self-similar stage from y0 (model.md 2.10): c = lambda t1, the
/// initial velocity kept, with gravity's O(t1^2) change of a_0.
pub fn self_similar_state(y0: &State, lambda: f64, kappa: f64, t1: f64, y: &mut State) {
    y.t = t1;
    y.c = lambda * t1;
    y.a.copy_from(&y0.a);
    y.a.axpy(t1, &y0.a_dot, 1.0);
    y.a[0] -= 0.5 * kappa * t1 * t1;
    y.a_dot.copy_from(&y0.a_dot);
    y.a_dot[0] -= kappa * t1;
}

/// The first point p, evaluated, with its wake cell [0, t_1] frozen: t_1 from 1e-3 (or t_max
/// / 2, so that a time limit is an event of the first step, found and landed on like any other)
/// down until |a_ddot(t_1) - a_ddot_self-similar| t_1 / 2 <= tolerance / 10 relative to
/// max(1, |a_dot|) (weighted as in the error norm); an evaluation that fails shrinks t_1
/// tenfold; t_1 is at least 1e-6 / lambda (c_1 >= 1e-6).
#[allow(clippy::too_many_arguments)] // the start's inputs, spelt out
pub fn first_point<F: RearLaw>(
    flow: &mut F,
    y0: &State,
    ss: &SelfSimilar,
    groups: &Groups,
    stiffness: &[f64],
    control: &Control,
    t_max: f64,
    var: Variable,
    p: &mut Point,
) -> Result<(), Ending> {
    let mut t1 = T1_MAX.min(0.5 * t_max);
    let t1_min = C1_MIN / ss.lambda;
    let mut last = Err(FailureKind::NoSelfSimilarRoot);
    for _ in 0..T1_TRIES {
        t1 = t1.max(t1_min);
        self_similar_state(y0, ss.lambda, groups.kappa, t1, &mut p.y);
        flow.clear();
        if let Err(error) = p.evaluate(flow, stiffness, var) {
            let stage = Stage::Start;
            last = Err(FailureKind::Evaluation { stage, error });
            t1 *= 0.1;
            continue;
        }
        last = Ok(());
        let dev = (0..p.y.a.len())
            .map(|k| {
                let gravity = if k == 0 { groups.kappa } else { 0.0 };
                let w = control.velocity_weight(k, p.y.a_dot[k]);
                (w * (p.a_ddot(k) + gravity)).abs()
            })
            .fold(0.0, f64::max);
        let err = dev * t1 / 2.0 / (START_SHARE * control.tolerance());
        if err <= 1.0 || t1 <= t1_min {
            break;
        }
        t1 *= (0.9 / err.sqrt()).clamp(0.05, 0.9);
    }
    match last {
        Ok(()) => {
            flow.freeze(p);
            Ok(())
        }
        Err(kind) => Err(Ending::failed(kind, p.y.t, p.y.c)),
    }
}

/// The point at t = 0 for the first step's extrapolation: c = 0, no force (a_ddot = -kappa
/// e_0), M = mu 1, c_dot = lambda.
pub fn origin_point(y0: &State, lambda: f64, groups: &Groups, var: Variable, q: &mut Point) {
    q.y.t = 0.0;
    q.y.c = 0.0;
    q.y.a.copy_from(&y0.a);
    q.y.a_dot.copy_from(&y0.a_dot);
    let opc = 1.0 + lambda;
    q.tau = match var {
        Variable::Time => 1.0,
        Variable::ArcLength => 1.0 / (1.0 + opc * opc).sqrt(),
    };
    q.dc = lambda * q.tau;
    q.dv.fill(0.0);
    q.dv[0] = -groups.kappa * q.tau;
    q.sp.mass.fill(0.0);
    q.sp.mass.fill_diagonal(groups.mu);
}

/// The self-similar solution (model.md 2.10), or a failure at t = 0 if (11) has no root for
/// this v0.
pub fn self_similar(groups: &Groups) -> Result<SelfSimilar, Ending> {
    SelfSimilar::solve(groups.v0)
        .ok_or_else(|| Ending::failed(FailureKind::NoSelfSimilarRoot, 0.0, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_plate_line_is_zeta_equals_s() {
        // zeta = a_0 psi_0 + a_1 psi_1 = 1/2 + (1/(2 sqrt3)) sqrt3 (2s - 1) = s.
        let g = crate::params::Case::paper().groups();
        let y = initial_state(&g, 4);
        for s in [0.0, 0.3, 1.0] {
            let zeta = y.a[0] + y.a[1] * 3f64.sqrt() * (2.0 * s - 1.0);
            assert!((zeta - s).abs() < 1e-15);
        }
        assert!((y.a_dot[0] + g.v0).abs() < 1e-15 && y.a[2].abs() < 1e-300);
    }

    #[test]
    fn self_similar_state_is_free_fall_at_the_initial_speed() {
        let g = crate::params::Case::paper().groups();
        let y0 = initial_state(&g, 2);
        let t1 = 1e-3;
        let mut y = y0.clone();
        self_similar_state(&y0, 2.47068, g.kappa, t1, &mut y);
        assert!((y.c - 2.47068e-3).abs() < 1e-15);
        let a0 = 0.5 - g.v0 * t1 - 0.5 * g.kappa * t1 * t1;
        assert!((y.a[0] - a0).abs() < 1e-15);
        assert!((y.a_dot[0] - (-g.v0 - g.kappa * t1)).abs() < 1e-15);
    }
}

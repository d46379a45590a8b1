//! The start of a run: the initial state of model.md 1.5 and the self-similar first step of
//! model.md 2.10 (c = lambda t, the plate at its initial velocity but for gravity).

use super::step::State;
use crate::dynamics::Rates;
use crate::fluid::self_similar::SelfSimilar;
use crate::params::Groups;
use nalgebra::DVector;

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

/// The rates at t = 0: no force, c_dot = lambda, and gravity's a_ddot_0 = -kappa.
pub fn initial_rates(lambda: f64, groups: &Groups, n: usize) -> Rates {
    let mut f = Rates::zeros(n);
    f.c_dot = lambda;
    f.a_ddot[0] = -groups.kappa;
    f
}

/// The self-similar solution, or NaNs (reported as a failure by the caller) if (11) has no
/// root for this v0.
pub fn self_similar(groups: &Groups) -> SelfSimilar {
    SelfSimilar::solve(groups.v0).unwrap_or(SelfSimilar {
        lambda: f64::NAN,
        a_s: f64::NAN,
        b_s: f64::NAN,
    })
}

/// The state at t1 after the self-similar stage from y0 (model.md 2.10): c = lambda t1, the
/// initial velocity kept, with gravity's O(t1^2) change of a_0.
pub fn self_similar_step(y0: &State, lambda: f64, groups: &Groups, t1: f64) -> State {
    let kappa = groups.kappa;
    let mut y = State {
        t: t1,
        c: lambda * t1,
        a: y0.a.clone(),
        a_dot: y0.a_dot.clone(),
    };
    y.a.axpy(t1, &y0.a_dot, 1.0);
    y.a[0] -= 0.5 * kappa * t1 * t1;
    y.a_dot[0] -= kappa * t1;
    y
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
    fn self_similar_step_is_free_fall_at_the_initial_speed() {
        let g = crate::params::Case::paper().groups();
        let y0 = initial_state(&g, 2);
        let t1 = 1e-3;
        let y = self_similar_step(&y0, 2.47068, &g, t1);
        assert!((y.c - 2.47068e-3).abs() < 1e-15);
        let a0 = 0.5 - g.v0 * t1 - 0.5 * g.kappa * t1 * t1;
        assert!((y.a[0] - a0).abs() < 1e-15);
        assert!((y.a_dot[0] - (-g.v0 - g.kappa * t1)).abs() < 1e-15);
    }
}

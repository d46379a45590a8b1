//! One modified-Euler (Heun) step on a [`State`], [P] section 3; model.md 3.2: the step size,
//! the predictor y* = y_n + h f_n and the corrector y_{n+1} = y_n + h (f_n + f*) / 2, with
//! y = (c, a, a_dot) and f = (c_dot, a_dot, a_ddot) from [`System::evaluate`].

use crate::dynamics::{EvalError, Rates, System, Workspace};
use crate::fluid::wake::Wake;
use crate::numerics::Numerics;
use nalgebra::DVector;

/// The state y = (c, a, a_dot) at time t: wetted length, modal amplitudes and velocities.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub t: f64,
    pub c: f64,
    pub a: DVector<f64>,
    pub a_dot: DVector<f64>,
}

/// The step from y with rates f: the nominal `dt`, cut to end at t_max, shortened so that c
/// moves by at most `max_dc` (the contact point's rapid advance near the end), and so that c
/// cannot more than halve on the way out of the water.
pub fn step_size(numerics: &Numerics, dt: f64, y: &State, f: &Rates) -> f64 {
    let mut h = dt.min(numerics.t_max - y.t);
    let rate = f.c_dot.abs();
    if rate * h > numerics.max_dc {
        h = numerics.max_dc / rate;
    }
    if f.c_dot < 0.0 {
        h = h.min(0.5 * y.c / rate);
    }
    h
}

/// Predictor: `out` = y + h f (explicit Euler).
pub fn predict(y: &State, f: &Rates, h: f64, out: &mut State) {
    out.t = y.t + h;
    out.c = y.c + h * f.c_dot;
    out.a.copy_from(&y.a);
    out.a.axpy(h, &y.a_dot, 1.0);
    out.a_dot.copy_from(&y.a_dot);
    out.a_dot.axpy(h, &f.a_ddot, 1.0);
}

/// Corrector: `out` = y + h (f(y) + f(y*)) / 2 (the trapezoidal average of the slopes).
pub fn correct(y: &State, f: &Rates, y_star: &State, f_star: &Rates, h: f64, out: &mut State) {
    out.t = y_star.t;
    out.c = y.c + 0.5 * h * (f.c_dot + f_star.c_dot);
    out.a.copy_from(&y.a);
    out.a.axpy(0.5 * h, &y.a_dot, 1.0);
    out.a.axpy(0.5 * h, &y_star.a_dot, 1.0);
    out.a_dot.copy_from(&y.a_dot);
    out.a_dot.axpy(0.5 * h, &f.a_ddot, 1.0);
    out.a_dot.axpy(0.5 * h, &f_star.a_ddot, 1.0);
}

/// The rates at y with the frozen `wake`; the open cell [wake end, y.t] is solved into
/// `out.g1_open`, `out.g2_open`.
pub fn evaluate_at(
    sys: &System,
    y: &State,
    wake: &Wake,
    ws: &mut Workspace,
    out: &mut Rates,
) -> Result<(), EvalError> {
    sys.evaluate(y.t, y.c, &y.a, &y.a_dot, wake, ws, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(t: f64, c: f64) -> State {
        State {
            t,
            c,
            a: DVector::from_vec(vec![0.5, 0.25]),
            a_dot: DVector::from_vec(vec![-1.0, 0.0]),
        }
    }

    fn rates(c_dot: f64) -> Rates {
        let mut f = Rates::zeros(2);
        f.c_dot = c_dot;
        f.a_ddot[0] = 2.0;
        f
    }

    #[test]
    fn step_is_cut_by_max_dc_and_on_the_way_out() {
        let num = Numerics::default();
        let y = state(0.1, 0.2);
        // c_dot = 1: nominal step (1e-3 * 1 < max_dc = 0.01).
        assert!((step_size(&num, 1e-3, &y, &rates(1.0)) - 1e-3).abs() < 1e-18);
        // c_dot = 100: c may move by max_dc only.
        assert!((step_size(&num, 1e-3, &y, &rates(100.0)) - 1e-4).abs() < 1e-18);
        // Leaving the water: c may at most halve, h <= c / (2 |c_dot|).
        let y = state(0.1, 1e-3);
        assert!((step_size(&num, 1e-3, &y, &rates(-5.0)) - 1e-4).abs() < 1e-18);
        // The last step ends on t_max.
        let y = state(num.t_max - 2e-4, 0.5);
        assert!((step_size(&num, 1e-3, &y, &rates(0.0)) - 2e-4).abs() < 1e-12);
    }

    #[test]
    fn heun_is_exact_for_constant_acceleration() {
        // a_ddot constant: Euler's a_dot is exact; the corrector's a is the exact parabola.
        let (y, f) = (state(0.0, 0.1), rates(1.0));
        let h = 0.01;
        let mut y_star = y.clone();
        predict(&y, &f, h, &mut y_star);
        let mut y_new = y.clone();
        correct(&y, &f, &y_star, &f, h, &mut y_new);
        let exact_a0 = 0.5 - h + 0.5 * 2.0 * h * h;
        assert!((y_new.a[0] - exact_a0).abs() < 1e-15);
        assert!((y_new.a_dot[0] - (-1.0 + 2.0 * h)).abs() < 1e-15);
        assert!((y_new.c - 0.11).abs() < 1e-15);
    }
}

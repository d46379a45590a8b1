use super::*;
use crate::solver::adams::Stencil;

/// A point of the free oscillator mu a'' + k a = 0 (one elastic mode beside two rigid
/// ones), tau = 1, with its exact derivatives.
fn point(t: f64, k: &[f64], mu: f64, w: f64) -> Point {
    let mut p = Point::new(3);
    p.y.t = t;
    p.y.c = 0.5;
    p.tau = 1.0;
    p.y.a[2] = (w * t).cos();
    p.y.a_dot[2] = -w * (w * t).sin();
    // Rigid modes in free flight under a constant acceleration -1.
    p.y.a[0] = 1.0 - 0.5 * t * t;
    p.y.a_dot[0] = -t;
    p.dv[0] = -1.0;
    p.dv[2] = -k[2] / mu * p.y.a[2];
    p.sp.mass.fill_diagonal(mu);
    p
}

#[test]
fn free_oscillation_is_propagated_exactly_at_any_omega_h() {
    // omega sigma = 40: far beyond any explicit method's stability, the phase is exact.
    let mu = 0.2;
    let w = 400.0;
    let k = [0.0, 0.0, mu * w * w];
    let mut int = Integrator::new(&k);
    let (pm, p0) = (point(0.0, &k, mu, w), point(0.1, &k, mu, w));
    assert!(int.start(&p0));
    let sigma = 0.1;
    let mut st = Point::new(3);
    int.predict(&p0, &pm, None, sigma, 0.1, &mut st)
        .expect("attempt");
    let exact = point(0.2, &k, mu, w);
    assert!((st.y.t - 0.2).abs() < 1e-15);
    for (x, e) in [(st.y.a[2], exact.y.a[2]), (st.y.a[0], exact.y.a[0])] {
        assert!((x - e).abs() < 1e-12, "predictor {x} vs {e}");
    }
    // The corrector with the exact forcing at the predicted point: exact too, and the
    // error estimate vanishes.
    let st = exact.clone();
    let mut out = Point::new(3);
    int.correct(&p0, &st, sigma, &mut out);
    assert!((out.y.a[2] - exact.y.a[2]).abs() < 1e-12);
    assert!((out.y.a_dot[2] - exact.y.a_dot[2]).abs() < 1e-9 * w);
    assert!(int.ea.amax() < 1e-12 && (int.stencil().milne() - 1.0 / 6.0).abs() < 1e-15);
}

#[test]
fn a_rigid_plate_needs_no_decomposition_and_falls_freely() {
    // K = 0: the transforms are copies. Free flight under the constant acceleration -1 of
    // mode 0 is quadratic in t, which AB2 and the trapezoid integrate exactly (round-off,
    // 1e-15), predictor and corrector alike, with a step twice the last (r = 2).
    let k = [0.0, 0.0, 0.0];
    let mut int = Integrator::new(&k);
    let rest = |t: f64| {
        let mut p = point(t, &k, 0.2, 1.0);
        p.y.a[2] = 0.0;
        p.y.a_dot[2] = 0.0;
        p.dv[2] = 0.0;
        p
    };
    let (pm, p0) = (rest(0.0), rest(0.1));
    assert!(int.start(&p0));
    let mut st = Point::new(3);
    int.predict(&p0, &pm, None, 0.2, 0.1, &mut st)
        .expect("attempt");
    let exact = rest(0.3);
    assert!((st.y.a[0] - exact.y.a[0]).abs() < 1e-15);
    assert!((st.y.a_dot[0] - exact.y.a_dot[0]).abs() < 1e-15);
    let mut out = Point::new(3);
    int.correct(&p0, &exact, 0.2, &mut out);
    assert!((out.y.a[0] - exact.y.a[0]).abs() < 1e-15);
    assert!((out.y.a_dot[0] - exact.y.a_dot[0]).abs() < 1e-15);
    assert!(out.y.a[2].abs() <= 0.0 && int.ea.amax() < 1e-15);
}

#[test]
fn third_order_integrates_a_quartic_fall_exactly() {
    // K = 0, mode 0 under the acceleration -1 + 6 t^2: a quartic in t, which the quadratic
    // forcing of the third-order pair integrates exactly, predictor and corrector, over
    // unequal steps (0.1, 0.2, then 0.15); the line of the second-order pair does not (its
    // error is ~1e-3 here). Round-off: 1e-15.
    let k = [0.0, 0.0, 0.0];
    let fall = |t: f64| {
        let mut p = point(t, &k, 0.2, 1.0);
        (p.y.a[2], p.y.a_dot[2], p.dv[2]) = (0.0, 0.0, 0.0);
        p.y.a[0] = 1.0 - 0.5 * t * t + 0.5 * t.powi(4);
        p.y.a_dot[0] = -t + 2.0 * t.powi(3);
        p.dv[0] = -1.0 + 6.0 * t * t;
        p
    };
    let (pmm, pm, p0) = (fall(0.0), fall(0.1), fall(0.3));
    let exact = fall(0.45);
    for (third, bound) in [(true, 1e-15), (false, 1e-5)] {
        let mut int = Integrator::new(&k);
        assert!(int.start(&p0));
        let back = third.then_some((&pmm, 0.1));
        let mut st = Point::new(3);
        int.predict(&p0, &pm, back, 0.15, 0.2, &mut st)
            .expect("attempt");
        let e_pred = (st.y.a[0] - exact.y.a[0]).abs();
        let mut out = Point::new(3);
        int.correct(&p0, &exact, 0.15, &mut out);
        let e_corr = (out.y.a[0] - exact.y.a[0]).abs() + (out.y.a_dot[0] - exact.y.a_dot[0]).abs();
        if third {
            assert!(e_pred < bound && e_corr < bound, "{e_pred} {e_corr}");
            assert!(
                (int.stencil().milne() - Stencil::new(0.15, 0.2, Some(0.1)).milne()).abs() < 1e-16
            );
        } else {
            assert!(
                e_pred > bound,
                "the line is exact only for a quadratic: {e_pred}"
            );
        }
    }
}

#[test]
fn a_vibrating_mode_under_a_quadratic_load_is_propagated_exactly() {
    // One elastic mode, mu a'' + k a = g(t) with g quadratic (the phi_3 and phi_4 terms of
    // propagate): a = a_p + cos(w t) + 0.3 sin(w t), a_p the quadratic particular solution.
    // w = 40 turns the mode by 6 rad over the step of 0.15 (below QUADRATIC_THETA), where no
    // polynomial in t comes near the cosine; the third-order pair, fed exact points, is exact
    // to round-off (1e-12 of the amplitude, as the free oscillation's test).
    let (mu, w) = (0.2, 40.0);
    let k = [0.0, 0.0, mu * w * w];
    let (g0, g1, g2) = (3.0, -20.0, 50.0);
    let w2 = w * w;
    let vib = |t: f64| {
        let mut p = point(t, &k, mu, w);
        let (c2, c1) = (g2 / mu / w2, g1 / mu / w2);
        let c0 = (g0 / mu - 2.0 * c2) / w2;
        let (s, c) = (w * t).sin_cos();
        p.y.a[2] = c0 + c1 * t + c2 * t * t + c + 0.3 * s;
        p.y.a_dot[2] = c1 + 2.0 * c2 * t - w * s + 0.3 * w * c;
        let load = g0 + g1 * t + g2 * t * t;
        p.dv[2] = (load - k[2] * p.y.a[2]) / mu;
        p
    };
    let (pmm, pm, p0, exact) = (vib(0.0), vib(0.1), vib(0.3), vib(0.45));
    let mut int = Integrator::new(&k);
    assert!(int.start(&p0));
    let mut st = Point::new(3);
    int.predict(&p0, &pm, Some((&pmm, 0.1)), 0.15, 0.2, &mut st)
        .expect("attempt");
    assert!((st.y.a[2] - exact.y.a[2]).abs() < 1e-12, "{}", st.y.a[2]);
    assert!((st.y.a_dot[2] - exact.y.a_dot[2]).abs() < 1e-12 * w);
    let mut out = Point::new(3);
    int.correct(&p0, &exact, 0.15, &mut out);
    assert!((out.y.a[2] - exact.y.a[2]).abs() < 1e-12);
    assert!((out.y.a_dot[2] - exact.y.a_dot[2]).abs() < 1e-12 * w);
}

/// The damped free vibration mu a'' + c a' + k a = 0 of one elastic mode, c = 2 zeta mu w
/// (model-bv-retreat.md R6), from a(0) = 1, a'(0) = 0: (a, a') at t.
fn damped(t: f64, zeta: f64, w: f64) -> (f64, f64) {
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let (s, c) = (wd * t).sin_cos();
    let e = (-zeta * w * t).exp();
    let a = e * (c + zeta * w / wd * s);
    (a, -e * w * w / wd * s)
}

/// A point of the damped oscillator whose state is (a, a') and dv = -(c a' + k a) / mu, the
/// damping a forcing as the solver evaluates it (`params::damp` in r0).
fn damped_point(t: f64, (a, v): (f64, f64), k: f64, mu: f64, c: f64) -> Point {
    let mut p = Point::new(3);
    (p.y.t, p.y.c, p.tau) = (t, 0.5, 1.0);
    (p.y.a[2], p.y.a_dot[2]) = (a, v);
    p.dv[2] = -(c * v + k * a) / mu;
    p.sp.mass.fill_diagonal(mu);
    p
}

/// The relative error at t = 3 periods of the damped vibration stepped at omega sigma = `ws`
/// by the pair's predictor, evaluation, corrector, evaluation (the solver's loop).
fn damped_error(zeta: f64, ws: f64) -> (f64, f64) {
    let (mu, w) = (0.2, 50.0);
    let (k, c) = (mu * w * w, 2.0 * zeta * mu * w);
    let sigma = ws / w;
    let stiffness = [0.0, 0.0, k];
    let mut int = Integrator::new(&stiffness);
    let at = |t: f64| damped_point(t, damped(t, zeta, w), k, mu, c);
    let (mut pmm, mut pm, mut p0) = (at(-2.0 * sigma), at(-sigma), at(0.0));
    assert!(int.start(&p0));
    let steps = (3.0 * std::f64::consts::TAU / ws).round() as usize;
    let (mut st, mut out) = (Point::new(3), Point::new(3));
    for _ in 0..steps {
        int.predict(&p0, &pm, Some((&pmm, sigma)), sigma, sigma, &mut st)
            .expect("attempt");
        st = damped_point(st.y.t, (st.y.a[2], st.y.a_dot[2]), k, mu, c);
        int.correct(&p0, &st, sigma, &mut out);
        let next = damped_point(out.y.t, (out.y.a[2], out.y.a_dot[2]), k, mu, c);
        int.accept();
        (pmm, pm, p0) = (pm, p0, next);
    }
    let t = p0.y.t;
    let (a, v) = damped(t, zeta, w);
    // The error against the size of the state (a, a'/w), which has decayed by exp(-zeta w t).
    let size = (a * a + v * v / (w * w)).sqrt();
    let err = ((p0.y.a[2] - a).powi(2) + ((p0.y.a_dot[2] - v) / w).powi(2)).sqrt();
    (err / size, (-zeta * w * t).exp())
}

#[test]
fn a_damped_free_vibration_decays_like_exp_minus_zeta_omega_t() {
    // Three periods at zeta 5 %: the amplitude falls to exp(-zeta w t) = exp(-0.94) (the
    // envelope; the closed form adds the damped frequency w sqrt(1 - zeta^2)). The damping is
    // forcing of the third-order pair: its local error per step is the corrector's constant
    // 1/24 times sigma^4 times the third derivative of -2 zeta w p, 2 zeta w^4 sigma^4 |p| / 24,
    // so over 3 periods (w t = 6 pi, w t / (w sigma) steps) the relative error is at most
    // zeta (w sigma)^3 w t / 12: 5e-4 at w sigma = 0.2.
    let zeta = 0.05;
    for ws in [0.2, 0.1] {
        let (rel, envelope) = damped_error(zeta, ws);
        let bound = zeta * ws.powi(3) * 6.0 * std::f64::consts::PI / 12.0;
        assert!(
            rel <= bound,
            "w sigma {ws}: error {rel:e} of the state, bound {bound:e}"
        );
        // Three periods to within half a step (w t = 6 pi +- w sigma / 2): the envelope
        // exp(-6 pi zeta) to within a factor exp(+-zeta w sigma / 2).
        let ratio = envelope / (-0.3 * std::f64::consts::PI).exp();
        assert!((ratio.ln()).abs() <= 0.5 * zeta * ws, "{ratio}");
    }
    // Third order: halving the step divides the error by about 8 (at least 6).
    let (coarse, fine) = (damped_error(zeta, 0.2).0, damped_error(zeta, 0.1).0);
    assert!(coarse / fine > 6.0, "{coarse:e} / {fine:e}");
    // Undamped, the pair is exact (the oscillator's propagation): round-off.
    assert!(damped_error(0.0, 0.2).0 < 1e-10);
}

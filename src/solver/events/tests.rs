//! Unit tests of the event functions.

use super::*;
use nalgebra::DVector;

fn state(c: f64, a1: f64) -> State {
    State {
        t: 0.3,
        c,
        a: DVector::from_vec(vec![0.1, a1]),
        a_dot: DVector::zeros(2),
    }
}

fn rates(c_dot: f64, bracket: f64) -> Rates {
    let mut f = Rates::zeros(2);
    f.c_dot = c_dot;
    f.bracket = bracket;
    f
}

fn close(x: f64, y: f64) -> bool {
    (x - y).abs() < 1e-12
}

#[test]
fn no_sign_change_no_event() {
    let n = Numerics::default();
    let e = first_event(
        &n,
        &state(0.5, 0.1),
        &rates(1.0, 1.0),
        &state(0.51, 0.09),
        &rates(1.2, 0.9),
    );
    assert_eq!(e, None);
}

#[test]
fn the_earliest_crossing_wins_with_its_fraction() {
    let n = Numerics::default();
    // c crosses 1 at 3/4 of the step, a_1 crosses 0 at 1/4: zero angle first.
    let e = first_event(
        &n,
        &state(0.97, 0.01),
        &rates(3.0, 1.0),
        &state(1.01, -0.03),
        &rates(3.0, 1.0),
    );
    let (class, x) = e.expect("an event");
    assert_eq!(class, Termination::ZeroAngle);
    assert!(close(x, 0.25));
    // 1 + c_dot from 0.5 to -1.5: reversal at 1/4 of the step.
    let e = first_event(
        &n,
        &state(0.3, 0.1),
        &rates(-0.5, 1.0),
        &state(0.29, 0.1),
        &rates(-2.5, 1.0),
    );
    let (class, x) = e.expect("an event");
    assert_eq!(class, Termination::ContactReversal);
    assert!(close(x, 0.25));
}

#[test]
fn a_bracket_through_zero_is_a_wetting_jump_whatever_else_changed() {
    // model.md 2.6 (ii): the bracket falls through zero; the corrected state (computed from
    // the singular c_dot) also shows a reversal, which must not count.
    let n = Numerics::default();
    let e = first_event(
        &n,
        &state(0.6, 0.1),
        &rates(5.0, 0.2),
        &state(0.62, 0.1),
        &rates(-3.0, -0.6),
    );
    let (class, x) = e.expect("an event");
    assert_eq!(class, Termination::WettingJump);
    assert!(close(x, 0.25));
}

#[test]
fn a_runaway_contact_point_is_a_jump_only_if_it_lands_on_the_plate() {
    let n = Numerics::default();
    // 1/(1 + c_dot) from 1/100 to 1/400 while c goes 0.5 -> 0.501: c* ~ 0.5013 < 1.
    let (y0, y1) = (state(0.5, 0.1), state(0.501, 0.1));
    let e = first_event(&n, &y0, &rates(99.0, 1.0), &y1, &rates(399.0, 1.0));
    let (class, x) = e.expect("an event");
    assert_eq!(class, Termination::WettingJump);
    // Linear in 1/(1 + c_dot): 1/100 - 1/200 over 1/100 - 1/400 = 2/3.
    assert!(close(x, 2.0 / 3.0));
    // The same speeds close to the leading edge: c* beyond 1, the run goes on.
    let (y0, y1) = (state(0.95, 0.1), state(0.99, 0.1));
    assert_eq!(
        first_event(&n, &y0, &rates(99.0, 1.0), &y1, &rates(399.0, 1.0)),
        None
    );
}

#[test]
fn wetting_point_extrapolates_the_inverse_speed_to_zero() {
    // 1/s falls linearly in c: 1/10 at c = 0.5, 1/20 at c = 0.6 -> zero at c = 0.7.
    assert!(close(wetting_point(0.5, 10.0, 0.6, 20.0), 0.7));
    // Not approaching a jump (speed falling): the last c.
    assert!(close(wetting_point(0.5, 20.0, 0.6, 10.0), 0.6));
}

#[test]
fn failure_prints_what_and_when() {
    let f = Failure {
        t: 0.123456789,
        c: 0.4,
        kind: FailureKind::StepBound(40000),
    };
    assert_eq!(f.to_string(), "step bound 40000 reached at t = 0.123457");
    let f = Failure {
        t: 0.5,
        c: 0.4,
        kind: FailureKind::Evaluation {
            stage: Stage::Predictor,
            error: EvalError::MassNotPositive,
        },
    };
    assert_eq!(
        f.to_string(),
        "predictor: mass matrix not positive definite at t = 0.500000"
    );
}

#[test]
fn corrected_length_classifies_exit_and_overshoot() {
    let n = Numerics::default();
    let f = rates(-1.0, 1.0);
    // c from 2e-4 to 0: crosses c_exit = 1e-4 half-way.
    let e = corrected_length(&n, 1.1, &state(2e-4, 0.1), &state(0.0, 0.1), &f, 1e-3).expect("exit");
    assert_eq!(e.class, Termination::Exit);
    assert!(close(e.t_end, 0.3 + 0.5e-3));
    // Past the table's end with a moderate speed: fully wetted where c = 1.
    let e = corrected_length(&n, 1.1, &state(0.9, 0.1), &state(1.2, 0.1), &f, 1e-3)
        .expect("past the end");
    assert_eq!(e.class, Termination::FullyWetted);
    assert!(close(e.t_end, 0.3 + 1e-3 / 3.0));
    let y = state(f64::NAN, 0.1);
    let e = corrected_length(&n, 1.1, &state(0.5, 0.1), &y, &f, 1e-3).expect("failed");
    assert_eq!(e.class, Termination::Failed);
}

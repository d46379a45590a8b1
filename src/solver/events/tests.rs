//! Unit tests of the event functions.

use super::*;

fn point(t: f64, c: f64, a1: f64, h: f64, bracket: f64) -> Point {
    let mut p = Point::new(2);
    p.y.t = t;
    p.y.c = c;
    p.y.a[1] = a1;
    p.sp.h = h;
    p.sp.bracket = bracket;
    p
}

#[test]
fn no_sign_change_no_event() {
    let p0 = point(0.3, 0.5, 0.1, -1.0, 1.0);
    let p1 = point(0.31, 0.51, 0.09, -1.2, 0.9);
    let (g0, g1) = (
        functions(&p0, true, 3.0, 0.51),
        functions(&p1, true, 3.0, 0.51),
    );
    assert_eq!(earliest(&g0, &g1), None);
}

#[test]
fn the_earliest_crossing_by_interpolation_wins() {
    // c crosses 1 at 3/4 of the step, a_1 crosses 0 at 1/4: zero angle first.
    let p0 = point(0.3, 0.97, 0.01, -1.0, 1.0);
    let p1 = point(0.31, 1.01, -0.03, -1.0, 1.0);
    let (g0, g1) = (
        functions(&p0, true, 3.0, 1.0),
        functions(&p1, true, 3.0, 1.0),
    );
    assert!(crossed(&g0, &g1, 0) && crossed(&g0, &g1, 1));
    assert_eq!(
        EVENTS[earliest(&g0, &g1).expect("event")],
        Termination::ZeroAngle
    );
}

#[test]
fn reversal_jump_and_exit_are_sign_changes_of_their_functions() {
    // H through 0 with B > 0: 1 + c_dot = -H/B through 0 (contact reversal).
    let (p0, p1) = (
        point(0.3, 0.3, 0.1, -0.5, 1.0),
        point(0.31, 0.3, 0.1, 0.2, 1.0),
    );
    let (g0, g1) = (
        functions(&p0, true, 3.0, 0.4),
        functions(&p1, true, 3.0, 0.4),
    );
    assert_eq!(
        EVENTS[earliest(&g0, &g1).unwrap()],
        Termination::ContactReversal
    );
    // B through 0 (the jump), H < 0 throughout.
    let (p0, p1) = (
        point(0.3, 0.6, 0.1, -1.0, 0.1),
        point(0.3, 0.61, 0.1, -1.0, -0.05),
    );
    let (g0, g1) = (
        functions(&p0, true, 3.0, 0.6),
        functions(&p1, true, 3.0, 0.6),
    );
    assert_eq!(
        EVENTS[earliest(&g0, &g1).unwrap()],
        Termination::WettingJump
    );
    // c falls below 1e-3 of its largest value 0.4 (exit), whatever its absolute size.
    let (p0, p1) = (
        point(0.5, 5e-4, 0.1, -1.0, 1.0),
        point(0.5, 3e-4, 0.1, -1.0, 1.0),
    );
    let (g0, g1) = (
        functions(&p0, true, 3.0, 0.4),
        functions(&p1, true, 3.0, 0.4),
    );
    assert_eq!(EVENTS[earliest(&g0, &g1).unwrap()], Termination::Exit);
    // A point without evaluation never crosses the evaluated events.
    let g1 = functions(&point(0.31, 0.3, 0.1, 0.2, -1.0), false, 3.0, 0.4);
    let g0 = functions(&point(0.3, 0.3, 0.1, -0.5, 1.0), true, 3.0, 0.4);
    assert_eq!(earliest(&g0, &g1), None);
}

#[test]
fn a_failure_ends_the_run_at_its_time() {
    let e = Ending::failed(FailureKind::StepUnderflow, 0.123, 0.4);
    assert_eq!(e.class, Termination::Failed);
    assert!((e.t_end - 0.123).abs() < 1e-15);
    assert_eq!(
        e.failure.expect("failure").to_string(),
        "step size underflow at t = 0.123000"
    );
}

/// A rear-point law's event (here the Brillouin-Villat reversal, slot 6) is a sign change of
/// the function it wrote into `Rear::events`, named by the law's class list; the trailing
/// edge's NaN never crosses.
#[test]
fn a_law_event_is_a_sign_change_of_its_function() {
    let law = [Termination::RearReversal];
    let (mut p0, mut p1) = (
        point(0.3, 0.5, 0.1, -1.0, 1.0),
        point(0.31, 0.51, 0.09, -1.2, 0.9),
    );
    (p0.rear.events, p1.rear.events) = ([-0.2], [0.1]);
    let (g0, g1) = (
        functions(&p0, true, 3.0, 0.51),
        functions(&p1, true, 3.0, 0.51),
    );
    let i = earliest(&g0, &g1).expect("the law's event");
    assert_eq!((i, class(i, &law)), (6, Termination::RearReversal));
    p1.rear.events = [f64::NAN];
    assert_eq!(earliest(&g0, &functions(&p1, true, 3.0, 0.51)), None);
}

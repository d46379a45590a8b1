//! The time loop does not allocate: the number of heap allocations of a run does not grow with
//! the number of steps (everything is reserved before the loop).

use plate_impact::{solve, Case, Model, Numerics, Record};
mod counting;

use counting::allocated;

fn allocations(t_max: f64, record: Record, damping_ratio: f64) -> (usize, usize) {
    let case = Case {
        damping_ratio,
        ..Case::paper()
    };
    let num = Numerics {
        t_max,
        ..Numerics::default()
    };
    let model = Model::new(7, &num).expect("valid model");
    let before = allocated();
    let s = solve(case.groups(), &model, &num, record);
    (allocated() - before, s.steps)
}

#[test]
fn allocations_do_not_grow_with_steps() {
    // Undamped and with the structural damping (issue 26), whose coefficients are set up once.
    for (record, zeta) in [
        (Record::Regime, 0.0),
        (Record::Full, 0.0),
        (Record::Regime, 0.02),
        (Record::Full, 0.02),
    ] {
        let (a1, s1) = allocations(0.1, record, zeta);
        let (a2, s2) = allocations(0.4, record, zeta);
        // Many more steps in the longer run (2.9 times with the damping, which smooths the ringing).
        assert!(s2 > 2 * s1, "{s1} vs {s2} steps");
        // Exactly equal: the same buffers are reserved up front whatever the run's length.
        // The counter sees the set-up's buffers (it is the global allocator of this binary).
        assert!(a1 > 0, "no allocation counted");
        assert_eq!(
            a1, a2,
            "{record:?}, zeta {zeta}: {a1} allocations for {s1} steps, {a2} for {s2}"
        );
    }
}

//! The time loop of the separation variant (issue 13) does not allocate either: a rigid run with
//! the Brillouin-Villat point makes as many heap allocations to t = 0.15 as to 0.45 (both past
//! the separation at t = 0.1008, so the root search runs in both), the patch table built before.

use plate_impact::{solve_with, Case, Model, Numerics, Record, Separation};
mod counting;

use counting::allocated;

fn allocations(model: &Model, t_max: f64, record: Record) -> (usize, usize) {
    let case = Case {
        modes: 2,
        ..Case::paper()
    };
    let num = Numerics {
        t_max,
        ..Numerics::default()
    };
    let before = allocated();
    let s = solve_with(
        case.groups(),
        Separation::BrillouinVillat,
        model,
        &num,
        record,
    );
    (allocated() - before, s.steps)
}

#[test]
fn separation_loop_allocations_do_not_grow_with_steps() {
    let model = Model::new(2, &Numerics::default()).expect("valid model");
    model.patch_table();
    for record in [Record::Regime, Record::Full] {
        let (a1, s1) = allocations(&model, 0.15, record);
        let (a2, s2) = allocations(&model, 0.45, record);
        assert!(s2 > s1 + 100, "{s1} vs {s2} steps");
        // Exactly equal: the same buffers are reserved up front whatever the run's length.
        // The counter sees the set-up's buffers (it is the global allocator of this binary).
        assert!(a1 > 0, "no allocation counted");
        assert_eq!(
            a1, a2,
            "{record:?}: {a1} allocations for {s1} steps, {a2} for {s2}"
        );
    }
}

/// The damped elastic variant (issue 26): past the separation at 0.146 to 0.2 and to 0.34 (its
/// reversal at 2 % is at 0.3466), the same allocations.
#[test]
fn damped_elastic_separation_loop_allocations_do_not_grow_with_steps() {
    let num = Numerics::default();
    let model = Model::new(7, &num).expect("valid model");
    model.patch_table();
    let case = Case {
        damping_ratio: 0.02,
        ..Case::paper()
    };
    let run = |t_max: f64, record: Record| {
        let num = Numerics { t_max, ..num };
        let before = allocated();
        let s = solve_with(
            case.groups(),
            Separation::BrillouinVillat,
            &model,
            &num,
            record,
        );
        assert_eq!(s.termination, plate_impact::Termination::TimeLimit);
        (allocated() - before, s.steps)
    };
    for record in [Record::Regime, Record::Full] {
        let ((a1, s1), (a2, s2)) = (run(0.2, record), run(0.34, record));
        assert!(s2 > s1 + 50, "{s1} vs {s2} steps");
        assert_eq!(
            a1, a2,
            "{record:?}: {a1} allocations for {s1} steps, {a2} for {s2}"
        );
    }
}

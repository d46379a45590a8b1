//! `Model::shared`: one build per mode count and numerics in a process (what `simulate`,
//! `analysis::analyse` and Python's `run()` use), the least recently used of
//! `SHARED_MODELS` dropped, and the same answers as a model of one's own. One test in its own
//! binary: the cache is per process, and tests in one binary share it.

use plate_impact::model::SHARED_MODELS;
use plate_impact::{simulate, solve, Case, Model, Numerics, Record};
use std::sync::Arc;

#[test]
fn models_are_built_once_and_shared() {
    let num = Numerics::default();
    let a = Model::shared(2, &num).unwrap();
    let b = Model::shared(2, &num).unwrap();
    assert!(
        Arc::ptr_eq(&a, &b),
        "the same mode count and numerics share one model"
    );
    // Whatever the model reads is part of the key; what it does not read (tolerance) is not.
    let tighter = Numerics {
        tolerance: 1e-7,
        ..num
    };
    assert!(Arc::ptr_eq(&a, &Model::shared(2, &tighter).unwrap()));
    let finer = Numerics {
        pressure_points: 128,
        ..num
    };
    let c = Model::shared(2, &finer).unwrap();
    assert!(!Arc::ptr_eq(&a, &c));
    assert_eq!(c.pressure_grid.len(), 128);
    // Bad input is refused as by Model::new.
    assert_eq!(Model::shared(1, &num).unwrap_err().field, "modes");
    // A shared model gives the bytes of one's own (the paper case, rigid).
    let mut case = Case::paper();
    case.modes = 2;
    let own = Model::new(2, &num).unwrap();
    let x = solve(case.groups(), &own, &num, Record::Summary);
    let y = simulate(&case, &num, Record::Summary).unwrap();
    assert_eq!(x.peak.force.to_bits(), y.peak.force.to_bits());
    assert_eq!(x.t_end.to_bits(), y.t_end.to_bits());
    // Least recently used out: touch `a`, then fill the cache with other keys.
    let _ = Model::shared(2, &num).unwrap();
    for stress_points in 0..SHARED_MODELS {
        let other = Numerics {
            stress_points: 50 + stress_points,
            ..num
        };
        Model::shared(2, &other).unwrap();
    }
    assert!(
        !Arc::ptr_eq(&a, &Model::shared(2, &num).unwrap()),
        "evicted and rebuilt"
    );
}

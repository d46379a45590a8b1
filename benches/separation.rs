//! Speed of the Brillouin-Villat variant (issue 13): the rigid paper case with the free rear
//! point against the same case at the trailing edge, both on a prebuilt model (the patch table
//! built before timing, as a sweep shares it). Target: the variant costs at most 4x the base run
//! (README "Separation" has the measured ratio). BV13's peak 423.7 kN/m is asserted first.

use criterion::{criterion_group, criterion_main, Criterion};
use plate_impact::{solve_with, Case, Model, Numerics, Record, Separation};
use std::hint::black_box;

fn rigid(c: &mut Criterion) {
    let num = Numerics::default();
    let case = Case {
        modes: 2,
        ..Case::paper()
    };
    let model = Model::new(2, &num).expect("valid model");
    model.patch_table();
    let bv = solve_with(
        case.groups(),
        Separation::BrillouinVillat,
        &model,
        &num,
        Record::Summary,
    );
    let peak = bv.peak.force * case.scales().force_n_per_m / 1e3;
    assert!((peak / 423.7 - 1.0).abs() < 1e-3, "not BV13's peak: {peak}");
    let mut group = c.benchmark_group("separation_rigid");
    group.sample_size(20);
    for (label, sep) in [
        ("trailing_edge", Separation::TrailingEdge),
        ("brillouin_villat", Separation::BrillouinVillat),
    ] {
        group.bench_function(label, |b| {
            b.iter(|| solve_with(black_box(case.groups()), sep, &model, &num, Record::Summary))
        });
    }
    group.finish();
}

criterion_group!(benches, rigid);
criterion_main!(benches);

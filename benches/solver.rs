//! Speed of one impact at the default tolerance: the paper's elastic case (peak within 0.1 % of
//! the converged 432.7 kN/m, asserted before timing) and the rigid case (217.7 kN/m). Issue 9's
//! targets, one thread: <= 3 ms elastic, <= 1 ms rigid (README "Speed" has the figures and
//! docs/numerics.md "Cost" where the time goes).

use criterion::{criterion_group, criterion_main, Criterion};
use plate_impact::{solve, Case, Model, Numerics, Record};
use std::hint::black_box;

fn paper(c: &mut Criterion) {
    let num = Numerics::default();
    let mut group = c.benchmark_group("paper_case");
    group.sample_size(20);
    for modes in [7usize, 2] {
        let mut case = Case::paper();
        case.modes = modes;
        let model = Model::new(modes, &num).expect("valid model");
        let s = solve(case.groups(), &model, &num, Record::Summary);
        let peak = s.peak.force * case.scales().force_n_per_m / 1e3;
        let want = if modes == 7 { 432.7 } else { 217.7 };
        assert!((peak / want - 1.0).abs() < 1e-3, "not converged: {peak}");
        let label = if modes == 2 { "rigid" } else { "elastic" };
        group.bench_function(format!("{label}_solve_prebuilt_model"), |b| {
            b.iter(|| solve(black_box(case.groups()), &model, &num, Record::Summary))
        });
        group.bench_function(format!("{label}_from_scratch"), |b| {
            b.iter(|| {
                let model = Model::new(modes, &num).expect("valid model");
                solve(black_box(case.groups()), &model, &num, Record::Summary)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, paper);
criterion_main!(benches);

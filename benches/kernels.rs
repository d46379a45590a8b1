//! The building blocks of one evaluation and one run, old against new (issue 9):
//! modal table evaluation (global degree 30 + 1.05 lambda_max against piecewise degree 14),
//! wake sums (cell differences with f64::ln against by-parts with ln_fast), bulk energy
//! (2048 x 96 against the default 256 x 64), and the model build.
//! `cargo bench --bench kernels`

use criterion::{criterion_group, criterion_main, Criterion};
use plate_impact::fluid::energy::{bulk_energy, EnergyResolution};
use plate_impact::fluid::modal::{ModalTable, Part};
use plate_impact::fluid::wake::Wake;
use plate_impact::{solve, Case, Model, Numerics, Record};
use std::hint::black_box;

fn kernels(c: &mut Criterion) {
    let num = Numerics::default();
    let mut g = c.benchmark_group("kernels");
    g.sample_size(30);
    let model = Model::new(7, &num).expect("valid model");
    let lmax = model.modes.lambda(6);
    let global = ModalTable::build(
        &model.modes,
        &model.rule,
        model.sine_terms,
        1.1,
        30 + (1.05 * lmax).ceil() as usize,
    );
    let mut v_new = model.table.values();
    let mut v_old = global.values();
    for (name, part) in [("dynamics", Part::Dynamics), ("spectral", Part::Spectral)] {
        g.bench_function(format!("table_{name}_piecewise_7modes"), |b| {
            b.iter(|| model.table.eval_into(black_box(0.637), part, &mut v_new))
        });
        g.bench_function(format!("table_{name}_global_7modes"), |b| {
            b.iter(|| global.eval_into(black_box(0.637), part, &mut v_old))
        });
    }
    for cells in [400usize, 4000] {
        let mut w = Wake::default();
        let mut x = 0.0;
        for i in 0..cells {
            x += 0.48 / cells as f64;
            w.push(x, -3.0 + 1e-3 * i as f64, 0.1);
        }
        let t = w.end() + 1e-3;
        g.bench_function(format!("wake_sums_far_field_{cells}"), |b| {
            b.iter(|| w.sums(black_box(t), black_box(0.8)))
        });
        g.bench_function(format!("wake_sums_exact_by_parts_{cells}"), |b| {
            b.iter(|| w.sums_exact(black_box(t), black_box(0.8)))
        });
        g.bench_function(format!("wake_sums_direct_{cells}"), |b| {
            b.iter(|| w.sums_direct(black_box(t), black_box(0.8)))
        });
    }
    let case = Case::paper();
    let s = solve(case.groups(), &model, &num, Record::Full);
    let h = s.history.unwrap();
    let wake = s.wake.unwrap();
    let i = (0..h.len())
        .rev()
        .find(|&i| h.wake_len[i] == wake.len())
        .unwrap();
    let mut vals = model.table.values();
    model.table.eval_into(h.c[i], Part::Spectral, &mut vals);
    for (name, res) in [
        ("default", EnergyResolution::default()),
        (
            "2048x96",
            EnergyResolution {
                points: 2048,
                wake_points: 96,
            },
        ),
    ] {
        g.bench_function(format!("bulk_energy_{name}"), |b| {
            b.iter(|| bulk_energy(&vals, &wake, h.t[i], h.a_at(i), h.a_dot_at(i), res))
        });
    }
    g.sample_size(10);
    for n in [7usize, 2] {
        g.bench_function(format!("model_new_{n}modes"), |b| {
            b.iter(|| Model::new(black_box(n), &num).expect("valid model"))
        });
    }
    g.finish();
}

criterion_group!(benches, kernels);
criterion_main!(benches);

//! Sweep throughput (runs per second) on 1 and 2 threads, rigid and elastic: a 6 x 8 grid
//! over the paper's Figure 2(a) range, run by the shipped driver (`sweep::driver::execute`, as
//! `plate-impact sweep` runs it: checkpoint, parallel map, JSON and SVG) into a temporary
//! directory. The issue's target: 2 threads at least 1.7x faster than 1.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use plate_impact::sweep::driver::{self, Options, Quiet};
use plate_impact::sweep::spec;

fn plan(modes: usize) -> spec::SweepPlan {
    let text = format!(
        r#"{{"name": "bench", "plate": "paper-steel", "u_m_s": 24.0, "modes": {modes},
        "alpha_deg": {{"from": 2.0, "to": 16.0, "count": 6}},
        "v_m_s": {{"from": 0.5, "to": 10.0, "count": 8}}}}"#
    );
    spec::parse(&text, "bench").unwrap()
}

fn throughput(c: &mut Criterion) {
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    let dir = tempfile::tempdir().unwrap();
    let options = Options {
        out_dir: dir.path().to_path_buf(),
        ..Options::default()
    };
    for modes in [2usize, 7] {
        let p = plan(modes);
        let model = p.model();
        group.throughput(Throughput::Elements(p.grid.len() as u64));
        for threads in [1usize, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let label = if modes == 2 { "rigid" } else { "elastic" };
            group.bench_function(format!("{label}_{threads}_threads"), |b| {
                b.iter(|| {
                    pool.install(|| {
                        driver::execute(
                            &p,
                            &model,
                            &options,
                            (plate_impact::plot::map::figures, &Quiet),
                        )
                        .unwrap()
                    })
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, throughput);
criterion_main!(benches);

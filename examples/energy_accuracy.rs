//! Accuracy of the bulk fluid energy against its resolution, at the end state of the paper's
//! runs (elastic and rigid). `cargo run --release --example energy_accuracy`
use plate_impact::fluid::energy::{bulk_energy, EnergyResolution};
use plate_impact::fluid::modal::Part;
use plate_impact::{solve, Case, Model, Numerics, Record};

fn main() {
    for modes in [7usize, 2] {
        let mut case = Case::paper();
        case.modes = modes;
        let num = Numerics::default();
        let model = Model::new(modes, &num).expect("valid model");
        let s = solve(case.groups(), &model, &num, Record::Full);
        let h = s.history.unwrap();
        let wake = s.wake.unwrap();
        // Last accepted step (its wake ends at its time).
        let i = (0..h.len())
            .rev()
            .find(|&i| h.wake_len[i] == wake.len())
            .unwrap();
        let mut vals = model.table.values();
        model.table.eval_into(h.c[i], Part::Spectral, &mut vals);
        let reference = bulk_energy(
            &vals,
            &wake,
            h.t[i],
            h.a_at(i),
            h.a_dot_at(i),
            EnergyResolution {
                points: 16384,
                wake_points: 384,
            },
        );
        println!(
            "modes {modes}: t {} c {} reference E_f {reference:.12}",
            h.t[i], h.c[i]
        );
        for (p, w) in [
            (256, 64),
            (512, 64),
            (512, 96),
            (1024, 96),
            (2048, 96),
            (512, 48),
            (512, 32),
        ] {
            let t0 = std::time::Instant::now();
            let e = bulk_energy(
                &vals,
                &wake,
                h.t[i],
                h.a_at(i),
                h.a_dot_at(i),
                EnergyResolution {
                    points: p,
                    wake_points: w,
                },
            );
            let us = t0.elapsed().as_secs_f64() * 1e6;
            println!(
                "  points {p:5} wake {w:3}: {e:.12}  err {:.2e}  {us:.0} us",
                e - reference
            );
        }
    }
}

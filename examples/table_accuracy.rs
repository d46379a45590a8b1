//! Accuracy of the Chebyshev modal table against direct quadrature: the global interpolant by
//! degree, and the piecewise interpolant (midpoint-rule sampling) by pieces and degree.
//! `cargo run --release --example table_accuracy`
use plate_impact::fluid::modal::{ModalTable, ModalValues, Part};
use plate_impact::fluid::quadrature::ThetaRule;
use plate_impact::plate::Modes;

fn worst(t: &ModalTable, modes: &Modes, rule: &ThetaRule, nc: usize) -> f64 {
    let mut v = t.values();
    let mut worst: f64 = 0.0;
    for i in 0..60 {
        let c = 0.002 + 1.096 * (i as f64 * 0.618_034).fract();
        t.eval_into(c, Part::All, &mut v);
        let d = ModalValues::direct(modes, rule, nc, c);
        let scale = d.flat().iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let err = v
            .flat()
            .iter()
            .zip(d.flat())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        worst = worst.max(err / scale);
    }
    worst
}

fn main() {
    let rule = ThetaRule::new(128);
    for n in [2usize, 5, 7, 9, 12] {
        let modes = Modes::new(n);
        let lmax = modes.lambda(n - 1);
        let nc = (lmax.ceil() as usize + 16).max(16);
        for extra in [26usize, 30] {
            let deg = extra + (lmax * 1.05).ceil() as usize;
            let t = ModalTable::build(&modes, &rule, nc, 1.1, deg);
            println!(
                "n={n} global deg={deg} worst rel err {:.2e}",
                worst(&t, &modes, &rule, nc)
            );
        }
        for (deg, rho, spec) in [
            (12usize, 0.36f64, 12usize),
            (14, 0.6, 14),
            (14, 0.6, 10),
            (14, 0.6, 9),
            (16, 0.75, 16),
        ] {
            let pieces = ((1.1 * 2.0 * lmax / (4.0 * rho)).ceil() as usize)
                .max(plate_impact::model::TABLE_MIN_PIECES);
            let t0 = std::time::Instant::now();
            let t =
                ModalTable::build_piecewise(&modes, nc, 1.1, pieces, deg).with_spectral_terms(spec);
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            // Every term of every nonzero block (the table before the tail was dropped).
            let full = t.clone().with_tail_tolerance(0.0);
            println!(
                "n={n} pieces={pieces} deg={deg} spectral terms {spec} (rho {rho}) worst rel err {:.2e} (all terms {:.2e})  build {ms:.1} ms",
                worst(&t, &modes, &rule, nc),
                worst(&full, &modes, &rule, nc),
            );
            println!(
                "    terms per entry (tail <= {:.0e} of the group scale): dynamics {:.2}, towing {:.2}, spectral {:.2} (all terms: {:.2}, {:.2}, {:.2}); sine terms {} of {nc}",
                plate_impact::fluid::modal::TAIL_TOL,
                t.mean_terms(Part::Dynamics),
                t.mean_terms(Part::Towing),
                t.mean_terms(Part::Spectral),
                full.mean_terms(Part::Dynamics),
                full.mean_terms(Part::Towing),
                full.mean_terms(Part::Spectral),
                t.sine_extent(),
            );
        }
    }
}

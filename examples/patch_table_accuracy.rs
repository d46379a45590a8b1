//! Accuracy and cost of the patch table (modal integrals on (d, c), separation::table) against
//! direct quadrature (separation::patch::PatchValues::direct), by mode count and degree; and the
//! cost of one evaluation against the base model's table at the same mode count.
//!
//! ```text
//! cargo run --release --example patch_table_accuracy
//! valgrind --tool=callgrind target/release/examples/patch_table_accuracy cost=7   # 1000 evaluations
//! ```
use plate_impact::fluid::modal::{ModalTable, Part as BasePart};
use plate_impact::fluid::quadrature::ThetaRule;
use plate_impact::model::C_HI;
use plate_impact::plate::Modes;
use plate_impact::separation::patch::PatchValues;
use plate_impact::separation::table::{Part, PatchTable};
use std::time::Instant;

/// Worst error of (vectors, matrices, sine coefficients), each relative to the largest entry of
/// its block at that point, over 60 scattered patches 0 <= d < c <= c_hi.
fn worst(table: &PatchTable, modes: &Modes, rule: &ThetaRule, nc: usize) -> [f64; 3] {
    let (mut v, mut ws) = table.values();
    let lay = table.layout;
    let blocks = [
        (0, lay.mat_off(0)),
        (lay.mat_off(0), lay.core_len()),
        (lay.core_len(), lay.len()),
    ];
    let mut w = [0.0f64; 3];
    for i in 0..60 {
        let c = 0.02 + (C_HI - 0.02) * (0.618034 * i as f64).fract();
        let d = c * 0.98 * (0.414214 * i as f64).fract();
        table.eval_into(d, c, Part::All, &mut v, &mut ws);
        let r = PatchValues::direct(modes, rule, nc, d, c);
        for (b, (from, to)) in blocks.iter().enumerate() {
            let scale = r.flat()[*from..*to]
                .iter()
                .fold(1e-300f64, |m, x| m.max(x.abs()));
            for e in *from..*to {
                w[b] = w[b].max((v.flat()[e] - r.flat()[e]).abs() / scale);
            }
        }
    }
    w
}

/// 1000 evaluations of each table (core, or with `spectral` the sine coefficients) at the base
/// degree rule, for instruction counts.
fn cost(n: usize) {
    let (modes, rule) = (Modes::new(n), ThetaRule::new(128));
    let lmax = modes.lambda(n - 1);
    let (nc, degree) = (
        (lmax.ceil() as usize + 16).max(16),
        30 + (1.05 * lmax).ceil() as usize,
    );
    let table = PatchTable::build(&modes, &rule, nc, C_HI, degree);
    let base = ModalTable::build(&modes, &rule, nc, C_HI, degree);
    let ((mut v, mut ws), mut bv) = (table.values(), base.values());
    let mut sink = 0.0;
    let spectral = std::env::args().any(|a| a == "spectral");
    let (parts, bparts) = if spectral {
        ([Part::Spectral], [BasePart::Spectral])
    } else {
        ([Part::Core], [BasePart::Core])
    };
    for part in parts {
        for i in 0..1000 {
            let c = 0.3 + 0.6e-3 * i as f64;
            table.eval_into(0.4 * c, c, part, &mut v, &mut ws);
            sink += v.flat()[0];
        }
    }
    for part in bparts {
        for i in 0..1000 {
            base.eval_into(0.3 + 0.6e-3 * i as f64, part, &mut bv);
            sink += bv.flat()[0];
        }
    }
    println!("{sink}");
}

fn main() {
    if let Some(n) =
        std::env::args().find_map(|a| a.strip_prefix("cost=").map(|v| v.parse().expect("cost=N")))
    {
        return cost(n);
    }
    let rule = ThetaRule::new(128);
    println!("modes  degree  vectors   matrices  spectral  | build s  eval core ns  eval all ns  base core ns  base all ns");
    for n in [2usize, 5, 7, 9, 12] {
        let modes = Modes::new(n);
        let lmax = modes.lambda(n - 1);
        let nc = (lmax.ceil() as usize + 16).max(16);
        for extra in [20usize, 25, 30] {
            let degree = extra + (1.05 * lmax).ceil() as usize;
            let clock = Instant::now();
            let table = PatchTable::build(&modes, &rule, nc, C_HI, degree);
            let build = clock.elapsed().as_secs_f64();
            let w = worst(&table, &modes, &rule, nc);
            let (mut v, mut ws) = table.values();
            let reps = 20_000;
            let time = |part: Part, v: &mut PatchValues, ws: &mut _| {
                let clock = Instant::now();
                for i in 0..reps {
                    let c = 0.3 + 0.6 * (i as f64 / reps as f64);
                    table.eval_into(0.4 * c, c, part, v, ws);
                }
                clock.elapsed().as_secs_f64() / reps as f64 * 1e9
            };
            let (core, all) = (
                time(Part::Core, &mut v, &mut ws),
                time(Part::All, &mut v, &mut ws),
            );
            let base = ModalTable::build(&modes, &rule, nc, C_HI, degree);
            let mut bv = base.values();
            let btime = |part: BasePart, bv: &mut _| {
                let clock = Instant::now();
                for i in 0..reps {
                    base.eval_into(0.3 + 0.6 * (i as f64 / reps as f64), part, bv);
                }
                clock.elapsed().as_secs_f64() / reps as f64 * 1e9
            };
            let (bcore, ball) = (
                btime(BasePart::Core, &mut bv),
                btime(BasePart::All, &mut bv),
            );
            println!(
                "{n:5}  {degree:6}  {:.1e}   {:.1e}   {:.1e}   | {build:7.3}  {core:12.0}  {all:11.0}  {bcore:12.0}  {ball:11.0}",
                w[0], w[1], w[2]
            );
        }
    }
}

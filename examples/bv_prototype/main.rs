//! An independent prototype of the Brillouin-Villat variant (issue 13, phase A; model-bv.md
//! BV10): today's Heun scheme at a fixed step on the library's public API, with the rear point
//! solved by Brent on P1(d) = 0 at every stage, the TE <-> BV switching and the termination
//! classes of BV11 (rear reversal included). It prints the numbers of model-bv.md BV13;
//! `tests/bv_prototype.rs` asserts them.
//!
//! ```text
//! cargo run --release --example bv_prototype -- rigid            # the rigid paper case
//! cargo run --release --example bv_prototype -- elastic          # 7 modes
//! cargo run --release --example bv_prototype -- rigid pin        # d = 0: the base model
//! cargo run --release --example bv_prototype -- rigid dt=1e-3 modes=2 quiet
//! cargo run --release --example bv_prototype -- rigid base       # the library's base solver only
//! cargo run --release --example bv_prototype -- rigid loose      # no root solve at the predictor
//! cargo run --release --example bv_prototype -- rigid V=2 alpha=6  # another impact (m/s, deg)
//! cargo run --release --example bv_prototype -- elastic D=1e10     # another rigidity (N m)
//! ```

mod prototype;
mod report;
mod run;
mod surface;
mod watch;

use plate_impact::model::Model;
use plate_impact::Case;
use prototype::{numerics, run_case, Options};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| args.iter().any(|a| a == name);
    let value = |key: &str| {
        args.iter()
            .find_map(|a| a.strip_prefix(&format!("{key}=")).map(|v| v.to_string()))
    };
    let default_modes = if flag("elastic") { 7 } else { 2 };
    let modes: usize = value("modes").map_or(default_modes, |v| v.parse().expect("modes"));
    let dt: f64 = value("dt").map_or(2.5e-4, |v| v.parse().expect("dt"));
    let paper = Case::paper();
    let number = |key: &str, default: f64| value(key).map_or(default, |v| v.parse().expect(key));
    // Other impacts than the paper's: V, alpha, U (m/s, degrees, m/s).
    let case = Case {
        modes,
        v_m_s: number("V", paper.v_m_s),
        alpha_deg: number("alpha", paper.alpha_deg),
        u_m_s: number("U", paper.u_m_s),
        plate: plate_impact::params::Plate {
            rigidity_n_m: number("D", paper.plate.rigidity_n_m),
            ..paper.plate
        },
        ..paper
    };
    let model = || Model::new(modes, &numerics(dt)).expect("valid numerics");
    if flag("base") {
        // Only the library's base solver (the cost reference of the issue's benchmark).
        let model = model();
        let clock = std::time::Instant::now();
        report::compare_base(&case, &model, &numerics(dt));
        println!("base solve: {:.3} s", clock.elapsed().as_secs_f64());
        return;
    }
    let o = Options {
        dt,
        pinned: flag("pin"),
        predictor_root: !flag("loose"),
    };
    let out = run_case(&case, o);
    println!("case: {modes} modes, dt = {dt:e}");
    out.summary.print(&case, out.seconds);
    if !flag("quiet") {
        report::print_history(&case, &out.summary.samples);
    }
    if o.pinned {
        report::compare_base(&case, &model(), &numerics(dt));
    }
}

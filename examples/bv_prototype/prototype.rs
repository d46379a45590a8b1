//! One prototype run from a case: the model, the patch table, the system, the loop and the
//! summary (shared by `main.rs` and `tests/bv_prototype.rs`).

use crate::report::{summarise, Summary};
use crate::run::{Run, Settings};
use crate::watch::Watch;
use plate_impact::model::{Model, C_HI};
use plate_impact::separation::stage::BvSystem;
use plate_impact::separation::table::PatchTable;
use plate_impact::{Case, Numerics};

/// How to run.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    pub dt: f64,
    /// d = 0 at every stage (BV12 item 1).
    pub pinned: bool,
    /// Solve P1 = 0 at the predictor stage too (model-bv.md BV10).
    pub predictor_root: bool,
}

/// A finished run: its summary and (run, table build) wall-clock seconds.
pub struct Outcome {
    pub summary: Summary,
    pub seconds: (f64, f64),
}

/// The numerics of a run at step dt (the base model's defaults otherwise).
pub fn numerics(dt: f64) -> Numerics {
    Numerics {
        dt: Some(dt),
        ..Numerics::default()
    }
}

/// Runs `case` with the variant.
pub fn run_case(case: &Case, o: Options) -> Outcome {
    let numerics = numerics(o.dt);
    let built = std::time::Instant::now();
    let model = Model::new(case.modes, &numerics).expect("valid numerics");
    // The degree rule of the base table (docs/separation.md): 30 + 1.05 lambda_max terms.
    let lmax = model.modes.lambda(case.modes - 1);
    let degree = 30 + (1.05 * lmax).ceil() as usize;
    let table = PatchTable::build(&model.modes, &model.rule, model.sine_terms, C_HI, degree);
    let build_s = built.elapsed().as_secs_f64();
    let sys = BvSystem::new(&table, &model.modes, case.groups());
    let set = Settings {
        dt: o.dt,
        pinned: o.pinned,
        t_max: 1.0,
        // The Heun scheme's own step control (the base solver's before issue 9).
        max_dc: 0.01,
        predictor_root: o.predictor_root,
    };
    let mut run = Run::new(&sys, set);
    let mut watch = Watch::new(&model, 256);
    let clock = std::time::Instant::now();
    let (end, t_end, last) = run.solve(&mut watch);
    let run_s = clock.elapsed().as_secs_f64();
    let summary = summarise(&mut run, &watch, end, t_end, &last);
    Outcome {
        summary,
        seconds: (run_s, build_s),
    }
}

//! The mode-count study of issue 22 (docs/convergence.md, "Mode count"): each case solved with
//! `modes: "auto"` ([`plate_impact::modes_rule`]) and again with four modes more, N + 4; the
//! class and the figures (peak force, lowest pressure, bending stress) compared where the run
//! at N flags them converged in time (a wetting jump's force and pressure are singular and
//! are not compared, as in `examples/convergence.rs`).
//!
//! `cargo run --release --example modes_study [-- --line | --calibrate]`
//!
//! `--calibrate` solves every N from 7 to 12 against N + 4 on 34 cases (the threshold's
//! evidence, docs/convergence.md). `--line` adds the thickness line of steel from 1 to 10 mm at V 2 and 5.5 m/s. Exit status 1
//! if a case flagged `modes_converged` differs from N + 4 in its class or by more than 1 % in a
//! figure (the acceptance of issue 22).

use plate_impact::analysis::{analyse, analyse_auto, Analysis};
use plate_impact::material::Material;
use plate_impact::{Case, Numerics, Record};

/// The named cases: the thin-plate runs, thin steel, a floppy and a stiff plate, thin
/// aluminium at U 30 m/s, the aluminium panel's worst cell and the paper's case.
pub fn cases(line: bool) -> Vec<(String, Case)> {
    let p = Case::paper();
    let steel = |h: f64, alpha: f64, v: f64| Case {
        plate: Material::STEEL.plate(2.4, h),
        alpha_deg: alpha,
        v_m_s: v,
        ..p
    };
    let mut out = vec![
        ("paper".to_string(), p),
        ("steel 1 mm".into(), steel(0.001, 8.6, 6.0)),
        ("steel 3 mm, 4 deg, 2 m/s".into(), steel(0.003, 4.0, 2.0)),
        ("steel 3 mm".into(), steel(0.003, 8.6, 6.0)),
        ("steel 10 mm, V 5.5".into(), steel(0.01, 8.6, 5.5)),
        ("steel 10 mm, V 10".into(), steel(0.01, 8.6, 10.0)),
    ];
    let mut floppy = p;
    floppy.plate.rigidity_n_m = 1e4;
    let mut stiff = p;
    stiff.plate.rigidity_n_m = 1e12;
    out.push(("D 1e4 N m".into(), floppy));
    out.push(("D 1e12 N m".into(), stiff));
    let alu4 = Case {
        plate: Material::ALUMINIUM.plate(2.4, 0.004),
        u_m_s: 30.0,
        ..p
    };
    out.push(("aluminium 4 mm, U 30".into(), alu4));
    let panel = Case {
        plate: Material::ALUMINIUM.plate(1.2, 0.012),
        alpha_deg: 14.0,
        v_m_s: 3.5,
        ..p
    };
    out.push(("aluminium panel, 14 deg, 3.5".into(), panel));
    if line {
        for v in [2.0, 5.5] {
            for mm in 1..=10 {
                let h = mm as f64 / 1000.0;
                out.push((format!("steel {mm} mm, V {v}"), steel(h, 8.6, v)));
            }
        }
    }
    out
}

/// One row: the auto run, the N + 4 run, and the largest relative difference of the figures
/// the auto run flags converged in time (None if the classes differ).
pub struct Row {
    pub auto: Analysis,
    pub more: Analysis,
    pub worst: Option<f64>,
}

pub fn compare(case: &Case) -> Row {
    let n = Numerics::default();
    let auto = analyse_auto(case, &n, Record::Summary, None).expect("a valid case");
    let more_case = Case {
        modes: auto.report.case.modes + 4,
        ..*case
    };
    let more = analyse(&more_case, &n, Record::Summary, None).expect("a valid case");
    let worst = worst_off(&auto.report, &more.report);
    Row { auto, more, worst }
}

/// The calibration of [`plate_impact::modes_rule::SHARE_MAX`]: N = 7..12 against N + 4 on steel
/// of 1 to 54 mm at V 2, 5.5 and 10 m/s and the named cases; the worst figure among the runs
/// whose share passes, and the smallest share of a run that is off by more than 1 %.
fn calibrate() {
    let p = Case::paper();
    let mut all = cases(false);
    for h in [0.001, 0.003, 0.006, 0.01, 0.015, 0.02, 0.03, 0.054] {
        for v in [2.0, 5.5, 10.0] {
            let c = Case {
                plate: Material::STEEL.plate(2.4, h),
                v_m_s: v,
                ..p
            };
            all.push((format!("steel {} mm, V {v}", h * 1e3), c));
        }
    }
    let n = Numerics::default();
    let (mut worst_pass, mut least_off) = (0.0f64, f64::INFINITY);
    let mut runs = 0;
    for (name, case) in &all {
        for modes in 7..=12 {
            let at = |m: usize| {
                let c = Case { modes: m, ..*case };
                analyse(&c, &n, Record::Summary, None).expect("a valid case")
            };
            let (a, b) = (at(modes), at(modes + 4));
            let off = worst_off(&a.report, &b.report).unwrap_or(f64::INFINITY);
            let share = a.solution.last_mode_share;
            runs += 1;
            if share <= plate_impact::modes_rule::SHARE_MAX {
                worst_pass = worst_pass.max(off);
                println!(
                    "{name}, {modes} modes: share {share:.4}, off {:.2} %",
                    off * 100.0
                );
            } else if off > 0.01 {
                least_off = least_off.min(share);
            }
        }
    }
    println!(
        "{runs} runs: worst figure off among the passing shares {:.2} %; smallest share of a \
         run off by more than 1 %: {least_off:.4}",
        worst_pass * 100.0
    );
}

/// The largest relative difference of the figures `a` flags converged in time (None if the
/// classes differ).
fn worst_off(
    a: &plate_impact::report::RunReport,
    b: &plate_impact::report::RunReport,
) -> Option<f64> {
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(1e-300);
    let mut e = vec![rel(a.max_bending_stress_mpa, b.max_bending_stress_mpa)];
    if a.peak_force_converged {
        e.push(rel(a.peak_force_kn_per_m, b.peak_force_kn_per_m));
    }
    if a.min_pressure_converged {
        e.push(rel(a.min_pressure_kpa, b.min_pressure_kpa));
    }
    (a.termination == b.termination).then(|| e.iter().copied().fold(0.0, f64::max))
}

fn main() {
    if std::env::args().any(|a| a == "--calibrate") {
        calibrate();
        return;
    }
    let line = std::env::args().any(|a| a == "--line");
    println!(
        "| case | N | share | modes_converged | class at N | at N + 4 | worst figure off |\n\
         |---|---|---|---|---|---|---|"
    );
    let mut failed = false;
    for (name, case) in cases(line) {
        let r = compare(&case);
        let m = r.auto.report.modes_auto.as_ref().expect("auto");
        let off = match r.worst {
            Some(w) => format!("{:.2} %", w * 100.0),
            None => "class differs".to_string(),
        };
        if m.modes_converged && r.worst.is_none_or(|w| w > 0.01) {
            failed = true;
        }
        println!(
            "| {name} | {} | {:.4} | {} | {} | {} | {off} |",
            r.auto.report.case.modes,
            m.last_mode_share,
            m.modes_converged,
            r.auto.report.termination.name(),
            r.more.report.termination.name(),
        );
    }
    if failed {
        eprintln!("a case flagged modes_converged differs from N + 4");
        std::process::exit(1);
    }
}

//! The convergence study of issue 9 (README "Convergence", docs/numerics.md): for each case,
//! the default settings against a run 100 times tighter (tolerance 2e-8), and the class at
//! fixed steps.
//!
//! `cargo run --release --example convergence [-- --dts 1e-3,1e-4,1e-5,1e-6 --max-fixed-steps N]`
//!
//! Criteria (issue 9): the same class; t_end within 1e-4; peak force, minimum pressure and
//! largest bending stress within 0.5 %. `--corners` adds the design maps' corners (issue 22:
//! thin steel, the aluminium panel's worst cells, thin aluminium at U 30 m/s, a floppy and a
//! stiff plate), and `--tight TOL` sets the reference tolerance (issue 22's table: 2e-9); a
//! load its default run flags not converged is shown `(n.c.)` and not compared. The force and pressure of a wetting jump are singular
//! at the jump (model.md 2.6) and are not compared (the run JSON flags them
//! `peak_force_converged: false`); their impulse and the stress are. A fixed-step run that
//! would take more than `--max-fixed-steps` (default 1 000 000; the wake sum is O(log n) per
//! evaluation, so dt = 1e-6 for all 18 cases takes ~6 min on two cores) is skipped and shown as
//! such. Exit status 1 if a criterion
//! fails.

use plate_impact::{simulate, Case, Numerics, Record, Solution, Termination};

/// The cases: every class, rigid and elastic, the paper's plate and three others (very stiff,
/// very light, thin aluminium at another U), and 12 modes.
fn cases() -> Vec<(&'static str, Case)> {
    let p = Case::paper();
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = p;
        f(&mut c);
        c
    };
    let at = |modes: usize, alpha: f64, v: f64| {
        with(&|c| {
            c.modes = modes;
            c.alpha_deg = alpha;
            c.v_m_s = v;
        })
    };
    let alu = |alpha: f64, v: f64| {
        with(&|c| {
            // h 20 mm, rho 2700, E 70 GPa, nu 0.33: D = E h^3 / 12 (1 - nu^2) = 52.3 kN m.
            c.plate.thickness_m = 0.02;
            c.plate.density_kg_m3 = 2700.0;
            c.plate.rigidity_n_m = 70e9 * 0.02f64.powi(3) / (12.0 * (1.0 - 0.33 * 0.33));
            c.u_m_s = 40.0;
            c.alpha_deg = alpha;
            c.v_m_s = v;
        })
    };
    vec![
        ("paper elastic", p),
        ("paper rigid", at(2, 8.6, 6.0)),
        ("rigid 8.6 deg 4 m/s", at(2, 8.6, 4.0)),
        ("D = 1e10 N m", with(&|c| c.plate.rigidity_n_m = 1e10)),
        ("rho_S = 1 kg/m3", with(&|c| c.plate.density_kg_m3 = 1.0)),
        ("12 modes 16 deg 0.5 m/s", at(12, 16.0, 0.5)),
        ("2 deg 8.7 m/s", at(7, 2.0, 8.7)),
        ("10 deg 5.4 m/s", at(7, 10.0, 5.4)),
        ("10 deg 5 m/s", at(7, 10.0, 5.0)),
        ("rigid 14 deg 1 m/s", at(2, 14.0, 1.0)),
        ("rigid 12 deg 2 m/s", at(2, 12.0, 2.0)),
        ("rigid 10 deg 3 m/s", at(2, 10.0, 3.0)),
        ("rigid 12 deg 3.5 m/s", at(2, 12.0, 3.5)),
        ("5.5 deg 8.7 m/s", at(7, 5.5, 8.7)),
        ("2 deg 6 m/s", at(7, 2.0, 6.0)),
        ("10 deg 6 m/s", at(7, 10.0, 6.0)),
        ("aluminium U 40", alu(8.6, 6.0)),
        ("aluminium U 40 6 deg 3 m/s", alu(6.0, 3.0)),
    ]
}

/// The design maps' corners (issue 22): `sweeps/thickness-steel.json`'s thinnest plate at V 5.5
/// and 10 m/s, `sweeps/aluminium-panel.json`'s worst cells, a 4 mm aluminium plate at U 30 m/s,
/// a floppy (D = 1e4 N m) and a stiff (D = 1e12 N m) paper plate.
fn corners() -> Vec<(&'static str, Case)> {
    use plate_impact::material::Material;
    let p = Case::paper();
    let plate = |m: Material, l: f64, h: f64, alpha: f64, u: f64, v: f64| Case {
        plate: m.plate(l, h),
        alpha_deg: alpha,
        u_m_s: u,
        v_m_s: v,
        ..p
    };
    let (steel, alu) = (Material::STEEL, Material::ALUMINIUM);
    vec![
        ("steel 10 mm V 5.5", plate(steel, 2.4, 0.01, 8.6, 24.0, 5.5)),
        ("steel 10 mm V 10", plate(steel, 2.4, 0.01, 8.6, 24.0, 10.0)),
        (
            "alu panel 14 deg 3.5",
            plate(alu, 1.2, 0.012, 14.0, 24.0, 3.5),
        ),
        (
            "alu panel 12.5 deg 3",
            plate(alu, 1.2, 0.012, 12.5, 24.0, 3.0),
        ),
        ("alu 4 mm U 30", plate(alu, 1.2, 0.004, 8.6, 30.0, 6.0)),
        (
            "D = 1e4 N m",
            Case {
                plate: plate_impact::Plate {
                    rigidity_n_m: 1e4,
                    ..p.plate
                },
                ..p
            },
        ),
        (
            "D = 1e12 N m",
            Case {
                plate: plate_impact::Plate {
                    rigidity_n_m: 1e12,
                    ..p.plate
                },
                ..p
            },
        ),
    ]
}

/// Relative difference in %, or 0 when both are 0 (a rigid plate's stress).
fn rel(a: f64, b: f64) -> f64 {
    if a.abs().max(b.abs()) <= 0.0 {
        0.0
    } else {
        100.0 * (a - b) / b.abs()
    }
}

fn solve(case: &Case, n: &Numerics) -> Solution {
    simulate(case, n, Record::Summary).expect("the study's cases are valid")
}

/// One row of the default-against-tight table; whether it passes.
fn compare(name: &str, case: &Case, tight_tol: f64) -> bool {
    let d = solve(case, &Numerics::default());
    let tight = Numerics {
        tolerance: tight_tol,
        ..Numerics::default()
    };
    let t = solve(case, &tight);
    let jump = d.termination == Termination::WettingJump;
    let df = rel(d.peak.force, t.peak.force);
    let dp = rel(d.min_pressure.value, t.min_pressure.value);
    let dk = rel(d.max_curvature.value, t.max_curvature.value);
    let di = rel(d.impulse, t.impulse);
    let dt_end = d.t_end - t.t_end;
    let (fc, pc) = (d.peak.converged, d.min_pressure_converged);
    let loads_ok = jump || ((!fc || df.abs() < 0.5) && (!pc || dp.abs() < 0.5));
    let ok = d.termination == t.termination
        && dt_end.abs() < 1e-4
        && loads_ok
        && dk.abs() < 0.5
        && di.abs() < 0.5;
    let spike = |x: f64, converged: bool| {
        if jump {
            "(spike)".to_string()
        } else if !converged {
            format!("({x:.3} n.c.)")
        } else {
            format!("{x:.3}")
        }
    };
    let stress = if case.modes > 2 {
        format!("{dk:.3}")
    } else {
        "-".to_string()
    };
    println!(
        "| {name} | {} | {:.1e} | {} | {} | {stress} | {di:.3} | {} | {} | {:.1e} | {} |",
        d.termination.name(),
        dt_end,
        spike(df, fc),
        spike(dp, pc),
        d.steps,
        d.evaluations,
        d.energy.residual_rel,
        if ok { "ok" } else { "FAIL" }
    );
    ok
}

/// The classes at the fixed steps `dts`; whether each equals the error-controlled class.
fn fixed(name: &str, case: &Case, dts: &[f64], max_steps: f64) -> bool {
    let d = solve(case, &Numerics::default());
    let mut ok = true;
    let mut cells = Vec::new();
    for &dt in dts {
        if d.t_end / dt > max_steps {
            cells.push(format!("(skipped: {:.0} steps)", d.t_end / dt));
            continue;
        }
        let n = Numerics {
            dt: Some(dt),
            ..Numerics::default()
        };
        let s = solve(case, &n);
        let same = s.termination == d.termination && (s.t_end - d.t_end).abs() < 1e-3;
        ok &= s.termination == d.termination;
        cells.push(format!(
            "{} {:.5}{}",
            s.termination.name(),
            s.t_end,
            if same { "" } else { " (!)" }
        ));
    }
    println!(
        "| {name} | {} {:.5} | {} |",
        d.termination.name(),
        d.t_end,
        cells.join(" | ")
    );
    ok
}

fn arg<'a>(args: &'a [String], flag: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dts: Vec<f64> = arg(&args, "--dts")
        .unwrap_or("1e-3,1e-4,1e-5,1e-6")
        .split(',')
        .map(|s| s.parse().expect("--dts: numbers separated by commas"))
        .collect();
    let max_steps: f64 = arg(&args, "--max-fixed-steps").map_or(1_000_000.0, |s| {
        s.parse().expect("--max-fixed-steps: a number")
    });
    let tight: f64 = arg(&args, "--tight").map_or(Numerics::TOLERANCE / 100.0, |s| {
        s.parse().expect("--tight: a tolerance")
    });
    let mut all = cases();
    if args.iter().any(|a| a == "--corners") {
        all.extend(corners());
    }
    let mut ok = true;
    println!("Default (tolerance 2e-6) against tolerance {tight:e}; differences default - tight, in %:\n");
    println!("| case | class | dt_end | dF % | dp_min % | dstress % | dimpulse % | steps | evaluations | energy residual | |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (name, case) in &all {
        ok &= compare(name, case, tight);
    }
    let head: Vec<String> = dts.iter().map(|d| format!("dt = {d:e}")).collect();
    println!("\nClass and t_end at fixed steps ((!): t_end more than 1e-3 from the error-controlled run):\n");
    println!("| case | error control | {} |", head.join(" | "));
    println!("|---|---|{}", "---|".repeat(dts.len()));
    for (name, case) in &all {
        ok &= fixed(name, case, &dts, max_steps);
    }
    if ok {
        std::process::ExitCode::SUCCESS
    } else {
        println!("\nFAILED: a criterion is not met (see the rows marked FAIL or (!))");
        std::process::ExitCode::FAILURE
    }
}

//! The measurement behind the digits of the run summary (`src/report/digits.rs`, issue 9): for
//! each case of `examples/convergence.rs`, with the trailing edge of [P] and with the
//! Brillouin-Villat variant, and for eleven plates of other stiffness with the trailing edge,
//! the default settings against a run 100 times tighter (tolerance 2e-8). For every printed
//! figure, the worst difference over the cases of each table of bounds (trailing edge; stiff
//! elastic plate; variant; variant ending in a rear reversal), what it is measured against, and whether it stays within the table's bound and below one unit of the digit the
//! summary prints. Exit status 1 if one does not: then raise that bound, or fix the solver.
//!
//! `cargo run --release --example digits` (about 5 s on two cores).
//!
//! The force and lowest pressure of a wetting jump (flagged not converged), with their times
//! and places, are left out, as the summary flags them.

use plate_impact::criteria::Criteria;
use plate_impact::report::digits::{
    Bound, Earned, BRILLOUIN_VILLAT, REAR_REVERSAL, STIFF, TRAILING_EDGE,
};
use plate_impact::report::RunReport;
use plate_impact::{simulate, Case, Numerics, Record, Separation};

/// The cases of `examples/convergence.rs`: every class, rigid and elastic, the paper's plate and
/// three others (very stiff, very light, thin aluminium at another U), and 12 modes.
fn cases() -> Vec<(&'static str, Case)> {
    let p = Case::paper();
    let at = |modes: usize, alpha: f64, v: f64, c: Case| Case {
        modes,
        alpha_deg: alpha,
        v_m_s: v,
        ..c
    };
    let mut stiff = p;
    stiff.plate.rigidity_n_m = 1e10;
    let mut light = p;
    light.plate.density_kg_m3 = 1.0;
    let mut alu = p;
    // h 20 mm, rho 2700, E 70 GPa, nu 0.33: D = E h^3 / 12 (1 - nu^2) = 52.3 kN m.
    alu.plate.thickness_m = 0.02;
    alu.plate.density_kg_m3 = 2700.0;
    alu.plate.rigidity_n_m = 70e9 * 0.02f64.powi(3) / (12.0 * (1.0 - 0.33 * 0.33));
    alu.u_m_s = 40.0;
    vec![
        ("paper elastic", p),
        ("paper rigid", at(2, 8.6, 6.0, p)),
        ("rigid 8.6 deg 4 m/s", at(2, 8.6, 4.0, p)),
        ("D = 1e10 N m", stiff),
        ("rho_S = 1 kg/m3", light),
        ("12 modes 16 deg 0.5 m/s", at(12, 16.0, 0.5, p)),
        ("2 deg 8.7 m/s", at(7, 2.0, 8.7, p)),
        ("10 deg 5.4 m/s", at(7, 10.0, 5.4, p)),
        ("10 deg 5 m/s", at(7, 10.0, 5.0, p)),
        ("rigid 14 deg 1 m/s", at(2, 14.0, 1.0, p)),
        ("rigid 12 deg 2 m/s", at(2, 12.0, 2.0, p)),
        ("rigid 10 deg 3 m/s", at(2, 10.0, 3.0, p)),
        ("rigid 12 deg 3.5 m/s", at(2, 12.0, 3.5, p)),
        ("5.5 deg 8.7 m/s", at(7, 5.5, 8.7, p)),
        ("2 deg 6 m/s", at(7, 2.0, 6.0, p)),
        ("10 deg 6 m/s", at(7, 10.0, 6.0, p)),
        ("aluminium U 40", alu),
        ("aluminium U 40 6 deg 3 m/s", at(7, 6.0, 3.0, alu)),
    ]
}

/// Plates between the paper's (D = 2.86e6 N m, gamma 0.36) and the study's D = 1e10 N m: D = 1e7,
/// 3e7, 6e7 N m (gamma 1.3 to 7.5, the [`TRAILING_EDGE`] table), and the stiff ones (gamma >=
/// `digits::STIFF_GAMMA`, the [`STIFF`] table) from 1e8 to 1e12 N m at the paper's impact, and
/// D = 1e9 at two other impacts. With the trailing edge only: the variant's stiff elastic runs
/// end in a rear reversal soon after leaving the edge (README, issue 13), its own table.
fn stiffness_cases() -> Vec<(&'static str, Case)> {
    let p = Case::paper();
    let d = |rigidity: f64, alpha: f64, v: f64| {
        let mut c = p;
        c.plate.rigidity_n_m = rigidity;
        c.alpha_deg = alpha;
        c.v_m_s = v;
        c
    };
    vec![
        ("D = 1e7 N m", d(1e7, 8.6, 6.0)),
        ("D = 3e7 N m", d(3e7, 8.6, 6.0)),
        ("D = 6e7 N m", d(6e7, 8.6, 6.0)),
        ("D = 1e8 N m", d(1e8, 8.6, 6.0)),
        ("D = 1e9 N m", d(1e9, 8.6, 6.0)),
        ("D = 3e9 N m", d(3e9, 8.6, 6.0)),
        ("D = 3e10 N m", d(3e10, 8.6, 6.0)),
        ("D = 1e11 N m", d(1e11, 8.6, 6.0)),
        ("D = 1e12 N m", d(1e12, 8.6, 6.0)),
        ("D = 1e9 N m 12 deg 3 m/s", d(1e9, 12.0, 3.0)),
        ("D = 1e9 N m 6 deg 8 m/s", d(1e9, 6.0, 8.0)),
    ]
}

fn report(case: &Case, tolerance: f64) -> RunReport {
    let n = Numerics {
        tolerance,
        ..Numerics::default()
    };
    let s = simulate(case, &n, Record::Summary).expect("the study's cases are valid");
    let mut r = RunReport::new(case, &n, &s);
    // A yield stress, so that the ratio the summary prints is measured too.
    let criteria = Criteria {
        yield_stress_pa: Some(355e6),
        ..Criteria::default()
    };
    r.assess(&criteria, None);
    r
}

/// What a figure skips: a wetting jump's singular force or lowest pressure.
#[derive(Clone, Copy, PartialEq)]
enum Skip {
    None,
    Force,
    Pressure,
}

/// A printed figure: its bound in a table, and its values with their scales in a report.
struct Figure {
    name: &'static str,
    bound: fn(&Earned) -> Bound,
    values: fn(&RunReport) -> Vec<(f64, f64)>,
    skip: Skip,
}

fn figures() -> Vec<Figure> {
    let f = |name, bound, values, skip| Figure {
        name,
        bound,
        values,
        skip,
    };
    vec![
        f(
            "t_end",
            |e| e.t_end,
            |r| vec![(r.t_end, r.t_end)],
            Skip::None,
        ),
        f(
            "peak force",
            |e| e.force,
            |r| vec![(r.peak_force_kn_per_m, 0.0)],
            Skip::Force,
        ),
        f(
            "t of the peak",
            |e| e.t_peak,
            |r| vec![(r.t_peak, r.t_end)],
            Skip::Force,
        ),
        f(
            "c at the peak",
            |e| e.c_at_peak,
            |r| vec![(r.c_at_peak, 1.0)],
            Skip::Force,
        ),
        f(
            "impulse",
            |e| e.impulse,
            |r| vec![(r.impulse_kn_s_per_m, 0.0)],
            Skip::None,
        ),
        f(
            "min pressure",
            |e| e.pressure,
            |r| vec![(r.min_pressure_kpa, r.scales.pressure_pa / 1e3)],
            Skip::Pressure,
        ),
        f(
            "t of min pressure",
            |e| e.pressure_t,
            |r| vec![(r.min_pressure_t, r.t_end)],
            Skip::Pressure,
        ),
        f(
            "s of min pressure",
            |e| e.pressure_s,
            |r| vec![(r.min_pressure_s, 1.0)],
            Skip::Pressure,
        ),
        f(
            "max stress",
            |e| e.stress,
            |r| vec![(r.max_bending_stress_mpa, 0.0)],
            Skip::None,
        ),
        f(
            "stress / yield",
            |e| e.stress,
            |r| r.stress_to_yield.map(|x| (x, 0.0)).into_iter().collect(),
            Skip::None,
        ),
        f(
            "t of max stress",
            |e| e.stress_t,
            |r| vec![(r.max_bending_stress_t, r.t_end)],
            Skip::None,
        ),
        f(
            "s of max stress",
            |e| e.stress_s,
            |r| vec![(r.max_bending_stress_s, 1.0)],
            Skip::None,
        ),
        f(
            "energy terms",
            |e| e.energy,
            |r| {
                let b = &r.energy.budget;
                let input = b.plate_initial + b.towing;
                [b.plate_initial, b.towing, b.jet, b.fluid, b.plate_final]
                    .map(|x| (x, input))
                    .to_vec()
            },
            Skip::None,
        ),
        f(
            "t leaving the edge",
            |e| e.separation.t_leave,
            |r| {
                r.separation
                    .as_ref()
                    .and_then(|s| s.t_leave)
                    .map(|t| (t, r.t_end))
                    .into_iter()
                    .collect()
            },
            Skip::None,
        ),
        f(
            "d max",
            |e| e.separation.d_max,
            |r| {
                r.separation
                    .as_ref()
                    .map(|s| (s.d_max, 1.0))
                    .into_iter()
                    .collect()
            },
            Skip::None,
        ),
        f(
            "t of d max",
            |e| e.separation.t_d_max,
            |r| {
                r.separation
                    .as_ref()
                    .map(|s| (s.t_d_max, r.t_end))
                    .into_iter()
                    .collect()
            },
            Skip::None,
        ),
        f(
            "wetted width at the peak",
            |e| e.separation.width,
            |r| {
                r.separation
                    .as_ref()
                    .map(|s| (s.wetted_width_at_peak, 1.0))
                    .into_iter()
                    .collect()
            },
            Skip::None,
        ),
        f(
            "d at the peak",
            |e| e.separation.d_at_peak,
            |r| {
                r.separation
                    .as_ref()
                    .map(|s| (s.d_at_peak, 1.0))
                    .into_iter()
                    .collect()
            },
            Skip::None,
        ),
    ]
}

/// The worst of one figure over a table's cases: the difference as a fraction of the bound and
/// of one unit of the printed digit, and the difference in the bound's own terms.
#[derive(Default)]
struct Worst {
    of_bound: (f64, &'static str),
    of_unit: (f64, &'static str),
    rel: f64,
    of_scale: f64,
    samples: usize,
}

/// The tables of bounds, as `RunReport::earned` chooses them.
const TABLES: [(&str, &Earned); 4] = [
    ("trailing edge", &TRAILING_EDGE),
    ("trailing edge, stiff elastic plate", &STIFF),
    (
        "Brillouin-Villat, not ending in a rear reversal",
        &BRILLOUIN_VILLAT,
    ),
    (
        "Brillouin-Villat, ending in a rear reversal",
        &REAR_REVERSAL,
    ),
];

/// Runs every case with both separation models and returns, per table, the number of runs
/// and the worst of each figure.
fn measure(figs: &[Figure]) -> Vec<(usize, Vec<Worst>)> {
    let mut worst: Vec<(usize, Vec<Worst>)> = TABLES
        .iter()
        .map(|_| (0, figs.iter().map(|_| Worst::default()).collect()))
        .collect();
    let runs = [Separation::TrailingEdge, Separation::BrillouinVillat]
        .into_iter()
        .flat_map(|separation| cases().into_iter().map(move |c| (separation, c)))
        .chain(
            stiffness_cases()
                .into_iter()
                .map(|c| (Separation::TrailingEdge, c)),
        );
    for (separation, (name, case)) in runs {
        let case = Case { separation, ..case };
        let d = report(&case, Numerics::TOLERANCE);
        let t = report(&case, Numerics::TOLERANCE / 100.0);
        assert_eq!(d.termination, t.termination, "{name}: the class moved");
        let e = d.earned();
        let k = TABLES
            .iter()
            .position(|(_, x)| std::ptr::eq(*x, e))
            .unwrap();
        worst[k].0 += 1;
        for (fig, w) in figs.iter().zip(&mut worst[k].1) {
            let skip = match fig.skip {
                Skip::None => false,
                Skip::Force => !d.peak_force_converged,
                Skip::Pressure => !d.min_pressure_converged,
            };
            if !skip {
                compare(name, (fig.bound)(e), (fig.values)(&d), (fig.values)(&t), w);
            }
        }
    }
    worst
}

/// Takes the default run's values of a figure (with their scales) against the tight run's.
fn compare(name: &'static str, b: Bound, d: Vec<(f64, f64)>, t: Vec<(f64, f64)>, w: &mut Worst) {
    for ((x, scale), (y, _)) in d.into_iter().zip(t) {
        let diff = (x - y).abs();
        let bound = (b.rel * x.abs()).max(b.of_scale * scale);
        let unit = b.place(x, scale).map_or(f64::INFINITY, |p| 10f64.powi(p));
        let frac = if diff > 0.0 { diff / bound } else { 0.0 };
        if frac > w.of_bound.0 {
            w.of_bound = (frac, name);
        }
        if diff / unit > w.of_unit.0 {
            w.of_unit = (diff / unit, name);
        }
        // In the terms of the part of the bound that governs this sample.
        w.samples += 1;
        if b.rel * x.abs() >= b.of_scale * scale {
            w.rel = w.rel.max(diff / x.abs().max(f64::MIN_POSITIVE));
        } else {
            w.of_scale = w.of_scale.max(diff / scale);
        }
    }
}

fn main() -> std::process::ExitCode {
    let figs = figures();
    let mut ok = true;
    println!("Default (tolerance 2e-6) against 100x tighter (2e-8). The scale of a time is the");
    println!(
        "run's t_end, of a position L, of the pressure alpha rho U^2, of the energy budget the"
    );
    println!("energy put in.");
    for ((table, earned), (runs, worst)) in TABLES.iter().zip(measure(&figs)) {
        println!("\n{table} ({runs} runs):\n");
        println!(
            "| figure | bound | worst difference | of the bound | of a unit of the last digit | |"
        );
        println!("|---|---|---|---|---|---|");
        for (fig, w) in figs.iter().zip(&worst) {
            let b = (fig.bound)(earned);
            let pass = w.of_bound.0 <= 1.0 && w.of_unit.0 < 1.0;
            ok &= pass;
            let bound = match (b.rel > 0.0, b.of_scale > 0.0) {
                (true, true) => format!("{:.0e} rel, {:.0e} of the scale", b.rel, b.of_scale),
                (true, false) => format!("{:.0e} rel", b.rel),
                _ => format!("{:.0e} of the scale", b.of_scale),
            };
            let measured = match (b.rel > 0.0, b.of_scale > 0.0) {
                _ if w.samples == 0 => "- (no such figure)".to_string(),
                (true, false) => format!("{:.2e} rel", w.rel),
                (false, _) => format!("{:.2e} of the scale", w.of_scale),
                (true, true) => format!("{:.2e} rel, {:.2e} of the scale", w.rel, w.of_scale),
            };
            println!(
                "| {} | {bound} | {measured} | {:.2} ({}) | {:.2} ({}) | {} |",
                fig.name,
                w.of_bound.0,
                w.of_bound.1,
                w.of_unit.0,
                w.of_unit.1,
                if pass { "ok" } else { "FAIL" }
            );
        }
    }
    if ok {
        std::process::ExitCode::SUCCESS
    } else {
        println!("\nFAILED: a figure's difference exceeds its bound or a unit of its last digit");
        std::process::ExitCode::FAILURE
    }
}

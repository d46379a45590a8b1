//! The command line: clap parses, then each command validates its inputs into a request once,
//! at the boundary. Exit status: 0 success, 1 a numerical failure (run) or a failed check,
//! 2 bad input or an output that cannot be written.

use crate::error::{CliError, InputError};
use crate::numerics::Numerics;
use crate::output::{ensure_writable_dir, ensure_writable_file, write_atomic};
use crate::params::{Case, Environment, Plate};
use crate::plot::run_figures::{self, RunPanel};
use crate::report::RunReport;
use crate::snapshots::{self, FigureData, PAPER_MOTION_TIMES};
use crate::solver::{solve, Record, Solution};
use crate::termination::Termination;
use crate::Model;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Debug, Parser)]
#[command(
    name = "plate-impact",
    version,
    about = "Linearised planing impact of a rigid or elastic plate on water (Reinhard, Korobkin & Cooker)"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Integrate one impact from first touch to termination.
    Run(Box<RunArgs>),
}

/// Inputs of one impact, in SI; the defaults are the paper's case.
#[derive(Debug, Clone, Args)]
pub struct CaseArgs {
    /// Plate preset giving the defaults of the four plate flags (paper-steel: L = 2.4 m,
    /// h = 0.054 m, rho_S = 7850 kg/m3, D = 2860 kN m).
    #[arg(long, default_value = "paper-steel")]
    pub preset: String,
    /// Plate length L, m.
    #[arg(long, allow_hyphen_values = true)]
    pub length_m: Option<f64>,
    /// Plate thickness h, m.
    #[arg(long, allow_hyphen_values = true)]
    pub thickness_m: Option<f64>,
    /// Plate density rho_S, kg/m3.
    #[arg(long, allow_hyphen_values = true)]
    pub density_kg_m3: Option<f64>,
    /// Flexural rigidity D = E h^3 / (12 (1 - nu^2)), N m.
    #[arg(long, allow_hyphen_values = true)]
    pub rigidity_n_m: Option<f64>,
    /// Horizontal speed U, m/s.
    #[arg(long, default_value_t = 24.0, allow_hyphen_values = true)]
    pub u_m_s: f64,
    /// Initial angle of attack alpha, degrees, in (0, 20].
    #[arg(long, default_value_t = 8.6, allow_hyphen_values = true)]
    pub alpha_deg: f64,
    /// Initial descent speed V, m/s.
    #[arg(long, default_value_t = 6.0, allow_hyphen_values = true)]
    pub v_m_s: f64,
    /// Water density rho_F, kg/m3.
    #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
    pub water_density_kg_m3: f64,
    /// Gravity g, m/s2 (acts on the plate only).
    #[arg(long, default_value_t = 9.81, allow_hyphen_values = true)]
    pub gravity_m_s2: f64,
    /// Number of dry modes, 2 = rigid plate, up to 12 (the paper: 7).
    #[arg(long, default_value_t = 7, allow_hyphen_values = true)]
    pub modes: i64,
}

/// Numerical settings; see `Numerics` for the reasons behind each default.
#[derive(Debug, Clone, Args)]
pub struct NumericsArgs {
    /// Time step, units L/U [default: min(5e-4, 0.25/omega_max)].
    #[arg(long, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Largest time, units L/U.
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    pub t_max: f64,
    /// Gauss-Legendre points for the modal integrals.
    #[arg(long, default_value_t = 128)]
    pub quadrature: usize,
    /// Sine terms in the added-mass form and the pressure.
    #[arg(long, default_value_t = 48)]
    pub sine_terms: usize,
}

#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub numerics: NumericsArgs,
    /// Write the result as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the time series as CSV to FILE.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write SVG figures of the run into DIR (created if needed): motion.svg, force.svg,
    /// pressure.svg, energy.svg ([P] Figure 2(b)-(d)).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Also solve the same case with 2 modes (rigid plate) and overlay it, dashed, on the force
    /// and pressure figures.
    #[arg(long)]
    pub compare_rigid: bool,
    /// Times (units L/U) of the pressure snapshots in the JSON (with --json, --csv or --plot) and
    /// pressure.svg, comma-separated [default: the time of peak force and the end; the rigid
    /// comparison uses the same times]. Times after the end, and t = 0 (c = 0), are dropped.
    #[arg(long, value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub snapshots: Option<String>,
    /// Times (units L/U) of the plate shapes in motion.svg, comma-separated [default: the paper's
    /// 0, 0.10, 0.19, 0.29, 0.39, 0.48]; a time after the end is moved to the end.
    #[arg(long, value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub motion_times: Option<String>,
}

/// "--flag-name" for a canonical field name.
pub fn flag(field: &str) -> String {
    format!("--{}", field.replace('_', "-"))
}

fn flag_error(e: InputError) -> CliError {
    CliError::Input(format!("{} = {}: {}", flag(&e.field), e.value, e.allowed))
}

impl CaseArgs {
    pub fn to_case(&self) -> Result<Case, CliError> {
        let base = Plate::preset(&self.preset).ok_or_else(|| {
            CliError::Input(format!(
                "--preset = {}: must be one of {}",
                self.preset,
                Plate::PRESETS.join(", ")
            ))
        })?;
        if self.modes < 0 {
            return Err(CliError::Input(format!(
                "--modes = {}: must be an integer in [2, {}]",
                self.modes,
                crate::params::MODES_MAX
            )));
        }
        let case = Case {
            plate: Plate {
                length_m: self.length_m.unwrap_or(base.length_m),
                thickness_m: self.thickness_m.unwrap_or(base.thickness_m),
                density_kg_m3: self.density_kg_m3.unwrap_or(base.density_kg_m3),
                rigidity_n_m: self.rigidity_n_m.unwrap_or(base.rigidity_n_m),
            },
            u_m_s: self.u_m_s,
            alpha_deg: self.alpha_deg,
            v_m_s: self.v_m_s,
            environment: Environment {
                water_density_kg_m3: self.water_density_kg_m3,
                gravity_m_s2: self.gravity_m_s2,
            },
            modes: self.modes as usize,
        };
        case.validate().map_err(flag_error)?;
        Ok(case)
    }
}

impl NumericsArgs {
    pub fn to_numerics(&self) -> Result<Numerics, CliError> {
        let n = Numerics {
            dt: self.dt,
            t_max: self.t_max,
            quadrature: self.quadrature,
            sine_terms: self.sine_terms,
            ..Numerics::default()
        };
        n.validate().map_err(flag_error)?;
        Ok(n)
    }
}

/// A comma-separated list of times (units L/U) for `flag`: finite, >= 0; sorted, without
/// repeats.
pub fn parse_times(text: &str, flag: &str) -> Result<Vec<f64>, CliError> {
    let bad = |v: &str| {
        CliError::Input(format!(
            "{flag} = {v}: must be comma-separated finite times >= 0 (units L/U), e.g. 0.45,0.48"
        ))
    };
    let mut out = Vec::new();
    for part in text.split(',') {
        let v = part.trim();
        let t: f64 = v
            .parse()
            .map_err(|_| bad(if v.is_empty() { text } else { v }))?;
        if !t.is_finite() || t < 0.0 {
            return Err(bad(v));
        }
        out.push(t);
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    Ok(out)
}

/// One solved run with what its outputs need.
struct Solved {
    report: RunReport,
    /// Snapshot times that were dropped, as lines for the summary.
    notes: Vec<String>,
    figures: Option<FigureData>,
    solution: Solution,
}

/// Solves `case`, then post-processes it: the pressure snapshots (with a full record) and the
/// figure data (when plotting).
fn solve_case(
    case: &Case,
    numerics: &Numerics,
    record: Record,
    snapshot_times: Option<&[f64]>,
    motion_times: Option<&[f64]>,
) -> Solved {
    let model = Model::new(case.modes, numerics);
    let solution = solve(case.groups(), &model, numerics, record);
    let mut report = RunReport::new(case, numerics, &solution);
    let scales = case.scales();
    let mut notes = Vec::new();
    if record == Record::Full {
        // The end: the last recorded state (an exit is detected by the corrector and its
        // interpolated end time has no recorded state).
        let last = solution
            .history
            .as_ref()
            .and_then(|h| h.t.last().copied())
            .unwrap_or(solution.t_end);
        let default = [solution.peak.t, last];
        let times = snapshot_times.unwrap_or(&default);
        let (snaps, skipped) = snapshots::pressure_snapshots(&model, &solution, &scales, times);
        for s in skipped {
            notes.push(format!(
                "pressure snapshot at t = {} dropped ({} modes): {}",
                (s.t * 1e4).round() / 1e4,
                case.modes,
                s.why
            ));
        }
        report.snapshots = Some(snaps);
    }
    let figures = motion_times.map(|m| snapshots::figure_data(&model, &solution, &scales, m));
    Solved {
        report,
        notes,
        figures,
        solution,
    }
}

/// `plate-impact run`: returns the exit status.
pub fn run(args: &RunArgs) -> Result<i32, CliError> {
    let case = args.case.to_case()?;
    let numerics = args.numerics.to_numerics()?;
    let snapshot_times = match &args.snapshots {
        Some(s) => Some(parse_times(s, "--snapshots")?),
        None => None,
    };
    let motion_times = match &args.motion_times {
        Some(s) => parse_times(s, "--motion-times")?,
        None => PAPER_MOTION_TIMES.to_vec(),
    };
    for (path, f) in [(&args.json, "--json"), (&args.csv, "--csv")] {
        if let Some(p) = path {
            ensure_writable_file(p, f).map_err(CliError::Io)?;
        }
    }
    if let Some(dir) = &args.plot {
        ensure_writable_dir(dir).map_err(|e| CliError::Io(format!("--plot: {e}")))?;
    }
    let record = if args.json.is_some() || args.csv.is_some() || args.plot.is_some() {
        Record::Full
    } else {
        Record::Summary
    };
    let plot_times = args.plot.as_ref().map(|_| motion_times.as_slice());
    let main = solve_case(
        &case,
        &numerics,
        record,
        snapshot_times.as_deref(),
        plot_times,
    );
    let (report, solution) = (&main.report, &main.solution);
    print!("{}", report.summary());
    for n in &main.notes {
        println!("{n}");
    }
    let rigid = args.compare_rigid.then(|| {
        let rigid_case = Case { modes: 2, ..case };
        // The rigid plate at the same times as the main run (the paper's Fig. 2(d)).
        let main_times: Option<Vec<f64>> = report
            .snapshots
            .as_ref()
            .map(|v| v.iter().map(|s| s.t).collect());
        let r = solve_case(
            &rigid_case,
            &numerics,
            record,
            snapshot_times.as_deref().or(main_times.as_deref()),
            plot_times,
        );
        println!(
            "rigid comparison (2 modes): peak force {:.1} kN/m at t = {:.4}; {} at t = {:.4}",
            r.report.peak_force_kn_per_m,
            r.report.t_peak,
            r.report.termination.words(),
            r.report.t_end
        );
        for n in &r.notes {
            println!("{n}");
        }
        r
    });
    if let Some(p) = &args.json {
        let text = serde_json::to_string_pretty(report).expect("report serialises");
        write_atomic(p, text.as_bytes())
            .map_err(|e| CliError::Io(format!("--json {}: {e}", p.display())))?;
        println!("wrote {}", p.display());
    }
    if let Some(p) = &args.csv {
        write_atomic(p, report.csv().as_bytes())
            .map_err(|e| CliError::Io(format!("--csv {}: {e}", p.display())))?;
        println!("wrote {}", p.display());
    }
    if let (Some(dir), Some(data)) = (&args.plot, &main.figures) {
        let panel = RunPanel { report, data };
        let rigid_panel = rigid.as_ref().and_then(|r| {
            r.figures.as_ref().map(|data| RunPanel {
                report: &r.report,
                data,
            })
        });
        let paths =
            run_figures::write_all(dir, &panel, rigid_panel.as_ref()).map_err(CliError::Io)?;
        for p in paths {
            println!("wrote {}", p.display());
        }
    }
    Ok(if solution.termination == Termination::Failed {
        1
    } else {
        0
    })
}

/// Parses and dispatches; returns the exit status.
pub fn main_with(cli: Cli) -> i32 {
    let result = match &cli.command {
        Command::Run(a) => run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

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

/// Prints a line to stdout, ignoring a closed pipe (`plate-impact sweep ... | head -1`): the
/// results are on disk by then, and a panic would only muddle the exit status.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}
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
    /// Map the termination class over a grid of (alpha, V) from a sweep file, in parallel.
    Sweep(SweepArgs),
    /// Evaluate a sweep file's `expect` list: exit 0 if all hold, 1 if any fails.
    Check(CheckArgs),
    /// Redraw a regime map's SVG from its JSON, without solving.
    Plot(PlotArgs),
    /// Combine the shard files of one sweep into the map a single run writes.
    Merge(MergeArgs),
}

/// The default sweep: the rigid plate's Figure 2(a).
pub const DEFAULT_SWEEP: &str = "sweeps/fig2a-rigid.json";

#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// Sweep file (JSON).
    #[arg(default_value = DEFAULT_SWEEP)]
    pub file: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Output directory for <name>.json and <name>.svg.
    #[arg(long, default_value = "output")]
    pub out_dir: PathBuf,
    /// Refine every boundary along V by bisection (tolerance from the file, default 0.005 m/s).
    #[arg(long)]
    pub refine: bool,
    /// Continue an interrupted sweep from DIR/<name>.partial.jsonl, solving only missing cells.
    #[arg(long)]
    pub resume: bool,
    /// Compute only shard K of N (cells with index % N == K - 1) into
    /// DIR/<name>.shard-K-of-N.json; combine the shards with `merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
}

#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// Shard files DIR/<name>.shard-K-of-N.json, all N of them.
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
    /// Output directory for <name>.json and <name>.svg.
    #[arg(long, default_value = "output")]
    pub out_dir: PathBuf,
    /// Worker threads for the boundary refinement (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Refine boundaries (as `sweep --refine`).
    #[arg(long)]
    pub refine: bool,
}

#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// Sweep file with an `expect` list.
    pub file: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

#[derive(Debug, Clone, Args)]
pub struct PlotArgs {
    /// A sweep result, DIR/<name>.json; the SVG is written beside it as DIR/<name>.svg.
    pub file: PathBuf,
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
    /// Time step, units L/U [default: min(1e-3, 0.25/omega_max)].
    #[arg(long, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Largest time, units L/U.
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    pub t_max: f64,
    /// Gauss-Legendre points for the modal integrals.
    #[arg(long, default_value_t = 128)]
    pub quadrature: usize,
    /// Sine terms in the added-mass form and the pressure [default: ceil(lambda_max) + 16].
    #[arg(long)]
    pub sine_terms: Option<usize>,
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
    let model =
        Model::new(case.modes, numerics).expect("case and numerics validated by the caller");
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

/// The figure files `run --plot DIR` writes.
pub const FIGURE_FILES: [&str; 4] = ["motion.svg", "force.svg", "pressure.svg", "energy.svg"];

/// Checks every output of `run` before solving: distinct paths, directories that exist (or, for
/// --json and --csv inside the --plot directory, will be created) and can be written. Only
/// then is the --plot directory created.
fn check_run_outputs(args: &RunArgs) -> Result<(), CliError> {
    let parent = |p: &std::path::Path| {
        p.parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(std::path::Path::new("."))
            .to_path_buf()
    };
    if let (Some(j), Some(c)) = (&args.json, &args.csv) {
        if j == c {
            return Err(CliError::Input(format!(
                "--json and --csv are the same file {}",
                j.display()
            )));
        }
    }
    for (path, f) in [(&args.json, "--json"), (&args.csv, "--csv")] {
        let Some(p) = path else { continue };
        if let Some(dir) = &args.plot {
            if parent(p) == *dir {
                let clash = p
                    .file_name()
                    .is_some_and(|n| FIGURE_FILES.iter().any(|f| n == *f));
                if clash {
                    return Err(CliError::Input(format!(
                        "{f} {}: clashes with a figure that --plot writes",
                        p.display()
                    )));
                }
                // Its directory is the one --plot creates.
                continue;
            }
        }
        ensure_writable_file(p, f).map_err(CliError::Io)?;
    }
    if let Some(dir) = &args.plot {
        ensure_writable_dir(dir).map_err(|e| CliError::Io(format!("--plot: {e}")))?;
    }
    Ok(())
}

/// `plate-impact run`: returns the exit status.
pub fn run(args: &RunArgs) -> Result<i32, CliError> {
    let case = args.case.to_case()?;
    let numerics = args.numerics.to_numerics()?;
    numerics
        .check_stability(case.omega_max())
        .map_err(flag_error)?;
    let snapshot_times = match &args.snapshots {
        Some(s) => Some(parse_times(s, "--snapshots")?),
        None => None,
    };
    let motion_times = match &args.motion_times {
        Some(s) => parse_times(s, "--motion-times")?,
        None => PAPER_MOTION_TIMES.to_vec(),
    };
    check_run_outputs(args)?;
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
    {
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), "{}", report.summary());
    }
    for n in &main.notes {
        say!("{n}");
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
        say!(
            "rigid comparison (2 modes): peak force {:.1} kN/m at t = {:.4}; {} at t = {:.4}",
            r.report.peak_force_kn_per_m,
            r.report.t_peak,
            r.report.termination.words(),
            r.report.t_end
        );
        for n in &r.notes {
            say!("{n}");
        }
        r
    });
    if let Some(p) = &args.json {
        let text = serde_json::to_string_pretty(report).expect("report serialises");
        write_atomic(p, text.as_bytes())
            .map_err(|e| CliError::Io(format!("--json {}: {e}", p.display())))?;
        say!("wrote {}", p.display());
    }
    if let Some(p) = &args.csv {
        write_atomic(p, report.csv().as_bytes())
            .map_err(|e| CliError::Io(format!("--csv {}: {e}", p.display())))?;
        say!("wrote {}", p.display());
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
            say!("wrote {}", p.display());
        }
    }
    Ok(if solution.termination == Termination::Failed {
        1
    } else {
        0
    })
}

fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if !(1..=1024).contains(&n) {
            return Err(CliError::Input(format!(
                "--threads = {n}: must be an integer in [1, 1024]"
            )));
        }
        b = b.num_threads(n);
    }
    b.build()
        .map_err(|e| CliError::Input(format!("--threads: cannot start the pool: {e}")))
}

fn progress_bar(n: usize) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if std::io::stderr().is_terminal() {
        let pb = indicatif::ProgressBar::new(n as u64);
        pb.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} solves, eta {eta}")
                .expect("valid template"),
        );
        pb
    } else {
        indicatif::ProgressBar::hidden()
    }
}

/// Solves the grid points `todo` (index, alpha, V) in parallel, appending each finished cell to
/// the checkpoint from a writer thread (the parallel map itself does no I/O). If the checkpoint
/// cannot be written (a full disk), the remaining cells are skipped and the error is returned
/// at once rather than after hours of unrecorded work.
fn solve_with_checkpoint(
    plan: &crate::sweep::spec::SweepPlan,
    model: &Model,
    todo: &[(usize, f64, f64)],
    mut writer: crate::sweep::store::CheckpointWriter,
    ckpt: &std::path::Path,
    pb: &indicatif::ProgressBar,
) -> Result<Vec<(usize, crate::sweep::run::Cell)>, CliError> {
    use indicatif::ParallelProgressIterator;
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicBool, Ordering};
    let broken = std::sync::Arc::new(AtomicBool::new(false));
    let (tx, rx) = std::sync::mpsc::channel::<(usize, crate::sweep::run::Cell)>();
    let flag = broken.clone();
    let io = std::thread::spawn(move || -> std::io::Result<()> {
        for (i, c) in rx {
            if let Err(e) = writer.append(i, &c) {
                flag.store(true, Ordering::Relaxed);
                return Err(e);
            }
        }
        Ok(())
    });
    let done: Vec<Option<(usize, crate::sweep::run::Cell)>> = todo
        .par_iter()
        .progress_with(pb.clone())
        .map_with(tx, |tx, (i, a, v)| {
            if broken.load(Ordering::Relaxed) {
                return None;
            }
            let c = crate::sweep::run::solve_cell(plan, model, *a, *v);
            let _ = tx.send((*i, c.clone()));
            Some((*i, c))
        })
        .collect();
    io.join()
        .map_err(|_| CliError::Io("checkpoint writer panicked".into()))?
        .map_err(|e| CliError::Io(format!("{}: cannot write checkpoint: {e}", ckpt.display())))?;
    Ok(done.into_iter().flatten().collect())
}

/// Refinement asked for by `--refine` (with the file's tolerance or the default) or the file.
fn refine_setting(
    flag: bool,
    plan: &crate::sweep::spec::SweepPlan,
) -> Option<crate::sweep::spec::Refine> {
    if flag {
        Some(plan.refine.unwrap_or_default())
    } else {
        plan.refine
    }
}

/// `plate-impact sweep`.
pub fn sweep(args: &SweepArgs) -> Result<i32, CliError> {
    use crate::sweep::{run as sr, spec, store};
    let plan = spec::load(&args.file).map_err(|e| CliError::Input(e.to_string()))?;
    let shard = args
        .shard
        .as_deref()
        .map(store::Shard::parse)
        .transpose()
        .map_err(CliError::Input)?;
    let pool = thread_pool(args.threads)?;
    crate::output::ensure_writable_dir(&args.out_dir).map_err(CliError::Io)?;
    let refine = refine_setting(args.refine, &plan);
    let name = plan.file.name.clone();
    let stem = shard.map_or(name.clone(), |s| s.stem(&name));
    let targets: Vec<std::path::PathBuf> = match shard {
        Some(_) => vec![args.out_dir.join(format!("{stem}.json"))],
        None => vec![
            args.out_dir.join(format!("{name}.json")),
            args.out_dir.join(format!("{name}.svg")),
        ],
    };
    for t in &targets {
        if t.is_dir() {
            return Err(CliError::Io(format!("{}: is a directory", t.display())));
        }
    }
    let target_refs: Vec<&std::path::Path> = targets.iter().map(|p| p.as_path()).collect();
    crate::output::check_not_input(&args.file, &target_refs).map_err(CliError::Input)?;
    let _lock = store::StemLock::acquire(&args.out_dir, &stem).map_err(CliError::Io)?;
    let started = std::time::Instant::now();
    let points = sr::grid_points(&plan);
    let total = points.len();
    let mine: Vec<(usize, f64, f64)> = points
        .iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|s| s.owns(*i)))
        .map(|(i, (a, v))| (i, *a, *v))
        .collect();
    let ckpt = store::checkpoint_path(&args.out_dir, &stem);
    let prior = if args.resume && ckpt.exists() {
        store::read_checkpoint(&ckpt, &plan.file, total).map_err(CliError::Input)?
    } else {
        store::Checkpoint::default()
    };
    let mut have = prior.cells;
    have.retain(|i, _| shard.is_none_or(|s| s.owns(*i)));
    let todo: Vec<(usize, f64, f64)> = mine
        .iter()
        .filter(|(i, _, _)| !have.contains_key(i))
        .copied()
        .collect();
    if args.resume {
        say!(
            "resuming {}: {} of {} cells already done",
            ckpt.display(),
            have.len(),
            mine.len()
        );
    }
    let writer = store::CheckpointWriter::open(&ckpt, &stem, &plan.file, prior.valid_len)
        .map_err(CliError::Io)?;
    let model = Model::new(plan.template.modes, &plan.numerics).map_err(flag_error)?;
    let pb = progress_bar(todo.len());
    let done = pool.install(|| solve_with_checkpoint(&plan, &model, &todo, writer, &ckpt, &pb))?;
    pb.finish_and_clear();
    have.extend(done);
    if let Some(s) = shard {
        let file = store::ShardFile {
            name: name.clone(),
            spec: plan.file.clone(),
            shard: s,
            total,
            refine,
            cells: have
                .into_iter()
                .map(|(i, cell)| store::Indexed { i, cell })
                .collect(),
        };
        let failed = file
            .cells
            .iter()
            .filter(|c| c.cell.termination == Termination::Failed)
            .count();
        let json = serde_json::to_string_pretty(&file).expect("shard serialises");
        crate::output::write_all_atomic(&[(targets[0].as_path(), json.as_bytes())])
            .map_err(CliError::Io)?;
        let _ = std::fs::remove_file(&ckpt);
        say!(
            "{stem}: {} of {total} cells in {:.1} s on {} threads",
            file.cells.len(),
            started.elapsed().as_secs_f64(),
            pool.current_num_threads()
        );
        if failed > 0 {
            say!("numerical failures: {failed} cells (reasons in the JSON's `failure`)");
        }
        say!("wrote {}", targets[0].display());
        return Ok(0);
    }
    let cells: Vec<sr::Cell> = have.into_values().collect();
    finish_map(
        &plan,
        &model,
        &pool,
        cells,
        refine,
        &args.out_dir,
        started,
        Some(&ckpt),
    )?;
    Ok(0)
}

/// Refines (if asked), assembles and writes `<name>.json` and `<name>.svg` together; removes
/// the checkpoint once they are in place; prints a summary.
#[allow(clippy::too_many_arguments)]
fn finish_map(
    plan: &crate::sweep::spec::SweepPlan,
    model: &Model,
    pool: &rayon::ThreadPool,
    cells: Vec<crate::sweep::run::Cell>,
    refine: Option<crate::sweep::spec::Refine>,
    out_dir: &std::path::Path,
    started: std::time::Instant,
    checkpoint: Option<&std::path::Path>,
) -> Result<(), CliError> {
    use crate::sweep::run as sr;
    let boundaries = pool.install(|| {
        refine.map(|r| {
            let (b, n) = sr::refine(plan, model, &cells, r.tolerance_m_s);
            (b, n, r.tolerance_m_s)
        })
    });
    let result = sr::assemble(plan, cells, boundaries);
    let json = serde_json::to_string_pretty(&result).expect("result serialises");
    let svg = crate::plot::map::regime_map_svg(&result).map_err(CliError::Io)?;
    let jp = out_dir.join(format!("{}.json", result.name));
    let sp = out_dir.join(format!("{}.svg", result.name));
    crate::output::write_all_atomic(&[
        (jp.as_path(), json.as_bytes()),
        (sp.as_path(), svg.as_bytes()),
    ])
    .map_err(CliError::Io)?;
    if let Some(c) = checkpoint {
        let _ = std::fs::remove_file(c);
    }
    let counts: Vec<String> = result
        .counts
        .iter()
        .map(|(t, n)| format!("{t} {n}"))
        .collect();
    say!(
        "{}: {} cells ({}) in {:.1} s on {} threads",
        result.name,
        result.cells.len(),
        counts.join(", "),
        started.elapsed().as_secs_f64(),
        pool.current_num_threads()
    );
    if let Some(d) = result.solves.dense_equivalent {
        say!(
            "refined {} boundaries with {} solves ({} in all; a dense grid at the tolerance needs {d})",
            result.boundaries.as_ref().map_or(0, |b| b.len()),
            result.solves.refine,
            result.solves.grid + result.solves.refine
        );
    }
    if let Some(n) = result.counts.get(&Termination::Failed) {
        say!("numerical failures: {n} cells (black on the map; reasons in the JSON's `failure`)");
    }
    say!("wrote {} and {}", jp.display(), sp.display());
    Ok(())
}

/// `plate-impact merge`.
pub fn merge(args: &MergeArgs) -> Result<i32, CliError> {
    use crate::sweep::{run as sr, spec, store};
    let mut shards = Vec::new();
    for p in &args.shards {
        let text = read_regular_file(p)?;
        let s: store::ShardFile = serde_json::from_str(&text).map_err(|e| {
            let what = match serde_json::from_str::<serde_json::Value>(&text) {
                Ok(v) if v.get("cells").is_some() && v.get("shard").is_none() => {
                    "a whole sweep result, not a shard file (merge takes DIR/<name>.shard-K-of-N.json)"
                        .to_string()
                }
                _ => format!("not a shard file: {e}"),
            };
            CliError::Input(format!("{}: {what}", p.display()))
        })?;
        shards.push((p.display().to_string(), s));
    }
    let (spec_file, cells) = store::merge_shards(&shards).map_err(CliError::Input)?;
    let text = serde_json::to_string(&spec_file).expect("spec serialises");
    let plan = spec::parse(&text, &shards[0].0).map_err(|e| CliError::Input(e.to_string()))?;
    // The cells must be the spec's grid, point for point.
    let points = sr::grid_points(&plan);
    if points.len() != cells.len() {
        return Err(CliError::Input(format!(
            "{}: the shards hold {} cells but their spec's grid has {}",
            shards[0].0,
            cells.len(),
            points.len()
        )));
    }
    if let Some(i) = points
        .iter()
        .zip(&cells)
        .position(|((a, v), c)| *a != c.alpha_deg || *v != c.v_m_s)
    {
        return Err(CliError::Input(format!(
            "{}: cell {i} is at (alpha, V) = ({}, {}) but the spec's grid point is ({}, {})",
            shards[0].0, cells[i].alpha_deg, cells[i].v_m_s, points[i].0, points[i].1
        )));
    }
    // Refinement: as the shards were asked (they must agree), or --refine.
    let asked = shards[0].1.refine;
    if let Some((name, _)) = shards.iter().find(|(_, s)| s.refine != asked) {
        return Err(CliError::Input(format!(
            "{name}: its --refine setting differs from {}'s",
            shards[0].0
        )));
    }
    let pool = thread_pool(args.threads)?;
    crate::output::ensure_writable_dir(&args.out_dir).map_err(CliError::Io)?;
    let refine = if args.refine {
        Some(asked.unwrap_or_default())
    } else {
        asked
    };
    let model = Model::new(plan.template.modes, &plan.numerics).map_err(flag_error)?;
    finish_map(
        &plan,
        &model,
        &pool,
        cells,
        refine,
        &args.out_dir,
        std::time::Instant::now(),
        None,
    )?;
    Ok(0)
}

/// Reads a regular file (not a directory, FIFO or device), naming it in the error.
fn read_regular_file(p: &std::path::Path) -> Result<String, CliError> {
    let meta = std::fs::metadata(p)
        .map_err(|e| CliError::Input(format!("{}: cannot read: {e}", p.display())))?;
    if !meta.is_file() {
        return Err(CliError::Input(format!(
            "{}: cannot read: not a regular file",
            p.display()
        )));
    }
    std::fs::read_to_string(p)
        .map_err(|e| CliError::Input(format!("{}: cannot read: {e}", p.display())))
}

/// `plate-impact check`.
pub fn check(args: &CheckArgs) -> Result<i32, CliError> {
    use crate::sweep::{check as ck, spec};
    let plan = spec::load(&args.file).map_err(|e| CliError::Input(e.to_string()))?;
    if plan.expect.is_empty() {
        return Err(CliError::Input(format!(
            "{}: field `expect`: empty or missing; nothing to check",
            args.file.display()
        )));
    }
    let pool = thread_pool(args.threads)?;
    let model = Model::new(plan.template.modes, &plan.numerics).map_err(flag_error)?;
    let tol = plan.refine.unwrap_or_default().tolerance_m_s;
    let lines: Vec<ck::CheckLine> = pool.install(|| {
        plan.expect
            .iter()
            .map(|e| ck::evaluate(&plan, &model, e, tol))
            .collect()
    });
    let failed = lines.iter().filter(|l| !l.ok).count();
    for l in &lines {
        say!("{}", l.text);
    }
    say!(
        "{}: {} passed, {} failed",
        plan.file.name,
        lines.len() - failed,
        failed
    );
    Ok(if failed > 0 { 1 } else { 0 })
}

/// `plate-impact plot`.
pub fn plot(args: &PlotArgs) -> Result<i32, CliError> {
    let text = std::fs::read_to_string(&args.file)
        .map_err(|e| CliError::Input(format!("{}: cannot read: {e}", args.file.display())))?;
    let result: crate::sweep::run::SweepResult = serde_json::from_str(&text).map_err(|e| {
        CliError::Input(format!("{}: not a sweep result: {e}", args.file.display()))
    })?;
    if result.cells.len() != result.alpha_deg.len() * result.v_m_s.len() || result.cells.is_empty()
    {
        return Err(CliError::Input(format!(
            "{}: field `cells`: {} cells for a {} x {} grid",
            args.file.display(),
            result.cells.len(),
            result.alpha_deg.len(),
            result.v_m_s.len()
        )));
    }
    let svg = crate::plot::map::regime_map_svg(&result).map_err(CliError::Io)?;
    let out = args.file.with_extension("svg");
    write_atomic(&out, svg.as_bytes())
        .map_err(|e| CliError::Io(format!("{}: {e}", out.display())))?;
    say!("wrote {}", out.display());
    Ok(0)
}

/// Parses and dispatches; returns the exit status.
pub fn main_with(cli: Cli) -> i32 {
    let result = match &cli.command {
        Command::Run(a) => run(a),
        Command::Sweep(a) => sweep(a),
        Command::Check(a) => check(a),
        Command::Plot(a) => plot(a),
        Command::Merge(a) => merge(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

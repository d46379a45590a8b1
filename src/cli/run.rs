//! `plate-impact run`: one impact, its summary, and the JSON, CSV and figures asked for; with
//! `--compare-rigid` the same case with 2 modes beside it.

use super::args::{RunArgs, RunRequest};
use super::error::{flag_error, output_error, CliError};
use crate::analysis;
use crate::io::{ensure_writable_dir, ensure_writable_file, parent_dir, write_all_atomic};
use crate::params::Case;
use crate::plot::{self, RunPanel, FIGURE_FILES};
use crate::report::{RigidComparison, RunReport};
use crate::snapshots::{self, FigureData};
use crate::termination::Termination;
use std::path::PathBuf;

/// One solved run with what its outputs need.
struct Solved {
    report: RunReport,
    /// Snapshot times that were dropped, as lines for the summary.
    notes: Vec<String>,
    figures: Option<FigureData>,
}

impl Solved {
    fn panel(&self) -> Option<RunPanel<'_>> {
        self.figures.as_ref().map(|data| RunPanel {
            report: &self.report,
            data,
            letters: false,
        })
    }
}

/// Solves `case` (inputs validated by the caller) and post-processes it: the report with its
/// pressure snapshots (with a full record) and the figure data (when plotting).
fn solve_case(
    req: &RunRequest,
    case: &Case,
    snapshot_times: Option<&[f64]>,
    motion_times: Option<&[f64]>,
) -> Result<Solved, CliError> {
    let mut a =
        analysis::analyse(case, &req.numerics, req.record, snapshot_times).map_err(flag_error)?;
    a.report.assess(&req.criteria, req.material);
    let notes = a.notes();
    let scales = case.scales();
    let figures = motion_times.map(|m| snapshots::figure_data(&a.model, &a.solution, &scales, m));
    Ok(Solved {
        report: a.report,
        notes,
        figures,
    })
}

/// Checks every output of `run` before solving: distinct paths, directories that exist (or, for
/// --json and --csv inside the --plot directory, will be created) and can be written. Only
/// then is the --plot directory created.
fn check_run_outputs(args: &RunArgs) -> Result<(), CliError> {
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
            if parent_dir(p) == *dir {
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
        ensure_writable_file(p).map_err(|e| output_error(f, e))?;
    }
    if let Some(dir) = &args.plot {
        ensure_writable_dir(dir).map_err(|e| CliError::Io(format!("--plot: {e}")))?;
        for f in FIGURE_FILES {
            ensure_writable_file(&dir.join(f)).map_err(|e| output_error("--plot", e))?;
        }
    }
    Ok(())
}

/// `plate-impact run`: returns the exit status.
pub fn run(args: &RunArgs) -> Result<i32, CliError> {
    args.figures.check()?;
    let req = args.request()?;
    check_run_outputs(args)?;
    let plot_times = args.plot.as_ref().map(|_| req.motion_times.as_slice());
    let mut main = solve_case(&req, &req.case, req.snapshot_times.as_deref(), plot_times)?;
    super::output::out(format_args!("{}", main.report.summary()));
    for n in &main.notes {
        tell!("warning: {n}");
    }
    for n in ignored_flags(args, req.case.modes) {
        tell!("note: {n}");
    }
    let rigid = match args.compare_rigid {
        true => Some(compare_rigid(&req, &main.report, plot_times)?),
        false => None,
    };
    main.report.rigid_comparison = rigid.as_ref().map(|r| RigidComparison::of(&r.report));
    let other = match args.compare_separation {
        true => Some(compare_separation(&req, plot_times)?),
        false => None,
    };
    write_outputs(args, &main, rigid.as_ref(), other.as_ref())?;
    Ok(if main.report.termination == Termination::Failed {
        1
    } else {
        0
    })
}

/// The same case with 2 modes, at the main run's snapshot times (the paper's Fig. 2(d)).
fn compare_rigid(
    req: &RunRequest,
    main: &RunReport,
    plot_times: Option<&[f64]>,
) -> Result<Solved, CliError> {
    let rigid_case = Case {
        modes: 2,
        ..req.case
    };
    let main_times: Option<Vec<f64>> = main
        .snapshots
        .as_ref()
        .map(|v| v.iter().map(|s| s.t).collect());
    let times = req.snapshot_times.as_deref().or(main_times.as_deref());
    let r = solve_case(req, &rigid_case, times, plot_times)?;
    let cav = match r.report.cavitation {
        Some(true) => "cavitation",
        Some(false) => "no cavitation",
        None => "cavitation unknown",
    };
    let f = r.report.printed();
    say!(
        "rigid comparison (2 modes): peak force {} kN/m at t = {}; {} at t = {}; min pressure {} kPa ({cav})",
        f.peak_force,
        f.t_peak,
        r.report.termination.words(),
        f.t_end,
        f.min_pressure
    );
    for n in &r.notes {
        tell!("warning: {n}");
    }
    Ok(r)
}

/// The same case with the other separation model, for the force figure.
fn compare_separation(req: &RunRequest, plot_times: Option<&[f64]>) -> Result<Solved, CliError> {
    let case = Case {
        separation: super::separation::other(req.case.separation),
        ..req.case
    };
    let r = solve_case(req, &case, None, plot_times)?;
    let f = r.report.printed();
    say!(
        "separation comparison ({}): peak force {} kN/m at t = {}; {} at t = {}",
        case.separation.name(),
        f.peak_force,
        f.t_peak,
        r.report.termination.words(),
        f.t_end
    );
    Ok(r)
}

/// Writes `--json`, `--csv` and the figures of `--plot` all together or none of them.
fn write_outputs(
    args: &RunArgs,
    main: &Solved,
    rigid: Option<&Solved>,
    other: Option<&Solved>,
) -> Result<(), CliError> {
    let mut files: Vec<(PathBuf, Vec<u8>, &str)> = Vec::new();
    if let Some(p) = &args.json {
        let text = serde_json::to_string_pretty(&main.report).expect("report serialises");
        files.push((p.clone(), text.into_bytes(), "--json"));
    }
    if let Some(p) = &args.csv {
        files.push((p.clone(), main.report.csv().into_bytes(), "--csv"));
    }
    if let (Some(dir), Some(panel)) = (&args.plot, main.panel()) {
        let letters = args.panel_letters;
        let panel = RunPanel { letters, ..panel };
        let rigid_panel = rigid
            .and_then(|r| r.panel())
            .map(|p| RunPanel { letters, ..p });
        let other_panel = other
            .and_then(|r| r.panel())
            .map(|p| RunPanel { letters, ..p });
        let mut figures: Vec<(PathBuf, Vec<u8>)> =
            plot::render(&panel, rigid_panel.as_ref(), other_panel.as_ref())?
                .into_iter()
                .map(|(name, svg)| (dir.join(name), svg.into_bytes()))
                .collect();
        args.figures.add_pngs(&mut figures)?;
        files.extend(figures.into_iter().map(|(p, b)| (p, b, "--plot")));
    }
    let refs: Vec<(&std::path::Path, &[u8])> = files
        .iter()
        .map(|(p, b, _)| (p.as_path(), b.as_slice()))
        .collect();
    write_all_atomic(&refs).map_err(|e| {
        let flag = files
            .iter()
            .find(|(p, _, _)| p == e.path())
            .map_or("run", |(_, _, f)| *f);
        output_error(flag, e)
    })?;
    for (p, _, _) in &files {
        say!("wrote {}", p.display());
    }
    Ok(())
}

/// Flags given that change nothing here, which a user would otherwise take as applied (a
/// hostile pass, 2026-12-15): snapshots with no output to hold them, a rigid comparison of a
/// plate that is rigid already.
fn ignored_flags(args: &RunArgs, modes: usize) -> Vec<&'static str> {
    let mut out = Vec::new();
    if args.snapshots.is_some() && args.json.is_none() && args.csv.is_none() && args.plot.is_none()
    {
        out.push("--snapshots has no effect without --json, --csv or --plot, which hold them");
    }
    if args.compare_rigid && modes == 2 {
        out.push("--compare-rigid with 2 modes compares the rigid plate with itself");
    }
    out
}

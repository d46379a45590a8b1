//! `plate-impact run`: one impact, its summary, and the JSON, CSV and figures asked for; with
//! `--compare-rigid` the same case with 2 modes beside it.

use super::args::{RunArgs, RunRequest};
use super::error::{flag_error, CliError};
use super::run_outputs::{check_run_outputs, write_outputs};
use crate::analysis;
use crate::params::Case;
use crate::plot::RunPanel;
use crate::report::{RigidComparison, RunReport, SeparationComparison};
use crate::snapshots::{self, FigureData};
use crate::termination::Termination;

/// One solved run with what its outputs need.
pub(super) struct Solved {
    pub(super) report: RunReport,
    /// Snapshot times that were dropped, as lines for the summary.
    notes: Vec<String>,
    figures: Option<FigureData>,
}

impl Solved {
    pub(super) fn panel(&self) -> Option<RunPanel<'_>> {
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
    // `--modes auto` chooses the count of every elastic run (not the rigid comparison).
    let solve = match req.auto_modes && case.modes != 2 {
        true => analysis::analyse_auto,
        false => analysis::analyse,
    };
    let mut a = solve(case, &req.numerics, req.record, snapshot_times).map_err(flag_error)?;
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

/// `plate-impact run`: returns the exit status.
pub fn run(args: &RunArgs) -> Result<i32, CliError> {
    args.figures.check()?;
    let req = args.request()?;
    check_run_outputs(args)?;
    if super::run_outputs::to_stdout(args) {
        // The data goes to standard output: the summary and notes go to standard error.
        super::output::divert_to_stderr();
    }
    let plot_times = args.plot.as_ref().map(|_| req.motion_times.as_slice());
    if args.compare_separation {
        // The comparison's numerics are checked for its model before anything is solved (a
        // tolerance the variant refuses was refused after the main run's summary).
        let other = super::separation::other(req.case.separation);
        req.numerics.validate_for(other).map_err(flag_error)?;
    }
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
    main.report.separation_comparison = other.as_ref().map(|r| SeparationComparison {
        separation: r.report.case.separation,
        run: RigidComparison::of(&r.report),
    });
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

//! One impact from its inputs to its report: validate, build the model, solve, and (with a full
//! record) take the pressure snapshots. The shared path of `plate-impact run` and of the Python
//! package's `plate_impact.run`, so that both write the same JSON.

use crate::error::InputError;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::Case;
use crate::report::RunReport;
use crate::snapshots::{self, Skipped};
use crate::solver::{solve_with, Record, Solution};
use std::sync::Arc;

/// A solved impact with its report and the model it was solved with (for post-processing:
/// pressure profiles, plate shapes, figures).
#[derive(Debug, Clone)]
pub struct Analysis {
    pub model: Arc<Model>,
    pub solution: Solution,
    /// The run JSON; with `Record::Full` it holds the pressure snapshots.
    pub report: RunReport,
    /// Snapshot times that were not used, and why.
    pub skipped: Vec<Skipped>,
}

impl Analysis {
    /// The lines a run prints for its dropped pressure snapshots.
    pub fn notes(&self) -> Vec<String> {
        let modes = self.model.n_modes();
        self.skipped
            .iter()
            .map(|s| {
                format!(
                    "pressure snapshot at t = {} dropped ({modes} modes): {}",
                    (s.t * 1e4).round() / 1e4,
                    s.why
                )
            })
            .collect()
    }
}

/// Validates the case and the numerics, builds the model and integrates one impact: the
/// one-call entry point of the library.
///
/// ```
/// use plate_impact::{simulate, Case, Numerics, Record, Termination};
/// let rigid = Case { modes: 2, ..Case::paper() };
/// let s = simulate(&rigid, &Numerics::default(), Record::Regime).unwrap();
/// assert_eq!(s.termination, Termination::FullyWetted);
/// let kn = rigid.scales().force_n_per_m / 1e3;
/// assert!((s.peak.force * kn - 217.7).abs() < 0.1); // model.md 4.2
///
/// let bad = Case { alpha_deg: 45.0, ..Case::paper() };
/// let e = simulate(&bad, &Numerics::default(), Record::Regime).unwrap_err();
/// assert_eq!(e.field, "alpha_deg");
/// ```
pub fn simulate(case: &Case, numerics: &Numerics, record: Record) -> Result<Solution, InputError> {
    let model = prepare(case, numerics)?;
    Ok(solve_with(
        case.groups(),
        case.separation,
        &model,
        numerics,
        record,
    ))
}

/// Validates the case and the numerics (the ranges of [`Case::validate`] and
/// [`Numerics::validate`]) and gives the model, built or shared ([`Model::shared`]).
pub fn prepare(case: &Case, numerics: &Numerics) -> Result<Arc<Model>, InputError> {
    case.validate()?;
    numerics.validate_for(case.separation)?;
    Model::shared(case.modes, numerics)
}

/// Solves `case` and reports it. With `Record::Full` the report gains pressure snapshots at
/// `snapshot_times`, by default at the time of peak force and at the end of the record.
pub fn analyse(
    case: &Case,
    numerics: &Numerics,
    record: Record,
    snapshot_times: Option<&[f64]>,
) -> Result<Analysis, InputError> {
    let model = prepare(case, numerics)?;
    let solution = solve_with(case.groups(), case.separation, &model, numerics, record);
    let mut report = RunReport::new(case, numerics, &solution);
    let mut skipped = Vec::new();
    if record == Record::Full {
        // The end: the last recorded state (the event's point, except at a wetting jump, whose
        // pressure is singular there: the last point before it).
        let last = solution
            .history
            .as_ref()
            .and_then(|h| h.t.last().copied())
            .unwrap_or(solution.t_end);
        let default = [solution.peak.t, last];
        let times = snapshot_times.unwrap_or(&default);
        let (snaps, dropped) =
            snapshots::pressure_snapshots(&model, &solution, &case.scales(), times);
        report.snapshots = Some(snaps);
        skipped = dropped;
    }
    Ok(Analysis {
        model,
        solution,
        report,
        skipped,
    })
}

/// [`analyse`] with the mode count chosen by [`crate::modes_rule`] (`modes: "auto"`;
/// `case.modes` is ignored). The report carries the choice in `modes_auto`.
pub fn analyse_auto(
    case: &Case,
    numerics: &Numerics,
    record: Record,
    snapshot_times: Option<&[f64]>,
) -> Result<Analysis, InputError> {
    let g = case.groups();
    let (mut a, choice) = crate::modes_rule::choose(g.mu, g.gamma, |n| {
        let trial = Case { modes: n, ..*case };
        let a = analyse(&trial, numerics, record, snapshot_times)?;
        let share = a.solution.last_mode_share;
        let usable = a.solution.termination != crate::termination::Termination::Failed;
        Ok((a, share, usable))
    })?;
    a.report.modes_auto = Some(choice);
    Ok(a)
}

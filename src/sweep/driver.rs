//! The sweep driver: plan -> this shard's cells -> the ones a checkpoint does not hold yet ->
//! a pure parallel map of solves (`grid.rs`: each finished cell appended to the checkpoint by a
//! writer thread; no I/O inside the map) -> cells in grid order -> refinement -> the map
//! document, its JSON, SVGs (class map and field maps) and CSV written as one all-or-none set,
//! or a shard file. The checkpoint is removed once the result is in place.
//!
//! Every path the sweep writes is checked before it solves; `DIR/<stem>.lock` is held
//! throughout and checked before each write (a directory deleted and recreated under a running
//! sweep stops it instead of letting two sweeps write one place). An existing checkpoint is
//! refused unless the options say to resume it or to start afresh. [`Options::cancel`] stops
//! the sweep between cells: [`SweepError::Interrupted`] says how many cells the checkpoint
//! holds.
//!
//! Runs on the current rayon pool (`pool.install(|| execute(..))` to choose the threads) and
//! reports progress through an [`Observer`]; it prints nothing and installs no signal handler.

use super::cancel::Cancel;
use super::cell::Cell;
use super::checkpoint::{self, checkpoint_path, read_checkpoint, Checkpoint, CheckpointError};
use super::checkpoint::{CheckpointWriter, Indexed, Sealed};
use super::fields::map_files;
use super::parallel::{missing, owned, solve_grid, solve_points};
use super::plan::{Refine, SweepPlan};
use super::refine::refine_observed;
use super::result::SweepResult;
use super::shard::{Merged, Shard, ShardFile};
use super::table;
use crate::io::{self, IoError, LockFile, LockProbe};
use crate::model::Model;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Where and how a sweep runs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Options {
    /// Directory of the result, the checkpoint and the lock.
    pub out_dir: PathBuf,
    /// Compute only this shard's cells into a shard file.
    pub shard: Option<Shard>,
    /// Continue from the checkpoint, solving only the cells it does not hold.
    pub resume: bool,
    /// Discard an existing checkpoint and start over. With neither this nor `resume`, an
    /// existing checkpoint is refused ([`SweepError::CheckpointExists`]) and left untouched.
    pub fresh: bool,
    /// Boundary refinement after the grid (not for a shard: merging refines).
    pub refine: Option<Refine>,
    /// The sweep file, which no output may overwrite.
    pub input: Option<PathBuf>,
    /// Set to stop the sweep (see [`Cancel`]).
    pub cancel: Cancel,
}

pub use observer::{Observer, Quiet};

/// A sweep that could not run to its end. Nothing half-written is left: results are written
/// whole, and the checkpoint keeps every finished cell for a resume.
#[derive(Debug, Error)]
pub enum SweepError {
    #[error(transparent)]
    Io(#[from] IoError),
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// Another sweep of the same stem is writing into the same directory.
    #[error("{}: another sweep is writing {stem} in {} now", lock.display(), dir.display())]
    Busy {
        lock: PathBuf,
        stem: String,
        dir: PathBuf,
    },
    /// The figures could not be drawn (the drawer's message).
    #[error("{0}")]
    Figures(String),
    /// A checkpoint is there and the options say neither to resume it nor to start afresh.
    #[error("{}: a checkpoint of an interrupted sweep is there ({cells} cells saved)", path.display())]
    CheckpointExists { path: PathBuf, cells: usize },
    /// Cancelled: the checkpoint holds `saved` of this run's `total` cells.
    #[error("interrupted: {saved} of {total} cells saved in {}", checkpoint.display())]
    Interrupted {
        checkpoint: PathBuf,
        saved: usize,
        total: usize,
    },
    /// Cancelled before the result was written, with no checkpoint (a merge): nothing written.
    #[error("interrupted before the result was written; nothing written")]
    Cancelled,
}

/// What the end of a sweep or a merge needs besides the cells: the stop flag, the lock that
/// must still hold when the files are written, and the observer.
pub struct Context<'a> {
    pub cancel: &'a Cancel,
    pub lock: LockProbe,
    pub draw: DrawMaps,
    pub observer: &'a dyn Observer,
}

/// Draws a map document's figures: the SVG texts of its class map and field maps, in the order
/// of [`map_files`]. The figure layer's `plot::map::figures`, handed in by the front end (the
/// command line, Python), so that the driver writes documents and imports no drawing code.
pub type DrawMaps = fn(&SweepResult) -> Result<Vec<String>, String>;

/// A finished sweep: the map written as `<name>.json`, `<name>.svg`, ..., or a shard file.
#[allow(clippy::large_enum_variant)] // returned once per sweep
#[derive(Debug)]
pub enum Finished {
    Map(MapWritten),
    Shard {
        file: ShardFile,
        path: PathBuf,
        stem: String,
    },
}

/// A map document and its files: JSON, class map, field maps and CSV (`files`, in that order;
/// see [`map_files`]).
#[derive(Debug)]
pub struct MapWritten {
    pub result: SweepResult,
    pub json: PathBuf,
    pub svg: PathBuf,
    pub files: Vec<PathBuf>,
}

/// Runs a sweep to its end: see the module documentation.
pub fn execute(
    plan: &SweepPlan,
    model: &Model,
    options: &Options,
    (draw, observer): (DrawMaps, &dyn Observer),
) -> Result<Finished, SweepError> {
    let name = &plan.file.name;
    let stem = options.shard.map_or(name.clone(), |s| s.stem(name));
    let targets = prepare_outputs(options, plan, &stem)?;
    let lock = lock(&options.out_dir, &stem, observer)?;
    let ckpt = checkpoint_path(&options.out_dir, &stem);
    if ckpt.exists() && !options.resume && !options.fresh {
        let cells = checkpoint::saved_cells(&ckpt);
        return Err(SweepError::CheckpointExists { path: ckpt, cells });
    }
    let points = plan.grid.points();
    let mine = owned(&points, options.shard);
    let found = options.resume && ckpt.exists();
    let prior = match found {
        true => resume_from(&ckpt, plan, &points)?,
        false => Checkpoint::default(),
    };
    let mut have = prior.cells;
    have.retain(|i, _| options.shard.is_none_or(|s| s.owns(*i)));
    let todo = missing(&mine, &have);
    if found {
        observer.resumed(&ckpt, have.len(), mine.len());
    } else if options.resume {
        observer.nothing_to_resume(&ckpt);
    }
    let writer = CheckpointWriter::open(&ckpt, &stem, &plan.file, prior.valid_len)?;
    let guard = (&options.cancel, lock.probe());
    have.extend(solve_grid(plan, model, &todo, writer, guard, observer)?);
    observer.grid_done();
    let interrupted = |saved| SweepError::Interrupted {
        checkpoint: ckpt.clone(),
        saved,
        total: mine.len(),
    };
    if options.cancel.is_cancelled() {
        return Err(interrupted(have.len()));
    }
    let ctx = Context {
        cancel: &options.cancel,
        lock: lock.probe(),
        draw,
        observer,
    };
    let finished = match options.shard {
        Some(shard) => {
            let file = ShardFile {
                format_version: crate::provenance::FORMAT_VERSION,
                generator: crate::provenance::generator(),
                name: name.clone(),
                spec: plan.file.clone(),
                shard,
                total: points.len(),
                refine: options.refine,
                cells: have
                    .into_iter()
                    .map(|(i, cell)| Sealed::new(Indexed { i, cell }))
                    .collect(),
                lines: Vec::new(),
            };
            write_shard(file, &targets[0], stem, &ctx.lock)?
        }
        None => {
            let saved = have.len();
            let cells = have.into_values().collect();
            let map = complete_map(plan, model, cells, options.refine, &options.out_dir, &ctx);
            Finished::Map(map.map_err(|e| match e {
                SweepError::Cancelled => interrupted(saved),
                e => e,
            })?)
        }
    };
    if lock.probe().holds() {
        io::remove_regular(&ckpt);
    }
    Ok(finished)
}

/// The checkpoint at `ckpt` read for a resume: every line's digest and grid point checked,
/// and every cell by the consistency check `plot` runs on a map.
fn resume_from(
    ckpt: &Path,
    plan: &SweepPlan,
    points: &[super::grid::At],
) -> Result<Checkpoint, SweepError> {
    let read = read_checkpoint(ckpt, &plan.file, points)?;
    read.check(ckpt, |c| super::verify::cell_follows(plan, c))?;
    Ok(read)
}

/// Writes a shard file, if the lock still holds.
fn write_shard(
    file: ShardFile,
    path: &Path,
    stem: String,
    lock: &LockProbe,
) -> Result<Finished, SweepError> {
    let json = serde_json::to_string_pretty(&file).expect("shard serialises");
    lock.check()?;
    io::write_all_atomic(&[(path, json.as_bytes())])?;
    Ok(Finished::Shard {
        file,
        path: path.to_path_buf(),
        stem,
    })
}

/// Checks before any work that every file the sweep writes can be written: the directory
/// (created if need be), names the file system takes (the checkpoint's and the lock's too), no
/// directory or special file in the way of a result file (the JSON, every SVG, the CSV), and
/// no result over the input file. Returns the result files.
fn prepare_outputs(
    options: &Options,
    plan: &SweepPlan,
    stem: &str,
) -> Result<Vec<PathBuf>, IoError> {
    let dir = &options.out_dir;
    io::ensure_writable_dir(dir)?;
    let targets: Vec<PathBuf> = match options.shard {
        Some(_) => vec![dir.join(format!("{stem}.json"))],
        None => result_paths(dir, plan),
    };
    for p in [checkpoint_path(dir, stem), lock_path(dir, stem)] {
        io::check_name_length(&p)?;
        io::refuse_special(&p)?;
    }
    for t in &targets {
        io::ensure_regular_output(t)?;
    }
    if let Some(input) = &options.input {
        let refs: Vec<&Path> = targets.iter().map(|p| p.as_path()).collect();
        io::check_not_input(input, &refs)?;
    }
    Ok(targets)
}

/// The files of the map of `plan` in `dir`, in the order of [`map_files`].
pub fn result_paths(dir: &Path, plan: &SweepPlan) -> Vec<PathBuf> {
    map_files(&plan.file.name, &plan.maps)
        .iter()
        .map(|f| dir.join(f))
        .collect()
}

fn lock_path(dir: &Path, stem: &str) -> PathBuf {
    dir.join(format!("{stem}.lock"))
}

/// `DIR/<stem>.lock`, held while a sweep (or a merge) writes that stem's files: a second one
/// into the same place fails at once instead of corrupting the checkpoint. On a file system
/// without locks the observer hears of it and the sweep goes on.
fn lock(dir: &Path, stem: &str, observer: &dyn Observer) -> Result<LockFile, SweepError> {
    let lock = LockFile::acquire(&lock_path(dir, stem)).map_err(|e| match e {
        IoError::Locked { path } => SweepError::Busy {
            lock: path,
            stem: stem.to_string(),
            dir: dir.to_path_buf(),
        },
        e => e.into(),
    })?;
    if let Some(why) = lock.unsupported() {
        observer.unlocked(lock.probe().path(), why);
    }
    Ok(lock)
}

/// Refines (if asked), assembles and writes the map's files (JSON, SVGs, CSV: see [`map_files`])
/// into `out_dir` all together or none, if the lock still holds. Used by [`execute`] and by [`merge_map`]. Cancelled
/// during the refinement: [`SweepError::Cancelled`], nothing written.
pub fn complete_map(
    plan: &SweepPlan,
    model: &Model,
    cells: Vec<Cell>,
    refinement: Option<Refine>,
    out_dir: &Path,
    ctx: &Context,
) -> Result<MapWritten, SweepError> {
    let result = assemble(plan, model, cells, refinement, (ctx.cancel, ctx.observer))?;
    let mut texts = vec![serde_json::to_string_pretty(&result).expect("result serialises")];
    texts.extend((ctx.draw)(&result).map_err(SweepError::Figures)?);
    texts.push(table::csv(&result));
    let paths = result_paths(out_dir, plan);
    debug_assert_eq!(paths.len(), texts.len());
    let pairs: Vec<(&Path, &[u8])> = paths
        .iter()
        .zip(&texts)
        .map(|(p, t)| (p.as_path(), t.as_bytes()))
        .collect();
    ctx.lock.check()?;
    io::write_all_atomic(&pairs)?;
    Ok(MapWritten {
        result,
        json: paths[0].clone(),
        svg: paths[1].clone(),
        files: paths,
    })
}

/// The map document of the cells in grid order: refined (if asked) and assembled, as
/// [`complete_map`] and [`compute`] (and the Python package's merge in memory) do. Cancelled
/// during the refinement: [`SweepError::Cancelled`].
pub fn assemble(
    plan: &SweepPlan,
    model: &Model,
    cells: Vec<Cell>,
    refinement: Option<Refine>,
    (cancel, observer): (&Cancel, &dyn Observer),
) -> Result<SweepResult, SweepError> {
    let refined = match refinement {
        Some(r) => Some(
            refine_observed(plan, model, &cells, r.tolerance, observer, cancel)
                .ok_or(SweepError::Cancelled)?,
        ),
        None => None,
    };
    if cancel.is_cancelled() {
        return Err(SweepError::Cancelled);
    }
    Ok(SweepResult::assemble(plan, cells, refined))
}

/// A whole sweep in memory, for callers that want the map document and no files (the Python
/// package): the parallel map of [`execute`] over every grid point, without checkpoint or lock,
/// then the same refinement and assembly, so `serde_json::to_string_pretty` of the result is
/// the JSON `execute` writes. Cancelled: [`SweepError::Cancelled`], the cells solved dropped.
pub fn compute(
    plan: &SweepPlan,
    model: &Model,
    refinement: Option<Refine>,
    cancel: &Cancel,
    observer: &dyn Observer,
) -> Result<SweepResult, SweepError> {
    let todo = owned(&plan.grid.points(), None);
    observer.solving(todo.len());
    let stop = || cancel.is_cancelled();
    let cells = solve_points(plan, model, &todo, &stop, &|_, _| {}, observer);
    observer.grid_done();
    if cancel.is_cancelled() {
        return Err(SweepError::Cancelled);
    }
    let cells = cells.into_iter().map(|(_, c)| c).collect();
    assemble(plan, model, cells, refinement, (cancel, observer))
}

mod merge;
pub use merge::merge_map;

mod observer;

#[cfg(test)]
mod tests;

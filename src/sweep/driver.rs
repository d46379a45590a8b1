//! The sweep driver: plan -> this shard's cells -> the ones a checkpoint does not hold yet ->
//! a pure parallel map of solves (each finished cell appended to the checkpoint by a writer
//! thread; no I/O inside the map) -> cells in grid order -> refinement -> the map document, its
//! JSON, SVGs and CSV written together, or a shard file. The checkpoint is removed once the result is
//! in place.
//!
//! Runs on the current rayon pool (`pool.install(|| execute(..))` to choose the threads) and
//! reports progress through an [`Observer`]; it prints nothing.

use super::cell::{solve_cell, Cell};
use super::checkpoint::{checkpoint_path, read_checkpoint, Checkpoint, CheckpointError};
use super::checkpoint::{CheckpointWriter, Indexed};
use super::fields::map_files;
use super::plan::{Refine, SweepPlan};
use super::refine::refine;
use super::result::SweepResult;
use super::shard::{Shard, ShardFile};
use super::table;
use crate::io::{self, IoError, LockFile};
use crate::model::Model;
use crate::plot::PlotError;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use thiserror::Error;

/// Where and how a sweep runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Directory of the result, the checkpoint and the lock.
    pub out_dir: PathBuf,
    /// Compute only this shard's cells into a shard file.
    pub shard: Option<Shard>,
    /// Continue from the checkpoint, solving only the cells it does not hold.
    pub resume: bool,
    /// Boundary refinement after the grid (not for a shard: merging refines).
    pub refine: Option<Refine>,
    /// The sweep file, which no output may overwrite.
    pub input: Option<PathBuf>,
}

/// What a sweep tells its caller while it runs. [`Observer::solved`] is called from the
/// worker threads.
pub trait Observer: Sync {
    /// Resuming from `checkpoint`, which holds `done` of this run's `mine` cells.
    fn resumed(&self, _checkpoint: &Path, _done: usize, _mine: usize) {}
    /// `cells` solves are about to start.
    fn solving(&self, _cells: usize) {}
    /// One cell is solved.
    fn solved(&self) {}
    /// The grid is solved (refinement may follow).
    fn grid_done(&self) {}
}

/// An observer that wants to hear nothing.
pub struct Quiet;

impl Observer for Quiet {}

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
    #[error(transparent)]
    Plot(#[from] PlotError),
}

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

/// A map document and its files: JSON, class map, field maps and CSV (`files`, in order).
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
    observer: &dyn Observer,
) -> Result<Finished, SweepError> {
    let name = &plan.file.name;
    let stem = options.shard.map_or(name.clone(), |s| s.stem(name));
    let targets = prepare_outputs(options, plan, &stem)?;
    let _lock = lock(&options.out_dir, &stem)?;
    let points: Vec<(f64, f64)> = plan.grid.points().iter().map(|p| (p.x.1, p.y.1)).collect();
    let mine = owned(&points, options.shard);
    let ckpt = checkpoint_path(&options.out_dir, &stem);
    let prior = if options.resume && ckpt.exists() {
        read_checkpoint(&ckpt, &plan.file, points.len())?
    } else {
        Checkpoint::default()
    };
    let mut have = prior.cells;
    have.retain(|i, _| options.shard.is_none_or(|s| s.owns(*i)));
    let todo = missing(&mine, &have);
    if options.resume {
        observer.resumed(&ckpt, have.len(), mine.len());
    }
    let writer = CheckpointWriter::open(&ckpt, &stem, &plan.file, prior.valid_len)?;
    have.extend(solve_with_checkpoint(plan, model, &todo, writer, observer)?);
    observer.grid_done();
    let finished = match options.shard {
        Some(shard) => {
            let file = ShardFile {
                name: name.clone(),
                spec: plan.file.clone(),
                shard,
                total: points.len(),
                refine: options.refine,
                cells: have
                    .into_iter()
                    .map(|(i, cell)| Indexed { i, cell })
                    .collect(),
            };
            let json = serde_json::to_string_pretty(&file).expect("shard serialises");
            io::write_all_atomic(&[(targets[0].as_path(), json.as_bytes())])?;
            Finished::Shard {
                file,
                path: targets[0].clone(),
                stem,
            }
        }
        None => {
            let cells = have.into_values().collect();
            Finished::Map(complete_map(
                plan,
                model,
                cells,
                options.refine,
                &options.out_dir,
            )?)
        }
    };
    let _ = std::fs::remove_file(&ckpt);
    Ok(finished)
}

/// Checks before any work that the outputs can be written: the directory (created if need
/// be), no directory in the way of a result file, and no result over the input file. Returns
/// the result files.
fn prepare_outputs(
    options: &Options,
    plan: &SweepPlan,
    stem: &str,
) -> Result<Vec<PathBuf>, IoError> {
    let dir = &options.out_dir;
    io::ensure_writable_dir(dir)?;
    let targets: Vec<PathBuf> = match options.shard {
        Some(_) => vec![dir.join(format!("{stem}.json"))],
        None => map_files(&plan.file.name, &plan.maps)
            .iter()
            .map(|f| dir.join(f))
            .collect(),
    };
    if let Some(t) = targets.iter().find(|t| t.is_dir()) {
        return Err(IoError::IsDir { path: t.clone() });
    }
    if let Some(input) = &options.input {
        let refs: Vec<&Path> = targets.iter().map(|p| p.as_path()).collect();
        io::check_not_input(input, &refs)?;
    }
    Ok(targets)
}

/// `DIR/<stem>.lock`, held while a sweep writes that stem's files: a second sweep into the same
/// place fails at once instead of corrupting the checkpoint.
fn lock(dir: &Path, stem: &str) -> Result<LockFile, SweepError> {
    LockFile::acquire(&dir.join(format!("{stem}.lock"))).map_err(|e| match e {
        IoError::Locked { path } => SweepError::Busy {
            lock: path,
            stem: stem.to_string(),
            dir: dir.to_path_buf(),
        },
        e => e.into(),
    })
}

/// The grid points (index, x, y) that `shard` computes; all of them without a shard.
fn owned(points: &[(f64, f64)], shard: Option<Shard>) -> Vec<(usize, f64, f64)> {
    points
        .iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|s| s.owns(*i)))
        .map(|(i, (a, v))| (i, *a, *v))
        .collect()
}

/// The points of `mine` that `have` does not hold yet.
fn missing(mine: &[(usize, f64, f64)], have: &BTreeMap<usize, Cell>) -> Vec<(usize, f64, f64)> {
    mine.iter()
        .filter(|(i, _, _)| !have.contains_key(i))
        .copied()
        .collect()
}

/// Solves the grid points `todo` (index, x, y) in parallel, appending each finished cell to
/// the checkpoint from a writer thread (the parallel map itself does no I/O). If the checkpoint
/// cannot be written (a full disk), the remaining cells are skipped and the error is returned
/// at once rather than after hours of unrecorded work.
fn solve_with_checkpoint(
    plan: &SweepPlan,
    model: &Model,
    todo: &[(usize, f64, f64)],
    mut writer: CheckpointWriter,
    observer: &dyn Observer,
) -> Result<Vec<(usize, Cell)>, CheckpointError> {
    let broken = std::sync::Arc::new(AtomicBool::new(false));
    let (tx, rx) = std::sync::mpsc::channel::<(usize, Cell)>();
    let flag = broken.clone();
    let appender = std::thread::spawn(move || -> Result<(), CheckpointError> {
        for (i, c) in rx {
            if let Err(e) = writer.append(i, &c) {
                flag.store(true, Ordering::Relaxed);
                return Err(e);
            }
        }
        Ok(())
    });
    observer.solving(todo.len());
    let done: Vec<Option<(usize, Cell)>> = todo
        .par_iter()
        .map_with(tx, |tx, (i, a, v)| {
            if broken.load(Ordering::Relaxed) {
                return None;
            }
            let c = solve_cell(plan, model, *a, *v);
            let _ = tx.send((*i, c.clone()));
            observer.solved();
            Some((*i, c))
        })
        .collect();
    appender
        .join()
        .map_err(|_| CheckpointError::WriterPanicked)??;
    Ok(done.into_iter().flatten().collect())
}

/// Refines (if asked), assembles and writes the map's files (see [`map_files`]) into `out_dir`
/// together. Used by [`execute`] and by a merge of shards.
pub fn complete_map(
    plan: &SweepPlan,
    model: &Model,
    cells: Vec<Cell>,
    refinement: Option<Refine>,
    out_dir: &Path,
) -> Result<MapWritten, SweepError> {
    let refined = refinement.map(|r| refine(plan, model, &cells, r.tolerance));
    let result = SweepResult::assemble(plan, cells, refined);
    let mut texts = vec![serde_json::to_string_pretty(&result).expect("result serialises")];
    texts.extend(crate::plot::map::all_maps(&result)?);
    texts.push(table::csv(&result));
    let paths: Vec<PathBuf> = map_files(&result.name, &result.maps)
        .iter()
        .map(|f| out_dir.join(f))
        .collect();
    let pairs: Vec<(&Path, &[u8])> = paths
        .iter()
        .zip(&texts)
        .map(|(p, t)| (p.as_path(), t.as_bytes()))
        .collect();
    io::write_all_atomic(&pairs)?;
    Ok(MapWritten {
        result,
        json: paths[0].clone(),
        svg: paths[1].clone(),
        files: paths,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::termination::Termination;
    use std::sync::atomic::AtomicUsize;

    /// A rigid 2 x 2 grid (four solves of about 10 ms).
    fn plan() -> SweepPlan {
        super::super::spec::parse(
            r#"{"name": "d", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
            "alpha_deg": {"from": 6.0, "to": 10.0, "count": 2},
            "v_m_s": {"from": 2.0, "to": 6.0, "count": 2}}"#,
            "d.json",
        )
        .unwrap()
    }

    fn options(dir: &Path) -> Options {
        Options {
            out_dir: dir.to_path_buf(),
            shard: None,
            resume: false,
            refine: None,
            input: None,
        }
    }

    #[derive(Default)]
    struct Count {
        resumed: std::sync::Mutex<Option<(usize, usize)>>,
        solving: AtomicUsize,
        solved: AtomicUsize,
    }

    impl Observer for Count {
        fn resumed(&self, _: &Path, done: usize, mine: usize) {
            *self.resumed.lock().unwrap() = Some((done, mine));
        }
        fn solving(&self, n: usize) {
            self.solving.store(n, Ordering::Relaxed);
        }
        fn solved(&self) {
            self.solved.fetch_add(1, Ordering::Relaxed);
        }
    }

    #[test]
    fn the_shards_partition_the_grid() {
        let points: Vec<(f64, f64)> = (0..11).map(|i| (i as f64, 0.0)).collect();
        for n in 1..5 {
            let mut seen: Vec<usize> = (1..=n)
                .flat_map(|k| owned(&points, Some(Shard { k, n })))
                .map(|(i, _, _)| i)
                .collect();
            seen.sort_unstable();
            assert_eq!(seen, (0..11).collect::<Vec<_>>(), "n = {n}");
        }
        // Shard 2 of 3 of a 2 x 2 grid holds cell 1 alone, and its file says so.
        let dir = tempfile::tempdir().unwrap();
        let opts = Options {
            shard: Some(Shard { k: 2, n: 3 }),
            ..options(dir.path())
        };
        let Finished::Shard { file, path, .. } =
            execute(&plan(), &plan().model(), &opts, &Quiet).unwrap()
        else {
            panic!("not a shard")
        };
        assert_eq!(file.cells.iter().map(|c| c.i).collect::<Vec<_>>(), vec![1]);
        assert_eq!(file.total, 4);
        assert!(path.ends_with("d.shard-2-of-3.json") && path.exists());
    }

    #[test]
    fn resume_solves_only_the_cells_the_checkpoint_lacks() {
        let dir = tempfile::tempdir().unwrap();
        let plan = plan();
        // A checkpoint holding cell 1 with values no solve gives.
        let mut mark = solve_cell(&plan, &plan.model(), 6.0, 6.0);
        mark.termination = Termination::TimeLimit;
        mark.t_end = 123.0;
        let ckpt = checkpoint_path(dir.path(), "d");
        let mut w = CheckpointWriter::open(&ckpt, "d", &plan.file, None).unwrap();
        w.append(1, &mark).unwrap();
        drop(w);
        let count = Count::default();
        let opts = Options {
            resume: true,
            ..options(dir.path())
        };
        let Finished::Map(map) = execute(&plan, &plan.model(), &opts, &count).unwrap() else {
            panic!("not a map")
        };
        assert_eq!(*count.resumed.lock().unwrap(), Some((1, 4)));
        assert_eq!(count.solving.load(Ordering::Relaxed), 3);
        assert_eq!(count.solved.load(Ordering::Relaxed), 3);
        assert_eq!(map.result.cells[1], mark);
        assert_ne!(map.result.cells[0].termination, Termination::TimeLimit);
        assert!(map.json.exists() && map.svg.exists());
        assert!(!ckpt.exists(), "checkpoint left after success");
        assert!(!dir.path().join("d.lock").exists(), "lock left");
    }
}

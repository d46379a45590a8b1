//! The solving part of a sweep: which grid points a shard owns, which of them a checkpoint
//! lacks, and the parallel map that solves them, a writer thread appending each finished cell to the
//! checkpoint (the map itself does no I/O). The map stops early, finishing the cells in flight,
//! when the sweep is cancelled, when the checkpoint cannot be written, or when the lock file is
//! found deleted or replaced (another sweep may own the directory then).

use super::cancel::Cancel;
use super::cell::{solve_cell, Cell};
use super::checkpoint::CheckpointWriter;
use super::driver::{Observer, SweepError};
use super::grid::At;
use super::plan::SweepPlan;
use super::shard::Shard;
use crate::io::LockProbe;
use crate::model::Model;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// The grid points (index, x, y) that `shard` computes; all of them without a shard.
pub(super) fn owned(points: &[At], shard: Option<Shard>) -> Vec<(usize, f64, f64)> {
    points
        .iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|s| s.owns(*i)))
        .map(|(i, p)| (i, p.x.1, p.y.1))
        .collect()
}

/// The points of `mine` that `have` does not hold yet.
pub(super) fn missing(
    mine: &[(usize, f64, f64)],
    have: &BTreeMap<usize, Cell>,
) -> Vec<(usize, f64, f64)> {
    mine.iter()
        .filter(|(i, _, _)| !have.contains_key(i))
        .copied()
        .collect()
}

/// Solves the grid points `todo` (index, x, y) in parallel, appending each finished cell to
/// the checkpoint from a writer thread. If the checkpoint cannot be written (a full disk) or the
/// lock is lost, the remaining cells are skipped and the error is returned at once rather than
/// after hours of unrecorded work. Once `cancel` is set the remaining cells are skipped too;
/// the cells solved so far are returned (and are in the checkpoint, flushed and synced).
pub(super) fn solve_grid(
    plan: &SweepPlan,
    model: &Model,
    todo: &[(usize, f64, f64)],
    mut writer: CheckpointWriter,
    (cancel, lock): (&Cancel, LockProbe),
    observer: &dyn Observer,
) -> Result<Vec<(usize, Cell)>, SweepError> {
    let broken = Arc::new(AtomicBool::new(false));
    let (tx, rx) = std::sync::mpsc::channel::<(usize, Cell)>();
    let flag = broken.clone();
    let appender = std::thread::spawn(move || -> Result<(), SweepError> {
        let mut append = |i, c: &Cell| -> Result<(), SweepError> {
            lock.check()?;
            Ok(writer.append(i, c)?)
        };
        for (i, c) in rx {
            if let Err(e) = append(i, &c) {
                flag.store(true, Ordering::Relaxed);
                return Err(e);
            }
        }
        Ok(writer.finish()?)
    });
    observer.solving(todo.len());
    let stop = || broken.load(Ordering::Relaxed) || cancel.is_cancelled();
    let sink = |i: usize, c: &Cell| {
        let _ = tx.send((i, c.clone()));
    };
    let done = solve_points(plan, model, todo, &stop, &sink, observer);
    drop(tx);
    appender
        .join()
        .map_err(|_| super::checkpoint::CheckpointError::WriterPanicked)??;
    Ok(done)
}

/// The parallel map itself, shared by the checkpointed sweep ([`solve_grid`]) and the sweep in
/// memory ([`super::driver::compute`]): solves the points of `todo` (index, x, y), hands each
/// finished cell to `sink`, and skips the remaining points once `stop` says so. The cells come
/// back in the order of `todo`, whatever the thread count.
pub(super) fn solve_points(
    plan: &SweepPlan,
    model: &Model,
    todo: &[(usize, f64, f64)],
    stop: &(dyn Fn() -> bool + Sync),
    sink: &(dyn Fn(usize, &Cell) + Sync),
    observer: &dyn Observer,
) -> Vec<(usize, Cell)> {
    let done: Vec<Option<(usize, Cell)>> = todo
        .par_iter()
        .map(|(i, x, y)| {
            if stop() {
                return None;
            }
            let c = solve_cell(plan, model, *x, *y);
            sink(*i, &c);
            observer.solved();
            Some((*i, c))
        })
        .collect();
    done.into_iter().flatten().collect()
}

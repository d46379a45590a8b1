//! Unit tests of the driver: shards, resume, refusal of a checkpoint, cancellation.
use super::*;
use crate::sweep::grid::At;
use crate::sweep::input::Input;
use crate::termination::Termination;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The figure layer's drawer, as the front ends hand it in.
const DRAW: DrawMaps = crate::plot::map::figures;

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
        ..Options::default()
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
    let axes = [Input::ThicknessM, Input::VMS];
    let points: Vec<At> = (0..11).map(|i| At::new(axes, i as f64, 0.0)).collect();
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
        execute(&plan(), &plan().model(), &opts, (DRAW, &Quiet)).unwrap()
    else {
        panic!("not a shard")
    };
    assert_eq!(
        file.cells.iter().map(|c| c.indexed.i).collect::<Vec<_>>(),
        vec![1]
    );
    assert_eq!(file.total, 4);
    assert!(path.ends_with("d.shard-2-of-3.json") && path.exists());
}

#[test]
fn resume_solves_only_the_cells_the_checkpoint_lacks() {
    let dir = tempfile::tempdir().unwrap();
    let plan = plan();
    // A checkpoint holding cell 1 with a class no solve gives, consistent otherwise (a resume
    // runs plot's consistency check on each line).
    let mut mark = solve_cell_at(&plan, 1);
    mark.termination = Termination::TimeLimit;
    mark.cavitation = plan
        .criteria
        .cavitation(mark.min_pressure_kpa, Termination::TimeLimit);
    let ckpt = checkpoint_path(dir.path(), "d");
    let mut w = CheckpointWriter::open(&ckpt, "d", &plan.file, None).unwrap();
    w.append(1, &mark).unwrap();
    drop(w);
    let count = Count::default();
    let opts = Options {
        resume: true,
        ..options(dir.path())
    };
    let Finished::Map(map) = execute(&plan, &plan.model(), &opts, (DRAW, &count)).unwrap() else {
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

/// An observer that acts after the first solved cell.
struct After<F: Fn() + Sync>(F);

impl<F: Fn() + Sync> Observer for After<F> {
    fn solved(&self) {
        (self.0)();
    }
}

#[test]
fn an_existing_checkpoint_is_refused_without_resume_or_fresh() {
    // issue 11: a rerun without --resume once truncated the checkpoint and began from zero.
    let dir = tempfile::tempdir().unwrap();
    let plan = plan();
    let ckpt = checkpoint_path(dir.path(), "d");
    let mut w = CheckpointWriter::open(&ckpt, "d", &plan.file, None).unwrap();
    w.append(1, &solve_cell_at(&plan, 1)).unwrap();
    w.finish().unwrap();
    let before = std::fs::read(&ckpt).unwrap();
    let e = execute(&plan, &plan.model(), &options(dir.path()), (DRAW, &Quiet)).unwrap_err();
    assert!(
        matches!(e, SweepError::CheckpointExists { cells: 1, .. }),
        "{e}"
    );
    assert_eq!(std::fs::read(&ckpt).unwrap(), before, "checkpoint touched");
    assert!(!dir.path().join("d.json").exists());
    // --fresh starts over on purpose.
    let opts = Options {
        fresh: true,
        ..options(dir.path())
    };
    let count = Count::default();
    execute(&plan, &plan.model(), &opts, (DRAW, &count)).unwrap();
    assert_eq!(count.solving.load(Ordering::Relaxed), 4);
    assert!(!ckpt.exists());
}

fn solve_cell_at(plan: &SweepPlan, i: usize) -> Cell {
    let p = plan.grid.points()[i];
    super::super::cell::solve_cell(plan, &plan.model(), p.x.1, p.y.1)
}

#[test]
fn a_cancelled_sweep_keeps_its_cells_and_a_resume_finishes_it() {
    let dir = tempfile::tempdir().unwrap();
    let plan = plan();
    let cancel = Cancel::new();
    let opts = Options {
        cancel: cancel.clone(),
        ..options(dir.path())
    };
    let stop = After(|| cancel.cancel());
    let e = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| execute(&plan, &plan.model(), &opts, (DRAW, &stop)))
        .unwrap_err();
    let SweepError::Interrupted {
        checkpoint,
        saved,
        total,
    } = e
    else {
        panic!("{e}")
    };
    // One thread: the cell in flight finishes, the other three are skipped.
    assert_eq!((saved, total), (1, 4));
    assert_eq!(checkpoint::saved_cells(&checkpoint), 1);
    assert!(!dir.path().join("d.json").exists() && !dir.path().join("d.lock").exists());
    let opts = Options {
        resume: true,
        ..options(dir.path())
    };
    let count = Count::default();
    let Finished::Map(map) = execute(&plan, &plan.model(), &opts, (DRAW, &count)).unwrap() else {
        panic!("not a map")
    };
    assert_eq!(count.solving.load(Ordering::Relaxed), 3);
    let whole = tempfile::tempdir().unwrap();
    let Finished::Map(reference) =
        execute(&plan, &plan.model(), &options(whole.path()), (DRAW, &Quiet)).unwrap()
    else {
        panic!("not a map")
    };
    assert_eq!(map.result, reference.result);
}

#[test]
fn a_sweep_whose_lock_file_was_replaced_stops_and_leaves_the_newcomer_alone() {
    // issue 11: delete and recreate the output directory (here: the lock file) and a second
    // sweep ran beside the first, which then deleted the second's lock and checkpoint.
    let dir = tempfile::tempdir().unwrap();
    let plan = plan();
    let lock = dir.path().join("d.lock");
    let newcomer: std::sync::Mutex<Option<LockFile>> = std::sync::Mutex::new(None);
    let replace = After(|| {
        let mut n = newcomer.lock().unwrap();
        if n.is_none() {
            std::fs::remove_file(&lock).unwrap();
            *n = Some(LockFile::acquire(&lock).unwrap());
        }
    });
    let e = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| execute(&plan, &plan.model(), &options(dir.path()), (DRAW, &replace)))
        .unwrap_err();
    assert!(matches!(e, SweepError::Io(IoError::LockLost { .. })), "{e}");
    assert!(lock.exists(), "the newcomer's lock was removed");
    assert!(!dir.path().join("d.json").exists());
}

#[test]
fn merge_refuses_to_write_where_a_sweep_holds_the_lock() {
    let dir = tempfile::tempdir().unwrap();
    let plan = plan();
    let cells: Vec<Cell> = (0..4).map(|i| solve_cell_at(&plan, i)).collect();
    let _held = LockFile::acquire(&dir.path().join("d.lock")).unwrap();
    let merged = Merged {
        plan: plan.clone(),
        cells,
        refine: None,
    };
    let e = merge_map(
        merged,
        &plan.model(),
        None,
        dir.path(),
        (&Cancel::new(), DRAW, &Quiet),
    )
    .unwrap_err();
    assert!(matches!(e, SweepError::Busy { .. }), "{e}");
    assert!(!dir.path().join("d.json").exists());
}

#[test]
fn a_name_too_long_for_the_file_system_fails_before_solving() {
    // issue 11: a 240-character name failed only after the whole compute, on the temporary
    // file's name, and again on every resume. Temporary names are short now: 240 characters
    // work; a name whose checkpoint name would pass 255 bytes fails before any solve.
    let dir = tempfile::tempdir().unwrap();
    let mut plan = plan();
    plan.file.name = "n".repeat(240);
    let Finished::Map(map) =
        execute(&plan, &plan.model(), &options(dir.path()), (DRAW, &Quiet)).unwrap()
    else {
        panic!("not a map")
    };
    assert!(map.json.exists() && map.svg.exists());
    plan.file.name = "n".repeat(242);
    let count = Count::default();
    let e = execute(&plan, &plan.model(), &options(dir.path()), (DRAW, &count)).unwrap_err();
    assert!(
        matches!(e, SweepError::Io(IoError::NameTooLong { .. })),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains(".partial.jsonl: file name too long (256 bytes; at most 255)"),
        "{e}"
    );
    assert_eq!(count.solving.load(Ordering::Relaxed), 0, "solved first");
}

#[test]
fn a_map_s_files_are_written_all_or_none() {
    // issue 10 with issue 11: JSON, class map, field maps and CSV are one set. A field map's
    // path taken by a directory is refused before solving; one that becomes a directory while
    // the sweep runs makes the write fail with no file of the set left, and no temporary file.
    let dir = tempfile::tempdir().unwrap();
    let mut plan = plan();
    plan.maps = vec![crate::sweep::fields::MapSpec {
        field: crate::sweep::fields::Field::PeakForceKnPerM,
        log: false,
        contours: Vec::new(),
    }];
    let blocked = dir.path().join("d.peak_force_kn_per_m.svg");
    std::fs::create_dir(&blocked).unwrap();
    let count = Count::default();
    let e = execute(&plan, &plan.model(), &options(dir.path()), (DRAW, &count)).unwrap_err();
    assert!(
        matches!(
            e,
            SweepError::Io(IoError::NotRegularFile {
                kind: "directory",
                ..
            })
        ),
        "{e}"
    );
    assert_eq!(count.solving.load(Ordering::Relaxed), 0, "solved first");
    std::fs::remove_dir(&blocked).unwrap();
    let block = After(|| {
        let _ = std::fs::create_dir(&blocked);
    });
    let e = execute(&plan, &plan.model(), &options(dir.path()), (DRAW, &block)).unwrap_err();
    assert!(matches!(e, SweepError::Io(_)), "{e}");
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "d.peak_force_kn_per_m.svg" && n != "d.partial.jsonl")
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
    // The checkpoint keeps the cells: a resume writes the whole set once the path is free.
    std::fs::remove_dir(&blocked).unwrap();
    let opts = Options {
        resume: true,
        ..options(dir.path())
    };
    let Finished::Map(map) = execute(&plan, &plan.model(), &opts, (DRAW, &Quiet)).unwrap() else {
        panic!("not a map")
    };
    let names: Vec<String> = map
        .files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        ["d.json", "d.svg", "d.peak_force_kn_per_m.svg", "d.csv"]
    );
    assert!(map.files.iter().all(|p| p.is_file()));
}

#[test]
fn a_sweep_in_memory_is_the_document_execute_writes() {
    // `compute` (the Python package's path) and `execute` (the CLI's) share the map, the
    // refinement and the assembly: the same JSON bytes, with and without refinement.
    let plan = plan();
    let model = plan.model();
    let refine = Some(plan.default_refine());
    for refinement in [None, refine] {
        let dir = tempfile::tempdir().unwrap();
        let opts = Options {
            refine: refinement,
            ..options(dir.path())
        };
        let Finished::Map(written) = execute(&plan, &model, &opts, (DRAW, &Quiet)).unwrap() else {
            panic!("a map")
        };
        let count = Count::default();
        let memory = compute(&plan, &model, refinement, &Cancel::new(), &count).unwrap();
        let json = serde_json::to_string_pretty(&memory).unwrap();
        assert_eq!(json, std::fs::read_to_string(&written.json).unwrap());
        assert_eq!(count.solving.load(Ordering::Relaxed), 4);
        assert_eq!(count.solved.load(Ordering::Relaxed), 4);
    }
    // Cancelled before it starts: no cell solved, no document.
    let cancel = Cancel::new();
    cancel.cancel();
    let count = Count::default();
    let r = compute(&plan, &model, None, &cancel, &count);
    assert!(matches!(r, Err(SweepError::Cancelled)), "{r:?}");
    assert_eq!(count.solved.load(Ordering::Relaxed), 0);
}

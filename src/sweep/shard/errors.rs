//! Shards that cannot be merged ([`MergeError`]).

use super::Shard;
use crate::io::IoError;
use crate::sweep::spec::SpecError;
use std::path::PathBuf;
use thiserror::Error;

/// Shards that cannot be merged. Each message names the shard file (the `name` it was given).
#[derive(Debug, Error)]
pub enum MergeError {
    #[error(transparent)]
    Read(#[from] IoError),
    #[error("{}: a whole sweep result, not a shard file (merge takes DIR/<name>.shard-K-of-N.json)", path.display())]
    WholeResult { path: PathBuf },
    #[error("{}: not a shard file: {source}", path.display())]
    NotShard {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("merge: no shard files given")]
    NoShards,
    #[error("{name}: foreign shard: it is of sweep `{sweep}`, {first} of `{first_sweep}`")]
    ForeignName {
        name: String,
        sweep: String,
        first: String,
        first_sweep: String,
    },
    #[error("{name}: foreign shard: sweep `{sweep}` with a spec that differs from {first}'s")]
    ForeignSpec {
        name: String,
        sweep: String,
        first: String,
    },
    #[error("{name}: shard {}/{} does not belong to a split in {n}", shard.k, shard.n)]
    OtherSplit {
        name: String,
        shard: Shard,
        n: usize,
    },
    #[error("shard {k}/{n} given twice: {first} and {name}")]
    Twice {
        k: usize,
        n: usize,
        first: String,
        name: String,
    },
    #[error("missing shard(s) {}", missing.iter().map(|k| format!("{k}/{n}")).collect::<Vec<_>>().join(", "))]
    Missing { missing: Vec<usize>, n: usize },
    #[error("{name}: cell {i} does not belong to shard {}/{}", shard.k, shard.n)]
    NotOwned {
        name: String,
        i: usize,
        shard: Shard,
    },
    #[error("{name}: cell {i} appears twice")]
    CellTwice { name: String, i: usize },
    #[error("shards leave {count} cell(s) of the grid uncovered (first: index {first})")]
    Uncovered { count: usize, first: usize },
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error("{name}: the shards hold {cells} cells but their spec's grid has {points}")]
    GridSize {
        name: String,
        cells: usize,
        points: usize,
    },
    #[error("{name}: cell {i} is at {at} but the spec's grid point is {point}")]
    GridPoint {
        name: String,
        i: usize,
        at: String,
        point: String,
    },
    /// The shards were run with different refinement settings.
    #[error("{name}: its refinement setting differs from {first}'s")]
    RefineDiffers { name: String, first: String },
    /// A shard written by another build or layout: its cells may differ.
    #[error("{name}: written by {found}, not by this {ours}; rerun that shard")]
    OtherGenerator {
        name: String,
        found: String,
        ours: String,
    },
    #[error("{name}: field `total` = {total}, but the spec's grid has {points} cells")]
    Total {
        name: String,
        total: usize,
        points: usize,
    },
    #[error("{name}: field `name` = {found:?}, but its spec is of sweep {spec:?}")]
    NameDiffers {
        name: String,
        found: String,
        spec: String,
    },
    /// A cell whose digest is not the one of its bytes: edited or corrupted.
    #[error("{name}: line {line}: cell {i}: its sha256 does not match its contents (edited or corrupted); rerun that shard")]
    Checksum { name: String, line: usize, i: usize },
    /// A cell that contradicts itself or the spec (the check `plot` runs).
    #[error("{name}: line {line}: cell {i}: {why}")]
    Contradicts {
        name: String,
        line: usize,
        i: usize,
        why: String,
    },
    /// A sweep file given to merge.
    #[error("{}: a sweep file, not a shard file: run it by shards first (plate-impact sweep FILE --shard K/N), then merge DIR/<name>.shard-*-of-N.json", path.display())]
    SweepFile { path: PathBuf },
    #[error("{name}: cell {i} ends `{termination}` but has null values")]
    NullValues {
        name: String,
        i: usize,
        termination: crate::termination::Termination,
    },
}

//! Crash-safe and distributed sweeps: the checkpoint of finished cells (one JSON line per
//! cell, appended as cells complete), shard files, and their checks on merge.
//!
//! - `DIR/<stem>.partial.jsonl`: a header line naming the sweep and its spec, then
//!   `{"i": index, ...cell}` lines. A torn last line (a kill mid-write) is ignored on resume.
//! - `DIR/<name>.shard-K-of-N.json`: the cells with index i, i % N == K - 1, of the grid in
//!   order (alpha outer, V inner).

use super::run::Cell;
use super::spec::SweepFile;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A cell with its index in the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Indexed {
    pub i: usize,
    #[serde(flatten)]
    pub cell: Cell,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Header {
    checkpoint_of: String,
    spec: SweepFile,
}

/// Which share of the grid a run computes: shard k of n (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    /// Parses "K/N" with 1 <= K <= N.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let bad = || format!("--shard = {s}: must be K/N with integers 1 <= K <= N <= 100000");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let k: usize = k.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if k == 0 || k > n || n > 100_000 {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }

    pub fn owns(&self, i: usize) -> bool {
        i % self.n == self.k - 1
    }

    /// The stem of this shard's files: `<name>.shard-K-of-N`.
    pub fn stem(&self, name: &str) -> String {
        format!("{name}.shard-{}-of-{}", self.k, self.n)
    }
}

/// `DIR/<stem>.partial.jsonl`.
pub fn checkpoint_path(dir: &Path, stem: &str) -> PathBuf {
    dir.join(format!("{stem}.partial.jsonl"))
}

/// Whether two specs define the same cells: everything but `refine` and `expect`, which act
/// after the grid, so editing them does not invalidate finished cells.
fn same_cells(a: &SweepFile, b: &SweepFile) -> bool {
    let strip = |s: &SweepFile| SweepFile {
        refine: None,
        expect: Vec::new(),
        ..s.clone()
    };
    strip(a) == strip(b)
}

/// What a checkpoint on disk holds: the finished cells, and where its valid part ends.
#[derive(Debug, Default)]
pub struct Checkpoint {
    pub cells: BTreeMap<usize, Cell>,
    /// Byte length of the header and the complete, valid cell lines; `None` if there is no
    /// valid header (an empty file or a header torn by a kill): start afresh.
    pub valid_len: Option<u64>,
}

/// Reads a checkpoint of `spec`. A torn last line (a kill in mid-write) and blank lines are
/// skipped; a checkpoint of another spec, or a bad line in the middle, is an error (it would
/// silently mix two sweeps).
pub fn read_checkpoint(path: &Path, spec: &SweepFile, total: usize) -> Result<Checkpoint, String> {
    let bytes = std::fs::read(path)
        .map_err(|e| format!("{}: cannot read checkpoint: {e}", path.display()))?;
    let mut out = Checkpoint::default();
    // Complete lines only: the text after the last newline is torn.
    let complete = bytes.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
    let text = String::from_utf8_lossy(&bytes[..complete]);
    let mut offset = 0u64;
    let mut lines = text.split_inclusive('\n').enumerate().peekable();
    // The header.
    let Some((_, first)) = lines.next() else {
        return Ok(out);
    };
    match serde_json::from_str::<Header>(first.trim_end()) {
        Ok(h) if same_cells(&h.spec, spec) => {}
        Ok(_) => {
            return Err(format!(
                "{}: checkpoint of a different sweep spec; delete it or use another --out-dir",
                path.display()
            ))
        }
        Err(_) if lines.peek().is_none() => return Ok(out),
        Err(e) => {
            return Err(format!(
                "{}: line 1: not a checkpoint header: {e}",
                path.display()
            ))
        }
    }
    offset += first.len() as u64;
    out.valid_len = Some(offset);
    while let Some((n, line)) = lines.next() {
        let body = line.trim_end();
        offset += line.len() as u64;
        if body.is_empty() {
            out.valid_len = Some(offset);
            continue;
        }
        match serde_json::from_str::<Indexed>(body) {
            Ok(c) if c.i < total => {
                out.cells.insert(c.i, c.cell);
                out.valid_len = Some(offset);
            }
            Ok(c) => {
                return Err(format!(
                    "{}: line {}: cell index {} outside the grid of {total}",
                    path.display(),
                    n + 1,
                    c.i
                ))
            }
            // A complete but unreadable last line: torn too (a kill between write and flush).
            Err(_) if lines.peek().is_none() => {}
            Err(e) => return Err(format!("{}: line {}: {e}", path.display(), n + 1)),
        }
    }
    Ok(out)
}

/// An exclusive lock on `DIR/<stem>.lock` for as long as a sweep writes that stem's files: a
/// second sweep into the same place fails at once instead of corrupting the checkpoint.
pub struct StemLock {
    path: PathBuf,
    _file: std::fs::File,
}

impl StemLock {
    pub fn acquire(dir: &Path, stem: &str) -> Result<Self, String> {
        let path = dir.join(format!("{stem}.lock"));
        let file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| format!("{}: cannot create lock: {e}", path.display()))?;
        match file.try_lock() {
            Ok(()) => Ok(Self { path, _file: file }),
            Err(std::fs::TryLockError::WouldBlock) => Err(format!(
                "{}: another sweep is writing {stem} in {} now; wait for it or use another --out-dir",
                path.display(),
                dir.display()
            )),
            Err(std::fs::TryLockError::Error(e)) => {
                Err(format!("{}: cannot lock: {e}", path.display()))
            }
        }
    }
}

impl Drop for StemLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

/// Appends finished cells to a checkpoint, one flushed line each.
pub struct CheckpointWriter {
    file: std::io::BufWriter<std::fs::File>,
}

impl CheckpointWriter {
    /// Opens `path`: when resuming (`valid_len` from [`read_checkpoint`]), cut the file back to
    /// its valid part and append; else start afresh with a header.
    pub fn open(
        path: &Path,
        name: &str,
        spec: &SweepFile,
        valid_len: Option<u64>,
    ) -> Result<Self, String> {
        let err = |e: std::io::Error| format!("{}: cannot write checkpoint: {e}", path.display());
        let file = match valid_len {
            Some(len) => {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .open(path)
                    .map_err(err)?;
                f.set_len(len).map_err(err)?;
                let mut f = f;
                std::io::Seek::seek(&mut f, std::io::SeekFrom::End(0)).map_err(err)?;
                f
            }
            None => {
                let mut f = std::fs::File::create(path).map_err(err)?;
                let h = Header {
                    checkpoint_of: name.to_string(),
                    spec: spec.clone(),
                };
                let line = serde_json::to_string(&h).expect("header serialises");
                writeln!(f, "{line}").map_err(err)?;
                f
            }
        };
        Ok(Self {
            file: std::io::BufWriter::new(file),
        })
    }

    pub fn append(&mut self, i: usize, cell: &Cell) -> std::io::Result<()> {
        let line = serde_json::to_string(&Indexed {
            i,
            cell: cell.clone(),
        })
        .expect("cell serialises");
        writeln!(self.file, "{line}")?;
        self.file.flush()
    }
}

/// A shard's result file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardFile {
    pub name: String,
    pub spec: SweepFile,
    pub shard: Shard,
    /// Cells in the whole grid.
    pub total: usize,
    /// Boundary refinement asked for by the shard's run (done by `merge`, which sees the
    /// whole grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<super::spec::Refine>,
    pub cells: Vec<Indexed>,
}

/// Checks that shards come from one spec and cover the grid exactly once; returns the cells in
/// grid order. `names` label the shards in messages.
pub fn merge_shards(shards: &[(String, ShardFile)]) -> Result<(SweepFile, Vec<Cell>), String> {
    let (first_name, first) = shards.first().ok_or("merge: no shard files given")?;
    let n = first.shard.n;
    let mut by_k: BTreeMap<usize, &str> = BTreeMap::new();
    for (name, s) in shards {
        if s.name != first.name {
            return Err(format!(
                "{name}: foreign shard: it is of sweep `{}`, {first_name} of `{}`",
                s.name, first.name
            ));
        }
        if s.spec != first.spec || s.total != first.total {
            return Err(format!(
                "{name}: foreign shard: sweep `{}` with a spec that differs from {first_name}'s",
                s.name
            ));
        }
        if s.shard.n != n {
            return Err(format!(
                "{name}: shard {}/{} does not belong to a split in {n}",
                s.shard.k, s.shard.n
            ));
        }
        if let Some(other) = by_k.insert(s.shard.k, name) {
            return Err(format!(
                "shard {}/{n} given twice: {other} and {name}",
                s.shard.k
            ));
        }
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_k.contains_key(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(format!("missing shard(s) {}", missing.join(", ")));
    }
    let mut cells: Vec<Option<Cell>> = vec![None; first.total];
    for (name, s) in shards {
        for c in &s.cells {
            if c.i >= first.total || !s.shard.owns(c.i) {
                return Err(format!(
                    "{name}: cell {} does not belong to shard {}/{n}",
                    c.i, s.shard.k
                ));
            }
            if cells[c.i].replace(c.cell.clone()).is_some() {
                return Err(format!("{name}: cell {} appears twice", c.i));
            }
        }
    }
    let holes: Vec<usize> = cells
        .iter()
        .enumerate()
        .filter(|(_, c)| c.is_none())
        .map(|(i, _)| i)
        .collect();
    if let Some(i) = holes.first() {
        return Err(format!(
            "shards leave {} cell(s) of the grid uncovered (first: index {i})",
            holes.len()
        ));
    }
    Ok((first.spec.clone(), cells.into_iter().flatten().collect()))
}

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
use std::io::{BufRead, Write};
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

/// Reads a checkpoint of `spec`; returns the finished cells by index. A checkpoint of another
/// spec is an error (it would silently mix two sweeps).
pub fn read_checkpoint(
    path: &Path,
    spec: &SweepFile,
    total: usize,
) -> Result<BTreeMap<usize, Cell>, String> {
    let f = std::fs::File::open(path)
        .map_err(|e| format!("{}: cannot read checkpoint: {e}", path.display()))?;
    let lines: Vec<String> = std::io::BufReader::new(f)
        .lines()
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{}: cannot read checkpoint: {e}", path.display()))?;
    let mut cells = BTreeMap::new();
    let Some(first) = lines.first() else {
        return Ok(cells);
    };
    match serde_json::from_str::<Header>(first) {
        Ok(h) if h.spec == *spec => {}
        Ok(_) => {
            return Err(format!(
                "{}: checkpoint of a different sweep spec; delete it or use another --out-dir",
                path.display()
            ))
        }
        // A torn header: nothing was finished yet.
        Err(_) if lines.len() == 1 => return Ok(cells),
        Err(e) => {
            return Err(format!(
                "{}: line 1: not a checkpoint header: {e}",
                path.display()
            ))
        }
    }
    for (n, line) in lines.iter().enumerate().skip(1) {
        match serde_json::from_str::<Indexed>(line) {
            Ok(c) if c.i < total => {
                cells.insert(c.i, c.cell);
            }
            Ok(c) => {
                return Err(format!(
                    "{}: line {}: cell index {} outside the grid of {total}",
                    path.display(),
                    n + 1,
                    c.i
                ))
            }
            // The last line may be torn by a kill in mid-write.
            Err(_) if n + 1 == lines.len() => {}
            Err(e) => return Err(format!("{}: line {}: {e}", path.display(), n + 1)),
        }
    }
    Ok(cells)
}

/// Appends finished cells to a checkpoint, one flushed line each.
pub struct CheckpointWriter {
    file: std::io::BufWriter<std::fs::File>,
}

impl CheckpointWriter {
    /// Opens `path`: appending when resuming an existing checkpoint, else fresh with a header.
    pub fn open(path: &Path, name: &str, spec: &SweepFile, append: bool) -> Result<Self, String> {
        let err = |e: std::io::Error| format!("{}: cannot write checkpoint: {e}", path.display());
        let mut file = if append {
            let mut f = std::fs::OpenOptions::new()
                .append(true)
                .open(path)
                .map_err(err)?;
            // End a torn last line so that the next record starts on its own line.
            f.write_all(b"\n").map_err(err)?;
            f
        } else {
            std::fs::File::create(path).map_err(err)?
        };
        if !append {
            let h = Header {
                checkpoint_of: name.to_string(),
                spec: spec.clone(),
            };
            let line = serde_json::to_string(&h).expect("header serialises");
            writeln!(file, "{line}").map_err(err)?;
        }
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
    pub cells: Vec<Indexed>,
}

/// Checks that shards come from one spec and cover the grid exactly once; returns the cells in
/// grid order. `names` label the shards in messages.
pub fn merge_shards(shards: &[(String, ShardFile)]) -> Result<(SweepFile, Vec<Cell>), String> {
    let (first_name, first) = shards.first().ok_or("merge: no shard files given")?;
    let n = first.shard.n;
    let mut by_k: BTreeMap<usize, &str> = BTreeMap::new();
    for (name, s) in shards {
        if s.spec != first.spec || s.name != first.name || s.total != first.total {
            return Err(format!(
                "{name}: foreign shard: its sweep `{}` differs from {first_name}'s `{}`",
                s.name, first.name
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

//! Distributed sweeps: shard K of N computes the cells with index i, i % N == K - 1, of the grid
//! in order (x outer, y inner) into `DIR/<name>.shard-K-of-N.json`; merging checks that the
//! shards come from one spec and cover its grid exactly once.

use super::cell::Cell;
use super::checkpoint::Sealed;
use super::plan::{Refine, SweepPlan};
use super::spec::{self, SweepFile};
use crate::error::InputError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

mod errors;
pub use errors::MergeError;

/// Which share of the grid a run computes: shard k of n (1-based). Read back from a shard
/// file it is checked like the command line's `K/N` (an edited `"n": 0` once divided by zero).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(try_from = "RawShard")]
pub struct Shard {
    #[schemars(range(min = 1))]
    pub k: usize,
    #[schemars(range(min = 1, max = 100000))]
    pub n: usize,
}

#[derive(Deserialize, schemars::JsonSchema)]
struct RawShard {
    #[schemars(range(min = 1))]
    k: usize,
    #[schemars(range(min = 1, max = 100000))]
    n: usize,
}

impl TryFrom<RawShard> for Shard {
    type Error = String;

    fn try_from(r: RawShard) -> Result<Shard, String> {
        if r.k == 0 || r.k > r.n || r.n > SHARDS_MAX {
            return Err(format!(
                "shard {}/{}: must be K/N with integers 1 <= K <= N <= {SHARDS_MAX}",
                r.k, r.n
            ));
        }
        Ok(Shard { k: r.k, n: r.n })
    }
}

/// Largest number of shards of one sweep.
pub const SHARDS_MAX: usize = 100_000;

impl std::str::FromStr for Shard {
    type Err = InputError;

    /// Parses "K/N" with 1 <= K <= N <= [`SHARDS_MAX`]; the error's field is `shard`.
    fn from_str(s: &str) -> Result<Shard, InputError> {
        let bad = || {
            InputError::new(
                "shard",
                s,
                format!("must be K/N with integers 1 <= K <= N <= {SHARDS_MAX}"),
            )
        };
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let k: usize = k.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if k == 0 || k > n || n > SHARDS_MAX {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }
}

impl Shard {
    pub fn owns(&self, i: usize) -> bool {
        i % self.n == self.k - 1
    }

    /// The stem of this shard's files: `<name>.shard-K-of-N`.
    pub fn stem(&self, name: &str) -> String {
        format!("{name}.shard-{}-of-{}", self.k, self.n)
    }
}

/// A shard's result file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ShardFile {
    /// The layout of this document ([`crate::provenance`]).
    pub format_version: u32,
    /// "plate-impact X.Y.Z"; shards of different builds are not merged.
    pub generator: String,
    pub name: String,
    pub spec: SweepFile,
    pub shard: Shard,
    /// Cells in the whole grid.
    pub total: usize,
    /// Boundary refinement asked for by the shard's run (done on merge, which sees the whole
    /// grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<Refine>,
    /// The cells, each with the SHA-256 of its compact re-serialisation (checked on merge).
    pub cells: Vec<Sealed>,
    /// The line of the file each cell starts on, when read from one (for messages).
    #[serde(skip)]
    #[schemars(skip)]
    pub lines: Vec<usize>,
}

/// Reads a shard file; a whole sweep result given by mistake is named as such, and a shard of
/// another layout (`format_version`) as that, before its cells are read.
pub fn read(path: &Path) -> Result<ShardFile, MergeError> {
    let text = crate::io::read_regular_file(path)?;
    let mut file: ShardFile = serde_json::from_str(&text).map_err(|source| {
        match serde_json::from_str::<serde_json::Value>(&text) {
            Ok(v) if v.get("cells").is_some() && v.get("shard").is_none() => {
                MergeError::WholeResult { path: path.into() }
            }
            Ok(v) if is_sweep_file(&v) => MergeError::SweepFile { path: path.into() },
            Ok(v) if crate::provenance::other_layout(&v).is_some() => MergeError::OtherGenerator {
                name: path.display().to_string(),
                found: crate::provenance::other_layout(&v).unwrap_or_default(),
                ours: crate::provenance::layout(),
            },
            _ => MergeError::NotShard {
                path: path.into(),
                source,
            },
        }
    })?;
    file.lines = cell_lines(&text, file.cells.len());
    Ok(file)
}

/// A sweep file (what `sweep` reads), by its shape: no layout, no cells, a plate and modes.
fn is_sweep_file(v: &serde_json::Value) -> bool {
    let has = |k: &str| v.get(k).is_some();
    !has("format_version") && !has("cells") && has("plate") && has("modes")
}

/// The line each of the `n` cells of a shard's text ends its digest on: the lines of the
/// `"sha256"` keys after `"cells"` (each cell has one, nothing else in a cell has that key).
fn cell_lines(text: &str, n: usize) -> Vec<usize> {
    let Some(start) = text.find("\"cells\"") else {
        return Vec::new();
    };
    let mut line = 1 + text[..start].matches('\n').count();
    let mut out = Vec::with_capacity(n);
    let mut rest = &text[start..];
    while let Some(k) = rest.find("\"sha256\"") {
        line += rest[..k].matches('\n').count();
        out.push(line);
        rest = &rest[k + 1..];
    }
    out.truncate(n);
    out
}

/// Merged shards: the plan of their spec, its cells in grid order, and the refinement the
/// shards were asked for.
#[derive(Debug)]
pub struct Merged {
    pub plan: SweepPlan,
    pub cells: Vec<Cell>,
    pub refine: Option<Refine>,
}

/// Merges shards, each labelled by a name for messages: one build, one spec (valid as a sweep
/// file), one split, every shard once, every cell of the spec's grid once, at its grid point
/// and whole, one refinement setting. The header of each shard is checked before anything is
/// allocated from it.
pub fn merge(shards: &[(String, ShardFile)]) -> Result<Merged, MergeError> {
    check_shards(shards)?;
    let (first, file) = &shards[0];
    let text = serde_json::to_string(&file.spec).expect("spec serialises");
    let plan = spec::reparse(&text, first)?;
    let points = plan.grid.len();
    if file.total != points {
        return Err(MergeError::Total {
            name: first.clone(),
            total: file.total,
            points,
        });
    }
    let cells = merge_cells(shards)?;
    check_grid(&plan, &cells, first)?;
    super::verify::cells_follow(&plan, &cells).map_err(|(i, why)| {
        let owner = shards.iter().find(|(_, s)| s.shard.owns(i));
        let line = owner.and_then(|(_, s)| {
            let k = s.cells.iter().position(|c| c.indexed.i == i)?;
            s.lines.get(k).copied()
        });
        MergeError::Contradicts {
            name: owner.map_or(first, |(n, _)| n).clone(),
            line: line.unwrap_or(0),
            i,
            why,
        }
    })?;
    let refine = shards[0].1.refine;
    if let Some((name, _)) = shards.iter().find(|(_, s)| s.refine != refine) {
        return Err(MergeError::RefineDiffers {
            name: name.clone(),
            first: first.clone(),
        });
    }
    Ok(Merged {
        plan,
        cells,
        refine,
    })
}

/// The cells must be the spec's grid, point for point.
fn check_grid(plan: &SweepPlan, cells: &[Cell], name: &str) -> Result<(), MergeError> {
    let points = plan.grid.points();
    if points.len() != cells.len() {
        return Err(MergeError::GridSize {
            name: name.into(),
            cells: cells.len(),
            points: points.len(),
        });
    }
    // Identity, not closeness: a shard's cells are the spec's grid values serialised and read
    // back, which round-trips every bit (serde_json's float_roundtrip).
    match points
        .iter()
        .zip(cells)
        .position(|(p, c)| !c.at.is(p.axes(), p.x.1, p.y.1))
    {
        Some(i) => Err(MergeError::GridPoint {
            name: name.into(),
            i,
            at: cells[i].at.describe(),
            point: points[i].describe(),
        }),
        None => Ok(()),
    }
}

/// Checks that shards come from this build, one spec and one split and name each shard once.
fn check_shards(shards: &[(String, ShardFile)]) -> Result<(), MergeError> {
    let (first_name, first) = shards.first().ok_or(MergeError::NoShards)?;
    let n = first.shard.n;
    let mut by_k: BTreeMap<usize, &str> = BTreeMap::new();
    let ours = crate::provenance::generator();
    for (name, s) in shards {
        if s.generator != ours || s.format_version != crate::provenance::FORMAT_VERSION {
            return Err(MergeError::OtherGenerator {
                name: name.clone(),
                found: format!("{} (format_version {})", s.generator, s.format_version),
                ours: crate::provenance::layout(),
            });
        }
        if s.name != s.spec.name {
            return Err(MergeError::NameDiffers {
                name: name.clone(),
                found: s.name.clone(),
                spec: s.spec.name.clone(),
            });
        }
        if s.name != first.name {
            return Err(MergeError::ForeignName {
                name: name.clone(),
                sweep: s.name.clone(),
                first: first_name.clone(),
                first_sweep: first.name.clone(),
            });
        }
        if s.spec != first.spec || s.total != first.total {
            return Err(MergeError::ForeignSpec {
                name: name.clone(),
                sweep: s.name.clone(),
                first: first_name.clone(),
            });
        }
        if s.shard.n != n {
            return Err(MergeError::OtherSplit {
                name: name.clone(),
                shard: s.shard,
                n,
            });
        }
        if let Some(other) = by_k.insert(s.shard.k, name) {
            return Err(MergeError::Twice {
                k: s.shard.k,
                n,
                first: other.to_string(),
                name: name.clone(),
            });
        }
    }
    let missing: Vec<usize> = (1..=n).filter(|k| !by_k.contains_key(k)).collect();
    if !missing.is_empty() {
        return Err(MergeError::Missing { missing, n });
    }
    Ok(())
}

/// The cells of checked shards (whose `total` is their spec's grid size) in grid order, each
/// exactly once and whole.
fn merge_cells(shards: &[(String, ShardFile)]) -> Result<Vec<Cell>, MergeError> {
    let first = &shards[0].1;
    let mut cells: Vec<Option<Cell>> = vec![None; first.total];
    for (name, s) in shards {
        for (k, sealed) in s.cells.iter().enumerate() {
            let c = &sealed.indexed;
            if !sealed.holds() {
                return Err(MergeError::Checksum {
                    name: name.clone(),
                    line: s.lines.get(k).copied().unwrap_or(0),
                    i: c.i,
                });
            }
            if c.i >= first.total || !s.shard.owns(c.i) {
                return Err(MergeError::NotOwned {
                    name: name.clone(),
                    i: c.i,
                    shard: s.shard,
                });
            }
            if !super::checkpoint::is_whole(&c.cell) {
                return Err(MergeError::NullValues {
                    name: name.clone(),
                    i: c.i,
                    termination: c.cell.termination,
                });
            }
            if cells[c.i].replace(c.cell.clone()).is_some() {
                return Err(MergeError::CellTwice {
                    name: name.clone(),
                    i: c.i,
                });
            }
        }
    }
    let holes: Vec<usize> = (0..cells.len()).filter(|i| cells[*i].is_none()).collect();
    if let Some(first) = holes.first() {
        return Err(MergeError::Uncovered {
            count: holes.len(),
            first: *first,
        });
    }
    Ok(cells.into_iter().flatten().collect())
}

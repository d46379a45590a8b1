//! The checkpoint of a running sweep, `DIR/<stem>.partial.jsonl`: a header line naming the sweep,
//! its spec and the build that wrote it, then one `{"i": index, ...cell}` line per finished
//! cell, appended and flushed as cells complete. A torn last line (a kill mid-write) is ignored
//! on resume; every other line must carry the SHA-256 of its re-serialised cell (`seal`), be the cell of
//! the grid point it claims (its coordinates under the axes' names, bit for bit), have all its
//! numbers unless it is `failed`, and pass the consistency check `plot` runs on a map
//! ([`crate::sweep::verify`], by the driver through [`Checkpoint::check`]). A line that fails
//! is an error naming the file and the line, never part of a map.

use super::cell::Cell;
use super::grid::At;
use super::spec::SweepFile;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

mod seal;
pub use seal::Sealed;

/// A cell with its index in the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Indexed {
    pub i: usize,
    #[serde(flatten)]
    pub cell: Cell,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Header {
    format_version: u32,
    /// Cells of another build may differ (its numerics): a resume does not mix them.
    generator: String,
    checkpoint_of: String,
    spec: SweepFile,
}

/// A checkpoint that cannot be used or written.
#[derive(Debug, Error)]
pub enum CheckpointError {
    #[error("{}: cannot read checkpoint: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The checkpoint belongs to a sweep with other cells: resuming would mix two sweeps.
    #[error("{}: checkpoint of a different sweep spec", path.display())]
    ForeignSpec { path: PathBuf },
    #[error("{}: line 1: not a checkpoint header: {source}", path.display())]
    Header {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("{}: line {line}: cell index {index} outside the grid of {total}", path.display())]
    OutsideGrid {
        path: PathBuf,
        line: usize,
        index: usize,
        total: usize,
    },
    /// A checkpoint written by another build (or layout) of this program.
    #[error("{}: checkpoint written by {found}, not by this {ours}", path.display())]
    OtherGenerator {
        path: PathBuf,
        found: String,
        ours: String,
    },
    /// A line whose cell is not at the grid point its index names (an edited or foreign line).
    #[error("{}: line {line}: cell {index} is at {at} but that grid point is {point}", path.display())]
    GridPoint {
        path: PathBuf,
        line: usize,
        index: usize,
        at: String,
        point: String,
    },
    /// A cell that is not `failed` but lacks a number (null in the file).
    #[error("{}: line {line}: cell {index} ends `{termination}` but has null values", path.display())]
    NullValues {
        path: PathBuf,
        line: usize,
        index: usize,
        termination: crate::termination::Termination,
    },
    /// A line whose digest is not the one of its bytes: edited or corrupted.
    #[error("{}: line {line}: cell {index}: its sha256 does not match its contents (edited or corrupted); rerun with --fresh to discard the checkpoint", path.display())]
    Checksum {
        path: PathBuf,
        line: usize,
        index: usize,
    },
    /// A line whose cell contradicts itself or the spec (the check `plot` runs).
    #[error("{}: line {line}: cell {index}: {why}", path.display())]
    Contradicts {
        path: PathBuf,
        line: usize,
        index: usize,
        why: String,
    },
    /// A bad line before the last one (the last one may be torn).
    #[error("{}: line {line}: {source}", path.display())]
    BadLine {
        path: PathBuf,
        line: usize,
        source: serde_json::Error,
    },
    #[error("{}: cannot write checkpoint: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("checkpoint writer panicked")]
    WriterPanicked,
}

/// `DIR/<stem>.partial.jsonl`.
pub fn checkpoint_path(dir: &Path, stem: &str) -> PathBuf {
    dir.join(format!("{stem}.partial.jsonl"))
}

/// Whether two specs define the same cells: everything but `refine`, `maps`, `expect` and `marks`, which
/// act after the grid, so editing them does not invalidate finished cells.
fn same_cells(a: &SweepFile, b: &SweepFile) -> bool {
    let strip = |s: &SweepFile| SweepFile {
        refine: None,
        maps: None,
        expect: Vec::new(),
        marks: Vec::new(),
        ..s.clone()
    };
    strip(a) == strip(b)
}

/// The number of cell lines in the checkpoint at `path` (for a message; 0 if unreadable).
pub fn saved_cells(path: &Path) -> usize {
    crate::io::read_regular_bytes(path)
        .map(|b| b.iter().filter(|c| **c == b'\n').count().saturating_sub(1))
        .unwrap_or(0)
}

/// Whether a cell read back is whole: a cell that is not `failed` has all its numbers (the ones
/// every run has; `stress_to_yield` is null for a rigid plate, `cavitation` for a wetting
/// jump), and the plate's D and mass, where given, are numbers.
pub fn is_whole(c: &Cell) -> bool {
    let plate = [c.plate_rigidity_n_m, c.plate_mass_kg_m2];
    plate.iter().flatten().all(|x| x.is_finite())
        && (c.termination == crate::termination::Termination::Failed
            || [
                c.t_end,
                c.t_end_s,
                c.peak_force_kn_per_m,
                c.min_pressure_kpa,
                c.max_bending_stress_mpa,
            ]
            .iter()
            .all(|x| x.is_finite()))
}

/// Checks a cell read from line `line` against the grid point `points[i]` it claims.
fn check_cell(path: &Path, line: usize, c: &Indexed, points: &[At]) -> Result<(), CheckpointError> {
    let Some(point) = points.get(c.i) else {
        return Err(CheckpointError::OutsideGrid {
            path: path.into(),
            line,
            index: c.i,
            total: points.len(),
        });
    };
    // Identity, not closeness: the grid values are serialised and read back, which round-trips
    // every bit (serde_json's float_roundtrip); the axes' names must be the grid's too.
    if !c.cell.at.is(point.axes(), point.x.1, point.y.1) {
        return Err(CheckpointError::GridPoint {
            path: path.into(),
            line,
            index: c.i,
            at: c.cell.at.describe(),
            point: point.describe(),
        });
    }
    if !is_whole(&c.cell) {
        return Err(CheckpointError::NullValues {
            path: path.into(),
            line,
            index: c.i,
            termination: c.cell.termination,
        });
    }
    Ok(())
}

/// What a checkpoint on disk holds: the finished cells, and where its valid part ends.
#[derive(Debug, Default)]
pub struct Checkpoint {
    pub cells: BTreeMap<usize, Cell>,
    /// The line of the file each cell was read from (1-based), for messages.
    pub lines: BTreeMap<usize, usize>,
    /// Byte length of the header and the complete, valid cell lines; `None` if there is no
    /// valid header (an empty file or a header torn by a kill): start afresh.
    pub valid_len: Option<u64>,
}

impl Checkpoint {
    /// Checks every cell read from the checkpoint at `path` with `follows` (the consistency
    /// check of a map's cells): the first that fails is an error naming its line.
    pub fn check(
        &self,
        path: &Path,
        follows: impl Fn(&Cell) -> Result<(), String>,
    ) -> Result<(), CheckpointError> {
        for (i, c) in &self.cells {
            if let Err(why) = follows(c) {
                return Err(CheckpointError::Contradicts {
                    path: path.into(),
                    line: self.lines.get(i).copied().unwrap_or(0),
                    index: *i,
                    why,
                });
            }
        }
        Ok(())
    }
}

/// Reads a checkpoint of `spec`, whose grid is `points`. A torn last line (a kill in
/// mid-write) and blank lines are skipped; a checkpoint of another spec or build, a bad line in
/// the middle, or a cell that is not the one of its grid point is an error (it would silently
/// mix two sweeps).
pub fn read_checkpoint(
    path: &Path,
    spec: &SweepFile,
    points: &[At],
) -> Result<Checkpoint, CheckpointError> {
    let bytes = crate::io::read_regular_bytes(path).map_err(|source| CheckpointError::Read {
        path: path.into(),
        source,
    })?;
    let mut out = Checkpoint::default();
    // Complete lines only: the text after the last newline is torn.
    let complete = bytes.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
    let text = String::from_utf8_lossy(&bytes[..complete]);
    let mut lines = text.split_inclusive('\n').enumerate().peekable();
    let Some((_, first)) = lines.next() else {
        return Ok(out);
    };
    let ours = crate::provenance::generator();
    match serde_json::from_str::<Header>(first.trim_end()) {
        Ok(h) if h.generator != ours || h.format_version != crate::provenance::FORMAT_VERSION => {
            return Err(CheckpointError::OtherGenerator {
                path: path.into(),
                found: format!("{} (format_version {})", h.generator, h.format_version),
                ours: crate::provenance::layout(),
            })
        }
        Ok(h) if same_cells(&h.spec, spec) => {}
        Ok(_) => return Err(CheckpointError::ForeignSpec { path: path.into() }),
        Err(_) if lines.peek().is_none() => return Ok(out),
        Err(source) => {
            return Err(CheckpointError::Header {
                path: path.into(),
                source,
            })
        }
    }
    let mut offset = first.len() as u64;
    out.valid_len = Some(offset);
    while let Some((n, line)) = lines.next() {
        let body = line.trim_end();
        offset += line.len() as u64;
        if body.is_empty() {
            out.valid_len = Some(offset);
            continue;
        }
        match serde_json::from_str::<Sealed>(body) {
            Ok(s) if !s.holds() => {
                return Err(CheckpointError::Checksum {
                    path: path.into(),
                    line: n + 1,
                    index: s.indexed.i,
                })
            }
            Ok(Sealed { indexed: c, .. }) => {
                check_cell(path, n + 1, &c, points)?;
                out.lines.insert(c.i, n + 1);
                out.cells.insert(c.i, c.cell);
                out.valid_len = Some(offset);
            }
            // A complete but unreadable last line: torn too (a kill between write and flush).
            Err(_) if lines.peek().is_none() => {}
            Err(source) => {
                return Err(CheckpointError::BadLine {
                    path: path.into(),
                    line: n + 1,
                    source,
                })
            }
        }
    }
    Ok(out)
}

/// Appends finished cells to a checkpoint, one flushed line each.
pub struct CheckpointWriter {
    path: PathBuf,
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
    ) -> Result<Self, CheckpointError> {
        let opened = match valid_len {
            Some(len) => Self::truncate_to(path, len),
            None => Self::create(path, name, spec),
        };
        let file = opened.map_err(|source| CheckpointError::Write {
            path: path.into(),
            source,
        })?;
        Ok(Self {
            path: path.into(),
            file: std::io::BufWriter::new(file),
        })
    }

    fn truncate_to(path: &Path, len: u64) -> std::io::Result<std::fs::File> {
        let mut f = crate::io::open_regular(path, std::fs::OpenOptions::new().write(true))
            .map_err(|e| e.into_io(path))?;
        f.set_len(len)?;
        std::io::Seek::seek(&mut f, std::io::SeekFrom::End(0))?;
        Ok(f)
    }

    fn create(path: &Path, name: &str, spec: &SweepFile) -> std::io::Result<std::fs::File> {
        let mut options = std::fs::OpenOptions::new();
        options.write(true).create(true).truncate(true);
        let mut f = crate::io::open_regular(path, &mut options).map_err(|e| e.into_io(path))?;
        let h = Header {
            format_version: crate::provenance::FORMAT_VERSION,
            generator: crate::provenance::generator(),
            checkpoint_of: name.to_string(),
            spec: spec.clone(),
        };
        let line = serde_json::to_string(&h).expect("header serialises");
        writeln!(f, "{line}")?;
        Ok(f)
    }

    /// Flushes and syncs the file (at the end of the grid, or when it stops early).
    pub fn finish(mut self) -> Result<(), CheckpointError> {
        self.file
            .flush()
            .and_then(|_| self.file.get_ref().sync_data())
            .map_err(|source| CheckpointError::Write {
                path: self.path.clone(),
                source,
            })
    }

    pub fn append(&mut self, i: usize, cell: &Cell) -> Result<(), CheckpointError> {
        let line = serde_json::to_string(&Sealed::new(Indexed {
            i,
            cell: cell.clone(),
        }))
        .expect("cell serialises");
        writeln!(self.file, "{line}")
            .and_then(|_| self.file.flush())
            .map_err(|source| CheckpointError::Write {
                path: self.path.clone(),
                source,
            })
    }
}

#[cfg(test)]
mod tests;

//! The checkpoint of a running sweep, `DIR/<stem>.partial.jsonl`: a header line naming the sweep
//! and its spec, then one `{"i": index, ...cell}` line per finished cell, appended and flushed as
//! cells complete. A torn last line (a kill mid-write) is ignored on resume.

use super::cell::Cell;
use super::spec::SweepFile;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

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

/// Whether two specs define the same cells: everything but `refine`, `maps` and `expect`, which act
/// after the grid, so editing them does not invalidate finished cells.
fn same_cells(a: &SweepFile, b: &SweepFile) -> bool {
    let strip = |s: &SweepFile| SweepFile {
        refine: None,
        maps: None,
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
pub fn read_checkpoint(
    path: &Path,
    spec: &SweepFile,
    total: usize,
) -> Result<Checkpoint, CheckpointError> {
    let bytes = std::fs::read(path).map_err(|source| CheckpointError::Read {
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
    match serde_json::from_str::<Header>(first.trim_end()) {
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
        match serde_json::from_str::<Indexed>(body) {
            Ok(c) if c.i < total => {
                out.cells.insert(c.i, c.cell);
                out.valid_len = Some(offset);
            }
            Ok(c) => {
                return Err(CheckpointError::OutsideGrid {
                    path: path.into(),
                    line: n + 1,
                    index: c.i,
                    total,
                })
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
        let mut f = std::fs::OpenOptions::new().write(true).open(path)?;
        f.set_len(len)?;
        std::io::Seek::seek(&mut f, std::io::SeekFrom::End(0))?;
        Ok(f)
    }

    fn create(path: &Path, name: &str, spec: &SweepFile) -> std::io::Result<std::fs::File> {
        let mut f = std::fs::File::create(path)?;
        let h = Header {
            checkpoint_of: name.to_string(),
            spec: spec.clone(),
        };
        let line = serde_json::to_string(&h).expect("header serialises");
        writeln!(f, "{line}")?;
        Ok(f)
    }

    pub fn append(&mut self, i: usize, cell: &Cell) -> Result<(), CheckpointError> {
        let line = serde_json::to_string(&Indexed {
            i,
            cell: cell.clone(),
        })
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
mod tests {
    use super::*;
    use crate::sweep::input::Input;
    use crate::termination::Termination;

    fn spec(modes: usize) -> SweepFile {
        let text = format!(
            r#"{{"name": "t", "plate": "paper-steel", "u_m_s": 24.0, "modes": {modes},
            "alpha_deg": {{"from": 6.0, "to": 10.0, "count": 2}},
            "v_m_s": {{"from": 2.0, "to": 6.0, "count": 2}}}}"#
        );
        super::super::spec::parse(&text, "t.json").unwrap().file
    }

    fn cell(v: f64) -> Cell {
        Cell {
            at: crate::sweep::grid::At::new([Input::AlphaDeg, Input::VMS], 6.0, v),
            termination: Termination::Exit,
            failure: None,
            t_end: 0.25,
            t_end_s: 0.025,
            peak_force_kn_per_m: 1.5,
            min_pressure_kpa: -3.0,
            max_bending_stress_mpa: 0.0,
            stress_to_yield: None,
            cavitation: Some(false),
            plate_rigidity_n_m: None,
            plate_mass_kg_m2: None,
        }
    }

    /// A checkpoint of `spec(2)` with cells 0 and 2, and whatever `tail` adds.
    fn written(tail: &str) -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::tempdir().unwrap();
        let p = checkpoint_path(dir.path(), "t");
        let mut w = CheckpointWriter::open(&p, "t", &spec(2), None).unwrap();
        w.append(0, &cell(2.0)).unwrap();
        w.append(2, &cell(6.0)).unwrap();
        drop(w);
        let mut f = std::fs::OpenOptions::new().append(true).open(&p).unwrap();
        f.write_all(tail.as_bytes()).unwrap();
        (dir, p)
    }

    #[test]
    fn cells_round_trip_and_a_torn_last_line_is_dropped() {
        let (_d, p) = written("");
        let full = std::fs::metadata(&p).unwrap().len();
        let c = read_checkpoint(&p, &spec(2), 4).unwrap();
        assert_eq!(c.cells.keys().copied().collect::<Vec<_>>(), vec![0, 2]);
        assert_eq!(c.cells[&2], cell(6.0));
        assert_eq!(c.valid_len, Some(full));
        // Torn without a newline, and torn with one (killed between write and flush).
        for tail in [r#"{"i": 1, "alpha_de"#, "{\"i\": 1, \"alpha_de\n"] {
            let (_d, p) = written(tail);
            let c = read_checkpoint(&p, &spec(2), 4).unwrap();
            assert_eq!(c.cells.len(), 2, "{tail:?}");
            assert_eq!(c.valid_len, Some(full), "{tail:?}");
        }
    }

    #[test]
    fn a_torn_header_starts_afresh() {
        let dir = tempfile::tempdir().unwrap();
        let p = checkpoint_path(dir.path(), "t");
        std::fs::write(&p, "{\"checkpoint_of\": \"t\", \"sp\n").unwrap();
        let c = read_checkpoint(&p, &spec(2), 4).unwrap();
        assert!(c.cells.is_empty() && c.valid_len.is_none());
    }

    #[test]
    fn a_checkpoint_of_another_spec_is_refused() {
        let (_d, p) = written("");
        let e = read_checkpoint(&p, &spec(7), 4).unwrap_err();
        assert!(matches!(e, CheckpointError::ForeignSpec { .. }), "{e}");
        // `refine` and `expect` do not change the cells: still the same sweep.
        let mut s = spec(2);
        s.refine = Some(Default::default());
        assert!(read_checkpoint(&p, &s, 4).is_ok());
    }

    #[test]
    fn a_bad_line_in_the_middle_is_an_error() {
        let (_d, p) = written("not json\n{\"i\": 3}\n");
        let e = read_checkpoint(&p, &spec(2), 4).unwrap_err();
        assert!(matches!(e, CheckpointError::BadLine { line: 4, .. }), "{e}");
    }

    #[test]
    fn an_index_outside_the_grid_is_an_error() {
        let (_d, p) = written("");
        let e = read_checkpoint(&p, &spec(2), 2).unwrap_err();
        assert!(
            matches!(
                e,
                CheckpointError::OutsideGrid {
                    line: 3,
                    index: 2,
                    total: 2,
                    ..
                }
            ),
            "{e}"
        );
    }
}

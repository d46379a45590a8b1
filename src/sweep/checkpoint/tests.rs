//! Unit tests of the checkpoint: round trip, torn lines, foreign specs and builds, lines that
//! are not the cell of their grid point.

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

/// The grid of `spec`: alpha outer, V inner.
const GRID: [(f64, f64); 4] = [(6.0, 2.0), (6.0, 6.0), (10.0, 2.0), (10.0, 6.0)];

/// Grid point `i` of `spec` under its axes' names.
fn at(i: usize) -> At {
    At::new([Input::AlphaDeg, Input::VMS], GRID[i].0, GRID[i].1)
}

/// The grid points of `spec`, as the driver passes them.
fn points() -> Vec<At> {
    (0..GRID.len()).map(at).collect()
}

/// Last lines torn without a newline, and with one (killed between write and flush).
const TORN: [&str; 2] = [r#"{"i": 1, "alpha_de"#, "{\"i\": 1, \"alpha_de\n"];

/// A made-up cell at grid point `i`.
fn cell(i: usize) -> Cell {
    Cell {
        at: at(i),
        termination: Termination::Exit,
        failure: None,
        t_end: 0.25,
        t_end_s: 0.025,
        peak_force_kn_per_m: 1.5,
        peak_force_converged: true,
        min_pressure_kpa: -3.0,
        min_pressure_converged: true,
        max_bending_stress_mpa: 0.0,
        stress_to_yield: None,
        cavitation: Some(false),
        plate_rigidity_n_m: None,
        plate_mass_kg_m2: None,
        modes_converged: None,
    }
}

/// A checkpoint of `spec(2)` with cells 0 and 2, and whatever `tail` adds.
fn written(tail: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let p = checkpoint_path(dir.path(), "t");
    let mut w = CheckpointWriter::open(&p, "t", &spec(2), None).unwrap();
    w.append(0, &cell(0)).unwrap();
    w.append(2, &cell(2)).unwrap();
    w.finish().unwrap();
    let mut f = std::fs::OpenOptions::new().append(true).open(&p).unwrap();
    f.write_all(tail.as_bytes()).unwrap();
    (dir, p)
}

/// A line as the writer writes it, for cell `c` claiming index `i`.
fn line(i: usize, c: &Cell) -> String {
    let text = serde_json::to_string(&Sealed::new(Indexed { i, cell: c.clone() })).unwrap();
    format!("{text}\n")
}

#[test]
fn cells_round_trip_and_a_torn_last_line_is_dropped() {
    let (_d, p) = written("");
    let full = std::fs::metadata(&p).unwrap().len();
    let c = read_checkpoint(&p, &spec(2), &points()).unwrap();
    assert_eq!(c.cells.keys().copied().collect::<Vec<_>>(), vec![0, 2]);
    assert_eq!(c.cells[&2], cell(2));
    assert_eq!(c.valid_len, Some(full));
    assert_eq!(saved_cells(&p), 2);
    // Torn without a newline, and torn with one (killed between write and flush).
    for tail in TORN {
        let (_d, p) = written(tail);
        let c = read_checkpoint(&p, &spec(2), &points()).unwrap();
        assert_eq!(c.cells.len(), 2, "{tail:?}");
        assert_eq!(c.valid_len, Some(full), "{tail:?}");
    }
}

#[test]
fn a_torn_header_starts_afresh() {
    let dir = tempfile::tempdir().unwrap();
    let p = checkpoint_path(dir.path(), "t");
    std::fs::write(&p, "{\"checkpoint_of\": \"t\", \"sp\n").unwrap();
    let c = read_checkpoint(&p, &spec(2), &points()).unwrap();
    assert!(c.cells.is_empty() && c.valid_len.is_none());
}

#[test]
fn a_checkpoint_of_another_spec_or_build_is_refused() {
    let (_d, p) = written("");
    let e = read_checkpoint(&p, &spec(7), &points()).unwrap_err();
    assert!(matches!(e, CheckpointError::ForeignSpec { .. }), "{e}");
    // `refine`, `maps` and `expect` do not change the cells: still the same sweep.
    let mut s = spec(2);
    s.refine = Some(Default::default());
    s.maps = Some(vec![crate::sweep::spec::MapEntry::Name("t_end".into())]);
    assert!(read_checkpoint(&p, &s, &points()).is_ok());
    // Another version of the program may solve the cells differently.
    let text = std::fs::read_to_string(&p).unwrap();
    let ours = crate::provenance::generator();
    std::fs::write(&p, text.replace(&ours, "plate-impact 0.0.1")).unwrap();
    let e = read_checkpoint(&p, &spec(2), &points()).unwrap_err();
    assert!(matches!(e, CheckpointError::OtherGenerator { .. }), "{e}");
    assert!(e.to_string().contains("plate-impact 0.0.1"), "{e}");
}

#[test]
fn a_bad_line_in_the_middle_is_an_error() {
    let (_d, p) = written("not json\n{\"i\": 3}\n");
    let e = read_checkpoint(&p, &spec(2), &points()).unwrap_err();
    assert!(matches!(e, CheckpointError::BadLine { line: 4, .. }), "{e}");
}

#[test]
fn an_index_outside_the_grid_is_an_error() {
    let (_d, p) = written("");
    let e = read_checkpoint(&p, &spec(2), &points()[..2]).unwrap_err();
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

#[test]
fn a_line_that_is_not_the_cell_of_its_grid_point_is_refused() {
    // issue 11: an edited cell (alpha = 99), a cell of another grid point, a cell with null
    // numbers that is not `failed`: once accepted into the result and its boundaries.
    let edited = Cell {
        at: At::new([Input::AlphaDeg, Input::VMS], 99.0, 6.0),
        ..cell(1)
    };
    // The same values under other axes' names (issue 10: any two inputs as axes).
    let renamed = Cell {
        at: At::new([Input::ThicknessM, Input::VMS], 6.0, 6.0),
        ..cell(1)
    };
    let nulls = Cell {
        t_end: f64::NAN,
        ..cell(1)
    };
    let no_seconds = Cell {
        t_end_s: f64::NAN,
        ..cell(1)
    };
    for (tail, want) in [
        (line(1, &edited), "cell 1 is at alpha = 99 deg, V = 6 m/s"),
        (
            line(1, &cell(3)),
            "cell 1 is at alpha = 10 deg, V = 6 m/s but that grid point is alpha = 6 deg, V = 6 m/s",
        ),
        (
            line(1, &renamed),
            "cell 1 is at h = 6 m, V = 6 m/s but that grid point is alpha = 6 deg",
        ),
        (line(1, &nulls), "cell 1 ends `exit` but has null values"),
        (line(1, &no_seconds), "cell 1 ends `exit` but has null values"),
    ] {
        // Followed by a good line, so that it is not the (possibly torn) last one.
        let (_d, p) = written(&format!("{tail}{}", line(3, &cell(3))));
        let e = read_checkpoint(&p, &spec(2), &points()).unwrap_err();
        assert!(e.to_string().contains(want), "{e}");
    }
    // A failed cell has no numbers, and that is whole.
    let failed = Cell {
        termination: Termination::Failed,
        failure: Some(crate::failure::FailureRecord::panic("x".into())),
        ..nulls
    };
    let (_d, p) = written(&line(1, &failed));
    assert_eq!(
        read_checkpoint(&p, &spec(2), &points())
            .unwrap()
            .cells
            .len(),
        3
    );
}

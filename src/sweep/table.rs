//! The flat table of a map, `DIR/<name>.csv`: one row per cell in grid order, the columns
//! named as the cell's JSON fields, whose names carry their units (`v_m_s`,
//! `peak_force_kn_per_m`, `min_pressure_kpa`; `t_end` is in L/U, `stress_to_yield` a ratio,
//! `cavitation`, `peak_force_converged`, `min_pressure_converged`, `modes_converged` true/false). Numbers are written with the shortest text that reads back to the
//! same f64; a missing value (a failed cell) is an empty field. The cell's `failure` is flat:
//! [`FAILURE_COLUMNS`], empty but for a failed cell. RFC 4180 quoting, so that
//! `pandas.read_csv` loads it as it is.

use super::cell::Cell;
use super::fields::Field;
use super::result::SweepResult;
use crate::failure::FailureRecord;

/// The columns of a cell's `failure` (`kind`, `stage`, `t`, `c`, `message`), after
/// `termination`.
pub const FAILURE_COLUMNS: [&str; 5] = [
    "failure_kind",
    "failure_stage",
    "failure_t",
    "failure_c",
    "failure_message",
];

/// The columns of the table of `r`, in order.
pub fn columns(r: &SweepResult) -> Vec<String> {
    let mut cols: Vec<String> = r.axes.iter().map(|i| i.name().to_string()).collect();
    cols.push("termination".into());
    cols.extend(FAILURE_COLUMNS.map(String::from));
    for f in present_fields(r) {
        cols.push(f.name().into());
        if let Some((name, _)) = flag_after(f) {
            cols.push(name.into());
        }
        if f == Field::MaxBendingStressMpa {
            // Ahead of the optional columns, as in the JSON.
            cols.push("cavitation".into());
        }
    }
    if r.plate.is_none() && r.modes > 2 {
        // The last, as in the JSON (cells of an elastic map over plate inputs).
        cols.push("modes_converged".into());
    }
    cols
}

/// The continuous fields the cells of `r` carry, in the order of the JSON.
fn present_fields(r: &SweepResult) -> Vec<Field> {
    let has_yield = r.criteria.yield_stress_pa.is_some();
    let has_plate = r.plate.is_none();
    let mut out = vec![
        Field::TEnd,
        Field::TEndS,
        Field::PeakForceKnPerM,
        Field::MinPressureKpa,
        Field::MaxBendingStressMpa,
    ];
    if has_yield {
        out.insert(5, Field::StressToYield);
    }
    if has_plate {
        out.push(Field::PlateRigidityNM);
        out.push(Field::PlateMassKgM2);
    }
    out
}

/// A true/false column of a cell.
type CellFlag = fn(&Cell) -> bool;

/// The flag column that follows a field's column in the JSON, and its value: whether a load
/// is converged (false at a wetting jump's singular spike and for a failed cell).
fn flag_after(f: Field) -> Option<(&'static str, CellFlag)> {
    match f {
        Field::PeakForceKnPerM => Some(("peak_force_converged", |c| c.peak_force_converged)),
        Field::MinPressureKpa => Some(("min_pressure_converged", |c| c.min_pressure_converged)),
        _ => None,
    }
}

/// A number as CSV: the shortest round-trip text, empty for NaN.
fn number(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        String::new()
    }
}

/// A text field, quoted when it holds a separator, a quote or a line break.
fn text(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The [`FAILURE_COLUMNS`] of a cell, all empty when it did not fail.
fn failure_fields(f: Option<&FailureRecord>) -> [String; 5] {
    let Some(f) = f else {
        return Default::default();
    };
    let opt = |x: Option<f64>| x.map_or(String::new(), number);
    [
        f.kind.name().to_string(),
        f.stage.map_or("", |s| s.name()).to_string(),
        opt(f.t),
        opt(f.c),
        text(&f.message),
    ]
}

fn row(c: &Cell, fields: &[Field]) -> String {
    let mut out = vec![
        number(c.at.x.1),
        number(c.at.y.1),
        c.termination.name().to_string(),
    ];
    out.extend(failure_fields(c.failure.as_ref()));
    for f in fields {
        // stress_to_yield sits between the stress and cavitation in the JSON; the table keeps
        // the stress columns together and cavitation after them (see `columns`).
        out.push(number(f.of(c)));
        if let Some((_, flag)) = flag_after(*f) {
            out.push(flag(c).to_string());
        }
        if *f == Field::MaxBendingStressMpa {
            out.push(c.cavitation.map_or(String::new(), |b| b.to_string()));
        }
    }
    if let Some(m) = c.modes_converged {
        out.push(m.to_string());
    }
    out.join(",")
}

/// The table as CSV text.
pub fn csv(r: &SweepResult) -> String {
    let fields = present_fields(r);
    let mut out = columns(r).join(",");
    out.push('\n');
    for c in &r.cells {
        out.push_str(&row(c, &fields));
        out.push('\n');
    }
    out
}

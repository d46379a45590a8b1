//! Two maps of the same grid compared cell by cell: which cells change class, grouped by the
//! pair of classes, and what names the two maps apart ("rigid" / "elastic", "trailing edge" /
//! "Brillouin-Villat"). The data behind `plate-impact compare` and `plate_impact.compare`;
//! the overlay figure is drawn from it in `plot::compare`.

use super::grid::{At, GridAxis};
use super::input::Input;
use super::result::SweepResult;
use crate::termination::Termination;
use thiserror::Error;

/// Two maps that cannot be compared cell by cell: other axes or another grid.
#[derive(Debug, Clone, Error, PartialEq)]
#[error("the maps are not comparable: {0}")]
pub struct NotComparable(pub String);

/// One cell whose class differs: its grid indices, its point, its class in A and in B.
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    pub i: usize,
    pub j: usize,
    pub at: At,
    pub a: Termination,
    pub b: Termination,
}

/// The differing cells of one pair of classes (A's class, B's class), in grid order.
#[derive(Debug, Clone, PartialEq)]
pub struct PairCount<'a> {
    pub a: Termination,
    pub b: Termination,
    pub cells: Vec<&'a Difference>,
}

/// The comparison of map B against map A.
#[derive(Debug, Clone, PartialEq)]
pub struct MapComparison {
    /// Cells in each map.
    pub cells: usize,
    /// The cells whose class differs, in grid order (x outer, y inner).
    pub differences: Vec<Difference>,
    /// What names A apart from B, and B apart from A ([`labels`]).
    pub labels: [String; 2],
}

impl MapComparison {
    /// Whether every cell has the same class in both maps.
    pub fn equal(&self) -> bool {
        self.differences.is_empty()
    }

    /// The differences per pair of classes, in the fixed order of the classes (A's, then B's).
    pub fn pairs(&self) -> Vec<PairCount<'_>> {
        let mut out = Vec::new();
        for a in Termination::ALL {
            for b in Termination::ALL {
                let cells: Vec<&Difference> = self
                    .differences
                    .iter()
                    .filter(|d| d.a == a && d.b == b)
                    .collect();
                if !cells.is_empty() {
                    out.push(PairCount { a, b, cells });
                }
            }
        }
        out
    }

    /// The summary in lines: the two maps, the count of differing cells, then per pair of
    /// classes its count and its cells.
    pub fn summary(&self, names: [&str; 2]) -> Vec<String> {
        let [la, lb] = &self.labels;
        let n = self.differences.len();
        let mut out = vec![
            format!("A: {} ({la}); B: {} ({lb})", names[0], names[1]),
            format!(
                "{} of {} cells of the same class; {n} differ",
                self.cells - n,
                self.cells
            ),
        ];
        for p in self.pairs() {
            out.push(format!(
                "{} (A) -> {} (B): {} cells",
                p.a.name(),
                p.b.name(),
                p.cells.len()
            ));
            for d in p.cells {
                out.push(format!("  {}, {}", short(d.at.x), short(d.at.y)));
            }
        }
        out
    }
}

/// "V = 2.4 m/s": the value to 9 decimals, trailing zeros dropped (a grid value such as
/// 2.4000000000000004 is the grid's 2.4).
fn short((input, v): (Input, f64)) -> String {
    let text = format!("{v:.9}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    match input.unit().text() {
        "" => format!("{} = {text}", input.symbol()),
        u => format!("{} = {text} {u}", input.symbol()),
    }
}

/// Compares map B against map A: the same axes, in the same order, with the same values (each
/// within 1e-9 of its magnitude: grid values are written with every digit, so a difference
/// there is another grid, not rounding).
pub fn compare(a: &SweepResult, b: &SweepResult) -> Result<MapComparison, NotComparable> {
    if a.axes != b.axes {
        return Err(NotComparable(format!(
            "A's axes are {}, {}; B's are {}, {}",
            a.axes[0], a.axes[1], b.axes[0], b.axes[1]
        )));
    }
    same_axis(&a.grid.x, &b.grid.x)?;
    same_axis(&a.grid.y, &b.grid.y)?;
    let mut differences = Vec::new();
    for i in 0..a.grid.x.len() {
        for j in 0..a.grid.y.len() {
            let (ca, cb) = (a.cell(i, j), b.cell(i, j));
            if ca.termination != cb.termination {
                differences.push(Difference {
                    i,
                    j,
                    at: ca.at,
                    a: ca.termination,
                    b: cb.termination,
                });
            }
        }
    }
    Ok(MapComparison {
        cells: a.cells.len(),
        differences,
        labels: labels(a, b),
    })
}

fn same_axis(a: &GridAxis, b: &GridAxis) -> Result<(), NotComparable> {
    let name = a.input.name();
    if a.len() != b.len() {
        return Err(NotComparable(format!(
            "axis {name}: A has {} values, B {}",
            a.len(),
            b.len()
        )));
    }
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1.0);
    match a
        .values
        .iter()
        .zip(&b.values)
        .position(|(x, y)| !close(*x, *y))
    {
        Some(k) => Err(NotComparable(format!(
            "axis {name}: value {} is {} in A and {} in B",
            k + 1,
            a.values[k],
            b.values[k]
        ))),
        None => Ok(()),
    }
}

/// The words that tell the two maps apart: the plate model ("rigid" / "elastic, 7 modes") when
/// it differs, else the separation model ("trailing edge" / "Brillouin-Villat"), else the
/// structural damping ("zeta = 0" / "zeta = 0.02"), else the sweeps' names.
pub fn labels(a: &SweepResult, b: &SweepResult) -> [String; 2] {
    let sep = |r: &SweepResult| match r.spec.separation.is_trailing_edge() {
        true => "trailing edge".to_string(),
        false => "Brillouin-Villat".to_string(),
    };
    if a.modes != b.modes {
        [a.kind(), b.kind()]
    } else if a.spec.separation != b.spec.separation {
        [sep(a), sep(b)]
    } else if a.spec.damping_ratio != b.spec.damping_ratio {
        let zeta = |r: &SweepResult| format!("zeta = {}", r.spec.damping_ratio.unwrap_or(0.0));
        [zeta(a), zeta(b)]
    } else if a.name != b.name {
        [a.name.clone(), b.name.clone()]
    } else {
        ["A".into(), "B".into()]
    }
}

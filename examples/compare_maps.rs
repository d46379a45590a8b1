//! Compares two regime maps of the same grid (sweep result JSON files) cell by cell: the share
//! of cells of the same class, and each differing cell with both classes and whether it touches
//! a boundary (one of its eight neighbours has another class, in the old map or in the new).
//! The two axes are the map's own (`axes`: alpha and V, or a design map's thickness, stiffness,
//! speed; alpha_deg x v_m_s for a file without `axes`).
//!
//! `cargo run --release --example compare_maps -- OLD.json NEW.json [MIN_AGREEMENT]`
//!
//! Exit status 1 if the agreement is below MIN_AGREEMENT (default 0.995, issue 9's acceptance)
//! or a differing cell is away from every boundary; 2 for unreadable or mismatched files.
//!
//! `... -- DEFAULT.json TIGHT.json --fields`: the same map at two tolerances (e.g. the default
//! and `"tolerance": 2e-9` in a copy of the sweep file), field by field: every peak force, lowest
//! pressure and bending stress that DEFAULT flags converged against the same cell of TIGHT, the
//! count within 0.5 %, between 0.5 % and 2 % and beyond, and each cell off by more than 0.5 %
//! (issue 22's acceptance: at most 0.5 % of the values between 0.5 % and 2 %, none beyond;
//! exit 1 otherwise, or where a class differs).

use serde_json::Value;
use std::process::ExitCode;

/// One map: its axes (names and values) and the class of each cell, first-axis-major as the
/// sweep writes them.
struct Map {
    names: [String; 2],
    alpha: Vec<f64>,
    v: Vec<f64>,
    class: Vec<String>,
    /// The cells themselves, in the same order.
    cells: Vec<Value>,
}

impl Map {
    fn read(path: &str) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        let doc: Value = serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
        let axis = |k: &str| -> Result<Vec<f64>, String> {
            doc[k]
                .as_array()
                .ok_or_else(|| format!("{path}: no axis `{k}`"))?
                .iter()
                .map(|x| {
                    x.as_f64()
                        .ok_or_else(|| format!("{path}: `{k}` not numbers"))
                })
                .collect()
        };
        let names: [String; 2] = match doc["axes"].as_array().map(|a| a.as_slice()) {
            Some([a, b]) => match (a.as_str(), b.as_str()) {
                (Some(a), Some(b)) => [a.to_string(), b.to_string()],
                _ => return Err(format!("{path}: `axes` not two names")),
            },
            Some(_) => return Err(format!("{path}: `axes` not two names")),
            None => ["alpha_deg".to_string(), "v_m_s".to_string()],
        };
        let (alpha, v) = (axis(&names[0])?, axis(&names[1])?);
        let cells = doc["cells"]
            .as_array()
            .ok_or_else(|| format!("{path}: no `cells`"))?;
        let mut class = vec![String::new(); alpha.len() * v.len()];
        let mut all = vec![Value::Null; alpha.len() * v.len()];
        for c in cells {
            let (a, w) = (c[&names[0]].as_f64(), c[&names[1]].as_f64());
            let (Some(a), Some(w)) = (a, w) else {
                return Err(format!("{path}: a cell without {}, {}", names[0], names[1]));
            };
            let off = |n: &str, x: f64| format!("{path}: {n} {x} off the grid");
            let i = nearest(&alpha, a).ok_or_else(|| off(&names[0], a))?;
            let j = nearest(&v, w).ok_or_else(|| off(&names[1], w))?;
            class[i * v.len() + j] = c["termination"].as_str().unwrap_or("?").to_string();
            all[i * v.len() + j] = c.clone();
        }
        Ok(Self {
            names,
            alpha,
            v,
            class,
            cells: all,
        })
    }

    fn at(&self, i: usize, j: usize) -> &str {
        &self.class[i * self.v.len() + j]
    }

    /// Whether a neighbour of cell (i, j) (eight-connected) has another class.
    fn touches_boundary(&self, i: usize, j: usize) -> bool {
        let (na, nv) = (self.alpha.len() as isize, self.v.len() as isize);
        let here = self.at(i, j);
        (-1isize..=1).any(|di| {
            (-1isize..=1).any(|dj| {
                let (a, b) = (i as isize + di, j as isize + dj);
                (0..na).contains(&a)
                    && (0..nv).contains(&b)
                    && self.at(a as usize, b as usize) != here
            })
        })
    }
}

/// The index of the axis value within 1e-9 of x.
fn nearest(axis: &[f64], x: f64) -> Option<usize> {
    axis.iter()
        .position(|a| (a - x).abs() <= 1e-9 * a.abs().max(1.0))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!("usage: compare_maps OLD.json NEW.json [MIN_AGREEMENT]");
        return ExitCode::from(2);
    }
    let fields = args.iter().any(|a| a == "--fields");
    let min: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.995);
    let (old, new) = match (Map::read(&args[0]), Map::read(&args[1])) {
        (Ok(o), Ok(n)) => (o, n),
        (Err(e), _) | (_, Err(e)) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    if old.names != new.names || old.alpha.len() != new.alpha.len() || old.v.len() != new.v.len() {
        eprintln!("error: the grids differ");
        return ExitCode::from(2);
    }
    if fields {
        return compare_fields(&old, &new);
    }
    let (mut differ, mut inland) = (0usize, 0usize);
    println!(
        "{}  {}  old -> new  (at a boundary?)",
        old.names[0], old.names[1]
    );
    for i in 0..old.alpha.len() {
        for j in 0..old.v.len() {
            if old.at(i, j) == new.at(i, j) {
                continue;
            }
            differ += 1;
            let edge = old.touches_boundary(i, j) || new.touches_boundary(i, j);
            inland += usize::from(!edge);
            println!(
                "{:8.4} {:8.4}  {} -> {}  ({})",
                old.alpha[i],
                old.v[j],
                old.at(i, j),
                new.at(i, j),
                if edge {
                    "boundary"
                } else {
                    "AWAY FROM A BOUNDARY"
                }
            );
        }
    }
    let total = old.class.len();
    let agree = 1.0 - differ as f64 / total as f64;
    println!(
        "{} of {total} cells agree ({:.3} %); {differ} differ, {inland} away from a boundary",
        total - differ,
        100.0 * agree
    );
    if agree < min || inland > 0 {
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}

/// The fields compared, each with the flag that says it is converged (none: always).
const FIELDS: [(&str, Option<&str>); 3] = [
    ("peak_force_kn_per_m", Some("peak_force_converged")),
    ("min_pressure_kpa", Some("min_pressure_converged")),
    ("max_bending_stress_mpa", None),
];

/// The default map against the tight one, field by field (`--fields`).
fn compare_fields(def: &Map, tight: &Map) -> ExitCode {
    let mut failed = false;
    let classes = (0..def.class.len())
        .filter(|&k| def.class[k] != tight.class[k])
        .count();
    println!("classes: {classes} of {} cells differ", def.class.len());
    failed |= classes > 0;
    for (field, flag) in FIELDS {
        let (mut n, mut mid, mut far, mut unflagged) = (0usize, 0usize, 0usize, 0usize);
        let mut worst = (0.0f64, String::new());
        for k in 0..def.cells.len() {
            let (a, b) = (&def.cells[k], &tight.cells[k]);
            let (Some(x), Some(y)) = (a[field].as_f64(), b[field].as_f64()) else {
                continue;
            };
            if flag.is_some_and(|f| a[f].as_bool() != Some(true)) {
                unflagged += 1;
                continue;
            }
            if y.abs() <= 0.0 {
                continue;
            }
            n += 1;
            let rel = (x / y - 1.0).abs();
            let (i, j) = (k / def.v.len(), k % def.v.len());
            if rel > 5e-3 {
                println!(
                    "  {field} at {} {}, {} {}: {x:.6e} against {y:.6e} ({:+.3} %, {})",
                    def.names[0],
                    def.alpha[i],
                    def.names[1],
                    def.v[j],
                    100.0 * (x / y - 1.0),
                    def.class[k]
                );
                if rel > 2e-2 {
                    far += 1;
                } else {
                    mid += 1;
                }
            }
            if rel > worst.0 {
                worst = (
                    rel,
                    format!(
                        "{} {}, {} {}",
                        def.names[0], def.alpha[i], def.names[1], def.v[j]
                    ),
                );
            }
        }
        println!(
            "{field}: {n} flagged converged ({unflagged} not), {} within 0.5 %, {mid} between 0.5 and 2 %, {far} beyond; worst {:.3} % at {}",
            n - mid - far,
            100.0 * worst.0,
            worst.1
        );
        failed |= far > 0 || (mid as f64) > 5e-3 * n as f64;
    }
    if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}

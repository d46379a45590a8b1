//! A sweep result read back from disk (`plot`), checked before it is drawn: it must be the map
//! its own spec defines (a valid spec; axes and their values, model, plate, fixed inputs,
//! material, criteria and maps as the spec gives them; one whole cell at each grid point;
//! the fields of each cell that follow from its class, values and the spec; boundaries on the
//! map's axes, at a grid value, inside the axis; counts that are the cells'), so that an
//! edited or contradictory document (`modes` 99, a repeated axis value, a boundary at V = 1e6)
//! is refused instead of drawn.

use super::cell::Cell;
use super::checkpoint::is_whole;
use super::grid::GridAxis;
use super::plan::SweepPlan;
use super::result::{Boundary, SweepResult};
use super::spec::{self, SpecError};
use crate::error::show;
use crate::termination::Termination;

/// The fields of a map document that follow from its spec alone, besides the grid.
const FROM_SPEC: [&str; 9] = [
    "name",
    "plate_name",
    "plate",
    "u_m_s",
    "axes",
    "fixed",
    "material",
    "criteria",
    "maps",
];

/// Checks `r`, read from `file` (for messages).
pub fn verify(r: &SweepResult, file: &str) -> Result<(), SpecError> {
    let bad = |message: String| SpecError::invalid(file, message);
    if r.format_version != crate::provenance::FORMAT_VERSION {
        return Err(bad(format!(
            "field `format_version` = {}: this build reads format_version {}",
            r.format_version,
            crate::provenance::FORMAT_VERSION
        )));
    }
    let text = serde_json::to_string(&r.spec).expect("spec serialises");
    let plan = spec::reparse(&text, file)
        .map_err(|e| bad(format!("field `spec` is not a valid sweep: {e}")))?;
    for (got, want) in [(&r.grid.x, &plan.grid.x), (&r.grid.y, &plan.grid.y)] {
        check_axis(got, want).map_err(bad)?;
    }
    if r.modes != plan.template.modes {
        return Err(bad(format!(
            "field `modes` = {}: the spec says {}",
            r.modes, plan.template.modes
        )));
    }
    // What the spec alone determines, as this build writes it (JSON values: a NaN is null on
    // both sides, and every number round-trips).
    let expected = SweepResult::assemble(&plan, r.cells.clone(), None);
    let (got, want) = (json(r), json(&expected));
    if let Some(field) = FROM_SPEC.iter().find(|f| got.get(**f) != want.get(**f)) {
        return Err(bad(format!("field `{field}`: not the one its spec gives")));
    }
    check_cells(r, &plan).map_err(bad)?;
    if r.counts != expected.counts {
        return Err(bad(
            "field `counts`: not the number of cells of each class".to_string()
        ));
    }
    Ok(())
}

fn json(r: &SweepResult) -> serde_json::Value {
    serde_json::to_value(r).expect("result serialises")
}

/// An axis of the document against the spec's: the same input and values, bit for bit.
fn check_axis(got: &GridAxis, want: &GridAxis) -> Result<(), String> {
    // Identity, not closeness: every value was serialised from the plan and read back, which
    // round-trips every bit (serde_json's float_roundtrip).
    let same = got.input == want.input
        && got.values.len() == want.values.len()
        && got
            .values
            .iter()
            .zip(&want.values)
            .all(|(x, y)| x.to_bits() == y.to_bits());
    if same {
        return Ok(());
    }
    let v = &want.values;
    Err(format!(
        "field `{}`: {} values that are not the spec's axis {} ({} evenly spaced from {} to {})",
        got.input,
        got.values.len(),
        want.input,
        v.len(),
        show(v[0]),
        show(v[v.len() - 1])
    ))
}

/// One whole cell at each grid point, and boundaries on the map's axes.
fn check_cells(r: &SweepResult, plan: &SweepPlan) -> Result<(), String> {
    let points = plan.grid.points();
    if r.cells.len() != points.len() {
        return Err(format!(
            "field `cells`: {} cells for a {} x {} grid",
            r.cells.len(),
            plan.grid.x.len(),
            plan.grid.y.len()
        ));
    }
    for (i, (c, p)) in r.cells.iter().zip(&points).enumerate() {
        if !c.at.is(p.axes(), p.x.1, p.y.1) {
            return Err(format!(
                "field `cells[{i}]`: at {}, but that grid point is {}",
                c.at.describe(),
                p.describe()
            ));
        }
        if !is_whole(c) {
            return Err(format!(
                "field `cells[{i}]`: ends `{}` but has null values",
                c.termination
            ));
        }
        derived(c, plan).map_err(|f| format!("field `cells[{i}].{f}`: {CONTRADICTS}"))?;
    }
    let mut last: Option<(usize, f64)> = None;
    for (i, b) in r.boundaries.iter().flatten().enumerate() {
        let bad = |why: String| format!("field `boundaries[{i}]`: {why}");
        let k = boundary(b, plan).map_err(bad)?;
        // In the order refinement writes them, x outer and y inner, brackets apart.
        if last.is_some_and(|(k0, hi0)| k < k0 || (k == k0 && b.bracket[0] < hi0)) {
            return Err(bad(format!(
                "at {}: not after the boundary before it (x outer, y inner, brackets apart)",
                b.at.describe()
            )));
        }
        last = Some((k, b.bracket[1]));
    }
    Ok(())
}

const CONTRADICTS: &str = "contradicts the cell's class and values and the spec (edited?)";

/// The first of `cells` (merged shards) with a field that does not follow from its own values
/// and the spec: its index and why.
pub(super) fn cells_follow(plan: &SweepPlan, cells: &[Cell]) -> Result<(), (usize, String)> {
    let bad = cells
        .iter()
        .enumerate()
        .find_map(|(i, c)| derived(c, plan).err().map(|f| (i, f)));
    match bad {
        Some((i, f)) => Err((i, format!("field `{f}` {CONTRADICTS}"))),
        None => Ok(()),
    }
}

/// Whether one cell (read from a checkpoint) follows from its own values and the spec, as
/// [`verify`] checks each cell of a map: why not, naming the field.
pub(super) fn cell_follows(plan: &SweepPlan, c: &Cell) -> Result<(), String> {
    derived(c, plan).map_err(|f| format!("field `{f}` {CONTRADICTS}"))
}

/// Whether `a` and `b` are the same number as written by one computation (both NaN, or equal
/// to 1e-12: a later build may round a product differently).
fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

/// Whether a failure's time is the cell's end time (both unknown for a solver that panicked).
fn failure_at_the_end(c: &Cell) -> bool {
    c.failure.as_ref().is_none_or(|f| match f.t {
        Some(t) => same(t, c.t_end),
        None => c.t_end.is_nan(),
    })
}

/// The fields of a cell that follow from its class, its values and the spec (the failure
/// record and its time, the end time in seconds, stress against yield, cavitation, the
/// plate's D and mass): the first that does not.
fn derived(c: &Cell, plan: &SweepPlan) -> Result<(), &'static str> {
    let cr = &plan.criteria;
    let failed = c.termination == Termination::Failed;
    if c.failure.is_some() != failed || !failure_at_the_end(c) {
        return Err("failure");
    }
    let ratio = cr.stress_to_yield(c.max_bending_stress_mpa, plan.template.modes > 2);
    let ratio_ok = match (ratio, c.stress_to_yield) {
        (Some(a), Some(b)) => same(a, b),
        (a, b) => a.is_none() && b.is_none(),
    };
    if !ratio_ok {
        return Err("stress_to_yield");
    }
    if cr.cavitation(c.min_pressure_kpa, c.termination) != c.cavitation {
        return Err("cavitation");
    }
    let case = plan.case_at(c.at.x.1, c.at.y.1);
    if !same(c.t_end_s, case.scales().seconds(c.t_end)) {
        return Err("t_end_s");
    }
    let plate = case.plate;
    let varies = plan.plate_varies();
    let fits = |got: Option<f64>, want: f64| match got {
        Some(v) => varies && same(v, want),
        None => !varies,
    };
    if !fits(c.plate_rigidity_n_m, plate.rigidity_n_m) {
        return Err("plate_rigidity_n_m");
    }
    if !fits(c.plate_mass_kg_m2, plate.mass_kg_m2()) {
        return Err("plate_mass_kg_m2");
    }
    Ok(())
}

/// A refined boundary of the map: on its axes, at a grid value of x, from a class to another
/// (the lower never `failed`: no boundary is refined next to a failed cell), its bracket
/// increasing inside the second axis and its y the bracket's midpoint.
/// Returns the index of its x.
fn boundary(b: &Boundary, plan: &SweepPlan) -> Result<usize, String> {
    let (xs, ys) = (&plan.grid.x.values, &plan.grid.y.values);
    if b.at.axes() != plan.axes() {
        return Err(format!(
            "at {}, not on the map's axes {} and {}",
            b.at.describe(),
            plan.grid.x.input,
            plan.grid.y.input
        ));
    }
    // Identity: x is a grid value and y the midpoint, as computed and round-tripped.
    let Some(k) = xs.iter().position(|x| x.to_bits() == b.at.x.1.to_bits()) else {
        return Err(format!("at {}: x is not a grid value", b.at.describe()));
    };
    if b.lower == b.upper || b.lower == Termination::Failed {
        return Err(format!(
            "from `{}` to `{}`: not a change of class",
            b.lower, b.upper
        ));
    }
    let [lo, hi] = b.bracket;
    let inside = ys[0] <= lo && lo < hi && hi <= ys[ys.len() - 1];
    if !inside || (0.5 * (lo + hi)).to_bits() != b.at.y.1.to_bits() {
        return Err(format!(
            "bracket [{}, {}] at {}: not an increasing bracket inside the axis [{}, {}] with the boundary at its midpoint",
            show(lo),
            show(hi),
            b.at.describe(),
            show(ys[0]),
            show(ys[ys.len() - 1])
        ));
    }
    Ok(k)
}

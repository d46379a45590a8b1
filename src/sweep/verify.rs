//! A sweep result read back from disk (`plot`), checked before it is drawn: it must be the map
//! its own spec defines (a valid spec; axes and their values, model, plate, fixed inputs,
//! material, criteria and maps as the spec gives them; one whole cell at each grid point;
//! boundaries on the map's axes; counts that are the cells'), so that an edited or
//! contradictory document (`modes` 99, a repeated axis value) is refused instead of drawn.

use super::checkpoint::is_whole;
use super::grid::GridAxis;
use super::plan::SweepPlan;
use super::result::SweepResult;
use super::spec::{self, SpecError};
use crate::error::show;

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
    let plan = spec::parse(&text, file)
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
    }
    let mut boundaries = r.boundaries.iter().flatten().enumerate();
    if let Some((i, b)) = boundaries.find(|(_, b)| b.at.axes() != plan.axes()) {
        return Err(format!(
            "field `boundaries[{i}]`: at {}, not on the map's axes {} and {}",
            b.at.describe(),
            plan.grid.x.input,
            plan.grid.y.input
        ));
    }
    Ok(())
}

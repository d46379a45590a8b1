//! A sweep result read back from disk (`plot`), checked before it is drawn: it must be the map
//! its own spec defines (a valid spec; axes, model, plate and speed as the spec gives them; one
//! whole cell at each grid point; counts that are the cells'), so that an edited or
//! contradictory document (`modes` 99, a repeated axis value) is refused instead of drawn.

use super::cell::grid_points;
use super::checkpoint::is_whole;
use super::result::SweepResult;
use super::spec::{self, SpecError};
use crate::error::show;
use std::collections::BTreeMap;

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
    let same = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    };
    // Identity, not closeness: every value was serialised from the plan and read back, which
    // round-trips every bit (serde_json's float_roundtrip).
    for (field, got, want) in [
        ("alpha_deg", &r.alpha_deg, &plan.alpha_deg),
        ("v_m_s", &r.v_m_s, &plan.v_m_s),
    ] {
        if !same(got, want) {
            return Err(bad(format!(
                "field `{field}`: {} values that are not the spec's axis ({} evenly spaced from {} to {})",
                got.len(),
                want.len(),
                show(want[0]),
                show(want[want.len() - 1])
            )));
        }
    }
    let t = &plan.template;
    if r.modes != t.modes {
        return Err(bad(format!(
            "field `modes` = {}: the spec says {}",
            r.modes, t.modes
        )));
    }
    if r.plate != t.plate || r.u_m_s.to_bits() != t.u_m_s.to_bits() || r.name != r.spec.name {
        return Err(bad(
            "fields `name`, `plate`, `u_m_s`: not those of the spec".to_string(),
        ));
    }
    check_cells(r, &plan).map_err(bad)
}

/// One whole cell at each grid point, and counts that are the cells'.
fn check_cells(r: &SweepResult, plan: &spec::SweepPlan) -> Result<(), String> {
    let points = grid_points(plan);
    if r.cells.len() != points.len() {
        return Err(format!(
            "field `cells`: {} cells for a {} x {} grid",
            r.cells.len(),
            plan.alpha_deg.len(),
            plan.v_m_s.len()
        ));
    }
    let mut counts = BTreeMap::new();
    for (i, (c, (a, v))) in r.cells.iter().zip(&points).enumerate() {
        if c.alpha_deg.to_bits() != a.to_bits() || c.v_m_s.to_bits() != v.to_bits() {
            return Err(format!(
                "field `cells[{i}]`: at (alpha, V) = ({}, {}), but that grid point is ({}, {})",
                show(c.alpha_deg),
                show(c.v_m_s),
                show(*a),
                show(*v)
            ));
        }
        if !is_whole(c) {
            return Err(format!(
                "field `cells[{i}]`: ends `{}` but has null values",
                c.termination
            ));
        }
        *counts.entry(c.termination).or_insert(0) += 1;
    }
    if counts != r.counts {
        return Err("field `counts`: not the number of cells of each class".to_string());
    }
    Ok(())
}

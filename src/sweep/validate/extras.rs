//! What acts after the grid, validated against the plan: the refinement tolerance (named by the
//! second axis' unit and bounded by its resolution), the maps to draw, and the expectations.

use super::RESOLUTION;
use crate::error::{check_open_closed, show, InputError};
use crate::sweep::fields::{Field, MapSpec, CLASS_MAP};
use crate::sweep::grid::At;
use crate::sweep::input::{Input, Unit};
use crate::sweep::plan::{Expect, Refine, SweepPlan};
use crate::sweep::spec::{ExpectEntry, MapEntry};
use crate::termination::Termination;

/// `refine`: `{}` (the default) or `{"tolerance_<unit of the second axis>": value}`, the value
/// in [1e-9 of the axis' largest |value|, that value].
pub(super) fn refine(plan: &SweepPlan) -> Result<Option<Refine>, InputError> {
    let Some(spec) = &plan.file.refine else {
        return Ok(None);
    };
    let y = &plan.grid.y;
    let unit = y.input.unit();
    let key = unit.tolerance_key();
    let mut entries = spec.iter();
    let Some((k, v)) = entries.next() else {
        return Ok(Some(plan.default_refine()));
    };
    if let Some((k2, _)) = entries.next() {
        return Err(InputError::new(
            format!("refine.{k2}"),
            "a second tolerance",
            format!("refine takes one tolerance, refine.{key}"),
        ));
    }
    if Unit::from_tolerance_key(k) != Some(unit) {
        return Err(InputError::new(
            format!("refine.{k}"),
            v,
            format!(
                "the refined (second) axis is {} ({}): name the tolerance refine.{key}",
                y.input,
                match unit.text() {
                    "" => "a pure number",
                    t => t,
                }
            ),
        ));
    }
    let top = y.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // The bound as a person computes it (9e-9, not the product's 9.000000000000001e-9): to
    // 12 significant digits, so that the limit given in the message is accepted as written.
    let least: f64 = format!("{:.11e}", RESOLUTION * top)
        .parse()
        .unwrap_or(RESOLUTION * top);
    if !(v.is_finite() && *v >= least && *v <= top) {
        return Err(InputError::new(
            format!("refine.{k}"),
            *v,
            format!("must be in [{}, {}] {} (from {RESOLUTION:e} of the axis' largest value, the resolution bisection can reach, to that value)", show(least), show(top), unit.text()),
        ));
    }
    Ok(Some(Refine {
        unit,
        tolerance: *v,
    }))
}

/// `maps`: the class map (`termination`, always drawn) and field maps, each once; a log scale
/// only for a field that cannot be negative; `stress_to_yield` only with a yield stress and
/// the plate's D and mass only when a plate input is on an axis.
pub(super) fn maps(plan: &SweepPlan) -> Result<Vec<MapSpec>, InputError> {
    let mut out: Vec<MapSpec> = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    for (i, e) in plan.file.maps.iter().flatten().enumerate() {
        let at = format!("maps[{i}]");
        let (name, log, contours) = match e {
            MapEntry::Name(n) => (n.clone(), false, Vec::new()),
            MapEntry::Object(o) => (o.field.clone(), o.log, o.contours.clone()),
        };
        if seen.contains(&name) {
            return Err(InputError::new(at, format!("{name:?}"), "is listed twice"));
        }
        seen.push(name.clone());
        if name == CLASS_MAP {
            if log || !contours.is_empty() {
                return Err(InputError::new(
                    at,
                    format!("{name:?}"),
                    "the class map takes no log scale or contours",
                ));
            }
            continue;
        }
        let field = Field::from_name(&name).ok_or_else(|| {
            InputError::new(
                &at,
                format!("{name:?}"),
                format!("must be one of {}", Field::map_names()),
            )
        })?;
        let has_yield = plan.criteria.yield_stress_pa.is_some();
        let unavailable = field
            .unavailable(has_yield, plan.plate_varies(), plan.template.modes, log)
            .err();
        if let Some(why) = unavailable {
            return Err(InputError::new(at, format!("{name:?}"), why));
        }
        if let Some(c) = contours
            .iter()
            .find(|c| !c.is_finite() || (log && **c <= 0.0))
        {
            return Err(InputError::new(
                format!("{at}.contours"),
                c,
                "must be finite (and > 0 on a log scale)",
            ));
        }
        out.push(MapSpec {
            field,
            log,
            contours,
        });
    }
    Ok(out)
}

/// A class named in `expect[i].key`: a regime (never `failed`).
fn class(i: usize, key: &str, s: &str) -> Result<Termination, InputError> {
    let t = Termination::from_name(s);
    match t {
        Some(Termination::Failed) => Err(InputError::new(
            format!("expect[{i}].{key}"),
            format!("{s:?}"),
            "a numerical failure is never a regime to expect",
        )),
        Some(t) => Ok(t),
        None => Err(InputError::new(
            format!("expect[{i}].{key}"),
            format!("{s:?}"),
            format!(
                "must be one of {}",
                Termination::ALL
                    .iter()
                    .filter(|t| **t != Termination::Failed)
                    .map(|t| t.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
    }
}

pub(super) fn expectations(plan: &SweepPlan) -> Result<Vec<Expect>, InputError> {
    plan.file
        .expect
        .iter()
        .enumerate()
        .map(|(i, e)| expectation(plan, i, e))
        .collect()
}

/// `expect[i]`: a point {x, y, termination} or a boundary {x, boundary, <y>_within}, x and y
/// under the names of the plan's axes.
fn expectation(plan: &SweepPlan, i: usize, e: &ExpectEntry) -> Result<Expect, InputError> {
    let [xi, yi] = plan.axes();
    let at = |key: &str| format!("expect[{i}].{key}");
    for input in Input::ALL {
        let not_axis = input != xi && input != yi;
        if let Some(v) = e.value(input).filter(|_| not_axis) {
            return Err(InputError::new(
                at(input.name()),
                v,
                format!("is not an axis of this sweep (axes: {xi}, {yi})"),
            ));
        }
        if let Some([a, b]) = e.within(input).filter(|_| input != yi) {
            return Err(InputError::new(
                at(&format!("{}_within", input.name())),
                format!("[{}, {}]", show(a), show(b)),
                format!("a boundary is bracketed along the second axis: {yi}_within"),
            ));
        }
    }
    let in_range = |input: Input, key: String, v: f64| {
        let (lo, hi) = input.range();
        check_open_closed(&key, v, lo, hi)
    };
    let x = e.value(xi).ok_or_else(|| {
        InputError::new(
            at(xi.name()),
            "missing",
            format!("an expectation holds at a value of the first axis, {xi}"),
        )
    })?;
    in_range(xi, at(xi.name()), x)?;
    let within_key = format!("{yi}_within");
    match (e.value(yi), &e.termination, &e.boundary, e.within(yi)) {
        (Some(y), Some(t), None, None) => {
            in_range(yi, at(yi.name()), y)?;
            runnable(plan, i, x, y)?;
            Ok(Expect::Point { at: At::new([xi, yi], x, y), termination: class(i, "termination", t)? })
        }
        (None, None, Some([lo, hi]), Some([a, b])) => {
            in_range(yi, at(&format!("{within_key}[0]")), a)?;
            in_range(yi, at(&format!("{within_key}[1]")), b)?;
            // Samples closer than the resolution are one input (a bracket of one ulp once gave
            // nine samples at one point and a FAIL that blamed the model).
            if b - a < RESOLUTION * b.abs().max(a.abs()) {
                return Err(InputError::new(at(&within_key), format!("[{}, {}]", show(a), show(b)), format!("must be an increasing pair [low, high], high - low at least {RESOLUTION:e} of the larger end")));
            }
            // Every check of a run is monotonic in each input: the bracket's ends bound it.
            runnable(plan, i, x, a)?;
            runnable(plan, i, x, b)?;
            let (lower, upper) = (class(i, "boundary[0]", lo)?, class(i, "boundary[1]", hi)?);
            if lower == upper {
                return Err(InputError::new(at("boundary"), format!("[{lo:?}, {hi:?}]"), "must name two different classes"));
            }
            Ok(Expect::Boundary { x: (xi, x), lower, upper, within: [a, b] })
        }
        _ => Err(InputError::new(
            format!("expect[{i}]"),
            serde_json::to_string(e).unwrap_or_default(),
            format!("must be {{{xi}, {yi}, termination}} or {{{xi}, boundary: [lower, upper], {within_key}: [low, high]}}"),
        )),
    }
}

/// `expect[i]` at (x, y) must be a run the model takes, as every grid point is (an expectation
/// off the grid at h > 0.2 L was once solved and could pass): the single run's checks. (No
/// step has a stability limit since issue 9: the stiff structural part is integrated exactly.)
fn runnable(plan: &SweepPlan, i: usize, x: f64, y: f64) -> Result<(), InputError> {
    let why = plan.case_at(x, y).validate().err();
    match why {
        None => Ok(()),
        Some(e) => Err(InputError::new(
            format!("expect[{i}]"),
            At::new(plan.axes(), x, y).describe(),
            format!(
                "is not a run the model takes: {} = {}: {}",
                e.field, e.value, e.allowed
            ),
        )),
    }
}

/// `marks[i]`: both axes' names with a value inside the grid (its first to its last value), no
/// other coordinate, and a label of 1 to 40 characters (it is drawn beside the point).
pub(super) fn marks(plan: &SweepPlan) -> Result<(), InputError> {
    let [gx, gy] = [&plan.grid.x, &plan.grid.y];
    for (i, m) in plan.file.marks.iter().enumerate() {
        let at = |k: &str| format!("marks[{i}].{k}");
        for (k, v) in &m.at {
            let Some(g) = [gx, gy].into_iter().find(|g| g.input.name() == k) else {
                return Err(InputError::new(
                    at(k),
                    v,
                    format!(
                        "is not an axis of this sweep (axes: {}, {})",
                        gx.input, gy.input
                    ),
                ));
            };
            let (lo, hi) = (g.values[0], g.values[g.values.len() - 1]);
            if !(v.is_finite() && *v >= lo && *v <= hi) {
                return Err(InputError::new(
                    at(k),
                    v,
                    format!("must be in [{}, {}], the grid's range", show(lo), show(hi)),
                ));
            }
        }
        if let Some(g) = [gx, gy]
            .into_iter()
            .find(|g| !m.at.contains_key(g.input.name()))
        {
            return Err(InputError::new(
                at(g.input.name()),
                "missing",
                "a mark is placed by both axes' values",
            ));
        }
        let n = m.label.chars().count();
        if !(1..=40).contains(&n) {
            return Err(InputError::new(
                at("label"),
                format!("{:?}", m.label),
                "must be 1 to 40 characters",
            ));
        }
    }
    Ok(())
}

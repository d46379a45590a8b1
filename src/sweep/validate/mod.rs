//! Validation of a parsed sweep file into a [`SweepPlan`], once, at the boundary: each check
//! names the field by its path in the file (`axes[0].count`, `alpha_deg.count`,
//! `plate.length_m`, `expect[2].boundary`), its value and the allowed range. The plate is
//! resolved in `plate.rs`; refinement, maps and expectations in `extras.rs`.

mod axes;
mod extras;
mod plate;

use super::grid::{Axis, Grid, GridAxis};
use super::input::Input;
use super::plan::SweepPlan;
use super::spec::{SpecError, SweepFile, ValueOrAxis};
use crate::criteria::Criteria;
use crate::error::{check_closed, check_open_closed, show, InputError};
use crate::params::{Case, Environment};

/// Grid spacing and refinement tolerances below this fraction of an axis' largest value are
/// refused: the bisection would meet the float resolution (2.2e-16) within a few steps, and no
/// input of the model is known to 9 digits.
pub(super) const RESOLUTION: f64 = 1e-9;

/// An axis of the file with the input it sweeps and its path in the file (`alpha_deg` in
/// today's form, `axes[0]` in the other).
#[derive(Debug, Clone)]
pub(super) struct Named {
    pub input: Input,
    pub axis: Axis,
    pub path: String,
}

/// Where `input` is on the axes.
pub(super) fn on_axis(axes: &[Named; 2], input: Input) -> Option<&Named> {
    axes.iter().find(|a| a.input == input)
}

/// Checks `raw` in the order of its fields and builds the plan.
pub(super) fn validate(raw: SweepFile, file: &str) -> Result<SweepPlan, SpecError> {
    let fe = |e: InputError| SpecError::field(file, e);
    check_name(&raw.name).map_err(fe)?;
    let axes = axes::axes_of(&raw).map_err(fe)?;
    for a in &axes {
        axes::check_axis(a).map_err(fe)?;
    }
    axes::check_size(&axes).map_err(fe)?;
    let plate = plate::resolve(&raw.plate, &axes).map_err(fe)?;
    let s = scalars(&raw, &axes).map_err(fe)?;
    let criteria = Criteria {
        yield_stress_pa: plate.yield_stress_pa,
        ambient_pressure_kpa: raw
            .ambient_pressure_kpa
            .unwrap_or(Criteria::default().ambient_pressure_kpa),
        vapour_pressure_kpa: raw
            .vapour_pressure_kpa
            .unwrap_or(Criteria::default().vapour_pressure_kpa),
    };
    criteria
        .validate()
        .map_err(|e| match e.field.as_str() {
            "yield_stress_pa" => InputError {
                field: "plate.yield_stress_pa".into(),
                ..e
            },
            _ => e,
        })
        .map_err(fe)?;
    let grid = Grid {
        x: GridAxis {
            input: axes[0].input,
            values: axes[0].axis.values(),
        },
        y: GridAxis {
            input: axes[1].input,
            values: axes[1].axis.values(),
        },
    };
    let template = Case {
        plate: plate.plate,
        u_m_s: s.u_m_s,
        alpha_deg: s.alpha_deg,
        v_m_s: s.v_m_s,
        environment: Environment {
            water_density_kg_m3: raw.water_density_kg_m3,
            gravity_m_s2: raw.gravity_m_s2,
        },
        modes: raw.modes,
        separation: raw.separation,
        damping_ratio: s.damping_ratio,
    };
    let mut plan = SweepPlan {
        template,
        plate_name: plate.name,
        material: plate.material,
        v0: s.v0,
        numerics: raw.numerics,
        criteria,
        refine: None,
        maps: Vec::new(),
        expect: Vec::new(),
        notes: Vec::new(),
        grid,
        file: raw,
    };
    plan.template = plan.case_at(plan.grid.x.values[0], plan.grid.y.values[0]);
    check_corners(&plan, &axes).map_err(fe)?;
    plan.refine = extras::refine(&plan).map_err(fe)?;
    plan.maps = extras::maps(&plan).map_err(fe)?;
    plan.expect = extras::expectations(&plan).map_err(fe)?;
    extras::marks(&plan).map_err(fe)?;
    Ok(plan)
}

/// The name becomes the stem of every file the sweep writes: letters, digits, '-' and '_'.
/// No '.': the program writes `<name>.json`, `<name>.<field>.svg`, `<name>.csv`,
/// `<name>.shard-K-of-N.json`, `<name>.partial.jsonl` and `<name>.lock`, and with a dot in the
/// name one sweep's file could be another's (`x.shard-1-of-2` was shard 1 of `x`, issue 25);
/// without one, a file's sweep is the part of its name before the first dot.
fn check_name(name: &str) -> Result<(), InputError> {
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_".contains(c));
    if ok {
        Ok(())
    } else {
        Err(InputError::new(
            "name",
            format!("{name:?}"),
            "must be a non-empty name of letters, digits, '-' and '_' (no '.': the files <name>.json, <name>.shard-K-of-N.json, <name>.<field>.svg, <name>.partial.jsonl and <name>.lock of two sweeps must differ)",
        ))
    }
}

/// The inputs that are numbers (NaN where an axis sets them): alpha, V or v0, U.
struct Scalars {
    alpha_deg: f64,
    v_m_s: f64,
    v0: Option<f64>,
    u_m_s: f64,
    damping_ratio: f64,
}

/// `name` given as a number in the file and on an axis: refused.
fn twice(name: &str, a: &Named) -> InputError {
    InputError::new(
        name,
        "a number",
        format!(
            "is also on {} ({}): give it as an axis or as a number, not both",
            a.path, a.input
        ),
    )
}

fn missing(name: &str) -> InputError {
    InputError::new(name, "missing", "give it as a number or on an axis")
}

/// A top-level number, or the axis that sets it (NaN: the grid gives it).
fn scalar(name: &str, input: Input, v: Option<f64>, axes: &[Named; 2]) -> Result<f64, InputError> {
    match (on_axis(axes, input), v) {
        (Some(a), Some(_)) => Err(twice(name, a)),
        (Some(_), None) => Ok(f64::NAN),
        (None, Some(x)) => Ok(x),
        (None, None) => Err(missing(name)),
    }
}

/// The number of a top-level field that may be today's axis object.
fn number(v: &Option<ValueOrAxis>) -> Option<f64> {
    match v {
        Some(ValueOrAxis::Value(x)) => Some(*x),
        _ => None,
    }
}

fn scalars(raw: &SweepFile, axes: &[Named; 2]) -> Result<Scalars, InputError> {
    let legacy = raw.axes.is_none();
    let alpha_deg = match legacy {
        true => f64::NAN,
        false => scalar("alpha_deg", Input::AlphaDeg, number(&raw.alpha_deg), axes)?,
    };
    let u_m_s = scalar("u_m_s", Input::UMS, raw.u_m_s, axes)?;
    let v_given = on_axis(axes, Input::VMS).is_some() || number(&raw.v_m_s).is_some();
    let v0_axis = on_axis(axes, Input::V0);
    if v_given && (v0_axis.is_some() || raw.v0.is_some()) {
        return Err(InputError::new(
            "v0",
            raw.v0.map_or("an axis".to_string(), show),
            "sets V = v0 alpha U, and v_m_s is given too: give one of them",
        ));
    }
    if let Some(a) = on_axis(axes, Input::AlphaDeg) {
        if let Some(v) = v0_axis {
            return Err(InputError::new(
                format!("{}.name", v.path),
                "\"v0\"",
                format!(
                    "cannot be swept with alpha_deg on {}: v0 = V/(alpha U) ties V to alpha; \
                     sweep alpha_deg against v_m_s, or v0 against another input",
                    a.path
                ),
            ));
        }
        if let Some(v0) = raw.v0 {
            return Err(InputError::new(
                "v0",
                v0,
                format!(
                    "with alpha_deg on {}, a fixed v0 makes V change with alpha: give v_m_s",
                    a.path
                ),
            ));
        }
    }
    if let Some(v0) = raw.v0 {
        let (lo, hi) = Input::V0.range();
        check_open_closed("v0", v0, lo, hi)?;
    }
    let v_m_s = match (v_given, v0_axis.is_some() || raw.v0.is_some()) {
        (false, false) => {
            return Err(InputError::new(
                "v_m_s",
                "missing",
                "give v_m_s or v0 = V/(alpha U), as a number or on an axis",
            ))
        }
        (true, _) if legacy => f64::NAN,
        (true, _) => scalar("v_m_s", Input::VMS, number(&raw.v_m_s), axes)?,
        (false, true) => f64::NAN,
    };
    Ok(Scalars {
        alpha_deg,
        v_m_s,
        v0: raw.v0,
        u_m_s,
        damping_ratio: damping_ratio(raw, axes)?,
    })
}

/// `damping_ratio`: a number in [0, 1], absent (0), or on an axis (NaN: the grid gives it).
fn damping_ratio(raw: &SweepFile, axes: &[Named; 2]) -> Result<f64, InputError> {
    match (on_axis(axes, Input::DampingRatio), raw.damping_ratio) {
        (Some(a), Some(_)) => Err(twice("damping_ratio", a)),
        (Some(_), None) => Ok(f64::NAN),
        (None, Some(z)) => {
            let (lo, hi) = Input::DampingRatio.range();
            check_closed("damping_ratio", z, lo, hi)?;
            Ok(z)
        }
        (None, None) => Ok(0.0),
    }
}

/// The path in the file of a canonical field that failed at the grid point whose ends are
/// `ends` ("from"/"to" of each axis), and the axis it belongs to (then the point is named).
fn field_path(
    plan: &SweepPlan,
    axes: &[Named; 2],
    field: &str,
    ends: [&str; 2],
) -> (String, Option<usize>) {
    for (k, a) in axes.iter().enumerate() {
        let derived = (field == "v_m_s" && a.input == Input::V0)
            || (field == "rigidity_n_m" && plan.material.is_some() && a.input.is_plate());
        if a.input.name() == field || derived {
            return (format!("{}.{}", a.path, ends[k]), Some(k));
        }
    }
    let path = match field {
        "v_m_s" if plan.v0.is_some() => "v0".into(),
        "length_m" | "thickness_m" | "density_kg_m3" | "rigidity_n_m" => format!("plate.{field}"),
        f => f.to_string(),
    };
    (path, None)
}

/// Every check of a single run at the four corners of the grid (each input's range, the thin
/// plate h <= 0.2 L, V from v0, D from E and h): each of these is monotonic in every input, so
/// the corners bound the grid. (No step is checked for stability: the stiff structural part
/// is integrated exactly, docs/numerics.md.)
fn check_corners(plan: &SweepPlan, axes: &[Named; 2]) -> Result<(), InputError> {
    let n = &plan.numerics;
    n.validate_for(plan.template.separation)
        .map_err(|e| InputError {
            field: format!("numerics.{}", e.field),
            ..e
        })?;
    let (xs, ys) = (&plan.grid.x.values, &plan.grid.y.values);
    let corners = [
        (0, 0),
        (0, ys.len() - 1),
        (xs.len() - 1, 0),
        (xs.len() - 1, ys.len() - 1),
    ];
    let end = |i: usize, len: usize| {
        if i == 0 {
            "from"
        } else if i + 1 == len {
            "to"
        } else {
            "from"
        }
    };
    for (i, j) in corners {
        let case = plan.case_at(xs[i], ys[j]);
        let at = format!(
            "at the grid point {}",
            super::grid::At::new(plan.axes(), xs[i], ys[j]).describe()
        );
        case.validate().map_err(|e| {
            let ends = [end(i, xs.len()), end(j, ys.len())];
            match field_path(plan, axes, &e.field, ends) {
                // The axis's own input, or one derived from it (D from E and h, V from v0):
                // then the range is the derived input's, said as such.
                (field, Some(k)) if axes[k].input.name() == e.field => InputError {
                    field,
                    value: show([xs[i], ys[j]][k]),
                    allowed: format!("{} ({} = {} {at})", e.allowed, e.field, e.value),
                },
                (field, Some(k)) => InputError {
                    field,
                    value: show([xs[i], ys[j]][k]),
                    allowed: format!("gives {} = {} {at}, which {}", e.field, e.value, e.allowed),
                },
                (field, None) => InputError { field, ..e },
            }
        })?;
    }
    Ok(())
}

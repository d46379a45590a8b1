//! Validation of a parsed sweep file into a [`SweepPlan`], once, at the boundary: each check
//! names the field by its path in the file (`alpha_deg.count`, `plate.length_m`,
//! `expect[2].boundary`), its value and the allowed range.

use super::spec::{
    Axis, Expect, ExpectEntry, PlateSpec, SpecError, SweepFile, SweepPlan, MAX_CELLS,
};
use crate::error::{check_count, check_open_closed, show, InputError};
use crate::params::{Case, Environment, Plate, ALPHA_MAX_DEG};
use crate::termination::Termination;

/// Largest descent speed of an axis or an expectation, m/s.
const V_MAX_M_S: f64 = 1e3;

/// Checks `raw` in the order of its fields and builds the plan.
pub(super) fn validate(raw: SweepFile, file: &str) -> Result<SweepPlan, SpecError> {
    let fe = |e: InputError| SpecError::field(file, e);
    check_name(&raw.name).map_err(fe)?;
    let (plate, plate_name) = plate_of(&raw.plate).map_err(fe)?;
    check_axis("alpha_deg", &raw.alpha_deg, ALPHA_MAX_DEG).map_err(fe)?;
    check_axis("v_m_s", &raw.v_m_s, V_MAX_M_S).map_err(fe)?;
    check_size(&raw).map_err(fe)?;
    let template = template(&raw, plate).map_err(fe)?;
    raw.numerics.validate().map_err(|e| {
        fe(InputError {
            field: format!("numerics.{}", e.field),
            ..e
        })
    })?;
    if let Some(r) = &raw.refine {
        check_open_closed("refine.tolerance_m_s", r.tolerance_m_s, 0.0, 10.0).map_err(fe)?;
    }
    let expect = raw
        .expect
        .iter()
        .enumerate()
        .map(|(i, e)| expectation(i, e))
        .collect::<Result<Vec<_>, _>>()
        .map_err(fe)?;
    Ok(SweepPlan {
        template,
        plate_name,
        alpha_deg: raw.alpha_deg.values(),
        v_m_s: raw.v_m_s.values(),
        numerics: raw.numerics,
        refine: raw.refine,
        expect,
        file: raw,
    })
}

/// The name becomes a file name: letters, digits, '-', '_' and '.', not starting with '.'.
fn check_name(name: &str) -> Result<(), InputError> {
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
        && !name.starts_with('.');
    if ok {
        Ok(())
    } else {
        Err(InputError::new(
            "name",
            format!("{name:?}"),
            "must be a non-empty file name of letters, digits, '-', '_' and '.'",
        ))
    }
}

/// The plate and its name: a preset's, or "custom".
fn plate_of(spec: &PlateSpec) -> Result<(Plate, String), InputError> {
    match spec {
        PlateSpec::Preset(s) => match Plate::preset(s) {
            Some(p) => Ok((p, s.clone())),
            None => Err(InputError::new(
                "plate",
                format!("{s:?}"),
                format!(
                    "must be a preset ({}) or an object {{length_m, thickness_m, density_kg_m3, rigidity_n_m}}",
                    Plate::PRESETS.join(", ")
                ),
            )),
        },
        PlateSpec::Custom(p) => Ok((*p, "custom".to_string())),
    }
}

/// An axis `name`: both ends in (0, hi], 1 to 10000 points, from <= to, and a single point
/// exactly when the ends are equal.
fn check_axis(name: &str, ax: &Axis, hi: f64) -> Result<(), InputError> {
    check_open_closed(&format!("{name}.from"), ax.from, 0.0, hi)?;
    check_open_closed(&format!("{name}.to"), ax.to, 0.0, hi)?;
    check_count(&format!("{name}.count"), ax.count, 1, 10_000)?;
    if ax.from > ax.to {
        return Err(InputError::new(
            format!("{name}.from"),
            ax.from,
            format!("must be <= {name}.to = {}", show(ax.to)),
        ));
    }
    // Both ends are finite and positive here, so equal bits are equal values: the ends as
    // written, not within a tolerance.
    let same = ax.to.to_bits() == ax.from.to_bits();
    if ax.count > 1 && same {
        return Err(InputError::new(
            format!("{name}.to"),
            ax.to,
            format!("must be > {name}.from = {} when count > 1", show(ax.from)),
        ));
    }
    if ax.count == 1 && !same {
        return Err(InputError::new(
            format!("{name}.to"),
            ax.to,
            format!("must equal {name}.from = {} when count is 1", show(ax.from)),
        ));
    }
    Ok(())
}

fn check_size(raw: &SweepFile) -> Result<(), InputError> {
    let cells = raw.alpha_deg.count * raw.v_m_s.count;
    if cells > MAX_CELLS {
        return Err(InputError::new(
            "alpha_deg.count * v_m_s.count",
            cells,
            format!("must be at most {MAX_CELLS} (split a larger study into several sweeps)"),
        ));
    }
    Ok(())
}

/// The case at the first grid point, validated; a plate field is named `plate.<field>`.
fn template(raw: &SweepFile, plate: Plate) -> Result<Case, InputError> {
    let template = Case {
        plate,
        u_m_s: raw.u_m_s,
        alpha_deg: raw.alpha_deg.from,
        v_m_s: raw.v_m_s.from,
        environment: Environment {
            water_density_kg_m3: raw.water_density_kg_m3,
            gravity_m_s2: raw.gravity_m_s2,
        },
        modes: raw.modes,
    };
    template.validate().map_err(|e| {
        let field = match e.field.as_str() {
            "length_m" | "thickness_m" | "density_kg_m3" | "rigidity_n_m" => {
                format!("plate.{}", e.field)
            }
            f => f.to_string(),
        };
        InputError { field, ..e }
    })?;
    Ok(template)
}

/// A class named in `expect[i].key`.
fn class(i: usize, key: &str, s: &str) -> Result<Termination, InputError> {
    Termination::from_name(s).ok_or_else(|| {
        InputError::new(
            format!("expect[{i}].{key}"),
            format!("{s:?}"),
            format!(
                "must be one of {}",
                Termination::ALL.map(|t| t.name()).join(", ")
            ),
        )
    })
}

/// `expect[i]`: a point {alpha_deg, v_m_s, termination} or a boundary {alpha_deg, boundary,
/// v_m_s_within}.
fn expectation(i: usize, e: &ExpectEntry) -> Result<Expect, InputError> {
    let at = |key: &str| format!("expect[{i}].{key}");
    check_open_closed(&at("alpha_deg"), e.alpha_deg, 0.0, ALPHA_MAX_DEG)?;
    match (&e.v_m_s, &e.termination, &e.boundary, &e.v_m_s_within) {
        (Some(v), Some(t), None, None) => {
            check_open_closed(&at("v_m_s"), *v, 0.0, V_MAX_M_S)?;
            Ok(Expect::Point {
                alpha_deg: e.alpha_deg,
                v_m_s: *v,
                termination: class(i, "termination", t)?,
            })
        }
        (None, None, Some([lo, hi]), Some([a, b])) => {
            check_open_closed(&at("v_m_s_within[0]"), *a, 0.0, V_MAX_M_S)?;
            check_open_closed(&at("v_m_s_within[1]"), *b, 0.0, V_MAX_M_S)?;
            if a >= b {
                return Err(InputError::new(
                    at("v_m_s_within"),
                    format!("[{a}, {b}]"),
                    "must be an increasing pair [low, high]",
                ));
            }
            let (lower, upper) = (class(i, "boundary[0]", lo)?, class(i, "boundary[1]", hi)?);
            if lower == upper {
                return Err(InputError::new(
                    at("boundary"),
                    format!("[{lo:?}, {hi:?}]"),
                    "must name two different classes",
                ));
            }
            Ok(Expect::Boundary {
                alpha_deg: e.alpha_deg,
                lower,
                upper,
                within: [*a, *b],
            })
        }
        _ => Err(InputError::new(
            format!("expect[{i}]"),
            serde_json::to_string(e).unwrap_or_default(),
            "must be {alpha_deg, v_m_s, termination} or {alpha_deg, boundary: [lower, upper], v_m_s_within: [low, high]}",
        )),
    }
}

//! The sweep file as written: JSON parsed with serde (unknown fields rejected) and validated
//! once into a [`SweepPlan`] (`validate.rs`), with errors naming the
//! file, the field, the value and the allowed range.
//!
//! Two forms: today's (`alpha_deg` and `v_m_s` as axis objects at the top level), and any two
//! inputs as `"axes": [{"name", "from", "to", "count"}, ...]` (first x, second y) with every
//! input not on an axis a number at the top level or in `plate`.

pub use super::grid::{Axis, AxisEntry};
pub use super::plan::{Expect, Refine, SweepPlan};
use crate::error::InputError;
use crate::io::IoError;
use crate::numerics::Numerics;
use crate::params::{Environment, Separation};
use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::collections::BTreeMap;
use std::path::Path;
use thiserror::Error;

/// Largest number of grid cells in one sweep (a million runs is days on a laptop, and the
/// result document grows past 200 MB).
pub const MAX_CELLS: usize = 1_000_000;

/// A top-level input: a number, or (today's form, `alpha_deg` and `v_m_s` only) an axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum ValueOrAxis {
    Value(f64),
    Axis(Axis),
}

/// The `plate` of a sweep file: a preset's name, or an object (`PlateObject`). Deserialised by
/// hand so that the object keeps serde's checks (unknown, missing or duplicate fields, with
/// their path) instead of an untagged enum's "did not match any variant".
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum PlateSpec {
    Preset(String),
    Object(PlateObject),
}

/// A plate given by its numbers: {length_m, thickness_m, density_kg_m3, rigidity_n_m}, or a
/// material {youngs_modulus_pa, poisson_ratio, density_kg_m3} with its size, or a preset with
/// its size ({"preset": "steel", "length_m", "thickness_m"}); `yield_stress_pa` with any.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlateObject {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_kg_m3: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rigidity_n_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_pa: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yield_stress_pa: Option<f64>,
}

/// A map to draw: a field's name, or {"field", "log", "contours"}.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum MapEntry {
    Name(String),
    Object(MapObject),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MapObject {
    pub field: String,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub log: bool,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub contours: Vec<f64>,
}

macro_rules! string_or_object {
    ($ty:ident, $str:ident, $obj:ident, $inner:ty, $expecting:expr) => {
        impl<'de> Deserialize<'de> for $ty {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                struct V;
                impl<'de> Visitor<'de> for V {
                    type Value = $ty;
                    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                        f.write_str($expecting)
                    }
                    fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<$ty, E> {
                        Ok($ty::$str(s.to_owned()))
                    }
                    fn visit_map<A: MapAccess<'de>>(self, m: A) -> Result<$ty, A::Error> {
                        <$inner>::deserialize(serde::de::value::MapAccessDeserializer::new(m))
                            .map($ty::$obj)
                    }
                }
                d.deserialize_any(V)
            }
        }
    };
}

string_or_object!(
    PlateSpec,
    Preset,
    Object,
    PlateObject,
    "a preset name or an object {length_m, thickness_m, density_kg_m3, rigidity_n_m} (or a material: youngs_modulus_pa, poisson_ratio)"
);
string_or_object!(
    MapEntry,
    Name,
    Object,
    MapObject,
    "a field name or an object {field, log, contours}"
);

impl<'de> Deserialize<'de> for ValueOrAxis {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = ValueOrAxis;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or an axis {from, to, count}")
            }
            fn visit_f64<E: serde::de::Error>(self, x: f64) -> Result<ValueOrAxis, E> {
                Ok(ValueOrAxis::Value(x))
            }
            fn visit_u64<E: serde::de::Error>(self, x: u64) -> Result<ValueOrAxis, E> {
                Ok(ValueOrAxis::Value(x as f64))
            }
            fn visit_i64<E: serde::de::Error>(self, x: i64) -> Result<ValueOrAxis, E> {
                Ok(ValueOrAxis::Value(x as f64))
            }
            fn visit_map<A: MapAccess<'de>>(self, m: A) -> Result<ValueOrAxis, A::Error> {
                Axis::deserialize(serde::de::value::MapAccessDeserializer::new(m))
                    .map(ValueOrAxis::Axis)
            }
        }
        d.deserialize_any(V)
    }
}

/// One `expect` entry as written: a point {x, y, termination} or a boundary
/// `{x, boundary: [lower, upper], <y>_within: [low, high]}`, with x and y under the axes' names.
/// The fields are listed in the order they are written.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExpectEntry {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_m_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_m_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_kg_m3: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rigidity_n_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_pa: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v0: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub termination: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary: Option<[String; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_deg_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_m_s_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_m_s_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness_m_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_kg_m3_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rigidity_n_m_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_pa_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v0_within: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio_within: Option<[f64; 2]>,
}

/// The sweep file as written. Fields are serialised in this order, and the optional ones only
/// when given, so that a file of today's form is written back as it always was.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// The schema an editor may be pointed to (`docs/schema/sweep.schema.json`); read and
    /// dropped, never part of the sweep's identity or of its outputs.
    #[serde(rename = "$schema", default, skip_serializing)]
    pub schema: Option<String>,
    pub name: String,
    /// A preset name ("paper-steel") or an object (see [`PlateObject`]).
    pub plate: PlateSpec,
    /// The two axes, first x, second y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axes: Option<Vec<AxisEntry>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_m_s: Option<f64>,
    pub modes: usize,
    /// The separation model (issue 13); absent: "trailing_edge".
    #[serde(default, skip_serializing_if = "Separation::is_trailing_edge")]
    pub separation: Separation,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<ValueOrAxis>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_m_s: Option<ValueOrAxis>,
    /// V / (alpha U), instead of v_m_s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v0: Option<f64>,
    /// Structural damping of the elastic modes, fraction of critical, in [0, 0.2]
    /// (model-bv-retreat.md R6); absent: 0, the undamped plate. A number, or an axis in `axes`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    #[serde(default = "default_rho")]
    pub water_density_kg_m3: f64,
    #[serde(default = "default_g")]
    pub gravity_m_s2: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ambient_pressure_kpa: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vapour_pressure_kpa: Option<f64>,
    #[serde(default)]
    pub numerics: Numerics,
    /// `{"tolerance_<unit of the second axis>": value}`, or `{}` for the default.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "super::plan::unique_tolerances"
    )]
    pub refine: Option<BTreeMap<String, f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub maps: Option<Vec<MapEntry>>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub expect: Vec<ExpectEntry>,
    /// Points drawn on the maps with their labels.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub marks: Vec<Mark>,
}

fn default_rho() -> f64 {
    Environment::default().water_density_kg_m3
}
fn default_g() -> f64 {
    Environment::default().gravity_m_s2
}

/// A sweep file that cannot be read, or is not a valid sweep.
#[derive(Debug, Error)]
pub enum SpecError {
    #[error(transparent)]
    Read(#[from] IoError),
    /// Names the file; `message` names the field, the value and the allowed range.
    #[error("{file}: {message}")]
    Invalid { file: String, message: String },
}

impl SpecError {
    pub(super) fn invalid(file: &str, message: String) -> Self {
        SpecError::Invalid {
            file: file.to_string(),
            message,
        }
    }

    /// An input value of the file outside its range.
    pub(super) fn field(file: &str, e: InputError) -> Self {
        Self::invalid(
            file,
            format!("field `{}` = {}: {}", e.field, e.value, e.allowed),
        )
    }
}

/// Reads and validates a sweep file.
pub fn load(path: &Path) -> Result<SweepPlan, SpecError> {
    let text = crate::io::read_regular_file(path)?;
    parse(&text, &path.display().to_string())
}

mod expect;
mod mark;
mod words;
pub use mark::Mark;
use words::serde_message;

/// The byte-order mark some editors put at the start of a UTF-8 file.
const BOM: char = '\u{feff}';

/// Parses and validates the text of a sweep file named `file` (for messages). A UTF-8
/// byte-order mark at the start is skipped, and the plan's notes say so. `numerics` may give
/// `dt` or `tolerance`, not both (as the command line's `--dt` and `--tolerance`).
pub fn parse(text: &str, file: &str) -> Result<SweepPlan, SpecError> {
    let body = text.strip_prefix(BOM).unwrap_or(text);
    if let Ok(v) = serde_json::from_str::<serde_json::Value>(body) {
        let n = v.get("numerics");
        let dt = n.and_then(|n| n.get("dt")).and_then(|d| d.as_f64());
        let tolerance = n.is_some_and(|n| n.get("tolerance").is_some());
        crate::inputs::fixed_step_or_tolerance(dt, tolerance).map_err(|e| {
            SpecError::invalid(
                file,
                format!("field `numerics.{}` = {}: {}", e.field, e.value, e.allowed),
            )
        })?;
    }
    reparse(text, file)
}

/// [`parse`] of a spec this program wrote (the `spec` of a map or a shard, which spells out
/// every numerical setting, `tolerance` beside `dt`): the same validation, without the check
/// that a person gave only one of them.
pub fn reparse(text: &str, file: &str) -> Result<SweepPlan, SpecError> {
    let (text, bom) = match text.strip_prefix(BOM) {
        Some(rest) => (rest, true),
        None => (text, false),
    };
    let de = &mut serde_json::Deserializer::from_str(text);
    let mut raw: SweepFile = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        let v = serde_json::from_str::<serde_json::Value>(text).unwrap_or_default();
        match v.get("cells").is_some() && v.get("format_version").is_some() {
            // Once "field `format_version`: unknown field".
            true => SpecError::invalid(file, "a result of plate-impact (a map or a shard), not a sweep file: give the sweep file it was made from (its field `spec`)".into()),
            false => SpecError::invalid(file, serde_message(e, text)),
        }
    })?;
    de.end().map_err(|e| {
        SpecError::invalid(
            file,
            format!("malformed JSON: trailing characters after the sweep: {e}"),
        )
    })?;
    raw.schema = None;
    let mut plan = super::validate::validate(raw, file)?;
    // The convergence study checks the default settings only (docs/convergence.md).
    let (tol, default) = (plan.numerics.tolerance, Numerics::TOLERANCE);
    if let Some(dt) = plan.numerics.dt {
        plan.notes.push(format!(
            "{file}: numerics.dt = {dt:.1e} is a fixed step for convergence studies: the map's \
             loads and boundaries are converged only where dt resolves each run (the default \
             tolerance {default:.0e} is checked to converge)"
        ));
    } else if tol > default {
        plan.notes.push(format!(
            "{file}: numerics.tolerance {tol:.1e} is looser than the default {default:.0e}, the \
             one whose figures are checked to converge (docs/convergence.md): compare with \
             a tighter map before trusting the loads and the boundaries"
        ));
    }
    if bom {
        plan.notes.push(format!(
            "{file}: skipped the UTF-8 byte-order mark (U+FEFF) at its start"
        ));
    }
    Ok(plan)
}

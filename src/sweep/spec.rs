//! The sweep file: JSON parsed with serde (unknown fields rejected) and validated once into a
//! [`SweepPlan`] (`validate.rs`), with errors naming the file, the field, the value and
//! the allowed range.

use crate::error::InputError;
use crate::io::IoError;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::{Case, Environment, Plate};
use crate::termination::Termination;
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

/// Largest number of grid cells in one sweep (a million runs is days on a laptop, and the
/// result document grows past 200 MB).
pub const MAX_CELLS: usize = 1_000_000;

/// An evenly spaced axis: `count` points from `from` to `to` inclusive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    pub from: f64,
    pub to: f64,
    pub count: usize,
}

impl Axis {
    pub fn values(&self) -> Vec<f64> {
        if self.count == 1 {
            return vec![self.from];
        }
        let h = (self.to - self.from) / (self.count - 1) as f64;
        (0..self.count)
            .map(|i| {
                if i + 1 == self.count {
                    self.to
                } else {
                    self.from + i as f64 * h
                }
            })
            .collect()
    }
}

/// Boundary refinement settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Refine {
    /// Bisection stops when the bracket in V is at most this wide, m/s.
    pub tolerance_m_s: f64,
}

impl Default for Refine {
    fn default() -> Self {
        Self {
            tolerance_m_s: 0.005,
        }
    }
}

impl Refine {
    /// The refinement a run does: the one `asked` for (by the sweep file, or recorded in the
    /// shards), or, when `forced` (the command line asks for it), that one's tolerance or the
    /// default.
    pub fn resolve(asked: Option<Refine>, forced: bool) -> Option<Refine> {
        if forced {
            Some(asked.unwrap_or_default())
        } else {
            asked
        }
    }
}

/// The `plate` of a sweep file: a preset's name or the four numbers. Deserialised by hand so
/// that the object form keeps serde's checks (unknown, missing or duplicate fields, with their
/// path) instead of an untagged enum's "did not match any variant".
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum PlateSpec {
    Preset(String),
    Custom(Plate),
}

impl<'de> Deserialize<'de> for PlateSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = PlateSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a preset name or an object {length_m, thickness_m, density_kg_m3, rigidity_n_m}",
                )
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<PlateSpec, E> {
                Ok(PlateSpec::Preset(s.to_owned()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, m: A) -> Result<PlateSpec, A::Error> {
                Plate::deserialize(serde::de::value::MapAccessDeserializer::new(m))
                    .map(PlateSpec::Custom)
            }
        }
        d.deserialize_any(V)
    }
}

/// One `expect` entry as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExpectEntry {
    pub alpha_deg: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_m_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub termination: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary: Option<[String; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_m_s_within: Option<[f64; 2]>,
}

/// The sweep file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    pub name: String,
    /// A preset name ("paper-steel") or {length_m, thickness_m, density_kg_m3, rigidity_n_m}.
    pub plate: PlateSpec,
    pub u_m_s: f64,
    pub modes: usize,
    pub alpha_deg: Axis,
    pub v_m_s: Axis,
    #[serde(default = "default_rho")]
    pub water_density_kg_m3: f64,
    #[serde(default = "default_g")]
    pub gravity_m_s2: f64,
    #[serde(default)]
    pub numerics: Numerics,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<Refine>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub expect: Vec<ExpectEntry>,
}

fn default_rho() -> f64 {
    Environment::default().water_density_kg_m3
}
fn default_g() -> f64 {
    Environment::default().gravity_m_s2
}

/// A validated expectation.
#[derive(Debug, Clone, PartialEq)]
pub enum Expect {
    /// The run at (alpha, V) ends in this class.
    Point {
        alpha_deg: f64,
        v_m_s: f64,
        termination: Termination,
    },
    /// At alpha, going up in V, the class changes from `lower` to `upper` inside the bracket
    /// and nowhere else in it.
    Boundary {
        alpha_deg: f64,
        lower: Termination,
        upper: Termination,
        within: [f64; 2],
    },
}

/// A validated sweep: the template case, the axes, the numerics and the optional parts.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    pub file: SweepFile,
    /// The case at (alpha, V) = the first grid point; `case_at` sets the two.
    pub template: Case,
    /// The plate's name: the preset, or "custom".
    pub plate_name: String,
    pub alpha_deg: Vec<f64>,
    pub v_m_s: Vec<f64>,
    pub numerics: Numerics,
    pub refine: Option<Refine>,
    pub expect: Vec<Expect>,
}

impl SweepPlan {
    pub fn case_at(&self, alpha_deg: f64, v_m_s: f64) -> Case {
        let mut c = self.template;
        c.alpha_deg = alpha_deg;
        c.v_m_s = v_m_s;
        c
    }

    /// The model every cell of the plan shares: built once per sweep (the plan's mode count and
    /// numerics were validated with it).
    pub fn model(&self) -> Model {
        Model::new(self.template.modes, &self.numerics).expect("a validated plan builds its model")
    }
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

/// Parses and validates the text of a sweep file named `file` (for messages).
pub fn parse(text: &str, file: &str) -> Result<SweepPlan, SpecError> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let raw: SweepFile = serde_path_to_error::deserialize(&mut *de)
        .map_err(|e| SpecError::invalid(file, serde_message(e)))?;
    de.end().map_err(|e| {
        SpecError::invalid(
            file,
            format!("malformed JSON: trailing characters after the sweep: {e}"),
        )
    })?;
    super::validate::validate(raw, file)
}

/// A serde error in words: malformed JSON, not a sweep at all, or a bad field (with its path).
fn serde_message(e: serde_path_to_error::Error<serde_json::Error>) -> String {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let syntax = matches!(
        inner.classify(),
        serde_json::error::Category::Syntax | serde_json::error::Category::Eof
    );
    let top = path == "." || path.is_empty();
    if syntax {
        let at = if top {
            String::new()
        } else {
            format!(" in field `{path}`")
        };
        format!("malformed JSON{at}: {inner}")
    } else if top {
        format!("not a sweep file: {inner}")
    } else {
        format!("field `{path}`: {inner}")
    }
}

//! The sweep file: JSON parsed with serde (unknown fields rejected) and validated once into a
//! [`SweepPlan`], with errors naming the file, the field, the value and the allowed range.

use crate::error::{check_count, check_open_closed, InputError};
use crate::numerics::Numerics;
use crate::params::{Case, Environment, Plate, ALPHA_MAX_DEG};
use crate::termination::Termination;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Largest number of grid cells in one sweep (a million runs is days on a laptop, and the
/// result document grows past 200 MB).
pub const MAX_CELLS: usize = 1_000_000;

/// An evenly spaced axis: `count` points from `from` to `to` inclusive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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

/// The `plate` of a sweep file: a preset's name or the four numbers. Deserialised by hand so
/// that the object form keeps serde's checks (unknown, missing or duplicate fields, with their
/// path) instead of an untagged enum's "did not match any variant".
#[derive(Debug, Clone, PartialEq, Serialize)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
}

/// A sweep-file error: names the file and the field.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecError {
    pub file: String,
    pub message: String,
}

impl std::fmt::Display for SpecError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

fn field_error(file: &str, e: InputError) -> SpecError {
    SpecError {
        file: file.to_string(),
        message: format!("field `{}` = {}: {}", e.field, e.value, e.allowed),
    }
}

/// Reads and validates a sweep file.
pub fn load(path: &Path) -> Result<SweepPlan, SpecError> {
    let name = path.display().to_string();
    let not_file = std::fs::metadata(path)
        .map(|m| !m.is_file())
        .unwrap_or(false);
    if not_file {
        return Err(SpecError {
            file: name,
            message: "cannot read: not a regular file".into(),
        });
    }
    let text = std::fs::read_to_string(path).map_err(|e| SpecError {
        file: name.clone(),
        message: format!("cannot read: {e}"),
    })?;
    parse(&text, &name)
}

/// Parses and validates the text of a sweep file named `file` (for messages).
pub fn parse(text: &str, file: &str) -> Result<SweepPlan, SpecError> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let raw: SweepFile = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let syntax = matches!(
            inner.classify(),
            serde_json::error::Category::Syntax | serde_json::error::Category::Eof
        );
        let at = if path == "." || path.is_empty() {
            String::new()
        } else {
            format!(" in field `{path}`")
        };
        let message = if syntax {
            format!("malformed JSON{at}: {inner}")
        } else if path == "." || path.is_empty() {
            format!("not a sweep file: {inner}")
        } else {
            format!("field `{path}`: {inner}")
        };
        SpecError {
            file: file.to_string(),
            message,
        }
    })?;
    de.end().map_err(|e| SpecError {
        file: file.to_string(),
        message: format!("malformed JSON: trailing characters after the sweep: {e}"),
    })?;
    validate(raw, file)
}

fn validate(raw: SweepFile, file: &str) -> Result<SweepPlan, SpecError> {
    let fe = |e: InputError| field_error(file, e);
    if raw.name.is_empty()
        || !raw
            .name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
        || raw.name.starts_with('.')
    {
        return Err(fe(InputError::new(
            "name",
            format!("{:?}", raw.name),
            "must be a non-empty file name of letters, digits, '-', '_' and '.'",
        )));
    }
    let (plate, plate_name) = match &raw.plate {
        PlateSpec::Preset(s) => match Plate::preset(s) {
            Some(p) => (p, s.clone()),
            None => {
                return Err(fe(InputError::new(
                    "plate",
                    format!("{s:?}"),
                    format!(
                        "must be a preset ({}) or an object {{length_m, thickness_m, density_kg_m3, rigidity_n_m}}",
                        Plate::PRESETS.join(", ")
                    ),
                )))
            }
        },
        PlateSpec::Custom(p) => (*p, "custom".to_string()),
    };
    for (name, ax, lo, hi) in [
        ("alpha_deg", &raw.alpha_deg, 0.0, ALPHA_MAX_DEG),
        ("v_m_s", &raw.v_m_s, 0.0, 1e3),
    ] {
        check_open_closed(&format!("{name}.from"), ax.from, lo, hi).map_err(fe)?;
        check_open_closed(&format!("{name}.to"), ax.to, lo, hi).map_err(fe)?;
        check_count(&format!("{name}.count"), ax.count, 1, 10_000).map_err(fe)?;
        if ax.from > ax.to {
            return Err(fe(InputError::new(
                format!("{name}.from"),
                ax.from,
                format!("must be <= {name}.to = {}", ax.to),
            )));
        }
        if ax.count > 1 && ax.to == ax.from {
            return Err(fe(InputError::new(
                format!("{name}.to"),
                ax.to,
                format!("must be > {name}.from = {} when count > 1", ax.from),
            )));
        }
        if ax.count == 1 && ax.to != ax.from {
            return Err(fe(InputError::new(
                format!("{name}.to"),
                ax.to,
                format!("must equal {name}.from = {} when count is 1", ax.from),
            )));
        }
    }
    let cells = raw.alpha_deg.count * raw.v_m_s.count;
    if cells > MAX_CELLS {
        return Err(fe(InputError::new(
            "alpha_deg.count * v_m_s.count",
            cells,
            format!("must be at most {MAX_CELLS} (split a larger study into several sweeps)"),
        )));
    }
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
        fe(InputError { field, ..e })
    })?;
    raw.numerics
        .validate()
        .and_then(|_| raw.numerics.check_stability(template.omega_max()))
        .map_err(|e| {
            fe(InputError {
                field: format!("numerics.{}", e.field),
                ..e
            })
        })?;
    if let Some(r) = &raw.refine {
        check_open_closed("refine.tolerance_m_s", r.tolerance_m_s, 0.0, 10.0).map_err(fe)?;
    }
    let class = |i: usize, key: &str, s: &str| -> Result<Termination, SpecError> {
        Termination::from_name(s).ok_or_else(|| {
            fe(InputError::new(
                format!("expect[{i}].{key}"),
                format!("{s:?}"),
                format!(
                    "must be one of {}",
                    Termination::ALL.map(|t| t.name()).join(", ")
                ),
            ))
        })
    };
    let mut expect = Vec::new();
    for (i, e) in raw.expect.iter().enumerate() {
        check_open_closed(
            &format!("expect[{i}].alpha_deg"),
            e.alpha_deg,
            0.0,
            ALPHA_MAX_DEG,
        )
        .map_err(fe)?;
        match (&e.v_m_s, &e.termination, &e.boundary, &e.v_m_s_within) {
            (Some(v), Some(t), None, None) => {
                check_open_closed(&format!("expect[{i}].v_m_s"), *v, 0.0, 1e3).map_err(fe)?;
                expect.push(Expect::Point {
                    alpha_deg: e.alpha_deg,
                    v_m_s: *v,
                    termination: class(i, "termination", t)?,
                });
            }
            (None, None, Some([lo, hi]), Some([a, b])) => {
                check_open_closed(&format!("expect[{i}].v_m_s_within[0]"), *a, 0.0, 1e3)
                    .map_err(fe)?;
                check_open_closed(&format!("expect[{i}].v_m_s_within[1]"), *b, 0.0, 1e3)
                    .map_err(fe)?;
                if a >= b {
                    return Err(fe(InputError::new(
                        format!("expect[{i}].v_m_s_within"),
                        format!("[{a}, {b}]"),
                        "must be an increasing pair [low, high]",
                    )));
                }
                let (lower, upper) = (class(i, "boundary[0]", lo)?, class(i, "boundary[1]", hi)?);
                if lower == upper {
                    return Err(fe(InputError::new(
                        format!("expect[{i}].boundary"),
                        format!("[{lo:?}, {hi:?}]"),
                        "must name two different classes",
                    )));
                }
                expect.push(Expect::Boundary {
                    alpha_deg: e.alpha_deg,
                    lower,
                    upper,
                    within: [*a, *b],
                });
            }
            _ => {
                return Err(fe(InputError::new(
                    format!("expect[{i}]"),
                    serde_json::to_string(e).unwrap_or_default(),
                    "must be {alpha_deg, v_m_s, termination} or {alpha_deg, boundary: [lower, upper], v_m_s_within: [low, high]}",
                )))
            }
        }
    }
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

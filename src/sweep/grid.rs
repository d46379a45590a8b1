//! The grid of a sweep: two axes of evenly spaced values of two inputs (first x, second y),
//! the grid points in order (x outer, y inner), and a point's coordinates as written in a cell
//! or a boundary: under the inputs' names (`{"thickness_m": 0.02, "v_m_s": 3.5}`).

use super::input::Input;
use serde::de::{Error as _, MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An evenly spaced axis as written: `count` points from `from` to `to` inclusive.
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

/// One entry of a file's `axes` list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AxisEntry {
    pub name: String,
    pub from: f64,
    pub to: f64,
    pub count: usize,
}

impl AxisEntry {
    pub fn axis(&self) -> Axis {
        Axis {
            from: self.from,
            to: self.to,
            count: self.count,
        }
    }
}

/// A validated axis: the input and its values, increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct GridAxis {
    pub input: Input,
    pub values: Vec<f64>,
}

impl GridAxis {
    /// The grid spacing (1 for a single point).
    pub fn spacing(&self) -> f64 {
        let v = &self.values;
        if v.len() > 1 {
            (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64
        } else {
            1.0
        }
    }

    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// A point of the plane of two inputs: its coordinates under their names. Written as a map
/// `{x name: x, y name: y}` (flattened into a cell or a boundary).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct At {
    pub x: (Input, f64),
    pub y: (Input, f64),
}

impl At {
    pub fn new(axes: [Input; 2], x: f64, y: f64) -> Self {
        Self {
            x: (axes[0], x),
            y: (axes[1], y),
        }
    }

    pub fn axes(&self) -> [Input; 2] {
        [self.x.0, self.y.0]
    }

    /// Whether this point is (x, y) on axes `axes`, bit for bit (grid values carried through
    /// JSON, which round-trips every bit).
    pub fn is(&self, axes: [Input; 2], x: f64, y: f64) -> bool {
        self.axes() == axes
            && self.x.1.to_bits() == x.to_bits()
            && self.y.1.to_bits() == y.to_bits()
    }

    /// "alpha = 8.6 deg, V = 6 m/s".
    pub fn describe(&self) -> String {
        format!(
            "{}, {}",
            self.x.0.describe(self.x.1),
            self.y.0.describe(self.y.1)
        )
    }
}

impl Serialize for At {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(2))?;
        m.serialize_entry(self.x.0.name(), &self.x.1)?;
        m.serialize_entry(self.y.0.name(), &self.y.1)?;
        m.end()
    }
}

/// Reads the entries of a map whose keys are input names, in order, with values of type T;
/// any other key is an unknown field. Exactly two entries.
/// An axis' values, or (skipped by [`two_inputs`]) a document's scalar of the same name.
struct AxisOrScalar(Vec<f64>);

impl<'de> Deserialize<'de> for AxisOrScalar {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Either {
            Axis(Vec<f64>),
            Scalar(#[allow(dead_code)] f64),
        }
        Ok(AxisOrScalar(match Either::deserialize(d)? {
            Either::Axis(v) => v,
            Either::Scalar(_) => Vec::new(),
        }))
    }
}

trait Skipped {
    /// A value that stands for no coordinate (a document's scalar under an input's name).
    fn skipped(&self) -> bool {
        false
    }
}

impl Skipped for f64 {}

impl Skipped for AxisOrScalar {
    fn skipped(&self) -> bool {
        self.0.is_empty()
    }
}

fn two_inputs<'de, T: Deserialize<'de> + Skipped, A: MapAccess<'de>>(
    mut m: A,
) -> Result<[(Input, T); 2], A::Error> {
    let mut got: Vec<(Input, T)> = Vec::with_capacity(2);
    while let Some(key) = m.next_key::<String>()? {
        let input = Input::from_name(&key).ok_or_else(|| {
            // The map is flattened into a cell or a document, whose own fields are taken
            // first: a key left over is neither one of them nor an input's name.
            A::Error::custom(format!(
                "unknown field `{key}`: not a field here, nor the name of an input ({})",
                Input::names()
            ))
        })?;
        if got.iter().any(|(i, _)| *i == input) {
            return Err(A::Error::custom(format!("duplicate field `{key}`")));
        }
        let value: T = m.next_value()?;
        if !value.skipped() {
            got.push((input, value));
        }
    }
    let n = got.len();
    let mut it = got.into_iter();
    match (it.next(), it.next()) {
        (Some(a), Some(b)) if n == 2 => Ok([a, b]),
        _ => Err(A::Error::custom(format!(
            "{n} coordinates (inputs named {}) where the two axes need 2",
            Input::names()
        ))),
    }
}

impl<'de> Deserialize<'de> for At {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = At;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("the two coordinates of a grid point")
            }
            fn visit_map<A: MapAccess<'de>>(self, m: A) -> Result<At, A::Error> {
                let [x, y] = two_inputs::<f64, A>(m)?;
                Ok(At { x, y })
            }
        }
        d.deserialize_map(V)
    }
}

/// The axis values of a map document, written as `{x name: [...], y name: [...]}` (flattened
/// into it: `"alpha_deg": [...], "v_m_s": [...]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub x: GridAxis,
    pub y: GridAxis,
}

impl Grid {
    pub fn axes(&self) -> [Input; 2] {
        [self.x.input, self.y.input]
    }

    pub fn len(&self) -> usize {
        self.x.len() * self.y.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index of grid point (i, j): x outer, y inner.
    pub fn index(&self, i: usize, j: usize) -> usize {
        i * self.y.len() + j
    }

    /// The grid points in order: x outer, y inner.
    pub fn points(&self) -> Vec<At> {
        let axes = self.axes();
        self.x
            .values
            .iter()
            .flat_map(|x| self.y.values.iter().map(move |y| At::new(axes, *x, *y)))
            .collect()
    }
}

impl Serialize for Grid {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(2))?;
        m.serialize_entry(self.x.input.name(), &self.x.values)?;
        m.serialize_entry(self.y.input.name(), &self.y.values)?;
        m.end()
    }
}

impl<'de> Deserialize<'de> for Grid {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Grid;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("the values of the two axes")
            }
            fn visit_map<A: MapAccess<'de>>(self, m: A) -> Result<Grid, A::Error> {
                // A map document's scalar `u_m_s` (U off the axes) is flattened in here too: a
                // number is not an axis.
                let [(xi, xv), (yi, yv)] = two_inputs::<AxisOrScalar, A>(m)?.map(|(i, v)| (i, v.0));
                Ok(Grid {
                    x: GridAxis {
                        input: xi,
                        values: xv,
                    },
                    y: GridAxis {
                        input: yi,
                        values: yv,
                    },
                })
            }
        }
        d.deserialize_map(V)
    }
}

/// The JSON Schema of a map keyed by two different input names, each with a value of schema
/// `value` (what [`At`] and [`Grid`] write by hand): exactly one pair of input names is
/// present (`oneOf`; three names would match three pairs). Flattened into a cell, a boundary
/// or a map document; a document's own field of the same name (its scalar `u_m_s`) keeps
/// its own schema, which must then admit this one's values too.
fn two_inputs_schema(description: &str, value: serde_json::Value) -> schemars::Schema {
    let names = Input::ALL.map(|i| i.name());
    let mut pairs = Vec::new();
    for (k, a) in names.iter().enumerate() {
        for b in &names[k + 1..] {
            pairs.push(serde_json::json!({
                "required": [a, b],
                "properties": {*a: value.clone(), *b: value.clone()}
            }));
        }
    }
    schemars::json_schema!({
        "type": "object",
        "description": description,
        "oneOf": pairs
    })
}

impl schemars::JsonSchema for At {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "At".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        two_inputs_schema(
            "A grid point: its two coordinates under the names of the axes (first x, second y)",
            serde_json::json!({"type": "number"}),
        )
    }
}

impl schemars::JsonSchema for Grid {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Grid".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        two_inputs_schema(
            "The values of the two axes, increasing, under the axes' names",
            serde_json::json!({"type": "array", "items": {"type": "number"}}),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_is_written_under_its_axis_names_and_read_back() {
        let at = At::new([Input::ThicknessM, Input::VMS], 0.0125, 3.5);
        let text = serde_json::to_string(&at).unwrap();
        assert_eq!(text, r#"{"thickness_m":0.0125,"v_m_s":3.5}"#);
        let back: At = serde_json::from_str(&text).unwrap();
        assert_eq!(back, at);
        let e = serde_json::from_str::<At>(r#"{"zzz":0.1,"v_m_s":3.5}"#).unwrap_err();
        assert!(
            e.to_string()
                .contains("unknown field `zzz`: not a field here, nor the name of an input"),
            "{e}"
        );
        for bad in [
            r#"{"thickness":0.1,"v_m_s":3.5}"#,
            r#"{"v_m_s":3.5}"#,
            r#"{"v_m_s":3.5,"v_m_s":3.5}"#,
        ] {
            assert!(serde_json::from_str::<At>(bad).is_err(), "{bad}");
        }
    }
}

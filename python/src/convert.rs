//! The CLI's JSON as Python objects, the way `json.loads` builds them from its text: null ->
//! None, integers -> int, other numbers -> float (the same f64), arrays -> list, objects -> dict
//! in the JSON's field order. Through this the `Run` exposes every field of the report the CLI
//! serialises, including fields added to it later.
//!
//! The value is read back from the JSON text into [`Json`], which keeps the order of the fields
//! (serde_json's own `Value` sorts them unless its `preserve_order` feature is on, which would
//! also reorder the main crate's JSON output in this build).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};

/// A JSON value with its objects' fields in order.
#[derive(Debug, Clone, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    Int(i64),
    /// An integer above i64::MAX.
    UInt(u64),
    Float(f64),
    Str(String),
    Array(Vec<Json>),
    Object(Vec<(String, Json)>),
}

impl Json {
    /// The JSON of `x`, as `serde_json::to_string` writes it and read back (exact: the text
    /// holds the shortest representation that reads back to the same f64).
    pub fn of<T: serde::Serialize>(x: &T) -> Json {
        let text = serde_json::to_string(x).expect("serialises");
        serde_json::from_str(&text).expect("JSON reads back")
    }

    /// The number as f64, NaN for null (a non-finite number in the JSON); None otherwise.
    pub fn as_f64_or_nan(&self) -> Option<f64> {
        match self {
            Json::Int(i) => Some(*i as f64),
            Json::UInt(u) => Some(*u as f64),
            Json::Float(x) => Some(*x),
            Json::Null => Some(f64::NAN),
            _ => None,
        }
    }

    /// The fields of an object (empty for anything else).
    pub fn into_fields(self) -> Vec<(String, Json)> {
        match self {
            Json::Object(f) => f,
            _ => Vec::new(),
        }
    }
}

impl<'de> serde::Deserialize<'de> for Json {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Json;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a JSON value")
            }
            fn visit_unit<E: de::Error>(self) -> Result<Json, E> {
                Ok(Json::Null)
            }
            fn visit_none<E: de::Error>(self) -> Result<Json, E> {
                Ok(Json::Null)
            }
            fn visit_bool<E: de::Error>(self, b: bool) -> Result<Json, E> {
                Ok(Json::Bool(b))
            }
            fn visit_i64<E: de::Error>(self, i: i64) -> Result<Json, E> {
                Ok(Json::Int(i))
            }
            fn visit_u64<E: de::Error>(self, u: u64) -> Result<Json, E> {
                Ok(i64::try_from(u).map_or(Json::UInt(u), Json::Int))
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Json, E> {
                Ok(Json::Float(x))
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Json, E> {
                Ok(Json::Str(s.to_owned()))
            }
            fn visit_string<E: de::Error>(self, s: String) -> Result<Json, E> {
                Ok(Json::Str(s))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Json, A::Error> {
                let mut out = Vec::with_capacity(s.size_hint().unwrap_or(0));
                while let Some(x) = s.next_element()? {
                    out.push(x);
                }
                Ok(Json::Array(out))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Json, A::Error> {
                let mut out = Vec::new();
                while let Some(kv) = m.next_entry::<String, Json>()? {
                    out.push(kv);
                }
                Ok(Json::Object(out))
            }
        }
        d.deserialize_any(V)
    }
}

pub fn to_py<'py>(py: Python<'py>, v: &Json) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Json::Null => py.None().into_bound(py),
        Json::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Json::Int(i) => i.into_pyobject(py)?.into_any(),
        Json::UInt(u) => u.into_pyobject(py)?.into_any(),
        Json::Float(x) => x.into_pyobject(py)?.into_any(),
        Json::Str(s) => s.into_pyobject(py)?.into_any(),
        Json::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Json::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_back_in_order_and_exactly() {
        let x = serde_json::json!({"b": 0.1, "a": [1, -2, null, 1e300, 5e-324]});
        // json! sorts its keys (no preserve_order): "a" comes first; a struct keeps its order.
        #[derive(serde::Serialize)]
        struct S {
            z: f64,
            y: u64,
            x: serde_json::Value,
        }
        let j = Json::of(&S {
            z: 0.1 + 0.2,
            y: u64::MAX,
            x,
        });
        let f = j.into_fields();
        assert_eq!(
            f.iter().map(|(k, _)| k.as_str()).collect::<Vec<_>>(),
            ["z", "y", "x"]
        );
        assert_eq!(f[0].1, Json::Float(0.1 + 0.2));
        assert_eq!(f[1].1, Json::UInt(u64::MAX));
        let Json::Object(inner) = &f[2].1 else {
            panic!()
        };
        assert_eq!(
            inner[0].1,
            Json::Array(vec![
                Json::Int(1),
                Json::Int(-2),
                Json::Null,
                Json::Float(1e300),
                Json::Float(5e-324)
            ])
        );
    }
}

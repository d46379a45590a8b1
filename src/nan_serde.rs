//! Serde for f64 values that may be NaN (a failed run has no end time or peak; an axis sets
//! a material's modulus): written as JSON `null`, read back as NaN, so that documents
//! round-trip byte for byte.

/// Serde for f64 fields that may be NaN (a failed cell has no end time or peak): written as
/// JSON `null`, read back as NaN, so that results round-trip byte for byte.
pub mod nan_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        if x.is_finite() {
            s.serialize_f64(*x)
        } else {
            s.serialize_none()
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
    }
}

/// [`nan_as_null`] for an optional field: absent is `None`, `null` is `Some(NaN)`.
pub mod opt_nan_as_null {
    use serde::{Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match x {
            Some(v) => super::nan_as_null::serialize(v, s),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        super::nan_as_null::deserialize(d).map(Some)
    }
}

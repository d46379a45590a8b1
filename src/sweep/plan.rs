//! A validated sweep ([`SweepPlan`]): the grid, the case at every grid point, the numerics, the
//! design criteria, the refinement, the maps to draw and the expectations.

use super::fields::MapSpec;
use super::grid::{At, Grid};
use super::input::{Input, Unit};
use super::spec::SweepFile;
use crate::criteria::Criteria;
use crate::material::Material;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::Case;
use crate::termination::Termination;
use serde::de::{Error as _, MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::collections::BTreeMap;

/// Boundary refinement: bisection along the second axis down to a bracket of `tolerance`, in
/// the unit of that axis. Written `{"tolerance_<unit>": value}` (`{"tolerance_m_s": 0.005}`
/// along V, `{"tolerance_m": 1e-4}` along a thickness, `{"tolerance": 0.01}` along v0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Refine {
    pub unit: Unit,
    pub tolerance: f64,
}

impl Refine {
    /// The refinement a run does: the one `asked` for (by the sweep file, or recorded in the
    /// shards), or, when `forced` (the command line asks for it), that one or `default`.
    pub fn resolve(asked: Option<Refine>, forced: bool, default: Refine) -> Option<Refine> {
        if forced {
            Some(asked.unwrap_or(default))
        } else {
            asked
        }
    }
}

impl Serialize for Refine {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(1))?;
        m.serialize_entry(&self.unit.tolerance_key(), &self.tolerance)?;
        m.end()
    }
}

impl<'de> Deserialize<'de> for Refine {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Refine;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("{\"tolerance_<unit>\": value}")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Refine, A::Error> {
                let key: String = m
                    .next_key()?
                    .ok_or_else(|| A::Error::custom("empty refinement"))?;
                let unit = Unit::from_tolerance_key(&key)
                    .ok_or_else(|| A::Error::custom(format!("unknown tolerance `{key}`")))?;
                let tolerance = m.next_value()?;
                if m.next_key::<String>()?.is_some() {
                    return Err(A::Error::custom("more than one tolerance"));
                }
                Ok(Refine { unit, tolerance })
            }
        }
        d.deserialize_map(V)
    }
}

impl schemars::JsonSchema for Refine {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Refine".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let keys: serde_json::Map<String, serde_json::Value> = Unit::ALL
            .iter()
            .map(|u| (u.tolerance_key(), serde_json::json!({"type": "number"})))
            .collect();
        schemars::json_schema!({
            "description": "Boundary refinement: one tolerance, named by the unit of the second axis",
            "type": "object",
            "properties": keys,
            "additionalProperties": false,
            "minProperties": 1,
            "maxProperties": 1
        })
    }
}

/// `refine` as a map whose keys are each given once: `{"tolerance_m_s": 0.5,
/// "tolerance_m_s": 0.01}` once took the last value silently, where every other object of the
/// file refuses a duplicate field.
pub(super) fn unique_tolerances<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<BTreeMap<String, f64>>, D::Error> {
    struct Unique(BTreeMap<String, f64>);
    impl<'de> Deserialize<'de> for Unique {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            struct V;
            impl<'de> Visitor<'de> for V {
                type Value = Unique;
                fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                    f.write_str("{\"tolerance_<unit>\": value}")
                }
                fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Unique, A::Error> {
                    let mut out = BTreeMap::new();
                    while let Some((k, v)) = m.next_entry::<String, f64>()? {
                        if out.contains_key(&k) {
                            return Err(serde::de::Error::custom(format!("duplicate field `{k}`")));
                        }
                        out.insert(k, v);
                    }
                    Ok(Unique(out))
                }
            }
            d.deserialize_map(V)
        }
    }
    Ok(Option::<Unique>::deserialize(d)?.map(|u| u.0))
}

/// A validated expectation.
#[derive(Debug, Clone, PartialEq)]
pub enum Expect {
    /// The run at this grid-plane point ends in this class.
    Point { at: At, termination: Termination },
    /// At x, going up along the second axis, the class changes from `lower` to `upper` inside
    /// `within` and nowhere else in it.
    Boundary {
        x: (Input, f64),
        lower: Termination,
        upper: Termination,
        within: [f64; 2],
    },
}

/// A validated sweep.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    pub file: SweepFile,
    /// The case at the first grid point; [`SweepPlan::case_at`] sets the axis inputs.
    pub template: Case,
    /// The plate's name: the preset, or "custom".
    pub plate_name: String,
    /// The plate's material, when D follows from E, nu and h.
    pub material: Option<Material>,
    /// v0 = V/(alpha U), when it sets V (as a number; on an axis it is a grid value).
    pub v0: Option<f64>,
    pub grid: Grid,
    pub numerics: Numerics,
    pub criteria: Criteria,
    pub refine: Option<Refine>,
    /// The field maps to draw besides the class map.
    pub maps: Vec<MapSpec>,
    pub expect: Vec<Expect>,
    /// What validation passed over, for the user (a byte-order mark skipped).
    pub notes: Vec<String>,
}

impl SweepPlan {
    pub fn axes(&self) -> [Input; 2] {
        self.grid.axes()
    }

    /// Whether an input of the plate is on an axis (D and mass differ between cells).
    pub fn plate_varies(&self) -> bool {
        self.axes().iter().any(|i| i.is_plate())
    }

    /// The case at (x, y) of the plane of the two axes.
    pub fn case_at(&self, x: f64, y: f64) -> Case {
        let mut c = self.template;
        let mut material = self.material;
        let mut v0 = self.v0;
        for (input, value) in [(self.grid.x.input, x), (self.grid.y.input, y)] {
            match input {
                Input::AlphaDeg => c.alpha_deg = value,
                Input::VMS => c.v_m_s = value,
                Input::UMS => c.u_m_s = value,
                Input::LengthM => c.plate.length_m = value,
                Input::ThicknessM => c.plate.thickness_m = value,
                Input::DensityKgM3 => c.plate.density_kg_m3 = value,
                Input::RigidityNM => c.plate.rigidity_n_m = value,
                Input::YoungsModulusPa => {
                    if let Some(m) = material.as_mut() {
                        m.youngs_modulus_pa = value;
                    }
                }
                Input::V0 => v0 = Some(value),
                Input::DampingRatio => c.damping_ratio = value,
            }
        }
        if let Some(m) = material {
            c.plate.rigidity_n_m = m.rigidity_n_m(c.plate.thickness_m);
        }
        if let Some(v0) = v0 {
            c.v_m_s = v0 * c.alpha() * c.u_m_s;
        }
        c
    }

    /// The model every cell of the plan shares: built once per sweep (the plan's mode count and
    /// numerics were validated with it).
    pub fn model(&self) -> Model {
        Model::new(self.template.modes, &self.numerics).expect("a validated plan builds its model")
    }

    /// The refinement `--refine` asks for when the file names none: 0.005 m/s along V (the
    /// boundaries of \[P\] Figure 2(a) to the digits they are drawn with), a twentieth of the grid
    /// spacing along any other axis (a thousandth of the value for a single point).
    pub fn default_refine(&self) -> Refine {
        let y = &self.grid.y;
        let tolerance = match y.input {
            Input::VMS => 0.005,
            _ if y.len() > 1 => y.spacing() / 20.0,
            _ => y.values[0].abs() / 1000.0,
        };
        Refine {
            unit: y.input.unit(),
            tolerance,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_refinement_is_written_under_its_unit_s_key() {
        let r = Refine {
            unit: Unit::MetrePerSecond,
            tolerance: 0.005,
        };
        let text = serde_json::to_string(&r).unwrap();
        assert_eq!(text, r#"{"tolerance_m_s":0.005}"#);
        assert_eq!(serde_json::from_str::<Refine>(&text).unwrap(), r);
        for bad in [
            r#"{}"#,
            r#"{"tolerance_x": 1}"#,
            r#"{"tolerance": 1, "tolerance_m": 1}"#,
        ] {
            assert!(serde_json::from_str::<Refine>(bad).is_err(), "{bad}");
        }
        // A tolerance given twice in a sweep file is refused, not the last one taken.
        #[derive(Deserialize)]
        struct F {
            #[serde(deserialize_with = "unique_tolerances")]
            refine: Option<BTreeMap<String, f64>>,
        }
        let twice = r#"{"refine": {"tolerance_m_s": 0.5, "tolerance_m_s": 0.01}}"#;
        let e = serde_json::from_str::<F>(twice).err().unwrap();
        assert!(
            e.to_string().contains("duplicate field `tolerance_m_s`"),
            "{e}"
        );
        let once = serde_json::from_str::<F>(r#"{"refine": {"tolerance_m_s": 0.5}}"#).unwrap();
        assert_eq!(
            once.refine.unwrap()["tolerance_m_s"].to_bits(),
            0.5f64.to_bits()
        );
        assert!(serde_json::from_str::<F>(r#"{"refine": null}"#)
            .unwrap()
            .refine
            .is_none());
        // The command line's default when the file names none, per second axis.
        let d = Refine::resolve(None, true, r).unwrap();
        assert_eq!(d, r);
        assert_eq!(Refine::resolve(None, false, r), None);
    }
}

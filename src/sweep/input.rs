//! The inputs a sweep can put on an axis: their names in files and cells, units, symbols,
//! axis titles and allowed ranges.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The unit of an input, which names a refinement tolerance along it (`tolerance_m_s`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unit {
    Deg,
    MetrePerSecond,
    Metre,
    KgPerM3,
    NewtonMetre,
    Pascal,
    /// Nondimensional.
    One,
}

impl Unit {
    pub const ALL: [Unit; 7] = [
        Unit::Deg,
        Unit::MetrePerSecond,
        Unit::Metre,
        Unit::KgPerM3,
        Unit::NewtonMetre,
        Unit::Pascal,
        Unit::One,
    ];

    /// The suffix of field names in this unit ("m_s"; "" for a pure number).
    pub fn suffix(self) -> &'static str {
        match self {
            Unit::Deg => "deg",
            Unit::MetrePerSecond => "m_s",
            Unit::Metre => "m",
            Unit::KgPerM3 => "kg_m3",
            Unit::NewtonMetre => "n_m",
            Unit::Pascal => "pa",
            Unit::One => "",
        }
    }

    /// The unit as printed ("m/s"; "" for a pure number).
    pub fn text(self) -> &'static str {
        match self {
            Unit::Deg => "deg",
            Unit::MetrePerSecond => "m/s",
            Unit::Metre => "m",
            Unit::KgPerM3 => "kg/m3",
            Unit::NewtonMetre => "N m",
            Unit::Pascal => "Pa",
            Unit::One => "",
        }
    }

    /// The key of a refinement tolerance in this unit: `tolerance_m_s`, or `tolerance`.
    pub fn tolerance_key(self) -> String {
        match self.suffix() {
            "" => "tolerance".to_string(),
            s => format!("tolerance_{s}"),
        }
    }

    /// The unit whose tolerance key is `key`.
    pub fn from_tolerance_key(key: &str) -> Option<Unit> {
        Self::ALL.into_iter().find(|u| u.tolerance_key() == key)
    }
}

/// An input that can be swept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Input {
    AlphaDeg,
    VMS,
    UMS,
    LengthM,
    ThicknessM,
    DensityKgM3,
    RigidityNM,
    YoungsModulusPa,
    /// v0 = V / (alpha U): sweeping it sets V.
    V0,
    /// zeta, the elastic modes' structural damping as a fraction of critical
    /// (model-bv-retreat.md R6).
    DampingRatio,
}

impl Input {
    pub const ALL: [Input; 10] = [
        Input::AlphaDeg,
        Input::VMS,
        Input::UMS,
        Input::LengthM,
        Input::ThicknessM,
        Input::DensityKgM3,
        Input::RigidityNM,
        Input::YoungsModulusPa,
        Input::V0,
        Input::DampingRatio,
    ];

    /// The name in sweep files, cells and the CSV header.
    pub fn name(self) -> &'static str {
        match self {
            Input::AlphaDeg => "alpha_deg",
            Input::VMS => "v_m_s",
            Input::UMS => "u_m_s",
            Input::LengthM => "length_m",
            Input::ThicknessM => "thickness_m",
            Input::DensityKgM3 => "density_kg_m3",
            Input::RigidityNM => "rigidity_n_m",
            Input::YoungsModulusPa => "youngs_modulus_pa",
            Input::V0 => "v0",
            Input::DampingRatio => "damping_ratio",
        }
    }

    pub fn from_name(s: &str) -> Option<Input> {
        Self::ALL.into_iter().find(|i| i.name() == s)
    }

    /// All names, for messages.
    pub fn names() -> String {
        Self::ALL.map(|i| i.name()).join(", ")
    }

    pub fn unit(self) -> Unit {
        match self {
            Input::AlphaDeg => Unit::Deg,
            Input::VMS | Input::UMS => Unit::MetrePerSecond,
            Input::LengthM | Input::ThicknessM => Unit::Metre,
            Input::DensityKgM3 => Unit::KgPerM3,
            Input::RigidityNM => Unit::NewtonMetre,
            Input::YoungsModulusPa => Unit::Pascal,
            Input::V0 | Input::DampingRatio => Unit::One,
        }
    }

    /// The symbol in the paper's notation, for titles and hover text.
    pub fn symbol(self) -> &'static str {
        match self {
            Input::AlphaDeg => "alpha",
            Input::VMS => "V",
            Input::UMS => "U",
            Input::LengthM => "L",
            Input::ThicknessM => "h",
            Input::DensityKgM3 => "rho_S",
            Input::RigidityNM => "D",
            Input::YoungsModulusPa => "E",
            Input::V0 => "v0",
            Input::DampingRatio => "zeta",
        }
    }

    /// The axis title of a map.
    pub fn title(self) -> &'static str {
        match self {
            Input::AlphaDeg => "initial angle of attack α (deg)",
            Input::VMS => "initial descent speed V (m/s)",
            Input::UMS => "horizontal speed U (m/s)",
            Input::LengthM => "plate length L (m)",
            Input::ThicknessM => "plate thickness h (m)",
            Input::DensityKgM3 => "plate density ρ_S (kg/m³)",
            Input::RigidityNM => "flexural rigidity D (N m)",
            Input::YoungsModulusPa => "Young's modulus E (Pa)",
            Input::V0 => "v0 = V/(αU)",
            Input::DampingRatio => "structural damping ζ (fraction of critical)",
        }
    }

    /// "alpha = 8.6 deg", "v0 = 1.2", "E = 2.1e11 Pa": every digit of the value, in powers of
    /// ten when it is large or small.
    pub fn describe(self, value: f64) -> String {
        let v = if value != 0.0 && !(1e-3..1e5).contains(&value.abs()) {
            format!("{value:e}")
        } else {
            format!("{value}")
        };
        match self.unit() {
            Unit::One => format!("{} = {v}", self.symbol()),
            u => format!("{} = {v} {}", self.symbol(), u.text()),
        }
    }

    /// Whether the input belongs to the plate.
    pub fn is_plate(self) -> bool {
        matches!(
            self,
            Input::LengthM
                | Input::ThicknessM
                | Input::DensityKgM3
                | Input::RigidityNM
                | Input::YoungsModulusPa
        )
    }

    /// The allowed values (lo, hi] ([lo, hi] where [`Input::closed_below`]), as the checks of
    /// a single run.
    pub fn range(self) -> (f64, f64) {
        match self {
            Input::AlphaDeg => (0.0, crate::params::ALPHA_MAX_DEG),
            Input::VMS | Input::UMS | Input::LengthM | Input::ThicknessM | Input::V0 => (0.0, 1e3),
            Input::DensityKgM3 => (0.0, 1e5),
            Input::RigidityNM => (0.0, 1e15),
            Input::YoungsModulusPa => (0.0, 1e13),
            Input::DampingRatio => (0.0, crate::params::DAMPING_RATIO_MAX),
        }
    }

    /// Whether the lower end of [`Input::range`] is allowed (zeta = 0: the undamped plate).
    pub fn closed_below(self) -> bool {
        self == Input::DampingRatio
    }
}

impl std::fmt::Display for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for Input {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Input {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Input::from_name(&s).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown input `{s}`, expected one of {}",
                Input::names()
            ))
        })
    }
}

impl schemars::JsonSchema for Input {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Input".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "An input a sweep can put on an axis, by its name",
            "type": "string",
            "enum": Input::ALL.map(|i| i.name())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_tolerance_keys_round_trip() {
        for i in Input::ALL {
            assert_eq!(Input::from_name(i.name()), Some(i));
            let key = i.unit().tolerance_key();
            assert_eq!(Unit::from_tolerance_key(&key), Some(i.unit()), "{key}");
        }
        assert_eq!(Input::VMS.unit().tolerance_key(), "tolerance_m_s");
        assert_eq!(Input::ThicknessM.unit().tolerance_key(), "tolerance_m");
        assert_eq!(Input::V0.unit().tolerance_key(), "tolerance");
        assert_eq!(Input::AlphaDeg.describe(8.6), "alpha = 8.6 deg");
        assert_eq!(Input::YoungsModulusPa.describe(210e9), "E = 2.1e11 Pa");
        assert_eq!(Input::ThicknessM.describe(0.0125), "h = 0.0125 m");
    }
}

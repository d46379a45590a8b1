//! The continuous fields of a map cell that can be drawn as a heatmap (their names in the JSON,
//! the CSV and `maps`, words, units and values), and the validated list of maps of a sweep.

use super::cell::Cell;
use serde::{Deserialize, Serialize};

/// A continuous field of a cell.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    Serialize,
    Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Field {
    TEnd,
    TEndS,
    PeakForceKnPerM,
    MinPressureKpa,
    MaxBendingStressMpa,
    StressToYield,
    PlateRigidityNM,
    PlateMassKgM2,
}

impl Field {
    pub const ALL: [Field; 8] = [
        Field::TEnd,
        Field::TEndS,
        Field::PeakForceKnPerM,
        Field::MinPressureKpa,
        Field::MaxBendingStressMpa,
        Field::StressToYield,
        Field::PlateRigidityNM,
        Field::PlateMassKgM2,
    ];

    /// The name in the JSON, the CSV and the file name of its map.
    pub fn name(self) -> &'static str {
        match self {
            Field::TEnd => "t_end",
            Field::TEndS => "t_end_s",
            Field::PeakForceKnPerM => "peak_force_kn_per_m",
            Field::MinPressureKpa => "min_pressure_kpa",
            Field::MaxBendingStressMpa => "max_bending_stress_mpa",
            Field::StressToYield => "stress_to_yield",
            Field::PlateRigidityNM => "plate_rigidity_n_m",
            Field::PlateMassKgM2 => "plate_mass_kg_m2",
        }
    }

    pub fn from_name(s: &str) -> Option<Field> {
        Self::ALL.into_iter().find(|f| f.name() == s)
    }

    /// Every name a map can be drawn of (the classes first), for messages.
    pub fn map_names() -> String {
        let mut v = vec![CLASS_MAP];
        v.extend(Self::ALL.map(|f| f.name()));
        v.join(", ")
    }

    /// Words and unit, for titles and colour bars.
    pub fn words(self) -> &'static str {
        match self {
            Field::TEnd => "end time t_end (L/U)",
            Field::TEndS => "end time (s)",
            Field::PeakForceKnPerM => "peak force (kN/m)",
            Field::MinPressureKpa => "lowest gauge pressure (kPa)",
            Field::MaxBendingStressMpa => "largest bending stress (MPa)",
            Field::StressToYield => "bending stress / yield stress",
            Field::PlateRigidityNM => "flexural rigidity D (N m)",
            Field::PlateMassKgM2 => "plate mass ρ_S h (kg/m²)",
        }
    }

    /// The unit after a value in hover text ("" for a ratio).
    pub fn unit(self) -> &'static str {
        match self {
            Field::TEnd => "L/U",
            Field::TEndS => "s",
            Field::PeakForceKnPerM => "kN/m",
            Field::MinPressureKpa => "kPa",
            Field::MaxBendingStressMpa => "MPa",
            Field::StressToYield => "",
            Field::PlateRigidityNM => "N m",
            Field::PlateMassKgM2 => "kg/m2",
        }
    }

    /// The cell's value (NaN where it has none: a failed cell, or no yield stress).
    pub fn of(self, c: &Cell) -> f64 {
        match self {
            Field::TEnd => c.t_end,
            Field::TEndS => c.t_end_s,
            Field::PeakForceKnPerM => c.peak_force_kn_per_m,
            Field::MinPressureKpa => c.min_pressure_kpa,
            Field::MaxBendingStressMpa => c.max_bending_stress_mpa,
            Field::StressToYield => c.stress_to_yield.unwrap_or(f64::NAN),
            Field::PlateRigidityNM => c.plate_rigidity_n_m.unwrap_or(f64::NAN),
            Field::PlateMassKgM2 => c.plate_mass_kg_m2.unwrap_or(f64::NAN),
        }
    }

    /// Whether the cell's value of this field is converged, as the cell says: the force and
    /// pressure of a wetting jump's end spike (model.md 2.6; README, the shipped maps), and of
    /// the end spike of a fully wetted run just before a jump (`solver::solution::
    /// NEAR_JUMP_SPEED`), are not; the end time and bending stress are (0.3 % between dt =
    /// 5.9e-4 and 1.25e-4 for a 40 mm steel plate at V = 8 m/s, a wetting jump).
    pub fn converged(self, c: &Cell) -> bool {
        match self {
            Field::PeakForceKnPerM => c.peak_force_converged,
            Field::MinPressureKpa => c.min_pressure_converged,
            _ => true,
        }
    }

    /// Why a map of this field cannot be drawn for a sweep with or without a yield stress,
    /// with or without a plate input on an axis, of `modes` modes, on a log scale or not.
    pub fn unavailable(
        self,
        has_yield: bool,
        plate_varies: bool,
        modes: usize,
        log: bool,
    ) -> Result<(), &'static str> {
        match self {
            Field::StressToYield if !has_yield => {
                Err("needs a yield stress: plate.yield_stress_pa, or a material preset")
            }
            Field::StressToYield | Field::MaxBendingStressMpa if modes == 2 => {
                Err("is not computed for a rigid plate (modes 2), which does not bend")
            }
            Field::PlateRigidityNM | Field::PlateMassKgM2 if !plate_varies => {
                Err("is drawn only when a plate input is on an axis")
            }
            f if log && f.signed() => Err("takes no log scale (gauge pressures are negative)"),
            _ => Ok(()),
        }
    }

    /// Whether the field can be negative (no log scale then).
    pub fn signed(self) -> bool {
        matches!(self, Field::MinPressureKpa)
    }
}

impl std::fmt::Display for Field {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The name of the class map in `maps`.
pub const CLASS_MAP: &str = "termination";

/// A field map to draw: `DIR/<name>.<field>.svg`, on a log colour scale or not, with contour
/// lines at the given values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MapSpec {
    pub field: Field,
    #[serde(default)]
    pub log: bool,
    #[serde(default)]
    pub contours: Vec<f64>,
}

impl MapSpec {
    /// The file name of the map of a sweep named `stem`.
    pub fn file_name(&self, stem: &str) -> String {
        format!("{stem}.{}.svg", self.field.name())
    }
}

/// The files of a map named `name`: `<name>.json`, `<name>.svg` (classes), a
/// `<name>.<field>.svg` per field map, and `<name>.csv`.
pub fn map_files(name: &str, maps: &[MapSpec]) -> Vec<String> {
    let mut v = vec![format!("{name}.json"), format!("{name}.svg")];
    v.extend(maps.iter().map(|m| m.file_name(name)));
    v.push(format!("{name}.csv"));
    v
}

//! The map document written to `DIR/<name>.json`: the spec, the axes, the cells in grid order,
//! the refined boundaries, the counts per class, and what the maps need (the resolved plate or
//! material, the design criteria, the maps listed). The SVGs and the CSV are drawn from it
//! alone.

use super::cell::Cell;
use super::fields::MapSpec;
use super::grid::{At, Grid};
use super::input::Input;
use super::plan::SweepPlan;
use super::spec::SweepFile;
use crate::criteria::Criteria;
use crate::material::Material;
use crate::params::Plate;
use crate::report::ModelLabel;
use crate::termination::Termination;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A refined boundary: at x, going up along the second axis, `lower` changes to `upper` inside
/// `bracket`; its coordinates (x and the bracket's midpoint) under the axes' names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Boundary {
    #[serde(flatten)]
    pub at: At,
    pub lower: Termination,
    pub upper: Termination,
    pub bracket: [f64; 2],
}

/// How many solves the map took, and how many a uniform grid as fine as the refinement
/// tolerance would have taken (saturating at the largest integer).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Solves {
    pub grid: usize,
    pub refine: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dense_equivalent: Option<usize>,
}

/// The document written to `DIR/<name>.json`. Fields are written in this order; a sweep of
/// today's form writes `plate`, `u_m_s` and the axes `alpha_deg` and `v_m_s` where it always
/// did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SweepResult {
    /// The layout of this document ([`crate::provenance`]).
    pub format_version: u32,
    /// "plate-impact X.Y.Z".
    pub generator: String,
    pub name: String,
    pub spec: SweepFile,
    pub plate_name: String,
    /// The plate, when no plate input is on an axis (else each cell has its D and mass).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plate: Option<Plate>,
    /// U, when not on an axis (on an axis, `u_m_s` holds the axis' values: see `grid`).
    /// Written under `u_m_s`; read back from `fixed` ([`SweepResult::from_json`]), so that the
    /// key `u_m_s`, a number or an axis' values, is the grid's to read (a map with U on an axis
    /// could not be read back: the field took the axis' array).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        rename(deserialize = "u_m_s (read from fixed)")
    )]
    #[schemars(schema_with = "u_or_axis")]
    pub u_m_s: Option<f64>,
    pub modes: usize,
    /// The axes' values under their names.
    #[serde(flatten)]
    pub grid: Grid,
    pub cells: Vec<Cell>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundaries: Option<Vec<Boundary>>,
    pub solves: Solves,
    /// Number of cells in each class.
    pub counts: BTreeMap<Termination, usize>,
    /// The axes' names, first x, second y.
    pub axes: [Input; 2],
    /// The inputs that are numbers, under their names: alpha_deg, v_m_s or v0, u_m_s, and the
    /// plate's when the plate varies (its length, thickness, density, E or D off the axes).
    pub fixed: BTreeMap<String, f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<Material>,
    pub criteria: Criteria,
    /// The field maps drawn besides the class map.
    pub maps: Vec<MapSpec>,
}

/// The refinement part of a map: the boundaries found, the solves they took and the tolerance
/// (in the unit of the second axis).
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    pub boundaries: Vec<Boundary>,
    pub solves: usize,
    pub tolerance: f64,
}

impl SweepResult {
    /// A map document read back: `u_m_s` (a number when U is not on an axis) from `fixed`.
    pub fn from_json(text: &str) -> serde_json::Result<Self> {
        let mut r: SweepResult = serde_json::from_str(text)?;
        if !r.axes.contains(&Input::UMS) {
            r.u_m_s = r.fixed.get(Input::UMS.name()).copied();
        }
        Ok(r)
    }
}

/// The schema of a document's `u_m_s`: U in m/s, or, with U on an axis, that axis' values.
fn u_or_axis(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    schemars::json_schema!({
        "description": "U, m/s; or, when U is on an axis, the axis' values",
        "anyOf": [
            {"type": "number"},
            {"type": "array", "items": {"type": "number"}}
        ]
    })
}

/// Grid points per x of a uniform grid of spacing `tol` over `span`: saturating, never
/// wrapping (a tiny tolerance once printed "needs 0").
pub fn dense_per_x(span: f64, tol: f64) -> usize {
    let n = (span / tol).ceil();
    if n.is_finite() && n < 1e18 {
        (n as usize).saturating_add(1)
    } else {
        usize::MAX
    }
}

impl SweepResult {
    pub fn cell(&self, i: usize, j: usize) -> &Cell {
        &self.cells[self.grid.index(i, j)]
    }

    /// "rigid" or "elastic, N modes".
    pub fn kind(&self) -> String {
        ModelLabel(self.modes).short()
    }

    /// Assembles the document from the cells in grid order and the refinement, if any.
    pub fn assemble(plan: &SweepPlan, cells: Vec<Cell>, refined: Option<Refined>) -> Self {
        let mut counts = BTreeMap::new();
        for c in &cells {
            *counts.entry(c.termination).or_insert(0) += 1;
        }
        let (boundaries, refine_solves, dense) = match refined {
            Some(r) => {
                let y = &plan.grid.y.values;
                let per_x = dense_per_x(y[y.len() - 1] - y[0], r.tolerance);
                (
                    Some(r.boundaries),
                    r.solves,
                    Some(per_x.saturating_mul(plan.grid.x.len())),
                )
            }
            None => (None, 0, None),
        };
        let axes = plan.axes();
        let t = &plan.template;
        let mut fixed = BTreeMap::new();
        let scalars = [(Input::AlphaDeg, t.alpha_deg), (Input::UMS, t.u_m_s)];
        for (i, v) in scalars.into_iter().filter(|(i, _)| !axes.contains(i)) {
            fixed.insert(i.name().to_string(), v);
        }
        match plan.v0 {
            Some(v0) => fixed.insert(Input::V0.name().to_string(), v0),
            None if !axes.contains(&Input::VMS) && !axes.contains(&Input::V0) => {
                fixed.insert(Input::VMS.name().to_string(), t.v_m_s)
            }
            None => None,
        };
        if t.damping_ratio != 0.0 && !axes.contains(&Input::DampingRatio) {
            fixed.insert(Input::DampingRatio.name().to_string(), t.damping_ratio);
        }
        if plan.plate_varies() {
            let p = &t.plate;
            let mut plate = vec![
                (Input::LengthM, p.length_m),
                (Input::ThicknessM, p.thickness_m),
                (Input::DensityKgM3, p.density_kg_m3),
            ];
            match &plan.material {
                Some(m) => plate.push((Input::YoungsModulusPa, m.youngs_modulus_pa)),
                None => plate.push((Input::RigidityNM, p.rigidity_n_m)),
            }
            for (i, v) in plate.into_iter().filter(|(i, _)| !axes.contains(i)) {
                fixed.insert(i.name().to_string(), v);
            }
        }
        SweepResult {
            format_version: crate::provenance::FORMAT_VERSION,
            generator: crate::provenance::generator(),
            name: plan.file.name.clone(),
            spec: plan.file.clone(),
            plate_name: plan.plate_name.clone(),
            plate: (!plan.plate_varies()).then_some(t.plate),
            u_m_s: (!axes.contains(&Input::UMS)).then_some(t.u_m_s),
            modes: t.modes,
            grid: plan.grid.clone(),
            solves: Solves {
                grid: cells.len(),
                refine: refine_solves,
                dense_equivalent: dense,
            },
            cells,
            boundaries,
            counts,
            axes,
            fixed,
            material: plan.material,
            criteria: plan.criteria,
            maps: plan.maps.clone(),
        }
    }
}

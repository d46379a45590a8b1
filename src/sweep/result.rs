//! The map document written to `DIR/<name>.json`: the spec, the axes, the cells in grid order,
//! the refined boundaries and the counts per class. The SVG is drawn from it alone.

use super::cell::Cell;
use super::spec::{SweepFile, SweepPlan};
use crate::params::Plate;
use crate::report::ModelLabel;
use crate::termination::Termination;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A refined boundary: at alpha, going up in V, `lower` changes to `upper` inside `bracket`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Boundary {
    pub alpha_deg: f64,
    /// Midpoint of the final bracket.
    pub v_m_s: f64,
    pub lower: Termination,
    pub upper: Termination,
    pub bracket: [f64; 2],
}

/// How many solves the map took, and how many a uniform grid as fine as the refinement
/// tolerance would have taken.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Solves {
    pub grid: usize,
    pub refine: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dense_equivalent: Option<usize>,
}

/// The document written to `DIR/<name>.json`: spec, axes, cells in order (alpha outer, V inner).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SweepResult {
    /// The layout of this document ([`crate::provenance`]).
    pub format_version: u32,
    /// "plate-impact X.Y.Z".
    pub generator: String,
    pub name: String,
    pub spec: SweepFile,
    pub plate_name: String,
    pub plate: Plate,
    pub u_m_s: f64,
    pub modes: usize,
    pub alpha_deg: Vec<f64>,
    pub v_m_s: Vec<f64>,
    pub cells: Vec<Cell>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundaries: Option<Vec<Boundary>>,
    pub solves: Solves,
    /// Number of cells in each class.
    pub counts: BTreeMap<Termination, usize>,
}

/// The refinement part of a map: the boundaries found, the solves they took and the tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    pub boundaries: Vec<Boundary>,
    pub solves: usize,
    pub tolerance_m_s: f64,
}

impl SweepResult {
    pub fn cell(&self, i_alpha: usize, j_v: usize) -> &Cell {
        &self.cells[i_alpha * self.v_m_s.len() + j_v]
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
                let span = plan.file.v_m_s.to - plan.file.v_m_s.from;
                let per_alpha = (span / r.tolerance_m_s).ceil() as usize + 1;
                (
                    Some(r.boundaries),
                    r.solves,
                    Some(per_alpha * plan.alpha_deg.len()),
                )
            }
            None => (None, 0, None),
        };
        SweepResult {
            format_version: crate::provenance::FORMAT_VERSION,
            generator: crate::provenance::generator(),
            name: plan.file.name.clone(),
            spec: plan.file.clone(),
            plate_name: plan.plate_name.clone(),
            plate: plan.template.plate,
            u_m_s: plan.template.u_m_s,
            modes: plan.template.modes,
            alpha_deg: plan.alpha_deg.clone(),
            v_m_s: plan.v_m_s.clone(),
            solves: Solves {
                grid: cells.len(),
                refine: refine_solves,
                dense_equivalent: dense,
            },
            cells,
            boundaries,
            counts,
        }
    }
}

//! SVG figures, drawn from results only (never from inside the solver), returned as text; the
//! caller writes them.
//!
//! - [`map`]: the regime map of a sweep (\[P\] Figure 2(a)), from its JSON document.
//! - One impact (\[P\] Figure 2(b)-(d)), from the [`RunReport`] (force series and pressure
//!   snapshots, as in the JSON) and the [`FigureData`] of the same run (plate shapes, energies,
//!   stress): [`motion`], [`force`], [`pressure`], [`energy`]; [`render`] draws all four.
//! - [`compare`]: map A with map B's class boundaries over it and the differing cells.
//! - `style`: the toolkit they share (canvas, supersampling, ticks, fonts, colours).

#![deny(clippy::float_cmp)]

mod annotate;
pub mod compare;
pub mod contour;
pub mod cvd;
pub mod energy;
mod field_legend;
pub mod field_map;
pub mod force;
mod frame;
pub mod map;
pub mod motion;
pub mod palette;
#[cfg(feature = "png")]
pub mod png;
pub mod pressure;
mod scale;
mod style;
mod units;

use crate::params::Separation;
use crate::report::{ModelLabel, RunReport};
use crate::snapshots::FigureData;
use thiserror::Error;

/// A drawing that failed inside plotters (with a string backend, in practice never).
#[derive(Debug, Error)]
#[error("{what}: {message}")]
pub struct PlotError {
    what: &'static str,
    message: String,
}

impl PlotError {
    /// An error drawing a figure of one run.
    pub fn figure(e: impl std::fmt::Display) -> Self {
        Self {
            what: "plotting",
            message: e.to_string(),
        }
    }

    /// An error rasterising a figure to PNG.
    pub fn png(e: impl std::fmt::Display) -> Self {
        Self {
            what: "writing the PNG",
            message: e.to_string(),
        }
    }

    /// An error drawing a regime map.
    pub fn map(e: impl std::fmt::Display) -> Self {
        Self {
            what: "drawing the map",
            message: e.to_string(),
        }
    }
}

/// One run to draw: its report and its figure data.
#[derive(Debug, Clone, Copy)]
pub struct RunPanel<'a> {
    pub report: &'a RunReport,
    pub data: &'a FigureData,
    /// The paper's panel letters before the titles ("(b) ", "(c) ", "(d) "): only when asked.
    pub letters: bool,
}

impl RunPanel<'_> {
    /// "(b) " for panel `b` when the letters are asked for, else "".
    pub fn letter(&self, panel: char) -> String {
        match self.letters {
            true => format!("({panel}) "),
            false => String::new(),
        }
    }

    /// "elastic, 7 modes" or "rigid, 2 modes".
    pub fn label(&self) -> String {
        let model = ModelLabel(self.report.case.modes).long();
        match self.report.case.separation {
            Separation::TrailingEdge => model,
            Separation::BrillouinVillat => format!("{model}, Brillouin-Villat separation"),
        }
    }
}

/// The file names of the figures of one run, in the order [`render`] returns them.
pub const FIGURE_FILES: [&str; 4] = ["motion.svg", "force.svg", "pressure.svg", "energy.svg"];

/// All figures of one run as (file name, SVG text), in the order of [`FIGURE_FILES`]; with
/// `rigid`, the rigid plate is overlaid on the force and pressure figures; with `other` (the
/// case with the other separation model) on the force figure instead of the rigid plate.
pub fn render(
    run: &RunPanel,
    rigid: Option<&RunPanel>,
    other: Option<&RunPanel>,
) -> Result<Vec<(&'static str, String)>, PlotError> {
    Ok(vec![
        (FIGURE_FILES[0], motion::motion(run)?),
        (FIGURE_FILES[1], force::force(run, other.or(rigid))?),
        (FIGURE_FILES[2], pressure::pressure(run, rigid)?),
        (FIGURE_FILES[3], energy::energy(run)?),
    ])
}

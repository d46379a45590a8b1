//! SVG figures, drawn from results only (never from inside the solver).

pub mod run_figures;

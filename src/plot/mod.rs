//! SVG figures, drawn from results only (never from inside the solver).
//!
//! - [`map`]: the regime map of a sweep ([P] Figure 2(a)).
//! - [`run_figures`]: motion, force, pressure and energy of one impact ([P] Figure 2(b)-(d)).

pub mod map;
pub mod run_figures;

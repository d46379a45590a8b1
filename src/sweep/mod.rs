//! Regime maps: sweeps over the initial angle of attack alpha and descent speed V ([P]
//! Figure 2(a)).
//!
//! Data flows one way: sweep file -> validated [`spec::SweepPlan`] -> ordered list of cases ->
//! parallel map of pure solves -> ordered [`run::Cell`]s -> JSON (temporary file + rename) ->
//! SVG drawn from the JSON alone ([`crate::plot::map`]).

pub mod check;
pub mod run;
pub mod spec;
pub mod store;

//! Maps: sweeps over any two inputs (first x, second y; [P] Figure 2(a) is alpha x V).
//!
//! Data flows one way: sweep file ([`spec`]) -> validated [`plan::SweepPlan`] (`validate/`) ->
//! ordered list of grid points ([`grid`]) -> parallel map of pure solves ([`cell`]) -> ordered
//! cells -> refinement ([`refine`]) -> the [`result::SweepResult`] -> JSON (temporary file +
//! rename) -> SVGs ([`crate::plot::map`], [`crate::plot::field_map`]) and the CSV ([`table`])
//! drawn from the JSON alone. [`driver::execute`] runs it, with the crash-safe [`checkpoint`]
//! and the [`shard`]s of a distributed sweep; [`check`] evaluates a file's expectations.

#![deny(clippy::float_cmp)]

pub mod cell;
pub mod check;
pub mod checkpoint;
pub mod driver;
pub mod fields;
pub mod grid;
pub mod input;
pub mod plan;
pub mod refine;
pub mod result;
pub mod shard;
pub mod spec;
pub mod table;
mod validate;

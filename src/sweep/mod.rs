//! Maps: sweeps over any two inputs (first x, second y; \[P\] Figure 2(a) is alpha x V).
//!
//! Data flows one way: sweep file ([`spec`], or a [`shipped`] one) -> validated
//! [`plan::SweepPlan`] (`validate/`) -> ordered list of grid points ([`grid`]) -> parallel map
//! of pure solves ([`cell`]; `parallel.rs`, whose writer thread appends each finished cell to
//! the [`checkpoint`], stops on [`cancel`]) -> ordered cells -> refinement ([`refine`]) -> the
//! [`result::SweepResult`] -> JSON, SVGs ([`crate::plot::map`], [`crate::plot::field_map`])
//! and the CSV ([`table`]) drawn from it alone, written all-or-none. [`driver::execute`] runs
//! it, with the crash-safe [`checkpoint`] and the [`shard`]s of a distributed sweep; [`check`]
//! evaluates a file's expectations; [`verify`] checks a result read back before `plot` draws it.

#![deny(clippy::float_cmp)]

pub mod cancel;
pub mod cell;
pub mod check;
pub mod checkpoint;
pub mod compare;
pub mod driver;
pub mod fields;
pub mod grid;
pub mod input;
mod parallel;
pub mod plan;
pub mod refine;
pub mod result;
pub mod shard;
pub mod shipped;
pub mod spec;
pub mod table;
mod validate;
pub mod verify;

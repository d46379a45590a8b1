//! Regime maps: sweeps over the initial angle of attack alpha and descent speed V ([P]
//! Figure 2(a)).
//!
//! Data flows one way: sweep file -> validated [`spec::SweepPlan`] (`validate.rs`) -> ordered
//! list of grid points -> parallel map of pure solves ([`cell`]) -> ordered cells ->
//! refinement ([`refine`]) -> the [`result::SweepResult`] -> JSON (temporary file + rename) ->
//! SVG drawn from the JSON alone ([`crate::plot::map`]). [`driver::execute`] runs it, with the
//! crash-safe [`checkpoint`] and the [`shard`]s of a distributed sweep; [`check`] evaluates a
//! file's expectations.

#![deny(clippy::float_cmp)]

pub mod cancel;
pub mod cell;
pub mod check;
pub mod checkpoint;
pub mod driver;
mod grid;
pub mod refine;
pub mod result;
pub mod shard;
pub mod shipped;
pub mod spec;
mod validate;
pub mod verify;

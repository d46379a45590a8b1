//! The fluid: linearised planing flow under the plate, \[P\] eqs. (1)-(5), (9)-(12); model.md 2.
//!
//! - [`quadrature`]: the theta substitution on the wetted interval (model.md 2.9).
//! - [`modal`]: modal integrals over the wetted length as functions of c (model.md 2.2-2.8).
//! - [`wake`]: the piecewise-constant frozen wake and its closed-form kernels (model.md 3.2).
//! - [`self_similar`]: the start at t = 0 (model.md 2.10).
//! - [`pressure`]: the pressure on the wetted part (model.md 2.7).
//! - [`energy`]: the bulk kinetic energy of the flow (model.md 2.11).

pub mod energy;
pub mod modal;
pub mod pressure;
pub mod quadrature;
pub mod self_similar;
pub mod wake;

//! # plate-impact
//!
//! Linearised planing impact of a free rigid or elastic plate onto deep water at high horizontal
//! speed, after Reinhard, Korobkin & Cooker, "Elastic plate impact onto water at high horizontal
//! speed" (\[P\]), with the formulation stated in the repository's `docs/model.md` (the section
//! numbers "model.md n.m" below are those of the derivation it summarises); the implementation
//! choices are in `docs/numerics.md`.
//!
//! Equation -> module:
//!
//! | What | \[P\] / model.md | Module |
//! |------|----------------|--------|
//! | mu, gamma, kappa, v0; scales | section 2; 1.2-1.3 | [`params`] |
//! | dry modes psi_k | (6)-(8); 1.4 | [`plate::modes`] |
//! | wetted-length quadrature | 2.9 | [`fluid::quadrature`] |
//! | P, P', I, J, dI/dc, M(c), n, r | (9)-(11), (13); 2.2-2.8 | [`fluid::modal`] |
//! | wake, Kutta (9), Wagner (10)-(12) | (9)-(12); 2.3, 3.2 | [`fluid::wake`] |
//! | self-similar start | 2.10 | [`fluid::self_similar`] |
//! | c_dot from d/dt (11); ODE (13) | (11), (13); 2.6, 2.8 | [`dynamics`] |
//! | pressure | 2.7 | [`fluid::pressure`] |
//! | bulk fluid energy | 2.11 | [`fluid::energy`] |
//! | exponential predictor-corrector: start, step, control, events, monitors, history | section 3; 2.10 | [`solver`], [`termination`] |
//! | pressure snapshots, shapes, energy in time | 2.7, 2.11; Fig. 2(b)-(d) | [`snapshots`] |
//! | one run to its report (validate, solve, snapshots) | | [`analysis`] |
//! | plate from a material, D = E h^3 / (12 (1 - nu^2)) | 1.3 | [`material`] |
//! | stress against yield; cavitation (ambient + p_min < vapour) | section 4; 2.7 | [`criteria`] |
//! | SVG figures of one run; class and field maps | Fig. 2(a)-(d) | [`plot`] |
//! | sweeps over any two inputs: spec, driver, checkpoint, shards, CSV | Fig. 2(a) | [`sweep`] |
//!
//! All quantities inside are nondimensional: lengths in L, time in L/U, pressure in
//! alpha rho U^2, force per span in alpha rho U^2 L, energy per span in rho alpha^2 U^2 L^2.
//!
//! The modules and the two data paths (one run -> record -> figures; sweep file -> plan ->
//! parallel cells -> JSON -> SVG) are mapped in `docs/architecture.md`. The command line
//! ([`cli`], feature `cli`, on by default) is the only place that knows flag names.

#![deny(clippy::float_cmp)]
// A function longer than a screen is split into named steps (threshold in clippy.toml).
#![warn(clippy::too_many_lines)]

pub mod analysis;
#[cfg(feature = "cli")]
pub mod cli;
pub mod criteria;
pub mod dynamics;
pub mod error;
pub mod failure;
pub mod fluid;
pub mod inputs;
pub mod io;
pub mod material;
pub mod model;
pub mod modes_rule;
pub mod nan_serde;
pub mod numerics;
pub mod params;
pub mod plate;
pub mod plot;
pub mod provenance;
pub mod rear;
pub mod report;
pub mod schema;
pub mod separation;
pub mod snapshots;
pub mod solver;
pub mod sweep;
pub mod termination;

pub use analysis::simulate;
pub use failure::FailureRecord;
pub use model::Model;
pub use numerics::Numerics;
pub use params::{Case, Groups, Plate, Separation};
pub use solver::{solve, solve_with, Failure, Record, Solution};
pub use termination::Termination;

//! The plate: dry free-free Euler-beam modes, \[P\] eqs. (6)-(8); model.md 1.4.
//!
//! The modal dynamics of \[P\] eq. (13) are assembled in [`crate::dynamics`], where the
//! hydrodynamic loads of [`crate::fluid`] meet the beam's mass and stiffness.

pub mod modes;

pub use modes::Modes;

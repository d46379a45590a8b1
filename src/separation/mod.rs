//! The second separation model: early water detachment with a Brillouin-Villat rear point,
//! after Reinhard, Korobkin & Cooker (Hydroelasticity in Marine Technology 2012); the
//! formulation is summarised in `docs/model.md` section 5 (its derivation's sections cited as
//! model-bv.md BVn), the design `docs/separation.md`.
//!
//! The wetted patch is d < s < c (width l = c - d); the rear point x = t + d leaves the plate
//! tangentially and is set by P1 = 0 (pressure O((s - d)^(3/2)) there), or stays at the trailing
//! edge (d = 0, the base model) while P1(0) >= 0. Phase A of issue 13: the pieces that do not
//! depend on the time stepper.
//!
//! | What | model-bv.md | Module |
//! |------|-------------|--------|
//! | wake with a moving rear point: (9'), (10'), (11'), Q, E, S0 | BV2 (12'), BV10 | [`crate::fluid::wake::moving`] |
//! | psi_k(d + x) as bases in x times coefficients in d, c | BV5 | [`shift`] |
//! | P, P', P'', I, J, dI/dc, dI/dd, Z, m, n, r, q, w, C_n on (d, c): reference | BV2-BV5 | [`patch`] |
//! | the same from one-dimensional Chebyshev tables | BV5 | [`table`] |
//! | pressure, C_b, C_a, P1 (modal and rigid closed forms) | BV3, BV5 | [`rear`] |
//! | one stage: open cell, c_dot, a_ddot, P1, T_d | BV4, BV5, BV10 | [`stage`] |
//! | bulk energy with the rear point at t + d | BV8 | [`energy`] |

pub mod energy;
pub mod patch;
pub mod rear;
pub mod shift;
pub mod stage;
pub mod table;

#[cfg(test)]
mod checks;

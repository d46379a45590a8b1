//! The energy budget of a recorded run in time (model.md 2.11; BV8 for the variant): the plate
//! energy, the towing and jet work from the history, and the bulk fluid energy at sampled steps
//! with the wake as it was then.

use super::patch;
use crate::fluid::energy::{bulk_energy, EnergyResolution};
use crate::fluid::modal::Part;
use crate::fluid::wake::Wake;
use crate::model::Model;
use crate::params::Scales;
use crate::solver::{History, Solution};
use rayon::prelude::*;

/// The energy budget of model.md 2.11 in time, kJ per metre span.
#[derive(Debug, Clone, Default)]
pub struct EnergySeries {
    pub t: Vec<f64>,
    /// Plate energy (kinetic + elastic + gravity potential).
    pub plate: Vec<f64>,
    /// Cumulative work of the towing force that keeps U constant.
    pub towing: Vec<f64>,
    /// Cumulative energy carried away by the jet.
    pub jet: Vec<f64>,
    /// Bulk kinetic energy of the flow.
    pub fluid: Vec<f64>,
    /// Cumulative work of the structural damping (model-bv-retreat.md R6; all 0 undamped).
    pub dissipated: Vec<f64>,
}

impl EnergySeries {
    /// Whether the plate is damped (some dissipated work): the figure then draws it.
    pub fn damped(&self) -> bool {
        self.dissipated.iter().any(|&x| x != 0.0)
    }
}

/// The frozen wake of a run: the base model's cells or the variant's moving wake.
#[derive(Clone, Copy)]
enum Frozen<'a> {
    Cells(&'a Wake),
    Moving(&'a crate::fluid::wake::moving::MovingWake),
}

impl Frozen<'_> {
    /// Whether step i is an accepted point whose wake ends at its own rear point (not the
    /// interpolated end point, whose last cell was never frozen).
    fn accepted(self, h: &History, i: usize) -> bool {
        match self {
            Frozen::Cells(wake) => {
                let n = h.wake_len[i];
                n > 0 && (wake.xi[n - 1] - h.t[i]).abs() <= 1e-12 * h.t[i].max(1.0)
            }
            Frozen::Moving(w) => patch::accepted(h, w, i),
        }
    }

    /// The bulk fluid energy at step i with the wake as it was then.
    fn fluid(self, model: &Model, h: &History, i: usize) -> f64 {
        match self {
            Frozen::Cells(wake) => {
                let mut w: Wake = wake.clone();
                w.truncate(h.wake_len[i]);
                let mut vals = model.table.values();
                model.table.eval_into(h.c[i], Part::Spectral, &mut vals);
                bulk_energy(
                    &vals,
                    &w,
                    h.t[i],
                    h.a_at(i),
                    h.a_dot_at(i),
                    EnergyResolution::default(),
                )
            }
            Frozen::Moving(w) => patch::fluid_energy(model, h, w, i),
        }
    }
}

/// The energies at about `samples` recorded steps spread evenly over the run, plus t = 0 and the
/// solver's own budget at its end. The bulk fluid energy at step i uses the wake as it was then
/// (its first `wake_len[i]` cells), so each sample is the budget a run ending there
/// would report. A Brillouin-Villat run's fluid energy has the rear point at t + d (BV8).
pub fn energy_series(
    model: &Model,
    solution: &Solution,
    scales: &Scales,
    samples: usize,
) -> EnergySeries {
    let frozen = match (&solution.wake, &solution.moving_wake) {
        (Some(w), _) => Frozen::Cells(w),
        (None, Some(p)) => Frozen::Moving(p),
        (None, None) => return EnergySeries::default(),
    };
    let Some(h) = solution.history.as_ref().filter(|h| !h.is_empty()) else {
        return EnergySeries::default();
    };
    let t_budget = solution.energy.t;
    let mut idx: Vec<usize> = Vec::with_capacity(samples + 1);
    for m in 1..samples {
        let target = t_budget * m as f64 / samples as f64;
        let i = h.t.partition_point(|&x| x < target).min(h.len() - 1);
        if h.t[i] < t_budget && frozen.accepted(h, i) && idx.last() != Some(&i) {
            idx.push(i);
        }
    }
    let fluid: Vec<f64> = idx.par_iter().map(|&i| frozen.fluid(model, h, i)).collect();
    let kj = scales.energy_j_per_m / 1e3;
    let e = &solution.energy;
    let mut out = EnergySeries::default();
    let mut push = |t: f64, plate: f64, towing: f64, jet: f64, fluid: f64, damped: f64| {
        out.t.push(t);
        out.plate.push(plate * kj);
        out.towing.push(towing * kj);
        out.jet.push(jet * kj);
        out.fluid.push(fluid * kj);
        out.dissipated.push(damped * kj);
    };
    push(0.0, e.plate_initial, 0.0, 0.0, 0.0, 0.0);
    for (&i, f) in idx.iter().zip(&fluid) {
        let d = h.dissipated[i];
        push(h.t[i], h.plate_energy[i], h.towing[i], h.jet[i], *f, d);
    }
    if e.fluid.is_finite() {
        push(e.t, e.plate_final, e.towing, e.jet, e.fluid, e.dissipated);
    }
    out
}

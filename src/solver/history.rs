//! What a run keeps of its steps: [`Record`] chooses how much, [`History`] holds the time series
//! of every accepted step (with `Record::Full`), ending with the point interpolated onto the
//! event that ended the run.

use super::step::State;
use crate::dynamics::Rates;

/// How much a run keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Record {
    /// What a regime map needs: class, times, peaks (no bulk fluid energy, which costs a few
    /// ms per run).
    Regime,
    /// The summary with the full energy budget.
    Summary,
    /// The time series of every step and the wake (single runs, figures).
    Full,
}

/// Everything recorded at each step (Record::Full). Modal vectors are flat, n per step.
#[derive(Debug, Clone, Default)]
pub struct History {
    pub n_modes: usize,
    pub t: Vec<f64>,
    pub c: Vec<f64>,
    pub c_dot: Vec<f64>,
    pub force: Vec<f64>,
    pub a: Vec<f64>,
    pub a_dot: Vec<f64>,
    pub a_ddot: Vec<f64>,
    /// beta H, the coefficient of the singular pressure.
    pub beta_h: Vec<f64>,
    pub plate_energy: Vec<f64>,
    /// Cumulative towing work and jet energy.
    pub towing: Vec<f64>,
    pub jet: Vec<f64>,
    /// Number of frozen wake cells at each step.
    pub wake_len: Vec<usize>,
}

/// The energies recorded with a state: plate energy and the cumulative towing and jet work.
#[derive(Debug, Clone, Copy)]
pub struct Energies {
    pub plate: f64,
    pub towing: f64,
    pub jet: f64,
}

impl History {
    /// Room for `cap` steps, so that recording never allocates in the time loop.
    pub fn with_capacity(n_modes: usize, cap: usize) -> Self {
        Self {
            n_modes,
            t: Vec::with_capacity(cap),
            c: Vec::with_capacity(cap),
            c_dot: Vec::with_capacity(cap),
            force: Vec::with_capacity(cap),
            a: Vec::with_capacity(cap * n_modes),
            a_dot: Vec::with_capacity(cap * n_modes),
            a_ddot: Vec::with_capacity(cap * n_modes),
            beta_h: Vec::with_capacity(cap),
            plate_energy: Vec::with_capacity(cap),
            towing: Vec::with_capacity(cap),
            jet: Vec::with_capacity(cap),
            wake_len: Vec::with_capacity(cap),
        }
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The modal amplitudes a at step i.
    pub fn a_at(&self, i: usize) -> &[f64] {
        &self.a[i * self.n_modes..(i + 1) * self.n_modes]
    }
    pub fn a_dot_at(&self, i: usize) -> &[f64] {
        &self.a_dot[i * self.n_modes..(i + 1) * self.n_modes]
    }
    pub fn a_ddot_at(&self, i: usize) -> &[f64] {
        &self.a_ddot[i * self.n_modes..(i + 1) * self.n_modes]
    }

    /// Appends an accepted state y with its rates f.
    pub fn push(&mut self, y: &State, f: &Rates, e: Energies, wake_len: usize) {
        self.t.push(y.t);
        self.c.push(y.c);
        self.c_dot.push(f.c_dot);
        self.force.push(f.force);
        self.a.extend(y.a.iter());
        self.a_dot.extend(y.a_dot.iter());
        self.a_ddot.extend(f.a_ddot.iter());
        self.beta_h.push(f.beta * f.h);
        self.energy_columns(e, wake_len);
    }

    /// Appends the end point at time `t_end`, a fraction x of the way through the step from
    /// (y0, f0) to (y1, f1), where an event fell: every state and rate interpolated linearly,
    /// the plate energy of the last accepted state, the work up to it.
    #[allow(clippy::too_many_arguments)] // two ends of a step, where and the energies
    pub fn push_interpolated(
        &mut self,
        t_end: f64,
        x: f64,
        (y0, f0): (&State, &Rates),
        (y1, f1): (&State, &Rates),
        towing: f64,
        jet: f64,
        wake_len: usize,
        plate_initial: f64,
    ) {
        let lerp = |u: f64, v: f64| u + x * (v - u);
        self.t.push(t_end);
        self.c.push(lerp(y0.c, y1.c));
        self.c_dot.push(lerp(f0.c_dot, f1.c_dot));
        self.force.push(lerp(f0.force, f1.force));
        for k in 0..self.n_modes {
            self.a.push(lerp(y0.a[k], y1.a[k]));
            self.a_dot.push(lerp(y0.a_dot[k], y1.a_dot[k]));
            self.a_ddot.push(lerp(f0.a_ddot[k], f1.a_ddot[k]));
        }
        self.beta_h.push(lerp(f0.beta * f0.h, f1.beta * f1.h));
        let plate = *self.plate_energy.last().unwrap_or(&plate_initial);
        self.energy_columns(Energies { plate, towing, jet }, wake_len);
    }

    fn energy_columns(&mut self, e: Energies, wake_len: usize) {
        self.plate_energy.push(e.plate);
        self.towing.push(e.towing);
        self.jet.push(e.jet);
        self.wake_len.push(wake_len);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    #[test]
    fn interpolated_end_point_lies_on_the_step() {
        let n = 2;
        let mut h = History::with_capacity(n, 4);
        let y0 = State {
            t: 0.1,
            c: 0.5,
            a: DVector::from_vec(vec![0.2, 0.1]),
            a_dot: DVector::from_vec(vec![-1.0, -0.5]),
        };
        let mut y1 = y0.clone();
        y1.t = 0.2;
        y1.c = 0.7;
        y1.a[1] = -0.1;
        let (mut f0, mut f1) = (Rates::zeros(n), Rates::zeros(n));
        f0.force = 1.0;
        f1.force = 3.0;
        let e = Energies {
            plate: 0.25,
            towing: 0.0,
            jet: 0.0,
        };
        h.push(&y0, &f0, e, 1);
        h.push_interpolated(0.15, 0.5, (&y0, &f0), (&y1, &f1), 0.1, 0.2, 1, 9.0);
        assert_eq!(h.len(), 2);
        assert!((h.c[1] - 0.6).abs() < 1e-15);
        assert!((h.force[1] - 2.0).abs() < 1e-15);
        assert!(h.a_at(1)[1].abs() < 1e-15);
        // The plate energy is the last accepted state's, not the initial one.
        assert!((h.plate_energy[1] - 0.25).abs() < 1e-15);
        assert!((h.towing[1] - 0.1).abs() < 1e-15);
    }
}

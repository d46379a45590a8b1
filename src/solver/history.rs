//! What a run keeps of its steps: [`Record`] chooses how much, [`History`] holds the time series
//! of every accepted point (with `Record::Full`), ending with the point on the event that ended
//! the run (except a wetting jump, whose rates are singular there: the series ends at the last
//! point before it).

use super::point::Point;
use super::step::State;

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
    /// Cumulative work of the structural damping (0 undamped).
    pub dissipated: Vec<f64>,
    /// Number of frozen wake cells at each step.
    pub wake_len: Vec<usize>,
    /// The rear end of the wetted part d (0 at the trailing edge; issue 13).
    pub d: Vec<f64>,
}

/// The energies recorded with a state: plate energy and the cumulative towing and jet work.
#[derive(Debug, Clone, Copy)]
pub struct Energies {
    pub plate: f64,
    pub towing: f64,
    pub jet: f64,
    pub dissipated: f64,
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
            dissipated: Vec::with_capacity(cap),
            wake_len: Vec::with_capacity(cap),
            d: Vec::with_capacity(cap),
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

    /// Appends the accepted point p with its force, its energies and the number of frozen wake
    /// cells.
    pub fn push(&mut self, p: &Point, force: f64, e: Energies, wake_len: usize) {
        let y = &p.y;
        self.t.push(y.t);
        self.c.push(y.c);
        self.c_dot.push(p.one_plus_c_dot() - 1.0);
        self.a.extend(y.a.iter());
        self.a_dot.extend(y.a_dot.iter());
        self.a_ddot.extend((0..y.a.len()).map(|k| p.a_ddot(k)));
        self.force.push(force);
        self.beta_h.push(p.beta_h());
        self.d.push(p.rear.d);
        self.energy_columns(e, wake_len);
    }

    /// Appends the state at t = 0 (c = 0, no force: c_dot = lambda, a_ddot = -kappa e_0).
    pub fn push_initial(&mut self, y: &State, lambda: f64, kappa: f64, e: Energies) {
        self.t.push(y.t);
        self.c.push(y.c);
        self.c_dot.push(lambda);
        self.force.push(0.0);
        self.a.extend(y.a.iter());
        self.a_dot.extend(y.a_dot.iter());
        self.a_ddot
            .extend((0..y.a.len()).map(|k| if k == 0 { -kappa } else { 0.0 }));
        self.beta_h.push(0.0);
        self.d.push(0.0);
        self.energy_columns(e, 0);
    }

    fn energy_columns(&mut self, e: Energies, wake_len: usize) {
        self.plate_energy.push(e.plate);
        self.towing.push(e.towing);
        self.jet.push(e.jet);
        self.dissipated.push(e.dissipated);
        self.wake_len.push(wake_len);
    }
}

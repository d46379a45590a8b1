//! The hydrodynamic model behind every evaluation of a run, as one trait: the stepper knows the
//! state (t, c, a, a_dot) and what an evaluation returns ([`Split`]); how the flow leaves the
//! plate at the rear, which wake it sheds and which modal table it reads are the model's.
//!
//! [`TrailingEdge`] is the model of [P] and model.md 2: the flow leaves the trailing edge
//! (Kutta at s = 0), the wake is 0 < x < t with one cell per accepted step. A separation
//! variant (the Brillouin-Villat point d of model-bv.md, issue 13) implements the same trait:
//! its algebraic unknown d is solved inside [`Flow::evaluate`] at every stage (and carried in
//! the evaluation), its wake panels move with d and are frozen by [`Flow::freeze`], and its
//! table on (d, c) serves the pressure and the towing power; the stepper, the events and the
//! loop stay as they are.

pub mod brillouin_villat;

pub use brillouin_villat::BrillouinVillat;

use super::point::{Point, Rear};
use super::step::State;
use crate::dynamics::{EvalError, Split, System, Workspace};
use crate::fluid::energy::{bulk_energy, EnergyResolution};
use crate::fluid::modal::Part;
use crate::fluid::wake::Wake;
use crate::params::Separation;
use crate::separation::panels::PanelWake;

/// One hydrodynamic model: evaluation, wake, and the loads the monitors need.
pub trait Flow {
    /// The split evaluation (model.md 2.6, 2.8) at the state y with the frozen wake; the open
    /// wake cell [wake end, y.t + d] is solved inside and returned in `out` (not frozen); the
    /// rear point d of the evaluation is returned (d = 0 at the trailing edge). On (d, c) `out`
    /// holds the patch's H, B, I, J, r0 and M.
    fn evaluate(&mut self, y: &State, out: &mut Split) -> Result<Rear, EvalError>;
    /// Freezes the open cell of the evaluated point p (accepted).
    fn freeze(&mut self, p: &Point);
    /// Drops every frozen cell (the start tries several first points).
    fn clear(&mut self);
    /// The newest frozen cell (the wake-resolution indicator), None if none.
    fn last_cell(&self) -> Option<LastCell>;
    /// Number of frozen cells.
    fn cells(&self) -> usize;
    /// The frozen wake of the base model, handed over at the end of the run (None where the
    /// wake is the variant's panels).
    fn into_wake(self) -> Option<Wake>
    where
        Self: Sized;
    /// The variant's frozen panel wake, taken out at the end of the run (None for the base
    /// model, whose wake is [`Flow::into_wake`]'s); the figures' energy series reads it.
    fn take_panels(&mut self) -> Option<PanelWake> {
        None
    }
    /// Which separation model this is.
    fn separation(&self) -> Separation;
    /// Whether the next evaluations are an attempt's predictor, whose rates only serve the
    /// corrector: the variant then takes the extrapolated rear point instead of its root
    /// (docs/separation.md 4.2). The base model has nothing to skip.
    fn predictor(&mut self, _on: bool) {}
    /// dt/ds times the towing power (model.md 2.11) at an evaluated point, finite at the
    /// wetting jump.
    fn towing_power_scaled(&mut self, p: &Point) -> f64;
    /// The pressure on the model's grid along the wetted part at an evaluated point with
    /// dt/ds > 0 (model.md 2.7) into `out`.
    fn pressure_profile(&mut self, p: &Point, out: &mut [f64]);
    /// The bulk kinetic energy of the flow at the state y (model.md 2.11), the wake frozen up
    /// to y.t.
    fn bulk_energy(&mut self, y: &State) -> f64;
}

/// The newest frozen wake cell as the wake-resolution indicator sees it.
#[derive(Debug, Clone, Copy)]
pub struct LastCell {
    /// g1, g2 at its end (the newest node, or the cell's constant value).
    pub g: (f64, f64),
    /// The slopes of g1, g2 on it for a piecewise-linear wake; None for a piecewise-constant
    /// one (the variant's panels).
    pub slope: Option<(f64, f64)>,
}

/// The flow leaves the trailing edge: [P] eqs. (9)-(13), model.md 2.
pub struct TrailingEdge<'m> {
    sys: System<'m>,
    wake: Wake,
    ws: Workspace,
    /// c of the `Part::Dynamics` entries now in `ws.vals`.
    dynamics_c: f64,
    /// Scratch: sine coefficients of the pressure, physical accelerations.
    an: Vec<f64>,
    acc: Vec<f64>,
}

impl<'m> TrailingEdge<'m> {
    /// The model for `sys`, with room for `cells` wake cells.
    pub fn new(sys: System<'m>, cells: usize) -> Self {
        let model = sys.model;
        Self {
            wake: Wake::with_capacity(cells),
            ws: Workspace::new(model),
            dynamics_c: f64::NAN,
            an: vec![0.0; model.sine_terms],
            acc: vec![0.0; model.n_modes()],
            sys,
        }
    }
}

impl Flow for TrailingEdge<'_> {
    fn evaluate(&mut self, y: &State, out: &mut Split) -> Result<Rear, EvalError> {
        self.dynamics_c = f64::NAN;
        self.sys
            .evaluate_split(y.t, y.c, &y.a, &y.a_dot, &self.wake, &mut self.ws, out)?;
        self.dynamics_c = y.c;
        Ok(Rear::EDGE)
    }

    fn freeze(&mut self, p: &Point) {
        self.wake.push(p.y.t, p.sp.g1_open, p.sp.g2_open);
    }

    fn clear(&mut self) {
        self.wake.truncate(0);
    }

    fn last_cell(&self) -> Option<LastCell> {
        let (g, slope) = self.wake.last_node()?;
        Some(LastCell {
            g,
            slope: Some(slope),
        })
    }

    fn cells(&self) -> usize {
        self.wake.len()
    }

    fn into_wake(self) -> Option<Wake> {
        Some(self.wake)
    }

    fn separation(&self) -> Separation {
        Separation::TrailingEdge
    }

    fn towing_power_scaled(&mut self, p: &Point) -> f64 {
        let y = &p.y;
        // The towing entries are evaluated at ws.vals.c, which must hold this point's core
        // entries: re-evaluate them if another evaluation came in between.
        if self.dynamics_c.to_bits() != y.c.to_bits() {
            let table = &self.sys.model.table;
            table.eval_into(y.c, Part::Dynamics, &mut self.ws.vals);
            self.dynamics_c = y.c;
        }
        self.sys.towing_power_scaled(
            &mut self.ws,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            p.dv.as_slice(),
            p.tau,
            p.tb * p.sp.h,
        )
    }

    fn pressure_profile(&mut self, p: &Point, out: &mut [f64]) {
        let model = self.sys.model;
        let y = &p.y;
        model
            .table
            .eval_into(y.c, Part::Spectral, &mut self.ws.vals);
        self.dynamics_c = f64::NAN;
        for (o, d) in self.acc.iter_mut().zip(p.dv.iter()) {
            *o = d / p.tau;
        }
        model.pressure_grid.profile(
            &self.ws.vals,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            &self.acc,
            p.beta_h(),
            &mut self.an,
            out,
        );
    }

    fn bulk_energy(&mut self, y: &State) -> f64 {
        let model = self.sys.model;
        model
            .table
            .eval_into(y.c, Part::Spectral, &mut self.ws.vals);
        self.dynamics_c = f64::NAN;
        bulk_energy(
            &self.ws.vals,
            &self.wake,
            y.t,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            EnergyResolution::default(),
        )
    }
}

//! The trailing-edge law of \[P\] eqs. (9)-(13), model.md 2: the flow leaves the trailing edge
//! (Kutta at s = 0, d = 0), the wake is 0 < x < t with one piecewise-linear cell per accepted
//! step; it adds no event.

use super::{LastCell, Rear, RearLaw};
use crate::dynamics::{EvalError, Split, System, Workspace};
use crate::fluid::energy::{bulk_energy, EnergyResolution};
use crate::fluid::modal::Part;
use crate::fluid::wake::Wake;
use crate::params::Separation;
use crate::solver::point::Point;
use crate::solver::step::State;

/// The flow leaves the trailing edge: \[P\] eqs. (9)-(13), model.md 2.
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

impl RearLaw for TrailingEdge<'_> {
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
        self.wake.last_node().map(LastCell::of)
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

//! The Brillouin-Villat law (issue 13, model-bv.md): the flow leaves the plate at a free rear
//! point s = d, set by the linearised Brillouin-Villat condition P1 = 0 (BV3, BV6), or at the
//! trailing edge while P1(0) >= 0. One [`RearLaw`] like [`super::TrailingEdge`]: the stepper,
//! its error control, the events and the monitors are the loop's.
//!
//! At every evaluation (predictor and end point of each attempt, and every trial of an event's
//! root) the rear point is solved from the state by [`solve_rear`] (docs/separation.md 4.2):
//! the guess is the last accepted d moved on at its cell's speed 1 + d_dot, the first secant
//! slope the previous root's dP1/dd. The modal integrals on (d, c) come from the model's
//! [`crate::separation::table::PatchTable`] (built once per mode count), the wake is the
//! piecewise-linear cells of [`MovingWake`], whose ends move with the rear point x = t + d. The evaluation is
//! handed to the stepper as the trailing edge's [`Split`] on the patch (H, B, r0, I, J, M), so
//! that the exponential integrator's structural part is unchanged.
//!
//! Switching: TE -> BV where P1(0) < 0, BV -> TE where the root reaches d = 0 (inside the root
//! search). Rear reversal (BV10, BV11) is the law's event: its function is the margin
//! `REAR_MARGIN` less 1 + d_dot, the rear point's speed from its last accepted positions, and
//! the loop locates its sign change like its own events; where P1 >= 0 already at the lowest forward position
//! (the wake's end with 1 + d_dot = `REAR_MARGIN` on the open cell) the evaluation holds d
//! there, so that every trial of the landing is an evaluation (model-bv-retreat.md R4 starts
//! its retreat from that state).

mod brent;
mod errors;
mod loads;
pub mod root;
mod speed;
mod summary;

pub use summary::SeparationSummary;

use super::{LastCell, Rear, RearLaw};
use crate::dynamics::{EvalError, Split, System, Workspace};
use crate::fluid::pressure::PressureGrid;
use crate::fluid::wake::moving::MovingWake;
use crate::fluid::wake::Wake;
use crate::model::Model;
use crate::params::{Groups, Separation};
use crate::separation::stage::{BvRates, BvSystem, BvWorkspace};
use crate::separation::table::Part;
use crate::solver::point::Point;
use crate::solver::step::State;
use crate::termination::Termination;
use errors::{root_error, stage_error};
use root::{solve_rear, Guess, RearFailure, RearSearch};
use summary::Track;

/// The lowest admissible d lies this fraction of the step beyond the wake's end: the newest
/// panel has 1 + d_dot >= 1e-3 (model-bv.md BV10, the prototype's margin); below it the rear
/// point is reversing.
const REAR_MARGIN: f64 = 1e-3;
/// The highest admissible d lies this far short of c: the unphysical second root of P1 lies
/// within 1.7-3 % of l from c (the retired prototype of issue 13, docs/separation.md 4), the physical one far below.
const CONTACT_GAP: f64 = 1e-4;
/// |P1| accepted as zero: the issue asks for 1e-9 along the run. From the extrapolated guess
/// one or two secant steps with the last root's slope reach 1e-10 (measured, rigid paper case: 3.2
/// evaluations of the wake sums per separated root where 1e-12 takes 3.6).
const P1_TOL: f64 = 1e-10;

/// The shortest step (in t) the approach to a reversal asks for: d is within 1e-10/|dP1/dd|
/// (~1e-11) of its root, so a speed over 1e-5 carries ~1e-6 of noise.
const APPROACH_MIN: f64 = 1e-5;

/// What the last accepted point hands to the next root: its time, d, 1 + d_dot of its cell,
/// and whether it was at the trailing edge.
#[derive(Debug, Clone, Copy)]
struct Accepted {
    t: f64,
    d: f64,
    speed: f64,
    /// d_dot as the reversal function reported it there.
    rate: f64,
    attached: bool,
}

const START: Accepted = Accepted {
    t: 0.0,
    d: 0.0,
    speed: 1.0,
    rate: 0.0,
    attached: true,
};

/// The Brillouin-Villat variant: the system on the patch, the moving wake and the scratch.
pub struct BrillouinVillat<'m> {
    sys: BvSystem<'m>,
    /// The trailing edge's evaluation (and its scratch), which the law hands the loop while
    /// the flow leaves the trailing edge: the base model's arithmetic there, bit for bit.
    edge: System<'m>,
    edge_ws: Workspace,
    wake: MovingWake,
    ws: BvWorkspace,
    rates: BvRates,
    last: Accepted,
    /// (t, d) of the accepted point before `last` (the reversal function's parabola), and of
    /// the one before that (the approach bound).
    before: Option<(f64, f64)>,
    before2: Option<(f64, f64)>,
    /// dP1/dd of the last root (the next root's first secant slope).
    slope: Option<f64>,
    /// Evaluating a predictor: the extrapolated d, no root, where it is admissible.
    loose: bool,
    /// The predictor's root estimate d - P1/slope: the guess of the end point's root.
    refined: Option<f64>,
    /// The model's pressure grid in theta (the monitors' points).
    grid: &'m PressureGrid,
    /// Scratch: sine coefficients of the pressure, physical accelerations.
    an: Vec<f64>,
    acc: Vec<f64>,
    track: Track,
}

impl<'m> BrillouinVillat<'m> {
    /// The model for `groups` on `model` (its patch table built here if it is not yet), with
    /// room for `cells` wake cells.
    pub fn new(model: &'m Model, groups: Groups, cells: usize) -> Self {
        let sys = BvSystem::new(model.patch_table(), &model.modes, groups);
        let n = model.n_modes();
        Self {
            edge: System::new(model, groups),
            edge_ws: Workspace::new(model),
            ws: sys.workspace(),
            rates: BvRates::zeros(n),
            wake: MovingWake::with_capacity(cells),
            last: START,
            before: None,
            before2: None,
            slope: None,
            loose: false,
            refined: None,
            grid: &model.pressure_grid,
            an: vec![0.0; model.sine_terms],
            acc: vec![0.0; n],
            track: Track::new(),
            sys,
        }
    }

    /// The search of the rear point at the state y, from the frozen wake's end.
    fn search(&mut self, y: &State) -> (RearSearch, Option<Guess>) {
        let h = y.t - self.wake.end().1;
        let search = RearSearch {
            lo: self.lowest_forward(y).max(0.0),
            hi: y.c - CONTACT_GAP,
            step: 1e-2 * h,
            tol: 1e-14,
            ftol: P1_TOL,
        };
        let last = self.last;
        let refined = self.refined.take().filter(|_| !self.loose);
        let guess = (!last.attached).then_some(Guess {
            d: refined.unwrap_or(last.d + (y.t - last.t) * (last.speed - 1.0)),
            slope: self.slope,
        });
        (search, guess)
    }

    /// The evaluation at (y, d) into `self.rates` (and the core entries into `self.ws`).
    fn stage(&mut self, y: &State, d: f64) -> Result<(), EvalError> {
        let (sys, wake) = (&self.sys, &self.wake);
        sys.evaluate(
            y.t,
            y.c,
            d,
            &y.a,
            &y.a_dot,
            wake,
            &mut self.ws,
            &mut self.rates,
        )
        .map_err(|e| stage_error(e, d))
    }

    /// The base model's split evaluation on the patch, from the rates and core entries of the
    /// last stage.
    fn split(&self, y: &State, out: &mut Split) {
        let (v, r, g) = (&self.ws.vals, &self.rates.base, &self.sys.groups);
        (out.h, out.bracket, out.q) = (r.h, r.bracket, r.q);
        (out.g1_open, out.g2_open) = (r.g1_open, r.g2_open);
        out.wagner_residual = r.wagner_residual;
        out.r0.gemv(2.0, &v.n(), &y.a_dot, 0.0);
        out.r0.gemv(-1.0, &v.r(), &y.a, 1.0);
        out.r0[0] -= g.mu * g.kappa;
        crate::params::damp(&self.sys.damping, y.a_dot.as_slice(), out.r0.as_mut_slice());
        out.i.as_mut_slice().copy_from_slice(v.i());
        out.j.as_mut_slice().copy_from_slice(v.j());
        out.mass.copy_from(&v.added_mass());
        for k in 0..out.mass.nrows() {
            out.mass[(k, k)] += g.mu;
        }
    }

    /// A predictor's evaluation at the extrapolated rear point d (separated, admissible): its
    /// P1 is O(h^2), which enters the corrected step at O(h^3); the end point's root restores
    /// P1 = 0.
    fn at_guess(&mut self, y: &State, d: f64, out: &mut Split) -> Result<Rear, EvalError> {
        self.stage(y, d)?;
        self.split(y, out);
        self.refined = self.slope.map(|k| d - self.rates.p1 / k);
        Ok(self.rear(y, d, false, f64::NAN))
    }

    /// The lowest forward position of the rear point at the state y, unclamped at 0: the wake's
    /// end with 1 + d_dot = `REAR_MARGIN` on the open cell (BV10).
    fn lowest_forward(&self, y: &State) -> f64 {
        let (xi_end, t_end) = self.wake.end();
        xi_end - y.t + REAR_MARGIN * (y.t - t_end)
    }

    /// The rear point d of the last stage at the state y, with its reversal function
    /// `REAR_MARGIN` - (1 + d_dot): 1 + d_dot at y from the parabola through the last two
    /// accepted rear points and this one (the chord where only one is known), so that it tends
    /// to the accepted point's own speed as the step goes to 0 (the open cell's mean speed
    /// would jump there); at the trailing edge 1 + d_dot = 1.
    fn rear(&self, y: &State, d: f64, attached: bool, p1_edge: f64) -> Rear {
        let reversal = if attached {
            REAR_MARGIN - 1.0
        } else {
            REAR_MARGIN - 1.0 - self.rear_speed_slope(y.t, d)
        };
        Rear {
            d,
            attached,
            p1: self.rates.p1,
            p1_edge,
            speed: 1.0 / self.rates.open_beta,
            events: [reversal],
        }
    }

    /// Past a rear reversal (P1 >= 0 at the lowest forward position lo > 0): the stage held at
    /// d = lo (the open cell's mean speed is `REAR_MARGIN`), so that the landing's trials are
    /// evaluations. Its reversal function is at least P1(lo)/(k h) >= 0, the speed the root
    /// lacks (k = dP1/dd, h the open cell's time), so that a held point is past the event even
    /// where the parabola through an accelerating rear point says otherwise.
    fn held(&mut self, y: &State, lo: f64, out: &mut Split) -> Result<Rear, EvalError> {
        self.stage(y, lo)?;
        self.split(y, out);
        let r = self.rear(y, lo, false, f64::NAN);
        let h = y.t - self.wake.end().1;
        let lack = self.rates.p1 / (self.slope.unwrap_or(1.0) * h);
        Ok(Rear {
            events: [r.events[0].max(lack)],
            ..r
        })
    }

    /// The entries `part` at the patch of the point p into `self.ws.vals`.
    fn entries_at(&mut self, d: f64, c: f64, part: Part) {
        let ws = &mut self.ws;
        self.sys
            .table
            .eval_into(d, c, part, &mut ws.vals, &mut ws.scratch);
    }
}

impl RearLaw for BrillouinVillat<'_> {
    const EVENTS: &'static [Termination] = &[Termination::RearReversal];

    fn evaluate(&mut self, y: &State, out: &mut Split) -> Result<Rear, EvalError> {
        let (search, guess) = self.search(y);
        if let Some(g) = guess.filter(|g| self.loose && g.d > search.lo && g.d < search.hi) {
            return self.at_guess(y, g.d, out);
        }
        let found = {
            let (sys, wake, ws, rates) = (&self.sys, &self.wake, &mut self.ws, &mut self.rates);
            let p1 = |d: f64| {
                sys.evaluate(y.t, y.c, d, &y.a, &y.a_dot, wake, ws, rates)
                    .map(|()| rates.p1)
                    .map_err(|e| stage_error(e, d))
            };
            match solve_rear(p1, guess, search) {
                Err(RearFailure::Reversal { lo, .. }) => return self.held(y, lo, out),
                r => r.map_err(root_error)?,
            }
        };
        if found.last.to_bits() != found.d.to_bits() {
            self.stage(y, found.d)?;
        }
        self.slope = found.slope.or(self.slope);
        if found.attached {
            // d = 0: the trailing edge's evaluation on the same cells (u = t - xi there), so
            // that a run that never leaves the trailing edge is the base run.
            let (sys, wake) = (&self.edge, self.wake.cells());
            sys.evaluate_split(y.t, y.c, &y.a, &y.a_dot, wake, &mut self.edge_ws, out)?;
        } else {
            self.split(y, out);
        }
        let p1_edge = found.p1_edge.unwrap_or(f64::NAN);
        Ok(self.rear(y, found.d, found.attached, p1_edge))
    }

    fn freeze(&mut self, p: &Point) {
        let (t, r) = (p.y.t, p.rear);
        self.wake.push(t, r.d, p.sp.g1_open, p.sp.g2_open);
        self.before2 = self.before;
        self.before = (self.wake.len() > 1).then_some((self.last.t, self.last.d));
        self.last = Accepted {
            t,
            d: r.d,
            speed: r.speed,
            rate: REAR_MARGIN - 1.0 - r.events[0],
            attached: r.attached,
        };
    }

    fn clear(&mut self) {
        self.wake.truncate(0);
        self.track = Track::new();
        self.last = START;
        self.before = None;
        self.before2 = None;
        self.slope = None;
        self.refined = None;
    }

    fn last_cell(&self) -> Option<LastCell> {
        self.wake.last_node().map(LastCell::of)
    }

    fn cells(&self) -> usize {
        self.wake.len()
    }

    fn into_wake(self) -> Option<Wake> {
        None
    }

    fn take_panels(&mut self) -> Option<MovingWake> {
        Some(std::mem::take(&mut self.wake))
    }

    fn separation(&self) -> Separation {
        Separation::BrillouinVillat
    }

    fn predictor(&mut self, on: bool) {
        self.loose = on;
    }

    fn step_bound(&self, p: &Point) -> f64 {
        self.approach_bound(p)
    }

    fn observe(&mut self, p: &Point, force: f64) {
        self.track.observe(p, force);
    }

    fn summary(&self) -> Option<SeparationSummary> {
        Some(self.track.summary())
    }

    fn towing_power_scaled(&mut self, p: &Point) -> f64 {
        self.towing(p)
    }

    fn pressure_profile(&mut self, p: &Point, out: &mut [f64]) {
        self.pressure(p, out)
    }

    fn bulk_energy(&mut self, y: &State) -> f64 {
        self.energy(y)
    }
}

//! The rear-point law: where the flow leaves the plate at the rear of the wetted part d < s < c,
//! as one trait ([`RearLaw`]) under the one time loop of `solver`. The stepper knows the state
//! (t, c, a, a_dot) and what an evaluation returns ([`Split`]); where the rear point lies, which
//! wake it sheds, which modal table it reads and which events it adds are the law's.
//!
//! | Law | Rear point | Module |
//! |---|---|---|
//! | trailing edge (\[P\], model.md 2) | d = 0, Kutta at s = 0 | [`trailing_edge`] |
//! | Brillouin-Villat (model-bv.md, issue 13) | P1(d) = 0 (BV3, BV6), or d = 0 while P1(0) >= 0 | [`brillouin_villat`] |
//!
//! A law's events are sign changes of functions it writes into [`Rear::events`] at each
//! evaluation; the loop locates them like its own (`solver::locate`) and ends the run in the
//! class the law declares ([`RearLaw::EVENTS`]). A third law is a module here, a
//! [`Separation`] value and one line of [`solve_with`].

pub mod brillouin_villat;
pub mod trailing_edge;

pub use brillouin_villat::{BrillouinVillat, SeparationSummary};
pub use trailing_edge::TrailingEdge;

use crate::dynamics::{EvalError, Split, System};
use crate::fluid::wake::moving::MovingWake;
use crate::fluid::wake::Wake;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::{Groups, Separation};
use crate::solver::point::Point;
use crate::solver::step::State;
use crate::solver::{integrate, Record, Solution};
use crate::termination::Termination;

/// Slots for a law's own event functions in [`Rear::events`] (the Brillouin-Villat law uses one:
/// its rear reversal).
pub const LAW_EVENTS: usize = 1;

/// Integrates one impact with the rear-point law `separation` (the inputs taken as valid): the
/// registration of the laws.
pub fn solve_with(
    groups: Groups,
    separation: Separation,
    model: &Model,
    numerics: &Numerics,
    record: Record,
) -> Solution {
    let sys = System::new(model, groups);
    let cells = numerics.step_bound() + 2;
    match separation {
        Separation::TrailingEdge => {
            let law = TrailingEdge::new(System::new(model, groups), cells);
            integrate(sys, law, numerics, record)
        }
        Separation::BrillouinVillat => {
            let law = BrillouinVillat::new(model, groups, cells);
            integrate(sys, law, numerics, record)
        }
    }
}

/// The rear end of the wetted part at an evaluation: the rear point d (0 at the trailing edge)
/// and what the law found there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rear {
    /// d: the wetted part is d < s < c.
    pub d: f64,
    /// The flow leaves the trailing edge (d = 0 with P1(0) >= 0, or the trailing-edge law).
    pub attached: bool,
    /// The Brillouin-Villat coefficient P1 at d (NaN under the trailing-edge law).
    pub p1: f64,
    /// P1 at d = 0 where the root search evaluated it (the TE/BV decision), else NaN.
    pub p1_edge: f64,
    /// 1 + d_dot of the open cell [wake end, t + d] (1 at the trailing edge).
    pub speed: f64,
    /// The law's event functions, each an event where it changes from < 0 to >= 0 between
    /// accepted points (NaN: none).
    pub events: [f64; LAW_EVENTS],
}

impl Rear {
    /// The trailing edge: d = 0, no event.
    pub const EDGE: Rear = Rear {
        d: 0.0,
        attached: true,
        p1: f64::NAN,
        p1_edge: f64::NAN,
        speed: 1.0,
        events: [f64::NAN; LAW_EVENTS],
    };
}

/// One rear-point law: the evaluation on its wetted part, its wake, its events, and the loads
/// the monitors need.
pub trait RearLaw {
    /// The classes the law's event functions ([`Rear::events`], in order) end a run in.
    const EVENTS: &'static [Termination] = &[];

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
    /// The frozen wake of the trailing-edge law, handed over at the end of the run (None where
    /// the wake is the Brillouin-Villat panels).
    fn into_wake(self) -> Option<Wake>
    where
        Self: Sized;
    /// The Brillouin-Villat law's frozen moving wake, taken out at the end of the run (None for
    /// the trailing edge, whose wake is [`RearLaw::into_wake`]'s); the figures' energy series
    /// reads it.
    fn take_panels(&mut self) -> Option<MovingWake> {
        None
    }
    /// Which law this is.
    fn separation(&self) -> Separation;
    /// Whether the next evaluations are an attempt's predictor, whose rates only serve the
    /// corrector: a law with a rear-point root may then take the extrapolated rear point
    /// (docs/separation.md 4.2). The trailing edge has nothing to skip.
    fn predictor(&mut self, _on: bool) {}
    /// dt/ds times the towing power (model.md 2.11) at an evaluated point, finite at the
    /// wetting jump.
    fn towing_power_scaled(&mut self, p: &Point) -> f64;
    /// The pressure on the law's grid along the wetted part at an evaluated point with
    /// dt/ds > 0 (model.md 2.7) into `out`.
    fn pressure_profile(&mut self, p: &Point, out: &mut [f64]);
    /// The bulk kinetic energy of the flow at the state y (model.md 2.11), the wake frozen up
    /// to y.t.
    fn bulk_energy(&mut self, y: &State) -> f64;
    /// The longest next step (in the arc length s) from the accepted point p that the law's own
    /// events allow: an event function approaching zero is not to be stepped across
    /// (unbounded by default).
    fn step_bound(&self, _p: &Point) -> f64 {
        f64::INFINITY
    }
    /// Observes the accepted point p with hydrodynamic force `force` (the law's summary).
    fn observe(&mut self, _p: &Point, _force: f64) {}
    /// What the run reports of its rear point (None at the trailing edge).
    fn summary(&self) -> Option<SeparationSummary> {
        None
    }
}

/// The newest frozen wake cell as the wake-resolution indicator sees it (both laws' wakes are
/// the piecewise-linear cells of `fluid::wake`).
#[derive(Debug, Clone, Copy)]
pub struct LastCell {
    /// The node values at its end (g1, g2; g1, g3 behind a moving rear point).
    pub g: (f64, f64),
    /// Their slopes on it.
    pub slope: (f64, f64),
}

impl LastCell {
    /// From a wake's newest node and the slopes of its cell (`Wake::last_node`).
    pub fn of((g, slope): ((f64, f64), (f64, f64))) -> Self {
        Self { g, slope }
    }
}

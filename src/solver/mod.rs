//! The time loop of one impact (docs/numerics.md): an exponential predictor-corrector with
//! error control in the arc length of the spray-root path, alternating with the integral
//! equations (9)-(10) for the wake as \[P\] section 3 does, from the self-similar start (model.md
//! 2.10) to the event that ends the run, located so that the last step lands on it.
//!
//! The loop owner `Run` does set-up, the first point, steps (attempt, reject or accept, or
//! land on an event) and the finish; the algorithm lives in the submodules:
//! - [`start`]: the initial state and the self-similar first point;
//! - [`point`]: an evaluated point and the independent variable;
//! - `crate::rear`: the rear-point law behind each evaluation ([`RearLaw`]), its events;
//! - [`oscillator`], [`step`]: the exponential predictor-corrector;
//! - [`control`]: the error norm and the step size;
//! - [`events`], `locate`: every way a run ends ([`Ending`], [`Failure`]) and the landing;
//! - [`monitors`]: peak force, minimum pressure, curvature, Wagner residual, energy work;
//! - [`history`]: what a run records ([`Record`], [`History`]).
//!
//! Nothing in the loop allocates (every buffer is reserved up front), prints or evaluates a
//! mode.

#![deny(clippy::float_cmp)]

mod adams;
pub mod control;
mod entry;
pub mod events;
pub mod history;
mod locate;
pub mod monitors;
pub mod oscillator;
pub mod point;
mod retry;
pub mod solution;
pub mod start;
pub mod step;

pub use crate::rear::{solve_with, SeparationSummary};
pub(crate) use entry::integrate;
pub use entry::solve;
pub use events::{Ending, Failure, FailureKind, Stage};
pub use history::{History, Record};
pub use monitors::{EnergyBudget, Extremum, Peak};
pub use solution::Solution;

use crate::dynamics::EvalError;
use crate::dynamics::System;
use crate::numerics::Numerics;

use crate::rear::RearLaw;
use control::Control;
use events::N_EVENTS;
use history::Energies;
use monitors::{Monitors, Work};
use point::{Point, Variable};
use step::{Integrator, State};

/// Most steps whose record is reserved up front; a fixed-step study beyond it (dt below
/// t_max / 1e6) lets the record grow.
const RESERVE_MAX: usize = 1 << 20;
/// Attempts in a row that may fail or be rejected before the run is declared `failed` (a
/// step that error control cannot make: the state is noise at this tolerance; CVODE stops at
/// 7 error-test failures of one step, this allows shrinking by 4^20 from a fixed step).
const REJECTIONS: usize = 20;

/// A run in progress: the plate, the flow, the integrator and its control, the last three
/// accepted points, the attempt's predictor and end point, the monitors and the record.
struct Run<'m, F: RearLaw> {
    sys: System<'m>,
    flow: F,
    numerics: &'m Numerics,
    record: Record,
    var: Variable,
    int: Integrator,
    control: Control,
    lambda: f64,
    y0: State,
    plate_initial: f64,
    p: Point,
    prev: Point,
    /// The point before `prev`: third order from the third step (the first two reach t = 0).
    prev2: Point,
    st: Point,
    nx: Point,
    /// Whether `nx` is evaluated.
    nx_ok: bool,
    /// The next step and the last two, in s.
    sigma: f64,
    sigma_prev: f64,
    sigma_prev2: f64,
    monitors: Monitors,
    work: Work,
    history: Option<History>,
    steps: usize,
    rejected: usize,
    evaluations: usize,
    /// Attempts rejected since the last accepted step.
    streak: usize,
    /// The error of the last failed evaluation of the attempt (the rear point's, issue 13).
    last_error: Option<EvalError>,
}

impl<'m, F: RearLaw> Run<'m, F> {
    /// Set-up: every buffer sized for the whole run; nothing evaluated yet.
    fn new(sys: System<'m>, flow: F, numerics: &'m Numerics, record: Record) -> Self {
        let model = sys.model;
        let n = model.n_modes();
        let lambda: Vec<f64> = (0..n).map(|k| model.modes.lambda(k)).collect();
        let fixed = numerics.dt.is_some();
        let control = Control::new(numerics.tolerance, fixed, &lambda, &sys.groups);
        let var = Variable::ArcLength;
        let y0 = start::initial_state(&sys.groups, n);
        let reserve = numerics.step_bound().min(RESERVE_MAX) + 2;
        Self {
            int: Integrator::new(&sys.stiffness)
                .decomposed_to(entry::decomposition_accuracy(numerics)),
            plate_initial: sys.plate_energy(&y0.a, &y0.a_dot),
            history: (record == Record::Full).then(|| History::with_capacity(n, reserve)),
            monitors: Monitors::new(model),
            flow,
            numerics,
            record,
            var,
            control,
            lambda: f64::NAN,
            y0,
            p: Point::new(n),
            prev: Point::new(n),
            prev2: Point::new(n),
            st: Point::new(n),
            nx: Point::new(n),
            nx_ok: false,
            sigma: 0.0,
            sigma_prev: 0.0,
            sigma_prev2: 0.0,
            work: Work::default(),
            steps: 0,
            rejected: 0,
            evaluations: 0,
            streak: 0,
            last_error: None,
            sys,
        }
    }

    /// The start: the self-similar first point at t_1 (its cell frozen), the point at t = 0
    /// behind it, the first decomposition, the monitors and the work integrals; the first step
    /// is the start segment's length. A failure here ends the run.
    fn begin(&mut self) -> Option<Ending> {
        let ss = start::self_similar(&self.sys.groups);
        self.lambda = ss.as_ref().map_or(f64::NAN, |s| s.lambda);
        let energies = self.energies(self.plate_initial);
        if let Some(h) = self.history.as_mut() {
            h.push_initial(&self.y0, self.lambda, self.sys.groups.kappa, energies);
        }
        let ss = match ss {
            Ok(ss) => ss,
            Err(e) => return Some(e),
        };
        let (g, k) = (&self.sys.groups, &self.sys.stiffness);
        let (t_max, var) = (self.numerics.t_max, self.var);
        let first = start::first_point(
            &mut self.flow,
            &self.y0,
            &ss,
            g,
            k,
            &self.control,
            t_max,
            var,
            &mut self.p,
        );
        self.evaluations += 1;
        if let Err(e) = first {
            return Some(e);
        }
        start::origin_point(&self.y0, ss.lambda, g, var, &mut self.prev);
        if !self.int.start(&self.p) {
            let kind = FailureKind::Evaluation {
                stage: Stage::Start,
                error: crate::dynamics::EvalError::MassNotPositive,
            };
            return Some(Ending::failed(kind, self.p.y.t, self.p.y.c));
        }
        self.control.begin(&self.p);
        let t1 = self.p.y.t;
        self.sigma_prev = t1 / (0.5 * (self.prev.tau + self.p.tau));
        self.sigma = t1 / self.p.tau;
        let powers = self.powers_at_p();
        self.work = Work::start(t1, self.p.tau, powers, self.sigma_prev);
        self.steps = 1;
        self.observe();
        // t_1 <= t_max / 2 unless c_1 = 1e-6 needs more (`Numerics::T_MAX_RANGE` keeps it
        // below): a time limit the first point already passed ends the run there.
        (t1 >= t_max).then(|| Ending::regime(crate::termination::Termination::TimeLimit, t1))
    }

    /// One step: an attempt of length sigma, rejected, accepted, or landed on an event;
    /// `Some` when the run ends.
    fn step(&mut self) -> Option<Ending> {
        if let Some(e) = self.step_guard() {
            return Some(e);
        }
        let sigma = self.sigma;
        let Ok(err) = self.attempt(sigma) else {
            return self.retry(0.25);
        };
        if err > 1.0 {
            return self.retry_after(err);
        }
        let err = self.end_point(err);
        if err > 1.0 {
            return self.retry_after(err);
        }
        let (g0, g1) = (self.event_values(&self.p, true), self.event_values_nx());
        if events::earliest(&g0, &g1).is_some() {
            return Some(self.land(g0, g1, sigma));
        }
        if !self.nx_ok {
            return self.retry(0.25);
        }
        let next = self
            .control
            .grown(sigma, err, self.int.exponent(), self.numerics.dt, &self.nx);
        self.accept(sigma, next)
    }

    /// The attempt from p: predictor, its evaluation, corrector; the error norm (with a fixed
    /// step, against the guard tolerance [`control::FIXED_GUARD`]). `Err` if the attempt could
    /// not be made or the predictor not evaluated.
    fn attempt(&mut self, sigma: f64) -> Result<f64, ()> {
        self.nx_ok = false;
        self.last_error = None;
        let (p, prev) = (&self.p, &self.prev);
        let pmm = (self.steps >= 3).then_some((&self.prev2, self.sigma_prev2));
        self.int
            .predict(p, prev, pmm, sigma, self.sigma_prev, &mut self.st)
            .map_err(|_| ())?;
        self.evaluations += 1;
        let k = &self.sys.stiffness;
        self.flow.predictor(true);
        let r = self.st.evaluate(&mut self.flow, k, self.var);
        self.flow.predictor(false);
        r.map_err(|e| self.last_error = Some(e))?;
        self.int.correct(&self.p, &self.st, sigma, &mut self.nx);
        let err = self.control.state_error(&self.int, &self.st, &self.nx);
        Ok(self.control.guarded(err))
    }

    /// Evaluates the attempt's end point; `err` raised by the errors of the force, of dc/ds
    /// and of the wake's resolution (with a fixed step, against the guard tolerance).
    fn end_point(&mut self, err: f64) -> f64 {
        self.evaluate_nx();
        if !self.nx_ok {
            return err;
        }
        let (last, (nx, p)) = (self.flow.last_cell(), (&self.nx, &self.p));
        let cell = nx.y.t + nx.rear.d - (p.y.t + p.rear.d);
        err.max(self.control.end_error(&self.int, &self.st, nx, last, cell))
    }

    /// Evaluates the attempt's end point nx.
    fn evaluate_nx(&mut self) {
        self.evaluations += 1;
        let k = &self.sys.stiffness;
        let r = self.nx.evaluate(&mut self.flow, k, self.var);
        self.nx_ok = r.is_ok();
        self.last_error = r.err().or(self.last_error.take());
    }

    /// Accepts the attempt's end point: its wake cell frozen, the work integrals, the points
    /// moved on, the monitors and the record, the energy guard, the next step.
    fn accept(&mut self, sigma: f64, next: f64) -> Option<Ending> {
        self.advance_to_nx(sigma);
        self.observe();
        let e_p = self.sys.plate_energy(&self.p.y.a, &self.p.y.a_dot);
        let supplied = self.plate_initial + self.work.towing;
        if let Some(e) = events::instability(e_p, supplied, &self.p) {
            return Some(e);
        }
        let bound = self.flow.step_bound(&self.p);
        self.sigma = self.control.limited(next, &self.p).min(bound);
        let cell = self.p.y.t + self.p.rear.d - (self.prev.y.t + self.prev.rear.d);
        self.control.observe(&self.p, self.flow.last_cell(), cell);
        None
    }

    /// nx becomes the accepted point p (p the previous one): decomposition kept, cell frozen,
    /// work integrated over the step sigma.
    fn advance_to_nx(&mut self, sigma: f64) {
        self.streak = 0;
        self.int.accept();
        self.flow.freeze(&self.nx);
        self.steps += 1;
        let powers = (
            self.flow.towing_power_scaled(&self.nx),
            self.nx.jet_power_scaled(),
            self.dissipation_scaled(&self.nx),
        );
        self.work.advance(sigma, powers);
        std::mem::swap(&mut self.prev2, &mut self.prev);
        std::mem::swap(&mut self.prev, &mut self.p);
        std::mem::swap(&mut self.p, &mut self.nx);
        self.sigma_prev2 = self.sigma_prev;
        self.sigma_prev = sigma;
    }

    /// The monitors and the record at the accepted point p.
    fn observe(&mut self) {
        let model = self.sys.model;
        let g = self.sys.groups;
        self.monitors.observe(&self.p, &g, model, &mut self.flow);
        self.flow.observe(&self.p, self.p.force(&g));
        self.record_p();
    }

    /// Records the point p (with `Record::Full`).
    fn record_p(&mut self) {
        if self.history.is_none() {
            return;
        }
        let e_p = self.sys.plate_energy(&self.p.y.a, &self.p.y.a_dot);
        let e = self.energies(e_p);
        let force = self.p.force(&self.sys.groups);
        let cells = self.flow.cells();
        if let Some(h) = self.history.as_mut() {
            h.push(&self.p, force, e, cells);
        }
    }

    fn energies(&self, plate: f64) -> Energies {
        Energies {
            plate,
            towing: self.work.towing,
            jet: self.work.jet,
            dissipated: self.work.dissipated,
        }
    }

    /// The scaled towing, jet and damping powers at p.
    fn powers_at_p(&mut self) -> (f64, f64, f64) {
        (
            self.flow.towing_power_scaled(&self.p),
            self.p.jet_power_scaled(),
            self.dissipation_scaled(&self.p),
        )
    }

    /// tau times the power the structural damping takes from the plate at q (0 undamped).
    fn dissipation_scaled(&self, q: &Point) -> f64 {
        q.tau * crate::params::dissipation(&self.sys.damping, q.y.a_dot.as_slice())
    }

    fn event_values(&self, q: &Point, evaluated: bool) -> [f64; N_EVENTS] {
        events::functions(q, evaluated, self.numerics.t_max, self.control.c_max)
    }

    fn event_values_nx(&self) -> [f64; N_EVENTS] {
        self.event_values(&self.nx, self.nx_ok)
    }
}

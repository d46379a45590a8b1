//! The time loop: modified Euler (Heun) on a preallocated workspace, alternating with the
//! integral equations (9)-(10) for the wake, as [P] section 3; model.md 3.2.
//!
//! Each step: evaluate at t_n (already known), predict y* = y_n + h f_n, evaluate at t_n + h with
//! a provisional wake cell, correct y_{n+1} = y_n + h (f_n + f*)/2, re-solve the cell with the
//! corrected state and freeze it. The start is the self-similar solution (model.md 2.10).
//! Events are found by sign changes between steps with the time interpolated linearly.
//! Nothing in the loop allocates (vectors are reserved up front), prints or evaluates a mode.
//!
//! - [`start`]: the initial state and the self-similar first step;
//! - [`step`]: step size, predictor, corrector;
//! - [`events`]: every way a run ends ([`Ending`], [`Failure`]);
//! - [`monitors`]: peak force, minimum pressure, curvature, Wagner residual, energy work;
//! - [`history`]: what a run records ([`Record`], [`History`]).

#![deny(clippy::float_cmp)]

pub mod events;
pub mod history;
pub mod monitors;
pub mod start;
pub mod step;

pub use events::{Ending, Failure, FailureKind, Stage};
pub use history::{History, Record};
pub use monitors::{EnergyBudget, Extremum, Peak};

use crate::dynamics::{Rates, System, Workspace};
use crate::error::InputError;
use crate::fluid::energy::{bulk_energy, EnergyResolution};
use crate::fluid::modal::Part;
use crate::fluid::wake::Wake;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::{Case, Groups};
use crate::termination::Termination;
use history::Energies;
use monitors::{Monitors, Work};
use step::State;

/// The result of one run, nondimensional (see [`crate::params::Scales`]).
#[derive(Debug, Clone)]
pub struct Solution {
    pub termination: Termination,
    /// For `failed`: what failed and when.
    pub failure: Option<Failure>,
    pub t_end: f64,
    /// Nominal time step used.
    pub dt: f64,
    pub steps: usize,
    /// c_dot at t = 0, the self-similar lambda.
    pub c_dot_initial: f64,
    pub peak: Peak,
    /// Lowest pressure on the wetted part over the run.
    pub min_pressure: Extremum,
    /// Largest |zeta_ss| along the plate over the run (bending).
    pub max_curvature: Extremum,
    pub energy: EnergyBudget,
    /// Largest |residual of (11)| over the run.
    pub wagner_residual_max: f64,
    pub history: Option<History>,
    /// The frozen wake up to the end (Record::Full).
    pub wake: Option<Wake>,
}

/// Validates the case and the numerics, builds the model and integrates one impact: the
/// one-call entry point of the library.
///
/// ```
/// use plate_impact::{simulate, Case, Numerics, Record, Termination};
/// let rigid = Case { modes: 2, ..Case::paper() };
/// let s = simulate(&rigid, &Numerics::default(), Record::Regime).unwrap();
/// assert_eq!(s.termination, Termination::FullyWetted);
/// let kn = rigid.scales().force_n_per_m / 1e3;
/// assert!((s.peak.force * kn - 217.7).abs() < 0.1); // model.md 4.2
///
/// let bad = Case { alpha_deg: 45.0, ..Case::paper() };
/// let e = simulate(&bad, &Numerics::default(), Record::Regime).unwrap_err();
/// assert_eq!(e.field, "alpha_deg");
/// ```
pub fn simulate(case: &Case, numerics: &Numerics, record: Record) -> Result<Solution, InputError> {
    let model = crate::analysis::prepare(case, numerics)?;
    Ok(solve(case.groups(), &model, numerics, record))
}

/// Integrates one impact from first touch to termination. The inputs are taken as valid (see
/// [`simulate`] for the validating entry point).
pub fn solve(groups: Groups, model: &Model, numerics: &Numerics, record: Record) -> Solution {
    let mut run = Run::new(groups, model, numerics, record);
    let ending = match run.begin() {
        Some(ending) => ending,
        None => loop {
            if let Some(ending) = run.step() {
                break ending;
            }
        },
    };
    run.finish(ending)
}

/// A run in progress: the system, the accepted state y with its rates f, the stages of the
/// next step (y*, f*) and (y_new, f_new), the frozen wake, the monitors and the record.
struct Run<'m> {
    sys: System<'m>,
    numerics: &'m Numerics,
    record: Record,
    /// Nominal time step.
    dt: f64,
    lambda: f64,
    wake: Wake,
    ws: Workspace,
    history: Option<History>,
    plate_initial: f64,
    y: State,
    f: Rates,
    y_star: State,
    f_star: Rates,
    y_new: State,
    f_new: Rates,
    monitors: Monitors,
    work: Work,
    steps: usize,
}

impl<'m> Run<'m> {
    /// Set-up: buffers sized for the whole run, the state at t = 0 recorded, and the state after
    /// the self-similar stage at t_1 = dt (not yet evaluated).
    fn new(groups: Groups, model: &'m Model, numerics: &'m Numerics, record: Record) -> Self {
        let sys = System::new(model, groups);
        let n = model.n_modes();
        let dt = numerics.step(crate::plate::modes::max_dry_frequency(
            n,
            groups.mu,
            groups.gamma,
        ));
        let lambda = start::self_similar(&groups).lambda;
        let cap = ((numerics.t_max / dt).ceil() as usize + 64).min(numerics.max_steps + 2);
        let y0 = start::initial_state(&groups, n);
        let plate_initial = sys.plate_energy(&y0.a, &y0.a_dot);
        let mut history = (record == Record::Full).then(|| History::with_capacity(n, cap + 2));
        if let Some(h) = history.as_mut() {
            let e = Energies {
                plate: plate_initial,
                towing: 0.0,
                jet: 0.0,
            };
            h.push(&y0, &start::initial_rates(lambda, &groups, n), e, 0);
        }
        let y = start::self_similar_step(&y0, lambda, &groups, dt.min(numerics.t_max));
        Self {
            numerics,
            record,
            dt,
            lambda,
            wake: Wake::with_capacity(cap),
            ws: Workspace::new(model),
            history,
            plate_initial,
            y_star: y.clone(),
            y_new: y.clone(),
            y,
            f: Rates::zeros(n),
            f_star: Rates::zeros(n),
            f_new: Rates::zeros(n),
            monitors: Monitors::new(model, lambda),
            work: Work::default(),
            steps: 1,
            sys,
        }
    }

    /// The first evaluation, at t_1: freezes the first wake cell and starts the monitors and
    /// the work integrals. A failure here ends the run (t_end stays t_max).
    fn begin(&mut self) -> Option<Ending> {
        let t_max = self.numerics.t_max;
        let ending = if !self.lambda.is_finite() {
            Some(Ending::failed_at(
                FailureKind::NoSelfSimilarRoot,
                0.0,
                0.0,
                t_max,
            ))
        } else {
            step::evaluate_at(&self.sys, &self.y, &self.wake, &mut self.ws, &mut self.f)
                .err()
                .map(|error| {
                    let kind = FailureKind::Evaluation {
                        stage: Stage::Start,
                        error,
                    };
                    Ending::failed(kind, &self.y, t_max)
                })
        };
        self.wake.push(self.y.t, self.f.g1_open, self.f.g2_open);
        let p_tow = self
            .sys
            .towing_power(&self.ws, &self.y.a, &self.y.a_dot, &self.f);
        self.work = Work::start(self.y.t, p_tow, Work::jet_power(&self.f));
        if ending.is_none() {
            let model = self.sys.model;
            self.monitors.observe(model, &self.y, &self.f, &mut self.ws);
            self.record_accepted();
        }
        ending
    }

    /// One step: guards, predictor, corrector, events; `None` if the run goes on.
    fn step(&mut self) -> Option<Ending> {
        let (numerics, y) = (self.numerics, &self.y);
        if let Some(e) = events::time_limit(numerics, y) {
            return Some(e);
        }
        let h = step::step_size(numerics, self.dt, y, &self.f);
        if let Some(e) = events::step_guard(numerics, self.steps, h, self.dt, y) {
            return Some(e);
        }
        step::predict(&self.y, &self.f, h, &mut self.y_star);
        let star = step::evaluate_at(
            &self.sys,
            &self.y_star,
            &self.wake,
            &mut self.ws,
            &mut self.f_star,
        );
        if let Err(error) = star {
            let kind = FailureKind::Evaluation {
                stage: Stage::Predictor,
                error,
            };
            return Some(Ending::failed(kind, &self.y_star, self.y.t));
        }
        if let Some(e) = events::predictor_jump(&self.y, &self.f, &self.y_star, &self.f_star, h) {
            return Some(e);
        }
        step::correct(
            &self.y,
            &self.f,
            &self.y_star,
            &self.f_star,
            h,
            &mut self.y_new,
        );
        let c_hi = self.sys.model.table.c_hi;
        let (y, y_new, f_star) = (&self.y, &self.y_new, &self.f_star);
        if let Some(e) = events::corrected_length(numerics, c_hi, y, y_new, f_star, h) {
            return Some(e);
        }
        self.freeze_corrected(h)
    }

    /// Evaluates the corrected state, freezes its wake cell and either ends the run on an event
    /// within the step or accepts the step.
    fn freeze_corrected(&mut self, h: f64) -> Option<Ending> {
        let wake_before = self.wake.len();
        let new = step::evaluate_at(
            &self.sys,
            &self.y_new,
            &self.wake,
            &mut self.ws,
            &mut self.f_new,
        );
        if let Err(error) = new {
            let kind = FailureKind::Evaluation {
                stage: Stage::Corrector,
                error,
            };
            return Some(Ending::failed(kind, &self.y_new, self.y.t));
        }
        self.wake
            .push(self.y_new.t, self.f_new.g1_open, self.f_new.g2_open);
        self.steps += 1;
        let event = events::first_event(self.numerics, &self.y, &self.f, &self.y_new, &self.f_new);
        match event {
            Some((class, x)) => Some(self.end_within_step(class, x, h, wake_before)),
            None => self.accept(h),
        }
    }

    /// The run ends at fraction x of the step: the wake is cut back to the accepted state, and
    /// the history gains the interpolated end point (not for a wetting jump, where c_dot and
    /// the force are singular within the step and a straight line through them means nothing).
    fn end_within_step(
        &mut self,
        class: Termination,
        x: f64,
        h: f64,
        wake_before: usize,
    ) -> Ending {
        let t_end = self.y.t + x * h;
        self.wake.truncate(wake_before);
        if let Some(hs) = self.history.as_mut() {
            if class != Termination::WettingJump {
                hs.push_interpolated(
                    t_end,
                    x,
                    (&self.y, &self.f),
                    (&self.y_new, &self.f_new),
                    self.work.towing,
                    self.work.jet,
                    wake_before,
                    self.plate_initial,
                );
            }
        }
        Ending::regime(class, t_end)
    }

    /// Accepts the corrected state: work integrals, monitors, record, and the energy guard.
    fn accept(&mut self, h: f64) -> Option<Ending> {
        let p_tow = self
            .sys
            .towing_power(&self.ws, &self.y_new.a, &self.y_new.a_dot, &self.f_new);
        self.work.advance(h, p_tow, Work::jet_power(&self.f_new));
        std::mem::swap(&mut self.y, &mut self.y_new);
        self.f.copy_from(&self.f_new);
        let model = self.sys.model;
        self.monitors.observe(model, &self.y, &self.f, &mut self.ws);
        let e_p = self.record_accepted();
        events::instability(e_p, self.plate_initial + self.work.towing, &self.y)
    }

    /// Records the accepted state (with `Record::Full`); returns its plate energy.
    fn record_accepted(&mut self) -> f64 {
        let e_p = self.sys.plate_energy(&self.y.a, &self.y.a_dot);
        if let Some(h) = self.history.as_mut() {
            let e = Energies {
                plate: e_p,
                towing: self.work.towing,
                jet: self.work.jet,
            };
            h.push(&self.y, &self.f, e, self.wake.len());
        }
        e_p
    }

    /// The solution: the energy budget at the last state within the regime (y, with the wake
    /// frozen up to y.t) and the monitors' values.
    fn finish(mut self, ending: Ending) -> Solution {
        let plate_final = self.sys.plate_energy(&self.y.a, &self.y.a_dot);
        let fluid = self.bulk_fluid_energy(ending.class);
        let energy = EnergyBudget::new(self.y.t, self.plate_initial, self.work, fluid, plate_final);
        Solution {
            termination: ending.class,
            failure: ending.failure,
            t_end: ending.t_end,
            dt: self.dt,
            steps: self.steps,
            c_dot_initial: self.lambda,
            peak: self.monitors.peak.peak(),
            min_pressure: self.monitors.min_pressure(),
            max_curvature: self.monitors.max_curvature,
            energy,
            wagner_residual_max: self.monitors.wagner_residual_max,
            history: self.history,
            wake: (self.record == Record::Full).then_some(self.wake),
        }
    }

    /// E_f at the last accepted state (model.md 2.11), unless only the regime is wanted or
    /// there is no flow to measure (NaN then).
    fn bulk_fluid_energy(&mut self, class: Termination) -> f64 {
        let y = &self.y;
        let wanted = self.record != Record::Regime && class != Termination::Failed;
        if !(wanted && y.c > 0.0) {
            return f64::NAN;
        }
        let model = self.sys.model;
        model
            .table
            .eval_into(y.c, Part::Spectral, &mut self.ws.vals);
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

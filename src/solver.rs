//! The time loop: modified Euler (Heun) on a preallocated workspace, alternating with the
//! integral equations (9)-(10) for the wake, as [P] section 3; model.md 3.2.
//!
//! Each step: evaluate at t_n (already known), predict y* = y_n + h f_n, evaluate at t_n + h with
//! a provisional wake cell, correct y_{n+1} = y_n + h (f_n + f*)/2, re-solve the cell with the
//! corrected state and freeze it. The start is the self-similar solution (model.md 2.10).
//! Events are found by sign changes between steps with the time interpolated linearly.
//! Nothing in the loop allocates (vectors are reserved up front), prints or evaluates a mode.

use crate::dynamics::{Rates, System, Workspace};
use crate::fluid::energy::{bulk_energy, EnergyResolution};
use crate::fluid::modal::Part;
use crate::fluid::self_similar::SelfSimilar;
use crate::fluid::wake::Wake;
use crate::model::Model;
use crate::numerics::Numerics;
use crate::params::Groups;
use crate::termination::Termination;
use nalgebra::DVector;
use serde::Serialize;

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

/// The largest force and when it happened (force in units alpha rho U^2 L).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Peak {
    pub force: f64,
    pub t: f64,
    pub c: f64,
}

/// An extremum over the run: value, time and plate coordinate s.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Extremum {
    pub value: f64,
    pub t: f64,
    pub s: f64,
}

/// Energy budget (model.md 2.11), units rho alpha^2 U^2 L^2, at time `t`. The residual is
/// |(plate_initial + towing) - (jet + fluid + plate_final)| / (plate_initial + towing).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct EnergyBudget {
    /// Time at which the budget is evaluated (the last step within the regime).
    pub t: f64,
    pub plate_initial: f64,
    pub towing: f64,
    pub jet: f64,
    pub fluid: f64,
    pub plate_final: f64,
    pub residual_rel: f64,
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

impl History {
    fn with_capacity(n_modes: usize, cap: usize) -> Self {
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
}

/// The result of one run, nondimensional (see [`crate::params::Scales`]).
#[derive(Debug, Clone)]
pub struct Solution {
    pub termination: Termination,
    /// For `failed`: what failed and when.
    pub failure: Option<String>,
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

/// Tracks the discrete force maximum and refines it with a parabola through its neighbours.
#[derive(Debug, Clone, Copy, Default)]
struct PeakTracker {
    best: (f64, f64, f64, f64), // t, F, c, c_dot
    before: Option<(f64, f64)>,
    after: Option<(f64, f64)>,
    last: (f64, f64),
    best_is_last: bool,
}

impl PeakTracker {
    fn sample(&mut self, t: f64, f: f64, c: f64, c_dot: f64) {
        if f > self.best.1 {
            self.before = Some(self.last);
            self.after = None;
            self.best = (t, f, c, c_dot);
            self.best_is_last = true;
        } else if self.best_is_last {
            self.after = Some((t, f));
            self.best_is_last = false;
        }
        self.last = (t, f);
    }

    fn peak(&self) -> Peak {
        let (t1, f1, c1, cd1) = self.best;
        let mut p = Peak {
            force: f1,
            t: t1,
            c: c1,
        };
        if let (Some((t0, f0)), Some((t2, f2))) = (self.before, self.after) {
            // Vertex of the parabola through the three points.
            let d = (t0 - t1) * (t0 - t2) * (t1 - t2);
            let a = (t2 * (f1 - f0) + t1 * (f0 - f2) + t0 * (f2 - f1)) / d;
            let b = (t2 * t2 * (f0 - f1) + t1 * t1 * (f2 - f0) + t0 * t0 * (f1 - f2)) / d;
            if a < 0.0 && d != 0.0 {
                let tv = (-b / (2.0 * a)).clamp(t0, t2);
                let l0 = (tv - t1) * (tv - t2) / ((t0 - t1) * (t0 - t2));
                let l1 = (tv - t0) * (tv - t2) / ((t1 - t0) * (t1 - t2));
                let l2 = (tv - t0) * (tv - t1) / ((t2 - t0) * (t2 - t1));
                p.force = f0 * l0 + f1 * l1 + f2 * l2;
                p.t = tv;
                p.c = c1 + cd1 * (tv - t1);
            }
        }
        p
    }
}

/// The state y = (c, a, a_dot) at time t.
#[derive(Debug, Clone)]
struct State {
    t: f64,
    c: f64,
    a: DVector<f64>,
    a_dot: DVector<f64>,
}

/// Where the bracket of model.md 2.6 vanishes, from two states near it: the bracket is nearly
/// linear in c there, so 1/(1 + c_dot) = -bracket/H falls linearly in c to zero at c*.
fn wetting_point(c0: f64, s0: f64, c1: f64, s1: f64) -> f64 {
    let (r0, r1) = (1.0 / s0, 1.0 / s1);
    if r0 > r1 && c1 > c0 {
        c1 + r1 * (c1 - c0) / (r0 - r1)
    } else {
        c1
    }
}

/// First event in a step from (y_n, f_n) to (y_{n+1}, f_{n+1}): class and fraction of the step.
fn first_event(
    numerics: &Numerics,
    y0: &State,
    f0: &Rates,
    y1: &State,
    f1: &Rates,
) -> Option<(Termination, f64)> {
    let frac = |e0: f64, e1: f64| (e0 / (e0 - e1)).clamp(0.0, 1.0);
    // The bracket of model.md 2.6 fell through zero within the step: c_dot went through
    // infinity, and whatever else the corrected state shows was computed from that singular
    // c_dot, so this takes precedence (a sign change of 1 + c_dot here is not a reversal).
    if f0.bracket > 0.0 && f1.bracket <= 0.0 {
        return Some((Termination::WettingJump, frac(f0.bracket, f1.bracket)));
    }
    let mut best: Option<(Termination, f64)> = None;
    let mut consider = |t: Termination, x: f64| {
        if best.is_none_or(|(_, b)| x < b) {
            best = Some((t, x));
        }
    };
    if y1.c >= 1.0 {
        consider(Termination::FullyWetted, frac(y0.c - 1.0, y1.c - 1.0));
    }
    if y1.a[1] <= 0.0 {
        consider(Termination::ZeroAngle, frac(y0.a[1], y1.a[1]));
    }
    let (s0, s1) = (1.0 + f0.c_dot, 1.0 + f1.c_dot);
    if s1 <= 0.0 {
        consider(Termination::ContactReversal, frac(s0, s1));
    }
    // The contact point runs away: a wetting jump if the bracket's zero c* lies on the plate;
    // if c* >= 1 the run goes on and becomes fully wetted first (with a hard stop at 100 times
    // the threshold). Interpolated in 1/(1 + c_dot), which is linear near the jump.
    let threshold = if wetting_point(y0.c, s0, y1.c, s1) < 1.0 {
        numerics.jump_speed
    } else {
        100.0 * numerics.jump_speed
    };
    if s1 >= threshold {
        let x = if s0 < threshold {
            frac(1.0 / s0 - 1.0 / threshold, 1.0 / s1 - 1.0 / threshold)
        } else {
            1.0
        };
        consider(Termination::WettingJump, x);
    }
    best
}

/// Integrates one impact from first touch to termination.
pub fn solve(groups: Groups, model: &Model, numerics: &Numerics, record: Record) -> Solution {
    let sys = System::new(model, groups);
    let n = model.n_modes();
    let dt = numerics.step(model.modes.max_dry_frequency(groups.mu, groups.gamma));
    let start = SelfSimilar::solve(groups.v0).unwrap_or(SelfSimilar {
        lambda: f64::NAN,
        a_s: f64::NAN,
        b_s: f64::NAN,
    });
    let cap = ((numerics.t_max / dt).ceil() as usize + 64).min(numerics.max_steps + 2);
    let mut wake = Wake::with_capacity(cap);
    let mut ws = Workspace::new(model);
    let mut hist = match record {
        Record::Full => Some(History::with_capacity(n, cap + 2)),
        Record::Summary | Record::Regime => None,
    };

    // Initial state (model.md 1.5): zeta = s, zeta_t = -v0.
    let r3 = 3f64.sqrt();
    let mut a0 = DVector::zeros(n);
    a0[0] = 0.5;
    a0[1] = 1.0 / (2.0 * r3);
    let mut ad0 = DVector::zeros(n);
    ad0[0] = -groups.v0;
    let plate_initial = sys.plate_energy(&a0, &ad0);
    let kappa = groups.kappa;

    // Pressure and stress scratch.
    let pg = &model.pressure_grid;
    let mut p_buf = vec![0.0; pg.len()];
    let mut an_buf = vec![0.0; model.sine_terms];
    let mut min_p = Extremum {
        value: f64::INFINITY,
        ..Default::default()
    };
    let mut max_k = Extremum::default();
    let mut peak = PeakTracker::default();
    peak.sample(0.0, 0.0, 0.0, start.lambda);
    let mut wagner_max: f64 = 0.0;

    let record_step = |hist: &mut Option<History>,
                       y: &State,
                       f: &Rates,
                       e_p: f64,
                       tow: f64,
                       jet: f64,
                       wake_len: usize| {
        if let Some(h) = hist.as_mut() {
            h.t.push(y.t);
            h.c.push(y.c);
            h.c_dot.push(f.c_dot);
            h.force.push(f.force);
            h.a.extend(y.a.iter());
            h.a_dot.extend(y.a_dot.iter());
            h.a_ddot.extend(f.a_ddot.iter());
            h.beta_h.push(f.beta * f.h);
            h.plate_energy.push(e_p);
            h.towing.push(tow);
            h.jet.push(jet);
            h.wake_len.push(wake_len);
        }
    };
    // t = 0: F = 0, c = 0, c_dot = lambda, a_ddot_0 = -kappa.
    {
        let mut f = Rates::zeros(n);
        f.c_dot = start.lambda;
        f.a_ddot[0] = -kappa;
        let y = State {
            t: 0.0,
            c: 0.0,
            a: a0.clone(),
            a_dot: ad0.clone(),
        };
        record_step(&mut hist, &y, &f, plate_initial, 0.0, 0.0, 0);
    }

    // Self-similar step to t_1 = dt (model.md 2.10): c = lambda t, constant velocity but gravity.
    let t1 = dt.min(numerics.t_max);
    let mut y = State {
        t: t1,
        c: start.lambda * t1,
        a: a0.clone(),
        a_dot: ad0.clone(),
    };
    y.a.axpy(t1, &ad0, 1.0);
    y.a[0] -= 0.5 * kappa * t1 * t1;
    y.a_dot[0] -= kappa * t1;
    let mut f = Rates::zeros(n);
    let mut f_star = Rates::zeros(n);
    let mut f_new = Rates::zeros(n);
    let mut y_star = y.clone();
    let mut y_new = y.clone();

    let failed = |why: String, t: f64| (Termination::Failed, Some(format!("{why} at t = {t:.6}")));
    let mut outcome: Option<(Termination, Option<String>)> = None;
    let mut t_end = numerics.t_max;
    let mut steps = 1usize;

    if !start.lambda.is_finite() {
        outcome = Some(failed(
            "self-similar start: (11) has no root for this v0 (model.md 2.10)".into(),
            0.0,
        ));
    } else if let Err(e) = sys.evaluate(y.t, y.c, &y.a, &y.a_dot, &wake, &mut ws, &mut f) {
        outcome = Some(failed(e.to_string(), y.t));
    }
    wake.push(y.t, f.g1_open, f.g2_open);
    // Power at t_1 and trapezoid from t = 0 (both powers vanish there).
    let mut p_tow = sys.towing_power(&ws, &y.a, &y.a_dot, &f);
    let mut p_jet = 0.5 * f.beta * f.h * f.h;
    let mut towing = 0.5 * t1 * p_tow;
    let mut jet = 0.5 * t1 * p_jet;

    // Per-step monitors of the accepted state (pressure minimum, bending).
    let mut monitor = |y: &State, f: &Rates, ws: &mut crate::dynamics::Workspace| {
        model.table.eval_into(y.c, Part::Spectral, &mut ws.vals);
        pg.profile(
            &ws.vals,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            f.a_ddot.as_slice(),
            f.beta * f.h,
            &mut an_buf,
            &mut p_buf,
        );
        for (j, p) in p_buf.iter().enumerate() {
            if *p < min_p.value {
                min_p = Extremum {
                    value: *p,
                    t: y.t,
                    s: pg.s_over_c[j] * y.c,
                };
            }
        }
        if n > 2 {
            for (j, s) in model.stress_s.iter().enumerate() {
                let row = &model.stress_psi2[j * n..(j + 1) * n];
                let k: f64 = row.iter().zip(y.a.iter()).map(|(p, a)| p * a).sum();
                if k.abs() > max_k.value {
                    max_k = Extremum {
                        value: k.abs(),
                        t: y.t,
                        s: *s,
                    };
                }
            }
        }
    };

    if outcome.is_none() {
        // Table entries for the towing power were computed by evaluate; the monitor overwrites
        // only the spectral part.
        monitor(&y, &f, &mut ws);
        peak.sample(y.t, f.force, y.c, f.c_dot);
        wagner_max = wagner_max.max(f.wagner_residual.abs());
        record_step(
            &mut hist,
            &y,
            &f,
            sys.plate_energy(&y.a, &y.a_dot),
            towing,
            jet,
            wake.len(),
        );
    }

    while outcome.is_none() {
        if y.t >= numerics.t_max * (1.0 - 1e-12) {
            outcome = Some((Termination::TimeLimit, None));
            t_end = y.t;
            break;
        }
        // Step size: nominal, shortened so that c moves at most max_dc, and so that c cannot
        // more than halve on the way out of the water.
        let mut h = dt.min(numerics.t_max - y.t);
        let rate = f.c_dot.abs();
        if rate * h > numerics.max_dc {
            h = numerics.max_dc / rate;
        }
        if f.c_dot < 0.0 {
            h = h.min(0.5 * y.c / rate);
        }
        if steps >= numerics.max_steps {
            outcome = Some(failed(
                format!("step bound {} reached", numerics.max_steps),
                y.t,
            ));
            t_end = y.t;
            break;
        }
        if h < 1e-9 * dt {
            outcome = Some(failed("step size underflow".into(), y.t));
            t_end = y.t;
            break;
        }
        // Predictor.
        y_star.t = y.t + h;
        y_star.c = y.c + h * f.c_dot;
        y_star.a.copy_from(&y.a);
        y_star.a.axpy(h, &y.a_dot, 1.0);
        y_star.a_dot.copy_from(&y.a_dot);
        y_star.a_dot.axpy(h, &f.a_ddot, 1.0);
        if let Err(e) = sys.evaluate(
            y_star.t,
            y_star.c,
            &y_star.a,
            &y_star.a_dot,
            &wake,
            &mut ws,
            &mut f_star,
        ) {
            outcome = Some(failed(format!("predictor: {e}"), y_star.t));
            t_end = y.t;
            break;
        }
        // The predictor crossed the zero of the bracket (model.md 2.6): the contact point jumps
        // within this step, unless c reaches 1 first. The corrector would average through the
        // singularity (c could even move backwards), so the step ends here.
        if f.bracket > 0.0 && f_star.bracket <= 0.0 {
            let x = (f.bracket / (f.bracket - f_star.bracket)).clamp(0.0, 1.0);
            let c_jump = y.c + x * (y_star.c - y.c);
            if c_jump >= 1.0 {
                outcome = Some((Termination::FullyWetted, None));
                t_end = y.t + h * ((1.0 - y.c) / (y_star.c - y.c)).clamp(0.0, 1.0);
            } else {
                outcome = Some((Termination::WettingJump, None));
                t_end = y.t + x * h;
            }
            break;
        }
        // Corrector.
        y_new.t = y_star.t;
        y_new.c = y.c + 0.5 * h * (f.c_dot + f_star.c_dot);
        y_new.a.copy_from(&y.a);
        y_new.a.axpy(0.5 * h, &y.a_dot, 1.0);
        y_new.a.axpy(0.5 * h, &y_star.a_dot, 1.0);
        y_new.a_dot.copy_from(&y.a_dot);
        y_new.a_dot.axpy(0.5 * h, &f.a_ddot, 1.0);
        y_new.a_dot.axpy(0.5 * h, &f_star.a_ddot, 1.0);
        let wake_before = wake.len();
        // A corrected c outside the table: the plate left the water, or the contact point
        // jumped past the table's end within one step.
        if !y_new.c.is_finite() {
            outcome = Some(failed("non-finite wetted length".into(), y_new.t));
            t_end = y.t;
            break;
        }
        if y_new.c <= numerics.c_exit {
            let x = ((y.c - numerics.c_exit) / (y.c - y_new.c)).clamp(0.0, 1.0);
            outcome = Some((Termination::Exit, None));
            t_end = y.t + x * h;
            break;
        }
        if y_new.c > model.table.c_hi {
            let x = ((1.0 - y.c) / (y_new.c - y.c)).clamp(0.0, 1.0);
            let class = if 1.0 + f_star.c_dot >= numerics.jump_speed || f_star.bracket <= 0.0 {
                Termination::WettingJump
            } else {
                Termination::FullyWetted
            };
            outcome = Some((class, None));
            t_end = y.t + x * h;
            break;
        }
        // Freeze the cell with the corrected state; this is also f_{n+1}.
        if let Err(e) = sys.evaluate(
            y_new.t,
            y_new.c,
            &y_new.a,
            &y_new.a_dot,
            &wake,
            &mut ws,
            &mut f_new,
        ) {
            outcome = Some(failed(format!("corrector: {e}"), y_new.t));
            t_end = y.t;
            break;
        }
        wake.push(y_new.t, f_new.g1_open, f_new.g2_open);
        steps += 1;
        if let Some((class, x)) = first_event(numerics, &y, &f, &y_new, &f_new) {
            t_end = y.t + x * h;
            wake.truncate(wake_before);
            // The interpolated end point; not for a wetting jump, where c_dot and the force
            // are singular within the step and a straight line through them means nothing.
            if let Some(hs) = hist.as_mut().filter(|_| class != Termination::WettingJump) {
                let lerp = |u: f64, v: f64| u + x * (v - u);
                hs.t.push(t_end);
                hs.c.push(lerp(y.c, y_new.c));
                hs.c_dot.push(lerp(f.c_dot, f_new.c_dot));
                hs.force.push(lerp(f.force, f_new.force));
                for k in 0..n {
                    hs.a.push(lerp(y.a[k], y_new.a[k]));
                    hs.a_dot.push(lerp(y.a_dot[k], y_new.a_dot[k]));
                    hs.a_ddot.push(lerp(f.a_ddot[k], f_new.a_ddot[k]));
                }
                hs.beta_h.push(lerp(f.beta * f.h, f_new.beta * f_new.h));
                hs.plate_energy
                    .push(*hs.plate_energy.last().unwrap_or(&plate_initial));
                hs.towing.push(towing);
                hs.jet.push(jet);
                hs.wake_len.push(wake_before);
            }
            outcome = Some((class, None));
            break;
        }
        // Accept.
        let p_tow_new = sys.towing_power(&ws, &y_new.a, &y_new.a_dot, &f_new);
        let p_jet_new = 0.5 * f_new.beta * f_new.h * f_new.h;
        towing += 0.5 * h * (p_tow + p_tow_new);
        jet += 0.5 * h * (p_jet + p_jet_new);
        p_tow = p_tow_new;
        p_jet = p_jet_new;
        std::mem::swap(&mut y, &mut y_new);
        f.copy_from(&f_new);
        monitor(&y, &f, &mut ws);
        peak.sample(y.t, f.force, y.c, f.c_dot);
        wagner_max = wagner_max.max(f.wagner_residual.abs());
        let e_p = sys.plate_energy(&y.a, &y.a_dot);
        record_step(&mut hist, &y, &f, e_p, towing, jet, wake.len());
        // Health: the plate can never hold more than it was given (model.md 2.11: jet and bulk
        // fluid energy are non-negative), E_p <= E_p(0) + towing work. A run that breaks this
        // by a quarter is numerically unstable (a time step too long for its stiffest mode).
        let supplied = plate_initial + towing;
        if e_p > 1.25 * supplied.abs() + 1e-12 {
            outcome = Some(failed(
                format!(
                    "numerical instability: plate energy {e_p:.4} exceeds the {supplied:.4} supplied"
                ),
                y.t,
            ));
            t_end = y.t;
        }
    }

    let (termination, failure) =
        outcome.unwrap_or((Termination::Failed, Some("no outcome".into())));
    // Energy budget at the last state within the regime (y, with the wake frozen up to y.t).
    let plate_final = sys.plate_energy(&y.a, &y.a_dot);
    let fluid = if record != Record::Regime && termination != Termination::Failed && y.c > 0.0 {
        model.table.eval_into(y.c, Part::Spectral, &mut ws.vals);
        bulk_energy(
            &ws.vals,
            &wake,
            y.t,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            EnergyResolution::default(),
        )
    } else {
        f64::NAN
    };
    let input = plate_initial + towing;
    let energy = EnergyBudget {
        t: y.t,
        plate_initial,
        towing,
        jet,
        fluid,
        plate_final,
        residual_rel: ((input - (jet + fluid + plate_final)) / input).abs(),
    };
    if min_p.value == f64::INFINITY {
        min_p.value = f64::NAN;
    }
    Solution {
        termination,
        failure,
        t_end,
        dt,
        steps,
        c_dot_initial: start.lambda,
        peak: peak.peak(),
        min_pressure: min_p,
        max_curvature: max_k,
        energy,
        wagner_residual_max: wagner_max,
        history: hist,
        wake: match record {
            Record::Full => Some(wake),
            Record::Summary | Record::Regime => None,
        },
    }
}

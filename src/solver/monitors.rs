//! What a run watches at every accepted step: the peak force (refined by a parabola), the
//! lowest pressure on the wetted part (model.md 2.7), the largest bending curvature |zeta_ss|,
//! the residual of [P] eq. (11) (a drift monitor), and the energy budget of model.md 2.11 with
//! the towing work and the jet energy integrated by the trapezoidal rule.

use super::step::State;
use crate::dynamics::{Rates, Workspace};
use crate::fluid::modal::Part;
use crate::model::Model;
use serde::Serialize;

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
#[derive(Debug, Clone, Copy, Default, Serialize, schemars::JsonSchema)]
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

impl EnergyBudget {
    /// The budget from its terms; the residual follows.
    pub fn new(t: f64, plate_initial: f64, work: Work, fluid: f64, plate_final: f64) -> Self {
        let input = plate_initial + work.towing;
        Self {
            t,
            plate_initial,
            towing: work.towing,
            jet: work.jet,
            fluid,
            plate_final,
            residual_rel: ((input - (work.jet + fluid + plate_final)) / input).abs(),
        }
    }
}

/// Tracks the discrete force maximum and refines it with a parabola through its neighbours.
#[derive(Debug, Clone, Copy, Default)]
pub struct PeakTracker {
    best: (f64, f64, f64, f64), // t, F, c, c_dot
    before: Option<(f64, f64)>,
    after: Option<(f64, f64)>,
    last: (f64, f64),
    best_is_last: bool,
}

impl PeakTracker {
    /// Takes the force f at time t (with c and c_dot there).
    pub fn sample(&mut self, t: f64, f: f64, c: f64, c_dot: f64) {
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

    /// The largest sample, or the vertex of the parabola through it and its two neighbours
    /// when both exist (c moved to the vertex with the sample's c_dot).
    pub fn peak(&self) -> Peak {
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

/// The per-step monitors of accepted states, with their preallocated scratch.
#[derive(Debug, Clone)]
pub struct Monitors {
    pressure: Vec<f64>,
    sine_coefficients: Vec<f64>,
    pub min_pressure: Extremum,
    pub max_curvature: Extremum,
    pub peak: PeakTracker,
    pub wagner_residual_max: f64,
}

impl Monitors {
    /// Empty monitors; the peak tracker starts from F = 0 at t = 0 (c = 0, c_dot = lambda).
    pub fn new(model: &Model, lambda: f64) -> Self {
        let mut peak = PeakTracker::default();
        peak.sample(0.0, 0.0, 0.0, lambda);
        Self {
            pressure: vec![0.0; model.pressure_grid.len()],
            sine_coefficients: vec![0.0; model.sine_terms],
            min_pressure: Extremum {
                value: f64::INFINITY,
                ..Default::default()
            },
            max_curvature: Extremum::default(),
            peak,
            wagner_residual_max: 0.0,
        }
    }

    /// Observes an accepted state y with its rates f. Overwrites the spectral part of
    /// `ws.vals` (the core part, which the towing power needs, is left as `evaluate` set it).
    pub fn observe(&mut self, model: &Model, y: &State, f: &Rates, ws: &mut Workspace) {
        self.observe_pressure(model, y, f, ws);
        self.observe_curvature(model, y);
        self.peak.sample(y.t, f.force, y.c, f.c_dot);
        self.wagner_residual_max = self.wagner_residual_max.max(f.wagner_residual.abs());
    }

    /// The pressure along the wetted part on the model's grid (model.md 2.7).
    fn observe_pressure(&mut self, model: &Model, y: &State, f: &Rates, ws: &mut Workspace) {
        let pg = &model.pressure_grid;
        model.table.eval_into(y.c, Part::Spectral, &mut ws.vals);
        pg.profile(
            &ws.vals,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            f.a_ddot.as_slice(),
            f.beta * f.h,
            &mut self.sine_coefficients,
            &mut self.pressure,
        );
        for (j, p) in self.pressure.iter().enumerate() {
            if *p < self.min_pressure.value {
                self.min_pressure = Extremum {
                    value: *p,
                    t: y.t,
                    s: pg.s_over_c[j] * y.c,
                };
            }
        }
    }

    /// |zeta_ss| = |sum a_k psi_k''| along the whole plate (elastic modes only).
    fn observe_curvature(&mut self, model: &Model, y: &State) {
        let n = model.n_modes();
        if n <= 2 {
            return;
        }
        for (j, s) in model.stress_s.iter().enumerate() {
            let row = &model.stress_psi2[j * n..(j + 1) * n];
            let k: f64 = row.iter().zip(y.a.iter()).map(|(p, a)| p * a).sum();
            if k.abs() > self.max_curvature.value {
                self.max_curvature = Extremum {
                    value: k.abs(),
                    t: y.t,
                    s: *s,
                };
            }
        }
    }

    /// The lowest pressure seen (NaN if no state was observed).
    pub fn min_pressure(&self) -> Extremum {
        let mut m = self.min_pressure;
        if m.value.is_infinite() && m.value > 0.0 {
            m.value = f64::NAN;
        }
        m
    }
}

/// The work integrals of model.md 2.11 by the trapezoidal rule over the steps: towing work
/// int P_tow dt and jet energy int P_jet dt, P_jet = beta H^2 / 2 = (1 + c_dot) H^2 / (2 pi c).
#[derive(Debug, Clone, Copy, Default)]
pub struct Work {
    /// Powers at the last accepted state.
    p_tow: f64,
    p_jet: f64,
    pub towing: f64,
    pub jet: f64,
}

impl Work {
    /// Jet power (1 + c_dot) H^2 / (2 pi c) of rates f.
    pub fn jet_power(f: &Rates) -> f64 {
        0.5 * f.beta * f.h * f.h
    }

    /// The work from t = 0 (both powers vanish there) to the first state at t1.
    pub fn start(t1: f64, p_tow: f64, p_jet: f64) -> Self {
        Self {
            p_tow,
            p_jet,
            towing: 0.5 * t1 * p_tow,
            jet: 0.5 * t1 * p_jet,
        }
    }

    /// Adds a step of size h ending with powers (p_tow, p_jet).
    pub fn advance(&mut self, h: f64, p_tow: f64, p_jet: f64) {
        self.towing += 0.5 * h * (self.p_tow + p_tow);
        self.jet += 0.5 * h * (self.p_jet + p_jet);
        self.p_tow = p_tow;
        self.p_jet = p_jet;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_of_sampled_parabola_is_its_vertex() {
        // F = 2 - (t - 0.43)^2 / 0.01 sampled every 0.02: the vertex lies between samples.
        let mut p = PeakTracker::default();
        let f = |t: f64| 2.0 - (t - 0.43) * (t - 0.43) / 0.01;
        for i in 0..40 {
            let t = 0.02 * i as f64;
            p.sample(t, f(t), t, 1.0);
        }
        let pk = p.peak();
        // A parabola through three samples of a parabola is exact (to round-off).
        assert!((pk.t - 0.43).abs() < 1e-12, "{pk:?}");
        assert!((pk.force - 2.0).abs() < 1e-12, "{pk:?}");
        // c moves to the vertex with the best sample's c_dot (= 1 here, c = t).
        assert!((pk.c - 0.43).abs() < 1e-12, "{pk:?}");
    }

    #[test]
    fn a_peak_at_the_last_sample_is_not_extrapolated() {
        // Still rising at the end (a zero-angle end spike): the last sample is the peak.
        let mut p = PeakTracker::default();
        for i in 0..10 {
            let t = 0.1 * i as f64;
            p.sample(t, t * t, 0.5, 0.0);
        }
        let pk = p.peak();
        assert!((pk.t - 0.9).abs() < 1e-15 && (pk.force - 0.81).abs() < 1e-15);
    }

    #[test]
    fn trapezoid_integrates_linear_power_exactly() {
        // P(t) = 3 t: int_0^T = 1.5 T^2 from a start at t1 and uneven steps.
        let mut w = Work::start(0.1, 0.3, 0.0);
        let mut t: f64 = 0.1;
        for h in [0.05, 0.2, 0.01, 0.14] {
            t += h;
            w.advance(h, 3.0 * t, 0.0);
        }
        assert!((w.towing - 1.5 * t * t).abs() < 1e-14);
    }
}

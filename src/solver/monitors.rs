//! What a run watches at every accepted point: the peak force, the lowest pressure on the wetted
//! part (model.md 2.7), the largest bending curvature |zeta_ss|, each refined by a parabola in
//! space and located in time (`track`); the residual of \[P\] eq. (11) (a drift monitor); and the work integrals of
//! the energy budget (model.md 2.11) by the parabola through the last three points.

use super::point::Point;
use crate::model::Model;
use crate::params::Groups;
use crate::rear::RearLaw;
use serde::Serialize;

mod track;
pub use track::{Located, Track};

/// The largest error estimate of a located extremum, relative to its value, that is flagged
/// converged: a fifth of the 0.5 % the convergence study allows (docs/numerics.md,
/// "Convergence"), so that the location's error is a small part of it.
pub const LOCATED_REL: f64 = 1e-3;

/// How the error of a load near a missed wetting jump grows with the spray-root speed: there
/// the force and the pressure's singular part go like 1 + c_dot = -H/B (model.md 2.6) with the
/// bracket B a small difference of O(1) terms, so their relative error is the state's, ~tol,
/// times 1 + c_dot. Measured on steel h 10 mm, V 5.5 m/s (`sweeps/thickness-steel.json`, the
/// peak at 1 + c_dot = 1.4e3): the peak force's error against tolerance 2e-9 is 3.5 tol (1 +
/// c_dot) at 2e-6 and 2 tol (1 + c_dot) at 2e-7; 4 bounds both.
pub const SPEED_CONDITION: f64 = 4.0;
/// The largest error of a load from its conditioning ([`SPEED_CONDITION`]) that is flagged
/// converged: half the 0.5 % the convergence study allows (the other half for the location
/// and the rest of the state's error).
pub const CONDITIONED_REL: f64 = 2.5e-3;

/// A lowest pressure below this times the tolerance times the run's largest |p| sampled is a
/// small difference of the pressure's terms, whose relative digits the tolerance does not earn.
/// Measured on `sweeps/thickness-steel.json` (exit runs at V 1-2 m/s, whose lowest pressure is
/// near 0): the lowest pressures 0.5-1.3 % off the run at 2e-9 are 3.5e-6 to 4.5e-4 of the
/// largest (absolute errors up to 3e-6 of it); the paper case's is 3.5e-3 of it (0.24 % off).
/// At the default tolerance 2e-6 the bound is 1e-3; it falls with the tolerance like the
/// absolute error.
pub const SMALL_PRESSURE_FACTOR: f64 = 500.0;

/// Whether a located extremum is converged at tolerance `tol`: its location's error estimate
/// within [`LOCATED_REL`] of its value, and, under error control (`tol` not NaN), its
/// conditioning by the spray-root speed within [`CONDITIONED_REL`].
pub fn resolved(l: &Located, tol: f64) -> bool {
    let condition = SPEED_CONDITION * tol * l.speed.abs();
    let conditioned = condition.is_nan() || condition <= CONDITIONED_REL;
    l.error <= LOCATED_REL * l.v.abs() && conditioned
}

/// The largest force and when it happened (force in units alpha rho U^2 L).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Peak {
    pub force: f64,
    pub t: f64,
    pub c: f64,
    /// False when the peak is the rising end of a wetting jump, whose force is singular
    /// (model.md 2.6): its value depends on how close the last step came to the jump.
    pub converged: bool,
}

/// An extremum over the run: value, time and plate coordinate s.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Extremum {
    pub value: f64,
    pub t: f64,
    pub s: f64,
}

/// Energy budget (model.md 2.11), units rho alpha^2 U^2 L^2, at time `t`. The residual is
/// |(plate_initial + towing) - (jet + fluid + plate_final + dissipated)| / (plate_initial +
/// towing).
#[derive(Debug, Clone, Copy, Default, Serialize, schemars::JsonSchema)]
pub struct EnergyBudget {
    /// Time at which the budget is evaluated (the end of the run).
    pub t: f64,
    pub plate_initial: f64,
    pub towing: f64,
    pub jet: f64,
    pub fluid: f64,
    pub plate_final: f64,
    /// The work of the structural damping, int sum_k 2 zeta mu omega_k a_dot_k^2 dt
    /// (model-bv-retreat.md R6); absent (0) when the plate is undamped.
    #[serde(default, skip_serializing_if = "crate::params::is_undamped")]
    pub dissipated: f64,
    pub residual_rel: f64,
}

impl EnergyBudget {
    /// The budget from its terms; the residual follows.
    pub fn new(t: f64, plate_initial: f64, work: &Work, fluid: f64, plate_final: f64) -> Self {
        let input = plate_initial + work.towing;
        let mut output = work.jet + fluid + plate_final;
        if work.dissipated != 0.0 {
            output += work.dissipated;
        }
        Self {
            t,
            plate_initial,
            towing: work.towing,
            jet: work.jet,
            fluid,
            plate_final,
            dissipated: work.dissipated,
            residual_rel: ((input - output) / input).abs(),
        }
    }
}

/// Vertex of the parabola through three points (x1 the middle and largest); the middle point
/// if the parabola is not concave.
pub fn parabola_vertex(x0: f64, f0: f64, x1: f64, f1: f64, x2: f64, f2: f64) -> (f64, f64) {
    let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    let a = (x2 * (f1 - f0) + x1 * (f0 - f2) + x0 * (f2 - f1)) / d;
    let b = (x2 * x2 * (f0 - f1) + x1 * x1 * (f2 - f0) + x0 * x0 * (f1 - f2)) / d;
    if !(a < 0.0 && a.is_finite() && b.is_finite()) {
        return (x1, f1);
    }
    let xv = (-b / (2.0 * a)).clamp(x0.min(x2), x0.max(x2));
    let l0 = (xv - x1) * (xv - x2) / ((x0 - x1) * (x0 - x2));
    let l1 = (xv - x0) * (xv - x2) / ((x1 - x0) * (x1 - x2));
    let l2 = (xv - x0) * (xv - x1) / ((x2 - x0) * (x2 - x1));
    (xv, f0 * l0 + f1 * l1 + f2 * l2)
}

/// The largest of samples y_j at x_j, refined by the parabola through it and its neighbours.
pub fn refine_max(x: &[f64], y: &[f64]) -> (f64, f64) {
    // The largest value in four lanes (no branch per sample; a NaN sample never wins), then
    // its first index: the sample a loop "first strictly larger" would pick.
    // (`if v > m` rather than f64::max: the same for NaN samples, and it maps onto maxpd.)
    let larger = |m: f64, v: f64| if v > m { v } else { m };
    let mut lanes = [f64::NEG_INFINITY; 4];
    let chunks = y.chunks_exact(4);
    for v in chunks.remainder() {
        lanes[0] = larger(lanes[0], *v);
    }
    for v in chunks {
        for (m, v) in lanes.iter_mut().zip(v) {
            *m = larger(*m, *v);
        }
    }
    let best = larger(larger(lanes[0], lanes[1]), larger(lanes[2], lanes[3]));
    let j = y
        .iter()
        .position(|v| v.to_bits() == best.to_bits())
        .unwrap_or(0);
    if j == 0 || j + 1 >= y.len() {
        return (x[j], y[j]);
    }
    parabola_vertex(x[j - 1], y[j - 1], x[j], y[j], x[j + 1], y[j + 1])
}

/// The monitors of the accepted points, with their preallocated scratch.
#[derive(Debug, Clone)]
pub struct Monitors {
    force: Track,
    /// -p (a maximum of -p is the pressure minimum).
    suction: Track,
    curvature: Track,
    pub wagner_residual_max: f64,
    /// The run's arc length at the last observed point, and its (t, c) there.
    x: f64,
    last_tc: (f64, f64),
    pressure: Vec<f64>,
    /// The largest |p| sampled over the run (the pressure's scale).
    pressure_scale: f64,
    kappa: Vec<f64>,
    /// The largest curvature scales of the last elastic mode and of all of them over the run
    /// ([`crate::modes_rule::curvature_scales`]).
    modal_curvature: (f64, f64),
}

impl Monitors {
    /// Empty monitors; the force starts from F = 0 at t = 0.
    pub fn new(model: &Model) -> Self {
        let mut force = Track::default();
        force.sample(0.0, 0.0, 0.0, 0.0, 1.0);
        Self {
            force,
            suction: Track::default(),
            curvature: Track::default(),
            wagner_residual_max: 0.0,
            x: 0.0,
            last_tc: (0.0, 0.0),
            pressure: vec![0.0; model.pressure_grid.len()],
            pressure_scale: 0.0,
            kappa: vec![0.0; model.stress_s.len()],
            modal_curvature: (0.0, 0.0),
        }
    }

    /// Observes the accepted point p.
    pub fn observe<F: RearLaw>(&mut self, p: &Point, groups: &Groups, model: &Model, flow: &mut F) {
        let t = p.y.t;
        // The chord of the spray-root path (t, t + c): the arc length s to second order.
        let (dt, dc) = (t - self.last_tc.0, p.y.c - self.last_tc.1);
        self.x += dt.hypot(dt + dc);
        self.last_tc = (t, p.y.c);
        let x = self.x;
        let speed = p.one_plus_c_dot();
        self.force.sample(x, t, p.force(groups), p.y.c, speed);
        self.wagner_residual_max = self.wagner_residual_max.max(p.sp.wagner_residual.abs());
        if model.n_modes() > 2 {
            model.curvature_into(p.y.a.as_slice(), &mut self.kappa);
            for k in self.kappa.iter_mut() {
                *k = k.abs();
            }
            let (s, v) = refine_max(&model.stress_s, &self.kappa);
            self.curvature.sample(x, t, v, s, speed);
            let (last, total) = crate::modes_rule::curvature_scales(&model.modes, p.y.a.as_slice());
            let m = &mut self.modal_curvature;
            *m = (m.0.max(last), m.1.max(total));
        }
        if p.tau > 0.0 {
            flow.pressure_profile(p, &mut self.pressure);
            let mut scale = self.pressure_scale;
            for x in self.pressure.iter_mut() {
                *x = -*x;
                scale = scale.max(x.abs());
            }
            self.pressure_scale = scale;
            let grid = &model.pressure_grid;
            let (th, v) = refine_max(&grid.theta, &self.pressure);
            // On the wetted part d < s < c (d = 0 in the base model; issue 13).
            let s = p.rear.d + 0.5 * (1.0 - th.cos()) * p.width();
            self.suction.sample(x, t, v, s, speed);
        }
    }

    /// The peak force; not converged where it is `singular`, as in a run that ends in a wetting
    /// jump: the force
    /// is singular at the jump (model.md 2.6), so the largest force over the run grows without
    /// bound as the last step nears the jump, whether or not the largest sample is the last
    /// (alpha 2 deg, V 8.7 m/s: 30 725 kN/m at tolerance 2e-6, 2.6e6 at 2e-7).
    /// Nor where the spike is narrower than the steps around it or conditioned by a near-miss
    /// of a wetting jump at tolerance `tol` (NaN with a fixed step) ([`resolved`]).
    pub fn peak(&self, singular: bool, tol: f64) -> Peak {
        let l = self.force.value();
        Peak {
            force: l.v,
            t: l.t,
            c: l.s,
            converged: !singular && resolved(&l, tol),
        }
    }

    /// Whether the largest force and the lowest pressure are the last samples (still
    /// growing at the end).
    pub fn extrema_at_end(&self) -> (bool, bool) {
        (self.force.at_end(), self.suction.at_end())
    }

    /// The lowest pressure (NaN if no point was observed).
    pub fn min_pressure(&self) -> Extremum {
        let l = self.suction.value();
        Extremum {
            value: -l.v,
            t: l.t,
            s: l.s,
        }
    }

    /// Whether the lowest pressure is converged at tolerance `tol` ([`resolved`]) and not a
    /// small difference ([`SMALL_PRESSURE_FACTOR`]).
    pub fn min_pressure_resolved(&self, tol: f64) -> bool {
        let l = self.suction.value();
        let small = l.v.abs() < SMALL_PRESSURE_FACTOR * tol * self.pressure_scale;
        resolved(&l, tol) && !small
    }

    /// The last mode's share of the curvature over the run (0 for a rigid plate;
    /// [`crate::modes_rule`]).
    pub fn last_mode_share(&self) -> f64 {
        let (last, total) = self.modal_curvature;
        if total > 0.0 {
            last / total
        } else {
            0.0
        }
    }

    /// The largest curvature |zeta_ss| (0 for a rigid plate).
    pub fn max_curvature(&self) -> Extremum {
        match self.curvature.value() {
            l if l.v.is_finite() => Extremum {
                value: l.v,
                t: l.t,
                s: l.s,
            },
            _ => Extremum::default(),
        }
    }
}

/// Integral over the last interval (length h1) of the parabola through three points spaced
/// h0, h1 with values f0, f1, f2: the trapezoid minus a h1^3 / 6 (third order).
pub fn quad3(h0: f64, h1: f64, f0: f64, f1: f64, f2: f64) -> f64 {
    let trap = 0.5 * h1 * (f1 + f2);
    if h0.is_nan() || h0 <= 0.0 {
        return trap;
    }
    let a = (f0 - f1 + h0 * (f2 - f1) / h1) / (h0 * (h0 + h1));
    trap - a * h1 * h1 * h1 / 6.0
}

/// The work integrals of model.md 2.11 in s: towing work int tau P_tow ds, jet energy
/// int tau P_jet ds and the structural damping's int tau P_d ds (model-bv-retreat.md R6), by
/// [`quad3`] over the accepted points.
#[derive(Debug, Clone, Copy, Default)]
pub struct Work {
    /// Scaled powers at the previous and the last accepted point, and the step between them.
    prev: (f64, f64, f64),
    last: (f64, f64, f64),
    h_prev: f64,
    pub towing: f64,
    pub jet: f64,
    pub dissipated: f64,
}

impl Work {
    /// The work from t = 0 (both powers vanish there) to the first point at t1 with its scaled
    /// powers, dt/ds = tau there; the start segment is h0 long in s.
    pub fn start(t1: f64, tau: f64, powers: (f64, f64, f64), h0: f64) -> Self {
        Self {
            prev: (0.0, 0.0, 0.0),
            last: powers,
            h_prev: h0,
            towing: 0.5 * t1 * powers.0 / tau,
            jet: 0.5 * t1 * powers.1 / tau,
            dissipated: 0.5 * t1 * powers.2 / tau,
        }
    }

    /// Adds a step of length h in s ending with the scaled powers `powers`.
    pub fn advance(&mut self, h: f64, powers: (f64, f64, f64)) {
        self.towing += quad3(self.h_prev, h, self.prev.0, self.last.0, powers.0);
        self.jet += quad3(self.h_prev, h, self.prev.1, self.last.1, powers.1);
        if powers.2 != 0.0 || self.last.2 != 0.0 {
            self.dissipated += quad3(self.h_prev, h, self.prev.2, self.last.2, powers.2);
        }
        self.prev = self.last;
        self.last = powers;
        self.h_prev = h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refine_max_takes_the_first_largest_sample_and_skips_nan() {
        // Samples of 1 - (x - 0.37)^2 on 0, 0.1, .., 1 (11: two full lanes and a remainder of 3)
        // with NaN at 0.5: the largest sample is at 0.4, its parabola's vertex the exact
        // maximum (a parabola through three samples of a parabola).
        let x: Vec<f64> = (0..11).map(|i| 0.1 * i as f64).collect();
        let mut y: Vec<f64> = x.iter().map(|x| 1.0 - (x - 0.37) * (x - 0.37)).collect();
        y[5] = f64::NAN;
        let (xv, v) = refine_max(&x, &y[..]);
        // y[5] is NaN, so the parabola through 0.3, 0.4 and NaN is not concave-finite: the
        // middle sample stands.
        assert_eq!((xv, v), (x[4], y[4]));
        y[5] = 1.0 - (0.5f64 - 0.37).powi(2);
        let (xv, v) = refine_max(&x, &y);
        assert!(
            (xv - 0.37).abs() < 1e-12 && (v - 1.0).abs() < 1e-12,
            "{xv} {v}"
        );
        // Two equal largest samples: the first is the one refined (the parabola through
        // (0, 0), (1, 2), (2, 1) peaks at 7/6; the second's would at 17/6); at either end, no
        // refinement.
        let flat = [0.0, 2.0, 1.0, 2.0, 0.0];
        let (xv, _) = refine_max(&[0.0, 1.0, 2.0, 3.0, 4.0], &flat);
        assert!((xv - 7.0 / 6.0).abs() < 1e-12, "{xv}");
        assert_eq!(refine_max(&[0.0, 1.0, 2.0], &[3.0, 1.0, 0.0]), (0.0, 3.0));
        assert_eq!(refine_max(&[0.0, 1.0, 2.0], &[0.0, 1.0, 3.0]), (2.0, 3.0));
        // All NaN: the first sample, as before the lanes.
        let (_, v) = refine_max(&[0.0, 1.0], &[f64::NAN, f64::NAN]);
        assert!(v.is_nan());
    }

    #[test]
    fn quad3_integrates_parabolas_exactly_on_uneven_steps() {
        // P(s) = 1 + 2 s - 3 s^2 from s = 0.1 over steps 0.05, 0.2, 0.01, 0.14.
        let pw = |s: f64| 1.0 + 2.0 * s - 3.0 * s * s;
        let prim = |s: f64| s + s * s - s * s * s;
        let (s0, h0) = (0.1, 0.1);
        let mut w = Work::start(s0, 1.0, (pw(s0), 0.0, 0.0), h0);
        w.prev = (pw(s0 - h0), 0.0, 0.0);
        let mut s = s0;
        let mut exact = 0.5 * s0 * pw(s0);
        for h in [0.05, 0.2, 0.01, 0.14] {
            exact += prim(s + h) - prim(s);
            s += h;
            w.advance(h, (pw(s), 0.0, 0.0));
        }
        assert!((w.towing - exact).abs() < 1e-14, "{} vs {exact}", w.towing);
    }
}

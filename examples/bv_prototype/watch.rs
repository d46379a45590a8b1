//! What the prototype watches at every accepted point: the history (t, c, d, force, P1), the
//! pressure on the patch, the largest |P1| while separated, the residual of (11') and T_d, the
//! bending curvature, the work integrals of model-bv.md BV8, and the end state.

use crate::run::{Point, Run};
use crate::surface::Surface;
use plate_impact::model::Model;
use plate_impact::separation::rear::{sine_coefficients, PatchGrid};
use plate_impact::separation::table::Part;
use plate_impact::solver::step::State;

/// One accepted point of the history.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub t: f64,
    pub c: f64,
    pub d: f64,
    pub force: f64,
    pub p1: f64,
    pub attached: bool,
    pub a1: f64,
    pub a1_dot: f64,
}

pub struct Watch<'m> {
    model: &'m Model,
    grid: PatchGrid,
    an: Vec<f64>,
    pressure: Vec<f64>,
    pub hist: Vec<Sample>,
    /// Lowest pressure on the patch: (p, t, s).
    pub min_pressure: (f64, f64, f64),
    /// Largest |P1| at separated points.
    pub max_abs_p1: f64,
    pub max_residual11: f64,
    pub max_t_d: f64,
    /// (t, P1(0)) at the last attached point and at the first separated one.
    pub leave: Option<((f64, f64), (f64, f64))>,
    pub reattached: Vec<f64>,
    pub work: Work,
    pub plate_initial: f64,
    /// Largest |zeta_ss|: (value, t, s).
    pub max_curvature: (f64, f64, f64),
    /// The end point interpolated onto the event.
    pub end: Option<Sample>,
    /// Times after which the first separated point is probed (BV12 items 5, 6).
    probe_times: Vec<f64>,
    pub probes: Vec<Probe>,
}

/// BV12 items 5 and 6 at one separated point: P1 over the admissible d, and p/(s-d)^(3/2) at
/// the grid points nearest the rear point.
#[derive(Debug, Clone)]
pub struct Probe {
    pub t: f64,
    pub d: f64,
    pub c: f64,
    /// (d', P1(d')) for d' from the lowest admissible d to c - 1e-3.
    pub scan: Vec<(f64, f64)>,
    /// ((s - d)/l, p/(s - d)^(3/2)) at the six grid points nearest the rear point.
    pub p3: Vec<(f64, f64)>,
    /// (r, gap) at distances r behind the rear point: gap = zeta - eta, the plate (or its
    /// continuation behind the trailing edge) above the free surface (BV7, BV12 item 7).
    pub gap: Vec<(f64, f64)>,
    /// P1 at this point (the trailing-edge law gap ~ -(2/3) P1 r^(3/2) when attached).
    pub p1: f64,
    /// 1 + d_dot of the open panel.
    pub speed: f64,
}

impl<'m> Watch<'m> {
    pub fn new(model: &'m Model, points: usize) -> Self {
        let nc = model.sine_terms;
        Self {
            model,
            grid: PatchGrid::midpoints(points, nc),
            an: vec![0.0; nc],
            pressure: vec![0.0; points],
            hist: Vec::with_capacity(8192),
            min_pressure: (f64::INFINITY, 0.0, 0.0),
            max_abs_p1: 0.0,
            max_residual11: 0.0,
            max_t_d: 0.0,
            leave: None,
            reattached: Vec::new(),
            work: Work::default(),
            plate_initial: 0.0,
            max_curvature: (0.0, 0.0, 0.0),
            end: None,
            probe_times: vec![0.15, 0.29, 0.45],
            probes: Vec::new(),
        }
    }

    fn sample(p: &Point) -> Sample {
        Sample {
            t: p.y.t,
            c: p.y.c,
            d: p.f.d,
            force: p.f.force,
            p1: p.f.p1,
            attached: p.attached,
            a1: p.y.a[1],
            a1_dot: p.y.a_dot[1],
        }
    }

    /// The first point at t_1, with the state y0 at t = 0.
    pub fn start(&mut self, run: &mut Run, y0: &State, p: &Point) {
        self.plate_initial = run.sys.plate_energy(&y0.a, &y0.a_dot);
        let p_tow = run.sys.towing_power(&run.ws, &p.y.a, &p.y.a_dot, &p.f);
        self.work = Work::start(p.y.t, p_tow, jet_power(p));
        self.hist.push(Sample {
            t: 0.0,
            c: 0.0,
            d: 0.0,
            force: 0.0,
            p1: f64::NAN,
            attached: true,
            a1: y0.a[1],
            a1_dot: 0.0,
        });
        self.observe(run, p);
    }

    /// An accepted point after a step of size h.
    pub fn accept(&mut self, run: &mut Run, p: &Point, h: f64) {
        let p_tow = run.sys.towing_power(&run.ws, &p.y.a, &p.y.a_dot, &p.f);
        self.work.advance(h, p_tow, jet_power(p));
        let prev = *self.hist.last().expect("started");
        if prev.attached && !p.attached {
            let edge = p.p1_edge.or_else(|| run.p1_at(p, 0.0)).unwrap_or(f64::NAN);
            self.leave.get_or_insert(((prev.t, prev.p1), (p.y.t, edge)));
        }
        if !prev.attached && p.attached {
            self.reattached.push(p.y.t);
        }
        self.observe(run, p);
    }

    fn observe(&mut self, run: &mut Run, p: &Point) {
        self.hist.push(Self::sample(p));
        if !p.attached {
            self.max_abs_p1 = self.max_abs_p1.max(p.f.p1.abs());
        }
        self.max_residual11 = self.max_residual11.max(p.f.wagner_residual.abs());
        self.max_t_d = self.max_t_d.max(p.f.t_d.abs());
        let (d, c) = (p.f.d, p.y.c);
        let ws = &mut run.ws;
        run.sys
            .table
            .eval_into(d, c, Part::Spectral, &mut ws.vals, &mut ws.scratch);
        let (a, ad, add) = (
            p.y.a.as_slice(),
            p.y.a_dot.as_slice(),
            p.f.a_ddot.as_slice(),
        );
        sine_coefficients(&ws.vals, a, ad, add, &mut self.an);
        self.grid
            .profile(c - d, &self.an, -p.f.beta * p.f.h, 0.0, &mut self.pressure);
        for (j, v) in self.pressure.iter().enumerate() {
            if *v < self.min_pressure.0 {
                self.min_pressure = (*v, p.y.t, d + self.grid.fraction[j] * (c - d));
            }
        }
        let probe = !p.attached || run.set.pinned;
        if probe && self.probe_times.first().is_some_and(|t| p.y.t >= *t) {
            self.probe_times.remove(0);
            self.probe(run, p);
        }
        let n = self.model.n_modes();
        if n > 2 {
            for (j, s) in self.model.stress_s.iter().enumerate() {
                let row = &self.model.stress_psi2[j * n..(j + 1) * n];
                let k: f64 = row.iter().zip(p.y.a.iter()).map(|(x, a)| x * a).sum();
                if k.abs() > self.max_curvature.0 {
                    self.max_curvature = (k.abs(), p.y.t, *s);
                }
            }
        }
    }

    /// Scans P1(d') at the state of `p` (its own panel not frozen) and the pressure's
    /// (s-d)^(3/2) coefficient near the rear point (`self.pressure` holds p's profile).
    fn probe(&mut self, run: &mut Run, p: &Point) {
        let (d, c) = (p.f.d, p.y.c);
        // Above d = 0 and beyond the frozen wake (the newest panel needs 1 + d_dot > 0).
        let lo = (run.wake.end().0 - p.y.t).max(0.0) + 1e-9;
        let hi = c - 1e-3;
        let scan = if p.attached {
            Vec::new()
        } else {
            (0..=80)
                .map(|i| lo + (hi - lo) * i as f64 / 80.0)
                .filter_map(|x| run.p1_at(p, x).map(|v| (x, v)))
                .collect()
        };
        let surface = Surface {
            t: p.y.t,
            d,
            c,
            a: p.y.a.as_slice(),
            modes: &self.model.modes,
            wake: &run.wake,
            open: (p.f.g1_open, p.f.g2_open, p.f.open_beta),
        };
        // Separated: across the dry part; attached: close behind the trailing edge (e2 law).
        let rs: Vec<f64> = if p.attached {
            vec![2e-3, 4e-3, 1e-2, 2e-2, 4e-2]
        } else {
            [0.1, 0.2, 0.4, 0.6, 0.8, 0.95]
                .iter()
                .map(|f| f * d)
                .collect()
        };
        let gap = rs.into_iter().map(|r| (r, surface.gap(d - r))).collect();
        let l = c - d;
        let p3 = (0..6)
            .map(|j| {
                let f = self.grid.fraction[j];
                (f, self.pressure[j] / (f * l).powf(1.5))
            })
            .collect();
        self.probes.push(Probe {
            t: p.y.t,
            d,
            c,
            scan,
            p3,
            gap,
            p1: p.f.p1,
            speed: 1.0 / p.f.open_beta,
        });
    }

    /// The run ends at fraction x of the step from p0 to p1.
    pub fn end_within(&mut self, p0: &Point, p1: &Point, x: f64) {
        let (s0, s1) = (Self::sample(p0), Self::sample(p1));
        let lerp = |a: f64, b: f64| a + x * (b - a);
        self.end = Some(Sample {
            t: lerp(s0.t, s1.t),
            c: lerp(s0.c, s1.c),
            d: lerp(s0.d, s1.d),
            force: lerp(s0.force, s1.force),
            p1: lerp(s0.p1, s1.p1),
            attached: s1.attached,
            a1: lerp(s0.a1, s1.a1),
            a1_dot: lerp(s0.a1_dot, s1.a1_dot),
        });
    }

    /// The largest force, refined by the parabola through the largest sample and its
    /// neighbours: (F, t, c, d), c and d interpolated linearly to the vertex.
    pub fn peak(&self) -> (f64, f64, f64, f64) {
        let h = &self.hist;
        let i = (0..h.len())
            .max_by(|&a, &b| h[a].force.total_cmp(&h[b].force))
            .unwrap_or(0);
        let s = h[i];
        if i == 0 || i + 1 >= h.len() {
            return (s.force, s.t, s.c, s.d);
        }
        let (p, q) = (h[i - 1], h[i + 1]);
        let (x0, x2) = (p.t - s.t, q.t - s.t);
        let (f0, f1, f2) = (p.force, s.force, q.force);
        // f = f1 + b x + a x^2 through (x0, f0), (0, f1), (x2, f2).
        let a = ((f0 - f1) / x0 - (f2 - f1) / x2) / (x0 - x2);
        let b = (f0 - f1) / x0 - a * x0;
        if a >= 0.0 {
            return (s.force, s.t, s.c, s.d);
        }
        let xv = (-b / (2.0 * a)).clamp(x0, x2);
        let (c, d) = if xv < 0.0 {
            (s.c + xv / x0 * (p.c - s.c), s.d + xv / x0 * (p.d - s.d))
        } else {
            (s.c + xv / x2 * (q.c - s.c), s.d + xv / x2 * (q.d - s.d))
        };
        (f1 + b * xv + a * xv * xv, s.t + xv, c, d)
    }

    /// The history with the end point, if the run ended on an event within a step.
    pub fn samples(&self) -> Vec<Sample> {
        let mut v = self.hist.clone();
        v.extend(self.end);
        v
    }
}

/// d at time t by linear interpolation in `samples` (None outside them).
pub fn d_at(samples: &[Sample], t: f64) -> Option<f64> {
    let i = samples.partition_point(|s| s.t < t);
    if i == 0 || i >= samples.len() {
        return None;
    }
    let (a, b) = (samples[i - 1], samples[i]);
    Some(a.d + (t - a.t) / (b.t - a.t) * (b.d - a.d))
}

/// P_jet = (1 + c_dot) H^2/(2 pi l) = beta H^2/2 (BV8).
pub fn jet_power(p: &Point) -> f64 {
    0.5 * p.f.beta * p.f.h * p.f.h
}

/// The work integrals of model.md 2.11 by the trapezoidal rule over the Heun steps (the base
/// solver's before issue 9, which now integrates in the arc length by a parabola).
#[derive(Debug, Clone, Copy, Default)]
pub struct Work {
    p_tow: f64,
    p_jet: f64,
    pub towing: f64,
    pub jet: f64,
}

impl Work {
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

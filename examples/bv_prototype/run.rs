//! The prototype's time loop: today's Heun scheme at a fixed step (model.md 3.2) with the rear
//! point solved at every stage (model-bv.md BV10): predictor, rear point, corrector, rear point,
//! the newest panel [wake end, t + d] frozen with the corrected state.

use crate::watch::Watch;
use plate_impact::separation::panels::PanelWake;
use plate_impact::separation::root::{solve_rear, Guess, RearFailure, RearPoint, RearSearch};
use plate_impact::separation::stage::{BvRates, BvSystem, BvWorkspace, StageError};
use plate_impact::solver::start;
use plate_impact::solver::step::State;

/// How a prototype run ended (model-bv.md BV11).
#[derive(Debug, Clone, PartialEq)]
pub enum End {
    /// A: c reaches 1.
    FullyWetted,
    /// B: a_1 reaches 0.
    ZeroAngle,
    /// C: the wetted width falls to 1e-3.
    Exit,
    /// 1 + c_dot falls through 0.
    ContactReversal,
    /// The bracket of BV4 falls through 0.
    WettingJump,
    /// R: the rear point would have to move backwards (1 + d_dot -> 0).
    RearReversal,
    TimeLimit,
    Failed(String),
}

/// Settings of a prototype run.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    pub dt: f64,
    /// d = 0 at every stage (the base model, BV12 item 1).
    pub pinned: bool,
    pub t_max: f64,
    /// Largest change of c in a step (the base solver's rule).
    pub max_dc: f64,
    /// Solve P1 = 0 at the predictor stage too (model-bv.md BV10); false: the predictor takes
    /// the extrapolated d with one evaluation (its error O(h^2) enters the step at O(h^3)).
    pub predictor_root: bool,
}

/// A state with its evaluation and rear point.
#[derive(Debug, Clone)]
pub struct Point {
    pub y: State,
    pub f: BvRates,
    pub attached: bool,
    /// P1(0) if it was evaluated at this stage.
    pub p1_edge: Option<f64>,
}

pub struct Run<'m> {
    pub sys: &'m BvSystem<'m>,
    pub set: Settings,
    pub wake: PanelWake,
    pub ws: BvWorkspace,
    pub evaluations: usize,
    pub stages: usize,
    /// dP1/dd of the last separated stage.
    pub slope: Option<f64>,
}

impl<'m> Run<'m> {
    pub fn new(sys: &'m BvSystem<'m>, set: Settings) -> Self {
        let cap = (set.t_max / set.dt).ceil() as usize + 64;
        Self {
            sys,
            set,
            wake: PanelWake::with_capacity(cap),
            ws: sys.workspace(),
            evaluations: 0,
            stages: 0,
            slope: None,
        }
    }

    /// The rear point and the rates at the state `out.y` (guess: None = start from the
    /// trailing edge).
    pub fn stage(
        &mut self,
        guess: Option<f64>,
        solve: bool,
        h: f64,
        out: &mut Point,
    ) -> Result<(), End> {
        let guess = guess.map(|d| Guess {
            d,
            slope: self.slope,
        });
        self.stages += 1;
        let (sys, wake, ws) = (self.sys, &self.wake, &mut self.ws);
        let (y, f) = (&out.y, &mut out.f);
        if self.set.pinned || !solve {
            let d = if self.set.pinned {
                0.0
            } else {
                guess.map_or(0.0, |g| g.d)
            };
            self.evaluations += 1;
            sys.evaluate(y.t, y.c, d, &y.a, &y.a_dot, wake, ws, f)
                .map_err(failed)?;
            (out.attached, out.p1_edge) = (d <= 0.0, (d <= 0.0).then_some(f.p1));
            return Ok(());
        }
        let lo = (wake.end().0 - y.t + 1e-3 * h).max(0.0);
        let search = RearSearch {
            lo,
            hi: y.c - 1e-4,
            step: 1e-2 * h,
            tol: 1e-14,
            ftol: 1e-12,
        };
        let mut evals = 0;
        let res = solve_rear(
            |d| {
                evals += 1;
                sys.evaluate(y.t, y.c, d, &y.a, &y.a_dot, wake, ws, f)
                    .map(|_| f.p1)
            },
            guess,
            search,
        );
        self.evaluations += evals;
        let rp: RearPoint = res.map_err(|e| match e {
            RearFailure::Reversal { .. } => End::RearReversal,
            RearFailure::NoRoot { lo, hi } => {
                End::Failed(format!("no BV root on ({lo}, {hi}) at t = {}", y.t))
            }
            RearFailure::NotConverged => End::Failed("Brent did not converge".into()),
            RearFailure::Evaluation(e) => failed(e),
            RearFailure::NonFinite { d } => End::Failed(format!("P1 not finite at d = {d}")),
        })?;
        if rp.last.to_bits() != rp.d.to_bits() {
            self.evaluations += 1;
            sys.evaluate(y.t, y.c, rp.d, &y.a, &y.a_dot, wake, ws, f)
                .map_err(failed)?;
        }
        (out.attached, out.p1_edge) = (rp.attached, rp.p1_edge);
        self.slope = rp.slope.or(self.slope);
        Ok(())
    }

    /// P1 at rear point d for the state of `p` (a diagnostic; leaves the workspace holding
    /// the evaluation at p's own d again).
    pub fn p1_at(&mut self, p: &Point, d: f64) -> Option<f64> {
        let (y, mut f) = (&p.y, p.f.clone());
        let (sys, wake, ws) = (self.sys, &self.wake, &mut self.ws);
        let at = |d: f64, ws: &mut BvWorkspace, f: &mut BvRates| {
            sys.evaluate(y.t, y.c, d, &y.a, &y.a_dot, wake, ws, f)
                .ok()
                .map(|_| f.p1)
        };
        let v = at(d, ws, &mut f);
        at(p.f.d, ws, &mut f);
        v
    }

    /// Integrates from the self-similar start to an event; `watch` sees every accepted point.
    pub fn solve(&mut self, watch: &mut Watch) -> (End, f64, Point) {
        let groups = self.sys.groups;
        let n = self.sys.table.layout.n;
        let lambda = start::self_similar(&groups).map_or(f64::NAN, |s| s.lambda);
        let y0 = start::initial_state(&groups, n);
        let y1 = self_similar_step(&y0, lambda, &groups, self.set.dt);
        let blank = || Point {
            y: y0.clone(),
            f: BvRates::zeros(n),
            attached: true,
            p1_edge: None,
        };
        let (mut p, mut star, mut new) = (blank(), blank(), blank());
        p.y = y1;
        if let Err(e) = self.stage(None, true, self.set.dt, &mut p) {
            return (e, p.y.t, p);
        }
        self.freeze(&p);
        watch.start(self, &y0, &p);
        loop {
            if p.y.t >= self.set.t_max * (1.0 - 1e-12) {
                return (End::TimeLimit, p.y.t, p);
            }
            let h = self.step_size(&p);
            predict(&p, h, &mut star.y);
            let guess = (!p.attached).then(|| p.f.d + h * (1.0 / p.f.open_beta - 1.0));
            if let Err(e) = self.stage(guess, self.set.predictor_root, h, &mut star) {
                return (e, p.y.t, p);
            }
            correct(&p, &star, h, &mut new.y);
            let guess = if self.set.predictor_root {
                (!star.attached).then_some(star.f.d).or(guess)
            } else {
                guess.map(|d| {
                    d + 0.5 * h * (1.0 / star.f.open_beta - 1.0)
                        - 0.5 * h * (1.0 / p.f.open_beta - 1.0)
                })
            };
            if let Err(e) = self.stage(guess, true, h, &mut new) {
                return (e, p.y.t, p);
            }
            if let Some((end, x)) = event(&p, &new) {
                watch.end_within(&p, &new, x);
                return (end, p.y.t + x * h, p);
            }
            std::mem::swap(&mut p, &mut new);
            // The watch sees the point with the wake as its evaluation saw it (its own panel
            // not yet frozen), so that it may probe P1 at other d.
            watch.accept(self, &p, h);
            self.freeze(&p);
        }
    }

    fn freeze(&mut self, p: &Point) {
        self.wake
            .push(p.y.t + p.f.d, p.y.t, p.f.g1_open, p.f.g2_open);
    }

    /// The nominal step, cut so that c moves by at most max_dc, and ends on t_max.
    fn step_size(&self, p: &Point) -> f64 {
        let mut h = self.set.dt.min(self.set.t_max - p.y.t);
        let rate = p.f.c_dot.abs();
        if rate * h > self.set.max_dc {
            h = self.set.max_dc / rate;
        }
        h
    }
}

fn failed(e: StageError) -> End {
    End::Failed(e.to_string())
}

/// y* = y + h f.
fn predict(p: &Point, h: f64, out: &mut State) {
    out.t = p.y.t + h;
    out.c = p.y.c + h * p.f.c_dot;
    out.a.copy_from(&p.y.a);
    out.a.axpy(h, &p.y.a_dot, 1.0);
    out.a_dot.copy_from(&p.y.a_dot);
    out.a_dot.axpy(h, &p.f.a_ddot, 1.0);
}

/// y_{n+1} = y + h (f + f*)/2.
fn correct(p: &Point, star: &Point, h: f64, out: &mut State) {
    out.t = star.y.t;
    out.c = p.y.c + 0.5 * h * (p.f.c_dot + star.f.c_dot);
    out.a.copy_from(&p.y.a);
    out.a.axpy(0.5 * h, &p.y.a_dot, 1.0);
    out.a.axpy(0.5 * h, &star.y.a_dot, 1.0);
    out.a_dot.copy_from(&p.y.a_dot);
    out.a_dot.axpy(0.5 * h, &p.f.a_ddot, 1.0);
    out.a_dot.axpy(0.5 * h, &star.f.a_ddot, 1.0);
}

/// The earliest event between two accepted points and its fraction of the step (BV11).
fn event(p0: &Point, p1: &Point) -> Option<(End, f64)> {
    let cross = |e0: f64, e1: f64| (e0 / (e0 - e1)).clamp(0.0, 1.0);
    if p0.f.bracket > 0.0 && p1.f.bracket <= 0.0 {
        return Some((End::WettingJump, cross(p0.f.bracket, p1.f.bracket)));
    }
    let mut best: Option<(End, f64)> = None;
    let mut consider = |e: End, x: f64| {
        if best.as_ref().is_none_or(|(_, b)| x < *b) {
            best = Some((e, x));
        }
    };
    let (y0, y1) = (&p0.y, &p1.y);
    if y1.c >= 1.0 {
        consider(End::FullyWetted, cross(y0.c - 1.0, y1.c - 1.0));
    }
    if y1.a[1] <= 0.0 {
        consider(End::ZeroAngle, cross(y0.a[1], y1.a[1]));
    }
    if 1.0 + p1.f.c_dot <= 0.0 {
        consider(
            End::ContactReversal,
            cross(1.0 + p0.f.c_dot, 1.0 + p1.f.c_dot),
        );
    }
    let (l0, l1) = (y0.c - p0.f.d, y1.c - p1.f.d);
    if l1 <= 1e-3 && l1 < l0 {
        consider(End::Exit, cross(l0 - 1e-3, l1 - 1e-3));
    }
    best
}

/// The self-similar state at t1 (model.md 2.10, with gravity's O(t^2) in a_0): the Heun
/// scheme's first step (the base solver's before issue 9, which now starts from
/// `start::self_similar_state` at a t_1 chosen from its tolerance).
fn self_similar_step(
    y0: &State,
    lambda: f64,
    groups: &plate_impact::params::Groups,
    t1: f64,
) -> State {
    let kappa = groups.kappa;
    let mut y = State {
        t: t1,
        c: lambda * t1,
        a: y0.a.clone(),
        a_dot: y0.a_dot.clone(),
    };
    y.a.axpy(t1, &y0.a_dot, 1.0);
    y.a[0] -= 0.5 * kappa * t1 * t1;
    y.a_dot[0] -= kappa * t1;
    y
}

//! The prototype's results: the model-bv.md BV13 quantities and the checks of BV12 gathered in
//! a [`Summary`] (which `tests/bv_prototype.rs` asserts on), and their printout.

use crate::run::{End, Point, Run};
use crate::watch::{d_at, Probe, Sample, Watch};
use plate_impact::fluid::energy::EnergyResolution;
use plate_impact::separation::energy::bulk_energy;
use plate_impact::separation::table::Part;
use plate_impact::{Case, Numerics, Record};

/// The energy budget at the last accepted point (BV8), units rho alpha^2 U^2 L^2.
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    pub t: f64,
    pub plate_initial: f64,
    pub towing: f64,
    pub jet: f64,
    /// Direct E_f (BV8: plate and wake parts).
    pub fluid: f64,
    pub plate: f64,
    /// |plate initial + towing - (jet + fluid + plate)| / (plate initial + towing).
    pub residual: f64,
}

/// What a prototype run found.
#[derive(Debug, Clone)]
pub struct Summary {
    pub end: End,
    /// The event's time interpolated within the step (A, B, C, breakdown), or the last accepted
    /// point (rear reversal, failures).
    pub t_end: f64,
    /// (c, d, a1, a1_dot) interpolated onto the event.
    pub end_state: Option<(f64, f64, f64, f64)>,
    /// Where P1(0) first falls through zero (linear between the last TE and first BV point).
    pub leaves: Option<f64>,
    /// R: where 1 + d_dot reaches zero, extrapolated linearly from the last two panel speeds.
    pub reversal: Option<f64>,
    /// (F, t, c, d) at the peak force, parabolic in t.
    pub peak: (f64, f64, f64, f64),
    /// Lowest pressure on the patch over the run: (p, t, s), pressure-scale units.
    pub min_pressure: (f64, f64, f64),
    pub max_abs_p1: f64,
    pub max_residual11: f64,
    pub max_t_d: f64,
    /// Largest |zeta_ss| (value, t, s), elastic runs.
    pub max_curvature: (f64, f64, f64),
    pub budget: Budget,
    /// The accepted points, and the end point if the run ended on an event within a step.
    pub samples: Vec<Sample>,
    pub reattached: Vec<f64>,
    /// BV12 items 5, 6 at a few separated points.
    pub probes: Vec<Probe>,
    pub steps: usize,
    pub stages: usize,
    pub evaluations: usize,
}

/// Gathers the results of a finished run (`last`: its last accepted point).
pub fn summarise(run: &mut Run, w: &Watch, end: End, t_end: f64, last: &Point) -> Summary {
    let leaves = w
        .leave
        .map(|((t0, p0), (t1, p1))| t0 + p0 / (p0 - p1) * (t1 - t0));
    Summary {
        reversal: (end == End::RearReversal).then(|| reversal_time(run)),
        end,
        t_end,
        end_state: w.end.map(|e| (e.c, e.d, e.a1, e.a1_dot)),
        leaves,
        peak: w.peak(),
        min_pressure: w.min_pressure,
        max_abs_p1: w.max_abs_p1,
        max_residual11: w.max_residual11,
        max_t_d: w.max_t_d,
        max_curvature: w.max_curvature,
        budget: budget(run, w, last),
        samples: w.samples(),
        reattached: w.reattached.clone(),
        probes: w.probes.clone(),
        steps: w.hist.len() - 1,
        stages: run.stages,
        evaluations: run.evaluations,
    }
}

fn budget(run: &mut Run, w: &Watch, p: &Point) -> Budget {
    let ws = &mut run.ws;
    let table = run.sys.table;
    table.eval_into(p.f.d, p.y.c, Part::Spectral, &mut ws.vals, &mut ws.scratch);
    let (a, ad) = (p.y.a.as_slice(), p.y.a_dot.as_slice());
    let res = EnergyResolution::default();
    let fluid = bulk_energy(&ws.vals, &run.wake, 0.0, p.y.t, a, ad, res);
    let plate = run.sys.plate_energy(&p.y.a, &p.y.a_dot);
    let input = w.plate_initial + w.work.towing;
    Budget {
        t: p.y.t,
        plate_initial: w.plate_initial,
        towing: w.work.towing,
        jet: w.work.jet,
        fluid,
        plate,
        residual: (input - (w.work.jet + fluid + plate)).abs() / input,
    }
}

/// 1 + d_dot extrapolated linearly to zero from the speeds of the last two panels (each the
/// mean speed of the rear point over its step, placed at the step's middle).
fn reversal_time(run: &Run) -> f64 {
    let wk = &run.wake;
    let n = wk.len();
    if n < 3 {
        return f64::NAN;
    }
    let speed = |j: usize| {
        let (x0, t0) = (wk.xi[j - 1], wk.t[j - 1]);
        ((wk.xi[j] - x0) / (wk.t[j] - t0), 0.5 * (wk.t[j] + t0))
    };
    let ((s1, t1), (s2, t2)) = (speed(n - 2), speed(n - 1));
    t2 + s2 * (t2 - t1) / (s1 - s2)
}

impl Summary {
    /// Prints the summary; `times`: (run, table build) in seconds.
    pub fn print(&self, case: &Case, times: (f64, f64)) {
        let sc = case.scales();
        let kn = sc.force_n_per_m / 1e3;
        println!("termination: {:?} at t_end = {:.7}", self.end, self.t_end);
        if let Some((c, d, a1, a1_dot)) = self.end_state {
            println!("  end state: c = {c:.4}, d = {d:.4}, a1 = {a1:.4}, a1_dot = {a1_dot:.3}");
        }
        if let Some(t) = self.reversal {
            println!("  rear reversal: 1 + d_dot -> 0 at t = {t:.5} (last two panels, linear)");
        }
        match self.leaves {
            Some(t) => println!("leaves the trailing edge: t = {t:.5}"),
            None => println!("leaves the trailing edge: never"),
        }
        if !self.reattached.is_empty() {
            println!("re-attached at t = {:?}", self.reattached);
        }
        let (f, t, c, d) = self.peak;
        println!(
            "peak force: {:.2} kN/m at t = {t:.4}, c = {c:.4}, d = {d:.4}",
            f * kn
        );
        let (p, tp, sp) = self.min_pressure;
        let kpa = p * sc.pressure_pa / 1e3;
        println!("min pressure on the patch: {p:.2e} of the scale ({kpa:.1} kPa) at t = {tp:.4}, s = {sp:.3}");
        println!(
            "max |P1| while separated: {:.1e}; max |residual (11')|: {:.1e}; max |T_d|: {:.1e}",
            self.max_abs_p1, self.max_residual11, self.max_t_d
        );
        if self.max_curvature.0 > 0.0 {
            let (k, tk, sk) = self.max_curvature;
            let mpa = k * sc.stress_pa / 1e6;
            println!(
                "max bending stress (6 D kappa/h^2): {mpa:.1} MPa at t = {tk:.4}, s = {sk:.2}"
            );
        }
        let ds: Vec<String> = [0.15, 0.19, 0.29, 0.39, 0.45, 0.46]
            .iter()
            .filter_map(|t| d_at(&self.samples, *t).map(|d| format!("{d:.4} ({t})")))
            .collect();
        println!("d(t): {}", ds.join(", "));
        let b = self.budget;
        println!(
            "energy at t = {:.4}: plate initial {:.4}, towing {:.4}, jet {:.4}, fluid {:.4}, plate {:.4}; residual {:.1e}",
            b.t, b.plate_initial, b.towing, b.jet, b.fluid, b.plate, b.residual
        );
        for pr in &self.probes {
            let gaps: Vec<String> = pr
                .gap
                .iter()
                .map(|(r, g)| {
                    format!(
                        "{g:.3e} = {:.4} r^2.5 = {:.4} r^1.5 (r {r:.0e})",
                        g / r.powf(2.5),
                        g / r.powf(1.5)
                    )
                })
                .collect();
            let (p3, v) = (pr.p3.first().map_or(f64::NAN, |x| x.1), pr.speed);
            println!(
                "probe t = {:.4}: P1 {:.4e}, 1 + d_dot {v:.4}, 2 P3/(5 (1 + d_dot)^2) {:.4}, gap {}",
                pr.t,
                pr.p1,
                2.0 * p3 / (5.0 * v * v),
                gaps.join("; ")
            );
            if pr.scan.is_empty() {
                continue;
            }
            let changes = pr
                .scan
                .windows(2)
                .filter(|w| (w[0].1 < 0.0) != (w[1].1 < 0.0))
                .count();
            let rising = pr.scan.windows(2).take_while(|w| w[1].1 > w[0].1).count() + 1;
            let until = pr.scan[rising.min(pr.scan.len()) - 1].0;
            let p3: Vec<String> = pr
                .p3
                .iter()
                .map(|(f, r)| format!("{r:.4} ({f:.1e})"))
                .collect();
            println!(
                "probe t = {:.4}, d = {:.4}, c = {:.4}: P1(d') on ({:.4}, {:.4}) has {changes} sign change(s), increasing up to d' = {until:.4}; p/(s-d)^1.5 = {}",
                pr.t, pr.d, pr.c, pr.scan[0].0, pr.scan.last().map_or(f64::NAN, |x| x.0), p3.join(", ")
            );
        }
        let per = self.evaluations as f64 / self.stages as f64;
        println!(
            "cost: {} steps, {} stages, {} evaluations ({per:.2} per stage), {:.3} s (table build {:.3} s)",
            self.steps, self.stages, self.evaluations, times.0, times.1
        );
    }
}

/// The history, about 40 lines.
pub fn print_history(case: &Case, samples: &[Sample]) {
    let kn = case.scales().force_n_per_m / 1e3;
    for s in samples.iter().step_by((samples.len() / 40).max(1)) {
        let mode = if s.attached { "TE" } else { "BV" };
        println!(
            "  t {:.4} c {:.4} d {:.4} F {:8.2} kN/m P1 {:+.3e} {mode}",
            s.t,
            s.c,
            s.d,
            s.force * kn,
            s.p1
        );
    }
}

/// BV12 item 1: the library's base solver at the same step, for comparison with a pinned run.
pub fn compare_base(case: &Case, model: &plate_impact::Model, numerics: &Numerics) {
    let s = plate_impact::solve(case.groups(), model, numerics, Record::Regime);
    let kn = case.scales().force_n_per_m / 1e3;
    println!(
        "base solver: {} at t_end = {:.7}, peak {:.3} kN/m at t = {:.4}, {} steps",
        s.termination,
        s.t_end,
        s.peak.force * kn,
        s.peak.t,
        s.steps
    );
}

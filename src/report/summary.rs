//! The run summary for the terminal: the figures of a [`RunReport`] to the digits the default
//! tolerance earns ([`super::digits`]), with the design criteria and the notes on settings.

use super::digits::{at_place, Bound, Earned, STIFF_GAMMA};
use super::{ModelLabel, RunReport};
use crate::error::show;
use crate::numerics::Numerics;
use crate::termination::Termination;

/// The energy residual (of the energy put in) above which the summary says the budget does
/// not close: twenty times the convergence study's worst (5.2e-5), ten times the solver's
/// acceptance criterion (1e-4). A plate of rho_S = 1e-6 kg/m3 ends at 5.7e-2, no smaller at a tighter
/// tolerance.
pub const ENERGY_RESIDUAL_NOTE: f64 = 1e-3;

/// The figures of a run as the summary prints them, each to its earned digits: the one place
/// the text of a figure is made (the summary, the cavitation line, the comparison lines of
/// `run`, the Python repr).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Printed {
    pub t_end: String,
    pub t_end_s: String,
    pub peak_force: String,
    pub t_peak: String,
    pub c_at_peak: String,
    pub impulse: String,
    pub min_pressure: String,
    /// ambient + min_pressure, to the digit of min_pressure.
    pub absolute_pressure: String,
    pub min_pressure_t: String,
    pub min_pressure_s: String,
    pub stress: String,
    pub stress_t: String,
    pub stress_s: String,
    /// max_bending_stress over the yield stress, when known.
    pub stress_to_yield: Option<String>,
}

impl RunReport {
    /// The error bounds of this run's figures: those measured for its separation model and
    /// ending, and for a stiff elastic plate.
    pub fn earned(&self) -> &'static Earned {
        Earned::of(self.case.separation, self.termination, self.stiff())
    }

    /// Whether the plate is elastic with gamma >= [`STIFF_GAMMA`].
    fn stiff(&self) -> bool {
        self.case.modes > 2 && self.case.groups().gamma >= STIFF_GAMMA
    }

    /// The figures of this run as the summary prints them.
    pub fn printed(&self) -> Printed {
        let e = self.earned();
        let t = self.t_end;
        let p_scale = self.scales.pressure_pa / 1e3;
        let min_p = self.min_pressure_kpa;
        let absolute = self.criteria.ambient_pressure_kpa + min_p;
        Printed {
            t_end: e.t_end.show(t, t),
            t_end_s: e.t_end.show(self.t_end_s, self.t_end_s),
            peak_force: e.force.show(self.peak_force_kn_per_m, 0.0),
            t_peak: e.t_peak.show(self.t_peak, t),
            c_at_peak: e.c_at_peak.show(self.c_at_peak, 1.0),
            impulse: e.impulse.show(self.impulse_kn_s_per_m, 0.0),
            min_pressure: e.pressure.show(min_p, p_scale),
            absolute_pressure: match e.pressure.place(min_p, p_scale) {
                Some(p) => at_place(absolute, p),
                None => format!("{absolute}"),
            },
            min_pressure_t: e.pressure_t.show(self.min_pressure_t, t),
            min_pressure_s: e.pressure_s.show(self.min_pressure_s, 1.0),
            stress: e.stress.show(self.max_bending_stress_mpa, 0.0),
            stress_t: e.stress_t.show(self.max_bending_stress_t, t),
            stress_s: e.stress_s.show(self.max_bending_stress_s, 1.0),
            stress_to_yield: self.stress_to_yield.map(|r| e.stress.show(r, 0.0)),
        }
    }

    /// The energy budget's line: every term to the one place its bound gives the energy put
    /// in (the terms add up to it, less the residual).
    fn energy_line(&self) -> String {
        let (b, unit) = (&self.energy.budget, self.energy.unit_kj_per_m);
        let e = self.earned();
        let input = b.plate_initial + b.towing;
        let term = |x: f64| match e.energy.place(x, input) {
            Some(p) => at_place(x, p),
            None => format!("{x}"),
        };
        let damped = match b.dissipated {
            0.0 => String::new(),
            d => format!(" + damping {}", term(d)),
        };
        format!(
            "energy at t = {} (units {} kJ/m): plate {} + towing {} -> jet {} + fluid {} + plate {}{damped}; residual {:.1e}\n",
            e.t_end.show(b.t, self.t_end),
            // The unit is exact: four figures (relative 1e-4), as the paper's 74.75.
            Bound::relative(1e-4).show(unit, 0.0),
            term(b.plate_initial),
            term(b.towing),
            term(b.jet),
            term(b.fluid),
            term(b.plate_final),
            b.residual_rel
        )
    }

    /// What the summary says after a load that is not converged (`peak_force_converged`,
    /// `min_pressure_converged`), and why.
    fn unconverged_note(&self, converged: bool) -> &'static str {
        match (converged, self.termination) {
            (true, _) => "",
            (false, Termination::WettingJump) => " (not converged: wetting-jump spike)",
            (false, Termination::Failed) => " (not converged: the run failed)",
            // solver::solution::NEAR_JUMP_SPEED: a load still growing at a runaway spray root.
            (false, _) => " (not converged: the end spike of an approaching wetting jump)",
        }
    }

    /// The first lines: the plate, the impact and its nondimensional groups.
    fn case_lines(&self) -> String {
        let c = &self.case;
        let g = &self.nondimensional;
        format!(
            "plate: length L = {} m, thickness h = {} m, density rho_S = {} kg/m3, flexural \
             rigidity D = {} N m ({})\n\
             impact: horizontal speed U = {} m/s, angle of attack alpha = {} deg, descent speed \
             V = {} m/s\n\
             nondimensional: plate mass mu = {}, stiffness gamma = {}, gravity kappa = {}, \
             descent v0 = V/(alpha U) = {}\n",
            show(c.plate.length_m),
            show(c.plate.thickness_m),
            show(c.plate.density_kg_m3),
            significant(c.plate.rigidity_n_m),
            match c.damping_ratio {
                0.0 => ModelLabel(c.modes).short(),
                // A rigid plate has no elastic mode: the damping (of those modes) does nothing.
                z if c.modes <= 2 => format!(
                    "{}; damping {} of critical: none, no elastic mode",
                    ModelLabel(c.modes).short(),
                    show(z)
                ),
                z => format!(
                    "{}, damping {} of critical",
                    ModelLabel(c.modes).short(),
                    show(z)
                ),
            },
            show(c.u_m_s),
            show(c.alpha_deg),
            show(c.v_m_s),
            group(g.mu, 6),
            group(g.gamma, 6),
            group(g.kappa, 6),
            group(g.v0, 6),
        )
    }

    /// A human summary for the terminal.
    pub fn summary(&self) -> String {
        let f = self.printed();
        let mut s = self.case_lines();
        s.push_str(&format!(
            "termination: {}{}\n\
             t_end = {} L/U ({} s), {} steps ({} rejected), {}\n\
             peak force {} kN/m{} at t = {} (c = {}); impulse {} kN s/m; c_dot(0) = {}\n\
             min pressure {} kPa{} at t = {}, s = {}; {}\n",
            self.termination.words(),
            self.failure
                .as_ref()
                .map(|f| format!(" ({})", f.message))
                .unwrap_or_default(),
            f.t_end,
            f.t_end_s,
            self.steps,
            self.rejected_steps,
            match self.dt {
                Some(dt) => format!("fixed dt = {dt:.3e}"),
                None => format!("tolerance {:.1e}", self.numerics.tolerance),
            },
            f.peak_force,
            self.unconverged_note(self.peak_force_converged),
            f.t_peak,
            f.c_at_peak,
            f.impulse,
            group(self.c_dot_initial, 5),
            f.min_pressure,
            self.unconverged_note(self.min_pressure_converged),
            f.min_pressure_t,
            f.min_pressure_s,
            // The rigid plate's stress is not computed (the JSON's 0): no bending to report.
            if self.case.modes == 2 {
                "max bending stress: none (a rigid plate does not bend)".to_string()
            } else {
                format!(
                    "max bending stress {} MPa at t = {}, s = {}",
                    f.stress, f.stress_t, f.stress_s
                )
            },
        ));
        s.push_str(&self.energy_line());
        s.push_str(&self.design_summary(&f));
        if let Some(sep) = &self.separation {
            s.push_str(&sep.summary(&self.earned().separation, self.t_end));
        }
        s.push_str(&format!(
            "Wagner condition (11) residual max {:.1e}\n",
            self.wagner_residual_max
        ));
        s.push_str(&self.convergence_note());
        s.push_str(&self.stiffness_note());
        s.push_str(&self.energy_note());
        s.push_str(&self.resolution_note());
        s.push_str(&self.modes_note());
        s
    }

    /// With `modes: "auto"`: the mode count chosen and whether it is converged
    /// ([`crate::modes_rule`]).
    fn modes_note(&self) -> String {
        let Some(m) = &self.modes_auto else {
            return String::new();
        };
        let tried: Vec<String> = m.tried.iter().map(|n| n.to_string()).collect();
        let verdict = if m.modes_converged {
            format!("converged (at most {})", crate::modes_rule::SHARE_MAX)
        } else if m.last_mode_share <= crate::modes_rule::SHARE_MAX {
            // Small, but of a run that failed at every count: nothing is converged.
            "NOT converged: the run failed at every mode count".to_string()
        } else {
            format!(
                "NOT converged in the mode count (above {} at the cap of {} modes): class and \
                 figures may change with more modes (docs/convergence.md, \"Mode count\")",
                crate::modes_rule::SHARE_MAX,
                crate::modes_rule::AUTO_MAX
            )
        };
        format!(
            "modes: auto chose {} (tried {}); the last mode's share of the curvature {:.2e}: \
             {verdict}\n",
            self.case.modes,
            tried.join(", "),
            m.last_mode_share
        )
    }

    /// A note when the sine terms are set below the automatic ceil(lambda_max) + 16, the ones
    /// the convergence study checks: fewer move the figures (8 for the paper's case: the lowest
    /// pressure by 4 %). (The quadrature only sets the reference integrals; the table has its
    /// own rule, and 16 points give the paper's run bit for bit.)
    fn resolution_note(&self) -> String {
        let modes = crate::plate::Modes::new(self.case.modes);
        let lmax = (0..modes.len())
            .map(|k| modes.lambda(k))
            .fold(0.0, f64::max);
        let auto = Numerics::default().sine_terms_for(lmax);
        let mut s = String::new();
        if let Some(n) = self.numerics.sine_terms.filter(|n| *n < auto) {
            s.push_str(&format!(
                "note: {n} sine terms, fewer than the automatic {auto} the convergence study \
                 checks; compare with the default before trusting these digits\n"
            ));
        }
        s
    }

    /// A note for a stiff elastic plate, whose lowest pressure and stress print to fewer digits.
    fn stiffness_note(&self) -> String {
        if !(self.stiff() && self.case.separation.is_trailing_edge()) {
            return String::new();
        }
        format!(
            "note: a stiff plate (gamma = {:.0} >= {STIFF_GAMMA}): its lowest pressure (and where \
             and when), its bending stress and the time of its peak force converge only to ~1 % \
             at the default tolerance, its peak force to 0.1 %, and they print to those digits \
             (docs/numerics.md, \"Stiff plates\")\n",
            self.case.groups().gamma
        )
    }

    /// A note when the energy budget does not close: above [`ENERGY_RESIDUAL_NOTE`] the run is
    /// outside what the convergence study covers (its 18 cases close to 5.2e-5 or better).
    fn energy_note(&self) -> String {
        let r = self.energy.budget.residual_rel;
        if r.abs() > ENERGY_RESIDUAL_NOTE {
            format!(
                "note: the energy budget does not close (residual {r:.1e} of the energy put in, \
                 above {ENERGY_RESIDUAL_NOTE:.0e}): this plate or impact is outside what the \
                 convergence study covers; do not trust these figures without a check\n"
            )
        } else {
            String::new()
        }
    }

    /// A note under the summary when its digits come from settings looser than the default,
    /// the only ones whose figures the convergence study checks (docs/convergence.md): a
    /// fixed step, or a tolerance above the default. Python's `run()` warns with it.
    pub fn convergence_note(&self) -> String {
        let default = Numerics::TOLERANCE;
        match self.dt {
            Some(dt) => format!(
                "note: fixed dt = {dt:.1e} is for convergence studies; its figures are converged \
                 only where dt resolves the run (compare with dt / 10, or drop --dt: the default \
                 tolerance {default:.0e} is checked to converge)\n"
            ),
            None if self.numerics.tolerance > default => format!(
                "note: tolerance {:.1e} is looser than the default {default:.0e}, the one whose \
                 figures are checked to converge (docs/convergence.md); compare with a tighter \
                 run before trusting these digits\n",
                self.numerics.tolerance
            ),
            None => String::new(),
        }
    }

    /// The design criteria in words: cavitation, and the stress against yield when known.
    fn design_summary(&self, f: &Printed) -> String {
        let c = &self.criteria;
        let mut s =
            match self.cavitation {
                Some(cav) => format!(
                "cavitation: {} (ambient {} kPa + min {} kPa = {} kPa absolute, vapour {} kPa)\n",
                if cav { "yes, the suction is not physical" } else { "no" },
                c.ambient_pressure_kpa,
                f.min_pressure,
                f.absolute_pressure,
                c.vapour_pressure_kpa
            ),
                None => format!(
                "cavitation: unknown (min {} kPa of a run ending {}: not a converged minimum)\n",
                f.min_pressure,
                self.termination.words()
            ),
            };
        match (&f.stress_to_yield, self.stress_to_yield, c.yield_stress_pa) {
            (Some(text), Some(r), Some(y)) if r.is_finite() => s.push_str(&format!(
                "bending stress / yield stress: {text} (yield {:.0} MPa)\n",
                y / 1e6
            )),
            (_, Some(_), Some(_)) if self.case.modes == 2 => {
                s.push_str("bending stress / yield stress: none (a rigid plate does not bend)\n")
            }
            _ => {}
        }
        s
    }
}

/// A nondimensional group (or c_dot(0), with five decimals): six decimals, or six figures in
/// exponent form outside [1e-4, 1e6) (`run --u-m-s 1e-6` has gamma = 2.06887e14, which six
/// decimals wrote with 21 digits, the last five beyond a double's).
/// A value computed from the inputs (D from E, h and nu) to six significant digits, trailing
/// zeros dropped: 2.86e6, 1.23077e6 (not 1230769.230769231).
fn significant(x: f64) -> String {
    if !x.is_finite() || x.abs() < 1e-300 {
        return format!("{x}");
    }
    let s = format!("{x:.5e}");
    let (mantissa, exp) = s.split_once('e').expect("exponent form");
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    match exp.parse::<i32>() {
        Ok(0) => mantissa.to_string(),
        _ => format!("{mantissa}e{exp}"),
    }
}

fn group(x: f64, decimals: usize) -> String {
    let a = x.abs();
    if !x.is_finite() || a < 1e-300 || (1e-4..1e6).contains(&a) {
        format!("{x:.decimals$}")
    } else {
        format!("{x:.5e}")
    }
}

//! The result of one run ([`Solution`]) and the run's finish: the energy budget at the end
//! point, the impulse and the monitors' values.

use super::monitors::{EnergyBudget, Extremum, Peak};
use super::{Ending, Failure, History, Record, Run};
use crate::fluid::wake::moving::MovingWake;
use crate::fluid::wake::Wake;
use crate::rear::RearLaw;
use crate::rear::SeparationSummary;
use crate::termination::Termination;

/// The result of one run, nondimensional (see [`crate::params::Scales`]).
#[derive(Debug, Clone)]
pub struct Solution {
    pub termination: Termination,
    /// For `failed`: what failed and when (t_end is that time).
    pub failure: Option<Failure>,
    pub t_end: f64,
    /// The fixed time step, or `None` under error control.
    pub dt: Option<f64>,
    /// Accepted steps, rejected attempts and evaluations of the system.
    pub steps: usize,
    pub rejected: usize,
    pub evaluations: usize,
    /// c_dot at t = 0, the self-similar lambda.
    pub c_dot_initial: f64,
    pub peak: Peak,
    /// Lowest pressure on the wetted part over the run.
    pub min_pressure: Extremum,
    /// False in a run that ends in a wetting jump: the pressure is singular there (model.md
    /// 2.6), and at the default tolerance the lowest sample may even come before the jump
    /// (alpha 2 deg, V 8.7 m/s: -362 kPa at t = 0.0723 at 2e-6, -28 801 kPa at the jump at
    /// 2e-7); and where it is the end spike of an approaching jump ([`NEAR_JUMP_SPEED`]).
    pub min_pressure_converged: bool,
    /// Largest |zeta_ss| along the plate over the run (bending).
    pub max_curvature: Extremum,
    /// The last mode's share of the curvature, max_t lambda_{N-1}^2 |a_{N-1}| over
    /// max_t sum_k lambda_k^2 |a_k| (0 for a rigid plate): the mode-count indicator of
    /// [`crate::modes_rule`].
    pub last_mode_share: f64,
    /// The impulse of the hydrodynamic force over the run, int F dt = mu (a_dot_0(t_end) -
    /// a_dot_0(0)) + mu kappa t_end (units alpha rho U L^2): finite and converged also where
    /// the force ends in the singular spike of a wetting jump.
    pub impulse: f64,
    pub energy: EnergyBudget,
    /// Largest |residual of (11)| over the run.
    pub wagner_residual_max: f64,
    pub history: Option<History>,
    /// The frozen wake up to the end (Record::Full; the base model only).
    pub wake: Option<Wake>,
    /// The frozen moving wake up to the end (Record::Full; the Brillouin-Villat variant only).
    pub moving_wake: Option<MovingWake>,
    /// The separation point (the Brillouin-Villat variant only).
    pub separation: Option<SeparationSummary>,
}

/// The spray-root speed 1 + c_dot at the end of a run above which a load still growing there
/// (its extremum the last sample) is the spike of an approaching wetting jump, not converged:
/// the run reached its end (c = 1, fully wetted) just before the bracket of model.md 2.6
/// vanished, and the load grows like 1/B towards the jump, so its value is set by how close
/// to the singularity the end falls. In `sweeps/fig2a-elastic.json` the 46 fully wetted cells
/// whose peak force is the last sample all end at 1 + c_dot >= 71 (up to 2e5), and their peaks
/// are 0.24 % to 3.4 % below the run 100 times tighter (15 of them by more than the 0.5 % the
/// convergence study allows; one is a wetting jump at every tighter tolerance); the paper's
/// case ends at 2.45, its peak well before the end, and no fully wetted cell of the rigid map
/// ends above 10 with its peak at the end. 10 is [`super::control::FIXED_SPEED`], the speed the
/// paper's runs stay below until the last 1 % of c.
pub const NEAR_JUMP_SPEED: f64 = super::control::FIXED_SPEED;

/// The spray-root speed at a zero-angle end above which a load still growing there is the
/// spike of an approaching wetting jump, not converged: steel h 10 mm, V 10 m/s
/// (`sweeps/thickness-steel.json`) ends at 1 + c_dot = 52 with its peak force 1.7 % and its
/// lowest pressure 1.9 % off the run at tolerance 2e-9; the rigid 8 deg, 4 m/s plate's steep
/// rise as a_1 -> 0 ends at 15 and is converged (469.38 kN/m, 469.45 at 2e-8).
pub const ZERO_ANGLE_JUMP_SPEED: f64 = 30.0;

impl<F: RearLaw> Run<'_, F> {
    /// The solution: the energy budget at the end point, the monitors' values.
    pub(super) fn finish(mut self, ending: Ending) -> Solution {
        // A wetting jump's loads are singular; a failed run's are no answer at all.
        let singular = matches!(ending.class, Termination::WettingJump | Termination::Failed);
        // The end spike of an approaching jump: a load still growing as c reaches 1 at a fast
        // spray root; or as a_1 reaches 0 at a faster one ([`ZERO_ANGLE_JUMP_SPEED`]).
        let speed = self.p.one_plus_c_dot();
        let spike = match ending.class {
            Termination::FullyWetted => speed > NEAR_JUMP_SPEED,
            Termination::ZeroAngle => speed > ZERO_ANGLE_JUMP_SPEED,
            _ => false,
        };
        let (force_at_end, suction_at_end) = self.monitors.extrema_at_end();
        // The tolerance the loads' conditioning is judged at (none with a fixed step).
        let tol = match self.numerics.dt {
            Some(_) => f64::NAN,
            None => self.numerics.tolerance,
        };
        let p = &self.p.y;
        let plate_final = self.sys.plate_energy(&p.a, &p.a_dot);
        let wanted = self.record != Record::Regime && ending.class != Termination::Failed;
        let fluid = if wanted && p.c > 0.0 {
            self.flow.bulk_energy(p)
        } else {
            f64::NAN
        };
        let energy = EnergyBudget::new(p.t, self.plate_initial, &self.work, fluid, plate_final);
        let g = self.sys.groups;
        let impulse = g.mu * (p.a_dot[0] - self.y0.a_dot[0]) + g.mu * g.kappa * p.t;
        Solution {
            termination: ending.class,
            failure: ending.failure,
            t_end: ending.t_end,
            dt: self.numerics.dt,
            steps: self.steps,
            rejected: self.rejected,
            evaluations: self.evaluations,
            c_dot_initial: self.lambda,
            peak: self.monitors.peak(singular || (spike && force_at_end), tol),
            min_pressure: self.monitors.min_pressure(),
            min_pressure_converged: !(singular || (spike && suction_at_end))
                && self.monitors.min_pressure_resolved(tol),
            max_curvature: self.monitors.max_curvature(),
            last_mode_share: self.monitors.last_mode_share(),
            impulse,
            energy,
            wagner_residual_max: self.monitors.wagner_residual_max,
            history: self.history,
            separation: self.flow.summary(),
            moving_wake: (self.record == Record::Full)
                .then(|| self.flow.take_panels())
                .flatten(),
            wake: (self.record == Record::Full)
                .then(|| self.flow.into_wake())
                .flatten(),
        }
    }
}

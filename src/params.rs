//! Physical inputs in SI and the nondimensional groups of \[P\] section 2; model.md 1.2-1.3.
//!
//! - mu = rho_S h / (rho_F L): plate mass over fluid mass;
//! - gamma = D / (rho_F L^3 U^2): plate rigidity;
//! - kappa = g L / (alpha U^2): gravity on the plate;
//! - v0 = V / (alpha U): initial descent speed, of order one.
//!
//! Scales (model.md 1.2): length L, time L/U, pressure alpha rho_F U^2, force per span
//! alpha rho_F U^2 L, energy per span rho_F alpha^2 U^2 L^2; plate deflection alpha L zeta.

use crate::error::{check_closed, check_count, check_open_closed, InputError};
use serde::{Deserialize, Serialize};

/// Largest angle of attack accepted, degrees: the theory is linear in alpha (alpha << 1).
pub const ALPHA_MAX_DEG: f64 = 20.0;
/// Largest number of modes accepted. The paper's peak has settled by 6-9 modes (model.md 4.2);
/// 16 lets `modes: "auto"` (at most [`crate::modes_rule::AUTO_MAX`] = 12) be checked against
/// N + 4 (docs/convergence.md, "Mode count").
pub const MODES_MAX: usize = 16;

/// Largest deflection scale over thickness, alpha L / h (docs/model.md 6, "Validity in h"):
/// the thinnest plates of the mode study deflect by ~1 % of alpha L (1 mm steel, 2.4 m: the
/// elastic amplitudes sum to 0.9-1.2 % of it), so a plate at alpha L = 1000 h would deflect
/// ~10 h, an order of magnitude past the small-deflection theory's w << h.
pub const DEFLECTION_PER_THICKNESS_MAX: f64 = 1000.0;

/// The plate's material and size.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Plate {
    /// L, m.
    pub length_m: f64,
    /// h, m.
    pub thickness_m: f64,
    /// rho_S, kg/m^3.
    pub density_kg_m3: f64,
    /// D = E h^3 / (12 (1 - nu^2)), N m.
    pub rigidity_n_m: f64,
}

impl Plate {
    /// The paper's steel plate (\[P\] section 4): L = 2.4 m, h = 0.054 m, rho_S = 7850 kg/m^3,
    /// D = 2860 kN m.
    pub const PAPER_STEEL: Plate = Plate {
        length_m: 2.4,
        thickness_m: 0.054,
        density_kg_m3: 7850.0,
        rigidity_n_m: 2.86e6,
    };

    /// A named preset.
    pub fn preset(name: &str) -> Option<Plate> {
        match name {
            "paper-steel" => Some(Self::PAPER_STEEL),
            _ => None,
        }
    }

    pub const PRESETS: &'static [&'static str] = &["paper-steel"];

    /// Mass per unit area rho_S h, kg/m^2.
    pub fn mass_kg_m2(&self) -> f64 {
        self.density_kg_m3 * self.thickness_m
    }
}

/// Water and gravity; the defaults are the paper's presumed values (model.md 1.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Environment {
    /// rho_F, kg/m^3 (default 1000: 1025 moves the paper case further from \[P\], model.md 1.3).
    pub water_density_kg_m3: f64,
    /// g, m/s^2 (default 9.81).
    pub gravity_m_s2: f64,
}

impl Default for Environment {
    fn default() -> Self {
        Self {
            water_density_kg_m3: 1000.0,
            gravity_m_s2: 9.81,
        }
    }
}

/// How the flow leaves the plate at the rear: the model of \[P\] (trailing edge, Kutta) or early
/// detachment at a Brillouin-Villat point d (issue 13, model-bv.md; `crate::separation`).
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Separation {
    /// The flow leaves the trailing edge (docs/model.md; \[P\]). Also read as the CLI spells it.
    #[default]
    #[serde(alias = "trailing-edge")]
    TrailingEdge,
    /// The rear point d is free and set by P1 = 0 (docs/model.md, "Early water detachment").
    #[serde(alias = "brillouin-villat")]
    BrillouinVillat,
}

impl Separation {
    /// The JSON name.
    pub fn name(&self) -> &'static str {
        match self {
            Separation::TrailingEdge => "trailing_edge",
            Separation::BrillouinVillat => "brillouin_villat",
        }
    }

    /// Whether this is the base model (its outputs carry no separation fields).
    pub fn is_trailing_edge(&self) -> bool {
        *self == Separation::TrailingEdge
    }
}

/// One impact: plate, speeds, angle, environment, the number of modes and the separation
/// model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Case {
    pub plate: Plate,
    /// U, horizontal speed, m/s.
    pub u_m_s: f64,
    /// alpha, initial angle of attack, degrees.
    pub alpha_deg: f64,
    /// V, initial descent speed, m/s.
    pub v_m_s: f64,
    pub environment: Environment,
    /// Number of dry modes k = 0..modes-1 (2 = rigid plate).
    pub modes: usize,
    /// The separation model (default trailing edge; absent from the JSON then).
    #[serde(default, skip_serializing_if = "Separation::is_trailing_edge")]
    pub separation: Separation,
    /// zeta, modal structural damping of the elastic modes k >= 2 as a fraction of critical
    /// (model-bv-retreat.md R6; default 0, \[P\]'s undamped plate; absent from the JSON then).
    #[serde(default, skip_serializing_if = "is_undamped")]
    pub damping_ratio: f64,
}

/// Largest damping ratio accepted. The damping force enters the time stepper with the rest of
/// the forcing (docs/numerics.md, "Structural damping"), which is stable while 2 zeta times
/// the stiffest mode's turn per step stays moderate: measured (7-12 modes, tolerance 2e-6) every
/// run of D = 2.86e6 to 1e15 N m ends in its class at zeta 0.2 and D = 1e12 at 0.3, but
/// D = 1e12 at 0.5 and D = 1e10 at 1 need 14 000 to 50 000 steps (the step bound). Plates'
/// structural damping is 0.5-5 % of critical.
pub const DAMPING_RATIO_MAX: f64 = 0.2;

/// Whether a damping ratio is the undamped default (its field is then left out of the JSON).
pub fn is_undamped(zeta: &f64) -> bool {
    *zeta == 0.0
}

impl Case {
    /// The paper's case: steel plate, U = 24 m/s, alpha = 8.6 deg, V = 6 m/s, 7 modes.
    pub fn paper() -> Self {
        Self {
            plate: Plate::PAPER_STEEL,
            u_m_s: 24.0,
            alpha_deg: 8.6,
            v_m_s: 6.0,
            environment: Environment::default(),
            modes: 7,
            separation: Separation::TrailingEdge,
            damping_ratio: 0.0,
        }
    }

    /// Every input within its allowed range (canonical field names).
    pub fn validate(&self) -> Result<(), InputError> {
        let p = &self.plate;
        check_open_closed("length_m", p.length_m, 0.0, 1e3)?;
        check_open_closed("thickness_m", p.thickness_m, 0.0, 1e3)?;
        // L / 5 rather than 0.2 L: the bound prints as the user would write it (2e-10 for
        // L = 1e-9, not 2.0000000000000003e-10).
        let h_max = p.length_m / 5.0;
        if p.thickness_m > h_max {
            return Err(InputError::new(
                "thickness_m",
                p.thickness_m,
                format!(
                    "must be in (0, 0.2 length_m = {}] (thin plate, h/L << 1; length_m = {})",
                    crate::error::show(h_max),
                    crate::error::show(p.length_m)
                ),
            ));
        }
        check_open_closed("density_kg_m3", p.density_kg_m3, 0.0, 1e5)?;
        check_open_closed("rigidity_n_m", p.rigidity_n_m, 0.0, 1e15)?;
        check_open_closed("u_m_s", self.u_m_s, 0.0, 1e3)?;
        check_open_closed("alpha_deg", self.alpha_deg, 0.0, ALPHA_MAX_DEG)?;
        self.check_deflection_scale()?;
        check_open_closed("v_m_s", self.v_m_s, 0.0, 1e3)?;
        check_open_closed(
            "water_density_kg_m3",
            self.environment.water_density_kg_m3,
            0.0,
            1e5,
        )?;
        check_closed("gravity_m_s2", self.environment.gravity_m_s2, 0.0, 1e3)?;
        check_count("modes", self.modes, 2, MODES_MAX)?;
        check_closed("damping_ratio", self.damping_ratio, 0.0, DAMPING_RATIO_MAX)?;
        Ok(())
    }

    /// The thinnest plate of the model: h >= alpha L / [`DEFLECTION_PER_THICKNESS_MAX`]
    /// (docs/model.md 6, "Validity in h"). The deflection's scale is alpha L; below the bound
    /// a deflection of a thousandth of that scale is already more than the thickness, far
    /// outside the small-deflection (linear) plate theory of \[P\] eqs. (6)-(7).
    fn check_deflection_scale(&self) -> Result<(), InputError> {
        let p = &self.plate;
        let h_min = self.alpha() * p.length_m / DEFLECTION_PER_THICKNESS_MAX;
        if p.thickness_m >= h_min {
            return Ok(());
        }
        Err(InputError::new(
            "thickness_m",
            p.thickness_m,
            format!(
                "must be in [alpha length_m / {} = {} (rounded up), 0.2 length_m = {}] (linear \
                 deflection: the deflection scale alpha L must not exceed {} h, docs/model.md \
                 6; alpha_deg = {}, length_m = {})",
                crate::error::show(DEFLECTION_PER_THICKNESS_MAX),
                rounded_up(h_min),
                crate::error::show(p.length_m / 5.0),
                crate::error::show(DEFLECTION_PER_THICKNESS_MAX),
                crate::error::show(self.alpha_deg),
                crate::error::show(p.length_m)
            ),
        ))
    }

    /// Highest dry natural frequency sqrt(gamma/mu) lambda_max^2 (units U/L; 0 for a rigid
    /// plate). It depends on the plate, U and the mode count, not on alpha or V.
    pub fn omega_max(&self) -> f64 {
        let g = self.groups();
        crate::plate::modes::max_dry_frequency(self.modes, g.mu, g.gamma)
    }

    /// alpha in radians.
    pub fn alpha(&self) -> f64 {
        self.alpha_deg.to_radians()
    }

    /// The nondimensional groups.
    pub fn groups(&self) -> Groups {
        let p = &self.plate;
        let rho = self.environment.water_density_kg_m3;
        let (l, u, a) = (p.length_m, self.u_m_s, self.alpha());
        Groups {
            mu: p.density_kg_m3 * p.thickness_m / (rho * l),
            gamma: p.rigidity_n_m / (rho * l.powi(3) * u * u),
            kappa: self.environment.gravity_m_s2 * l / (a * u * u),
            v0: self.v_m_s / (a * u),
            damping_ratio: self.damping_ratio,
        }
    }

    /// The scales that turn nondimensional results into SI.
    pub fn scales(&self) -> Scales {
        let p = &self.plate;
        let rho = self.environment.water_density_kg_m3;
        let (l, u, a) = (p.length_m, self.u_m_s, self.alpha());
        Scales {
            time_s: l / u,
            pressure_pa: a * rho * u * u,
            force_n_per_m: a * rho * u * u * l,
            energy_j_per_m: rho * a * a * u * u * l * l,
            // Plate bending stress 6 D kappa_b / h^2 with curvature kappa_b = alpha zeta_ss / L.
            stress_pa: 6.0 * p.rigidity_n_m * a / (p.thickness_m * p.thickness_m * l),
        }
    }
}

/// The nondimensional groups of \[P\] section 2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Groups {
    pub mu: f64,
    pub gamma: f64,
    pub kappa: f64,
    pub v0: f64,
    /// zeta: the elastic modes' damping, 2 zeta mu omega_k with omega_k = lambda_k^2
    /// sqrt(gamma/mu) (model-bv-retreat.md R6; 0 and absent from the JSON by default).
    #[serde(default, skip_serializing_if = "is_undamped")]
    pub damping_ratio: f64,
}

impl Groups {
    /// The modal damping coefficients 2 zeta mu omega_k = 2 zeta sqrt(mu gamma lambda_k^4) of
    /// the modes with stiffness gamma lambda_k^4 (0 for the rigid modes k = 0, 1); empty when
    /// undamped, so that [`damp`] leaves the undamped model's arithmetic untouched.
    pub fn damping(&self, stiffness: &[f64]) -> Vec<f64> {
        let z = self.damping_ratio;
        if is_undamped(&z) {
            return Vec::new();
        }
        stiffness
            .iter()
            .map(|k| 2.0 * z * (self.mu * k).sqrt())
            .collect()
    }
}

/// Subtracts the structural damping force c_k a_dot_k from the generalised force `r0`
/// (`damping` from [`Groups::damping`]; nothing when it is empty).
pub fn damp(damping: &[f64], a_dot: &[f64], r0: &mut [f64]) {
    for ((r, c), v) in r0.iter_mut().zip(damping).zip(a_dot) {
        *r -= c * v;
    }
}

/// The dissipated power sum_k c_k a_dot_k^2 (model-bv-retreat.md R6; 0 when undamped).
pub fn dissipation(damping: &[f64], a_dot: &[f64]) -> f64 {
    damping
        .iter()
        .zip(a_dot)
        .fold(0.0, |sum, (c, v)| sum + c * v * v)
}

/// SI values of the nondimensional units (model.md 1.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Scales {
    /// L / U.
    pub time_s: f64,
    /// alpha rho U^2.
    pub pressure_pa: f64,
    /// alpha rho U^2 L, per metre span.
    pub force_n_per_m: f64,
    /// rho alpha^2 U^2 L^2, per metre span.
    pub energy_j_per_m: f64,
    /// Bending stress per unit |zeta_ss|: 6 D alpha / (h^2 L) (plate, plane strain).
    pub stress_pa: f64,
}

impl Scales {
    // The one place each SI value of a run's extremes is computed, so that a map cell and the
    // run JSON of the same case carry the same bits.

    /// Seconds of a nondimensional time.
    pub fn seconds(&self, t: f64) -> f64 {
        t * self.time_s
    }

    /// kN per metre span of a nondimensional force.
    pub fn force_kn_per_m(&self, f: f64) -> f64 {
        f * self.force_n_per_m / 1e3
    }

    /// kPa of a nondimensional pressure.
    pub fn pressure_kpa(&self, p: f64) -> f64 {
        p * self.pressure_pa / 1e3
    }

    /// MPa of the bending stress at curvature |zeta_ss| = k.
    pub fn stress_mpa(&self, k: f64) -> f64 {
        k * self.stress_pa / 1e6
    }
}

/// x > 0 to three significant digits, rounded up (a bound a user can type and pass: 3.61e-4,
/// not 0.00036023595761162957, whose digits the bound has not earned).
fn rounded_up(x: f64) -> String {
    let unit = 10f64.powi(x.log10().floor() as i32 - 2);
    format!("{:.2e}", (x / unit).ceil() * unit)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_groups_model_1_3() {
        // model.md 1.3, printed to 6 digits.
        let g = Case::paper().groups();
        assert!((g.mu - 0.176625).abs() < 1e-6);
        assert!((g.gamma - 0.359178).abs() < 1e-6);
        assert!((g.kappa - 0.272322).abs() < 1e-6);
        assert!((g.v0 - 1.665575).abs() < 1e-6);
        let s = Case::paper().scales();
        assert!((s.time_s - 0.1).abs() < 1e-12);
        assert!((s.pressure_pa / 1e3 - 86.457).abs() < 1e-3);
        assert!((s.force_n_per_m / 1e3 - 207.50).abs() < 1e-2);
        assert!((s.energy_j_per_m / 1e3 - 74.75).abs() < 1e-2);
    }
}

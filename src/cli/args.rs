//! The arguments: clap structs, then their conversion into validated values once, at the
//! boundary. An [`InputError`](crate::error::InputError) of the library is named by its flag
//! here ([`flag_error`]).

// These doc comments are the `--help` text too, where `<name>` and `[P]` are literal, not HTML
// or links.
#![allow(rustdoc::invalid_html_tags, rustdoc::broken_intra_doc_links)]

use super::error::{flag_error, CliError};
use super::separation::SeparationArg;
use crate::criteria::Criteria;
use crate::material::Material;
use crate::modes_rule::ModeCount;
use crate::numerics::Numerics;
use crate::params::{Case, Plate};
use crate::snapshots::PAPER_MOTION_TIMES;
use crate::solver::Record;
use clap::Args;
use std::path::PathBuf;

mod commands;
pub use commands::{CheckArgs, MergeArgs, PlotArgs, SweepArgs};

/// The default sweep: the rigid plate's Figure 2(a), shipped inside the program.
pub const DEFAULT_SWEEP: &str = crate::sweep::shipped::DEFAULT;

/// Inputs of one impact, in SI; the defaults are the paper's case.
#[derive(Debug, Clone, Args)]
pub struct CaseArgs {
    /// Plate preset giving the defaults of the four plate flags (paper-steel: L = 2.4 m,
    /// h = 0.054 m, rho_S = 7850 kg/m3, D = 2860 kN m).
    #[arg(long, default_value = "paper-steel")]
    pub preset: String,
    /// Plate length L, m.
    #[arg(long, allow_hyphen_values = true)]
    pub length_m: Option<f64>,
    /// Plate thickness h, m.
    #[arg(long, allow_hyphen_values = true)]
    pub thickness_m: Option<f64>,
    /// Plate density rho_S, kg/m3.
    #[arg(long, allow_hyphen_values = true)]
    pub density_kg_m3: Option<f64>,
    /// Flexural rigidity D = E h^3 / (12 (1 - nu^2)), N m.
    #[arg(long, allow_hyphen_values = true)]
    pub rigidity_n_m: Option<f64>,
    /// Plate material, giving D from E, nu and h, the density and the yield stress (steel:
    /// 210 GPa, 0.3, 7850 kg/m3, 355 MPa; aluminium: 70 GPa, 0.33, 2700 kg/m3, 215 MPa).
    #[arg(long)]
    pub material: Option<String>,
    /// Young's modulus E, Pa (D from E, nu and h; with --poisson-ratio, or over --material's).
    #[arg(long, allow_hyphen_values = true)]
    pub youngs_modulus_pa: Option<f64>,
    /// Poisson's ratio nu (D from E, nu and h).
    #[arg(long, allow_hyphen_values = true)]
    pub poisson_ratio: Option<f64>,
    /// Yield stress, Pa: the JSON then reports stress_to_yield.
    #[arg(long, allow_hyphen_values = true)]
    pub yield_stress_pa: Option<f64>,
    /// Ambient pressure at the surface, kPa (cavitation: ambient + min pressure < vapour).
    #[arg(long, default_value_t = crate::criteria::AMBIENT_PRESSURE_KPA, allow_hyphen_values = true)]
    pub ambient_pressure_kpa: f64,
    /// Vapour pressure of the water, kPa (2.34: water at 20 C).
    #[arg(long, default_value_t = crate::criteria::VAPOUR_PRESSURE_KPA, allow_hyphen_values = true)]
    pub vapour_pressure_kpa: f64,
    /// Horizontal speed U, m/s.
    #[arg(long, default_value_t = 24.0, allow_hyphen_values = true)]
    pub u_m_s: f64,
    /// Initial angle of attack alpha, degrees, in (0, 20].
    #[arg(long, default_value_t = 8.6, allow_hyphen_values = true)]
    pub alpha_deg: f64,
    /// Initial descent speed V, m/s.
    #[arg(long, default_value_t = 6.0, allow_hyphen_values = true)]
    pub v_m_s: f64,
    /// Water density rho_F, kg/m3.
    #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
    pub water_density_kg_m3: f64,
    /// Gravity g, m/s2 (acts on the plate only).
    #[arg(long, default_value_t = 9.81, allow_hyphen_values = true)]
    pub gravity_m_s2: f64,
    /// Number of dry modes, 2 = rigid plate, up to 16 (the paper: 7); `auto`: the smallest
    /// count from 7 to 12 whose last mode carries at most 0.8 % of the curvature, said converged
    /// or not in the summary (docs/convergence.md, "Mode count").
    #[arg(long, default_value = "7", value_parser = ModeCount::parse, allow_hyphen_values = true)]
    pub modes: ModeCount,
}

/// Numerical settings; see `Numerics` for the reasons behind each default.
#[derive(Debug, Clone, Args)]
pub struct NumericsArgs {
    /// Local error tolerance of the error-controlled time stepping, in [1e-9, 1e-3]; every
    /// reported number is converged at the default (docs/convergence.md).
    // The text of Numerics::TOLERANCE (tests/issue9.rs checks that they agree), as the default
    // would print as 0.000002.
    // With --dt it would be ignored (fixed steps): clap refuses the two together.
    #[arg(
        long,
        default_value = "2e-6",
        allow_hyphen_values = true,
        conflicts_with = "dt"
    )]
    pub tolerance: f64,
    /// Fixed time step, units L/U, in [1e-7, 0.01], for convergence studies in dt: the same
    /// integrator at steps of dt (any dt is stable; the error falls like dt^2 or faster), shortened only
    /// where the local error exceeds 1e-3 (dt does not resolve the run). Without it the step
    /// is chosen by --tolerance.
    #[arg(long, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Largest time, units L/U, in [1e-4, 100].
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    pub t_max: f64,
    /// Gauss-Legendre points for the modal integrals.
    #[arg(long, default_value_t = 128)]
    pub quadrature: usize,
    /// Sine terms in the added-mass form and the pressure [default: ceil(lambda_max) + 16].
    #[arg(long)]
    pub sine_terms: Option<usize>,
}

#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub numerics: NumericsArgs,
    /// Write the result as JSON to FILE (`-`: standard output, the summary then on stderr).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the time series as CSV to FILE (`-`: standard output, the summary then on stderr).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write SVG figures of the run into DIR (created if needed): motion.svg, force.svg,
    /// pressure.svg, energy.svg ([P] Figure 2(b)-(d)).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Begin the figures' titles with the paper's panel letters: (b) motion, (c) force, (d)
    /// pressure (with --plot).
    #[arg(long)]
    pub panel_letters: bool,
    #[command(flatten)]
    pub figures: super::png::FigureArgs,
    /// Also solve the same case with 2 modes (rigid plate) and overlay it, dashed, on the force
    /// and pressure figures.
    #[arg(long)]
    pub compare_rigid: bool,
    /// Times (units L/U) of the pressure snapshots in the JSON (with --json, --csv or --plot) and
    /// pressure.svg, comma-separated [default: the time of peak force and the end; the rigid
    /// comparison uses the same times]. Times after the end, and t = 0 (c = 0), are dropped.
    #[arg(long, value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub snapshots: Option<String>,
    /// Times (units L/U) of the plate shapes in motion.svg, comma-separated [default: the paper's
    /// 0, 0.10, 0.19, 0.29, 0.39, 0.48]; a time after the end is moved to the end.
    #[arg(long, value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub motion_times: Option<String>,
    /// Rear separation: trailing-edge (the paper's Kutta condition) or brillouin-villat (the
    /// rear point set free by the Brillouin-Villat condition; docs/model.md); the sweep files'
    /// spellings trailing_edge and brillouin_villat are accepted too
    #[arg(long, value_enum, default_value = "trailing-edge")]
    pub separation: SeparationArg,
    /// Also solve the case with the other separation model and overlay its force, dashed, on
    /// force.svg (its peak and class in the summary)
    #[arg(long)]
    pub compare_separation: bool,
    /// Modal structural damping of the elastic modes, fraction of critical, in [0, 0.2]
    /// (model-bv-retreat.md R6; 0: the paper's undamped plate)
    #[arg(
        long,
        value_name = "ZETA",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub damping_ratio: f64,
}

impl CaseArgs {
    pub fn to_case(&self) -> Result<Case, CliError> {
        let base = Plate::preset(&self.preset).ok_or_else(|| {
            CliError::Input(format!(
                "--preset = {}: must be one of {}",
                self.preset,
                Plate::PRESETS.join(", ")
            ))
        })?;
        // `auto` validates with the fewest modes it chooses; the run sets the count.
        let modes = match self.modes {
            ModeCount::Count(n) => n,
            ModeCount::Auto => crate::modes_rule::AUTO_MIN as i64,
        };
        if modes < 0 {
            return Err(CliError::Input(format!(
                "--modes = {modes}: must be an integer in [2, {}]",
                crate::params::MODES_MAX
            )));
        }
        let named = crate::inputs::NamedCase {
            preset: base,
            length_m: self.length_m,
            thickness_m: self.thickness_m,
            density_kg_m3: self.density_kg_m3,
            rigidity_n_m: self.rigidity_n_m,
            u_m_s: self.u_m_s,
            alpha_deg: self.alpha_deg,
            v_m_s: self.v_m_s,
            water_density_kg_m3: self.water_density_kg_m3,
            gravity_m_s2: self.gravity_m_s2,
            modes: modes as usize,
        };
        named.case().map_err(flag_error)
    }
}

impl NumericsArgs {
    pub fn to_numerics(&self) -> Result<Numerics, CliError> {
        let n = Numerics {
            tolerance: self.tolerance,
            dt: self.dt,
            t_max: self.t_max,
            quadrature: self.quadrature,
            sine_terms: self.sine_terms,
            ..Numerics::default()
        };
        n.validate().map_err(flag_error)?;
        Ok(n)
    }
}

/// A comma-separated list of times (units L/U) for `flag`: finite, >= 0; sorted, without
/// repeats.
pub fn parse_times(text: &str, flag: &str) -> Result<Vec<f64>, CliError> {
    let bad = |v: &str| {
        CliError::Input(format!(
            "{flag} = {v}: must be comma-separated finite times >= 0 (units L/U), e.g. 0.45,0.48"
        ))
    };
    let mut out = Vec::new();
    for part in text.split(',') {
        let v = part.trim();
        let t: f64 = v
            .parse()
            .map_err(|_| bad(if v.is_empty() { text } else { v }))?;
        if !t.is_finite() || t < 0.0 {
            return Err(bad(v));
        }
        out.push(t);
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    Ok(out)
}

/// A validated `run`: the case, the numerics and the times asked for.
#[derive(Debug, Clone)]
pub struct RunRequest {
    pub case: Case,
    /// The plate's material, when D follows from E, nu and h.
    pub material: Option<Material>,
    pub criteria: Criteria,
    pub numerics: Numerics,
    /// `--snapshots`, if given.
    pub snapshot_times: Option<Vec<f64>>,
    /// `--motion-times`, or the paper's.
    pub motion_times: Vec<f64>,
    /// The full series when any file is written.
    pub record: Record,
    /// `--modes auto`: the mode count is chosen by the run.
    pub auto_modes: bool,
}

impl RunArgs {
    pub fn request(&self) -> Result<RunRequest, CliError> {
        let (mut case, material) = self.case.to_case_and_material()?;
        case.separation = self.separation.into();
        case.damping_ratio = self.damping_ratio;
        case.validate().map_err(flag_error)?;
        let criteria = self.case.to_criteria(material.as_ref())?;
        let numerics = self.numerics.to_numerics()?;
        let snapshot_times = match &self.snapshots {
            Some(s) => Some(parse_times(s, "--snapshots")?),
            None => None,
        };
        let motion_times = match &self.motion_times {
            Some(s) => parse_times(s, "--motion-times")?,
            None => PAPER_MOTION_TIMES.to_vec(),
        };
        let record = if self.json.is_some() || self.csv.is_some() || self.plot.is_some() {
            Record::Full
        } else {
            Record::Summary
        };
        Ok(RunRequest {
            case,
            material,
            criteria,
            numerics,
            snapshot_times,
            motion_times,
            record,
            auto_modes: self.case.modes == ModeCount::Auto,
        })
    }
}

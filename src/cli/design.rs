//! The plate's material and the design criteria of `run` (`--material`, `--youngs-modulus-pa`,
//! `--poisson-ratio`, `--yield-stress-pa`, `--ambient-pressure-kpa`, `--vapour-pressure-kpa`),
//! and the values of `plot --contour`.

use super::args::CaseArgs;
use super::error::{flag_error, CliError};
use crate::criteria::Criteria;
use crate::material::{Material, MaterialInputs};
use crate::params::{Case, Plate};

impl CaseArgs {
    /// The plate's material, when one is asked for (--material, --youngs-modulus-pa or
    /// --poisson-ratio; D then follows from E, nu and h, and --rigidity-n-m is refused).
    fn to_material(&self) -> Result<Option<Material>, CliError> {
        let plate_density = Plate::preset(&self.preset).map_or(f64::NAN, |p| p.density_kg_m3);
        MaterialInputs {
            material: self.material.as_deref(),
            youngs_modulus_pa: self.youngs_modulus_pa,
            poisson_ratio: self.poisson_ratio,
            density_kg_m3: self.density_kg_m3,
            yield_stress_pa: self.yield_stress_pa,
            rigidity_given: self.rigidity_n_m.is_some(),
        }
        .resolve(plate_density)
        .map_err(flag_error)
    }

    /// The limits of the design criteria: yield stress (the material's unless given), ambient
    /// and vapour pressure.
    pub fn to_criteria(&self, material: Option<&Material>) -> Result<Criteria, CliError> {
        let c = Criteria {
            yield_stress_pa: self
                .yield_stress_pa
                .or(material.and_then(|m| m.yield_stress_pa)),
            ambient_pressure_kpa: self.ambient_pressure_kpa,
            vapour_pressure_kpa: self.vapour_pressure_kpa,
        };
        c.validate().map_err(flag_error)?;
        Ok(c)
    }

    /// The validated case and the plate's material, if it has one.
    pub fn to_case_and_material(&self) -> Result<(Case, Option<Material>), CliError> {
        let material = self.to_material()?;
        let mut case = self.to_case()?;
        if let Some(m) = &material {
            case.plate = m.plate(case.plate.length_m, case.plate.thickness_m);
            case.validate().map_err(flag_error)?;
        }
        Ok((case, material))
    }
}

/// A comma-separated list of finite values for `flag` (contour levels); sorted, without
/// repeats.
pub fn parse_values(text: &str, flag: &str) -> Result<Vec<f64>, CliError> {
    let mut out = Vec::new();
    for (k, part) in text.split(',').enumerate() {
        let v = part.trim();
        match v.parse::<f64>() {
            Ok(x) if x.is_finite() => out.push(x),
            // An empty item (`1,,2`) once read `--contour = :`: the whole value, and which item.
            _ if v.is_empty() => {
                return Err(CliError::Input(format!(
                    "{flag} = {text}: item {} is empty; must be comma-separated finite numbers, e.g. 0.5,1",
                    k + 1
                )))
            }
            _ => {
                return Err(CliError::Input(format!(
                    "{flag} = {text}: {v:?} is not a finite number; must be comma-separated finite numbers, e.g. 0.5,1"
                )))
            }
        }
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    Ok(out)
}

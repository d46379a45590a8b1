//! Plate materials: Young's modulus E, Poisson's ratio nu, density rho_S and yield stress, and
//! the flexural rigidity they give a plate of thickness h, D = E h^3 / (12 (1 - nu^2))
//! (model.md 1.3). Sweeping h with a material changes mass and stiffness together.

#![deny(clippy::float_cmp)]

use crate::error::{check_open_closed, InputError};
use crate::params::Plate;
use serde::{Deserialize, Serialize};

/// An isotropic, linearly elastic plate material.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// E, Pa (null in a map document when an axis sets it).
    #[serde(with = "crate::nan_serde::nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub youngs_modulus_pa: f64,
    /// nu, in (-1, 0.5).
    pub poisson_ratio: f64,
    /// rho_S, kg/m^3 (null in a map document when an axis sets it).
    #[serde(with = "crate::nan_serde::nan_as_null")]
    #[schemars(with = "Option<f64>")]
    pub density_kg_m3: f64,
    /// Yield stress, Pa (unknown: no `stress_to_yield`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yield_stress_pa: Option<f64>,
}

impl Material {
    /// Structural steel S355: E = 210 GPa, nu = 0.3, 7850 kg/m^3, yield 355 MPa (EN 10025-2,
    /// EN 1993-1-1 3.2.6).
    pub const STEEL: Material = Material {
        youngs_modulus_pa: 210e9,
        poisson_ratio: 0.3,
        density_kg_m3: 7850.0,
        yield_stress_pa: Some(355e6),
    };

    /// Marine aluminium (5083/6082 class): E = 70 GPa, nu = 0.33, 2700 kg/m^3, yield 215 MPa.
    pub const ALUMINIUM: Material = Material {
        youngs_modulus_pa: 70e9,
        poisson_ratio: 0.33,
        density_kg_m3: 2700.0,
        yield_stress_pa: Some(215e6),
    };

    /// The material presets by name.
    pub const PRESETS: &'static [&'static str] = &["steel", "aluminium"];

    pub fn preset(name: &str) -> Option<Material> {
        match name {
            "steel" => Some(Self::STEEL),
            "aluminium" => Some(Self::ALUMINIUM),
            _ => None,
        }
    }

    /// D = E h^3 / (12 (1 - nu^2)), N m, of a plate of thickness `thickness_m`.
    pub fn rigidity_n_m(&self, thickness_m: f64) -> f64 {
        let nu = self.poisson_ratio;
        self.youngs_modulus_pa * thickness_m.powi(3) / (12.0 * (1.0 - nu * nu))
    }

    /// The plate of this material with length L and thickness h.
    pub fn plate(&self, length_m: f64, thickness_m: f64) -> Plate {
        Plate {
            length_m,
            thickness_m,
            density_kg_m3: self.density_kg_m3,
            rigidity_n_m: self.rigidity_n_m(thickness_m),
        }
    }

    /// Every property in its range (canonical field names).
    pub fn validate(&self) -> Result<(), InputError> {
        check_open_closed("youngs_modulus_pa", self.youngs_modulus_pa, 0.0, 1e13)?;
        let nu = self.poisson_ratio;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(InputError::new(
                "poisson_ratio",
                nu,
                "must be in (-1, 0.5) (an isotropic elastic solid)",
            ));
        }
        check_open_closed("density_kg_m3", self.density_kg_m3, 0.0, 1e5)?;
        if let Some(y) = self.yield_stress_pa {
            crate::criteria::check_yield_stress(y)?;
        }
        Ok(())
    }
}

/// What one run was given of its plate's material (the CLI's flags, the Python `run`'s
/// keywords): a preset name and/or E and nu, with the density and yield stress that override.
#[derive(Debug, Clone, Copy, Default)]
pub struct MaterialInputs<'a> {
    pub material: Option<&'a str>,
    pub youngs_modulus_pa: Option<f64>,
    pub poisson_ratio: Option<f64>,
    pub density_kg_m3: Option<f64>,
    pub yield_stress_pa: Option<f64>,
    /// A rigidity was given as well (refused: D follows from the material).
    pub rigidity_given: bool,
}

impl MaterialInputs<'_> {
    /// The plate's material, when one is asked for (a preset name, E or nu); `None` otherwise.
    /// The density is the given one, else the preset material's, else `plate_density` (the
    /// plate preset's). Errors name the input (its field name), the value and what is allowed.
    pub fn resolve(&self, plate_density: f64) -> Result<Option<Material>, InputError> {
        let asked = self.material.is_some()
            || self.youngs_modulus_pa.is_some()
            || self.poisson_ratio.is_some();
        if !asked {
            return Ok(None);
        }
        if self.rigidity_given {
            return Err(InputError::new(
                "rigidity_n_m",
                "given",
                "must be absent when a material is given (D = E h^3 / (12 (1 - nu^2)) then)",
            ));
        }
        let base = match self.material {
            Some(name) => Material::preset(name).ok_or_else(|| {
                InputError::new(
                    "material",
                    name,
                    format!("must be one of {}", Material::PRESETS.join(", ")),
                )
            })?,
            None => {
                let (Some(e), Some(nu)) = (self.youngs_modulus_pa, self.poisson_ratio) else {
                    let missing = if self.youngs_modulus_pa.is_none() {
                        "youngs_modulus_pa"
                    } else {
                        "poisson_ratio"
                    };
                    return Err(InputError::new(
                        missing,
                        "missing",
                        "must be given: a material needs both Young's modulus and Poisson's ratio, or a preset material",
                    ));
                };
                Material {
                    youngs_modulus_pa: e,
                    poisson_ratio: nu,
                    density_kg_m3: plate_density,
                    yield_stress_pa: None,
                }
            }
        };
        let m = Material {
            youngs_modulus_pa: self.youngs_modulus_pa.unwrap_or(base.youngs_modulus_pa),
            poisson_ratio: self.poisson_ratio.unwrap_or(base.poisson_ratio),
            density_kg_m3: self.density_kg_m3.unwrap_or(base.density_kg_m3),
            yield_stress_pa: self.yield_stress_pa.or(base.yield_stress_pa),
        };
        m.validate()?;
        Ok(Some(m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rigidity_of_the_paper_plate_model_1_3() {
        // model.md 1.3: D = 2860 kN m and nu = 0.3 give E = 1.983e11 Pa for h = 0.054 m; back
        // from that E, D is 2860 kN m to the four digits E is printed with.
        let m = Material {
            youngs_modulus_pa: 1.983e11,
            ..Material::STEEL
        };
        let d = m.rigidity_n_m(0.054);
        assert!((d / 2.86e6 - 1.0).abs() < 5e-4, "D = {d}");
        // D scales as h^3: doubling h multiplies it by 8 (to round-off).
        assert!((m.rigidity_n_m(0.108) / d - 8.0).abs() < 1e-12);
    }

    #[test]
    fn presets_are_valid_and_bad_values_are_named() {
        for name in Material::PRESETS {
            Material::preset(name).unwrap().validate().unwrap();
        }
        let bad = Material {
            poisson_ratio: 0.5,
            ..Material::STEEL
        };
        assert_eq!(bad.validate().unwrap_err().field, "poisson_ratio");
        let bad = Material {
            yield_stress_pa: Some(-1.0),
            ..Material::ALUMINIUM
        };
        assert_eq!(bad.validate().unwrap_err().field, "yield_stress_pa");
    }
}

//! The coordinates of an `expect` entry by input.

use super::ExpectEntry;
use crate::sweep::input::Input;

impl ExpectEntry {
    /// The coordinate given for `input`.
    pub fn value(&self, input: Input) -> Option<f64> {
        match input {
            Input::AlphaDeg => self.alpha_deg,
            Input::VMS => self.v_m_s,
            Input::UMS => self.u_m_s,
            Input::LengthM => self.length_m,
            Input::ThicknessM => self.thickness_m,
            Input::DensityKgM3 => self.density_kg_m3,
            Input::RigidityNM => self.rigidity_n_m,
            Input::YoungsModulusPa => self.youngs_modulus_pa,
            Input::V0 => self.v0,
            Input::DampingRatio => self.damping_ratio,
        }
    }

    /// The bracket `<input>_within` given for `input`.
    pub fn within(&self, input: Input) -> Option<[f64; 2]> {
        match input {
            Input::AlphaDeg => self.alpha_deg_within,
            Input::VMS => self.v_m_s_within,
            Input::UMS => self.u_m_s_within,
            Input::LengthM => self.length_m_within,
            Input::ThicknessM => self.thickness_m_within,
            Input::DensityKgM3 => self.density_kg_m3_within,
            Input::RigidityNM => self.rigidity_n_m_within,
            Input::YoungsModulusPa => self.youngs_modulus_pa_within,
            Input::V0 => self.v0_within,
            Input::DampingRatio => self.damping_ratio_within,
        }
    }
}

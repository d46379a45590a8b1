//! The plate of a sweep file resolved: the paper's preset, a material preset with its size,
//! a material (D = E h^3 / (12 (1 - nu^2))), or a plate given by its rigidity D; each input
//! given exactly once, in `plate` or on an axis.

use super::{on_axis, Named};
use crate::error::InputError;
use crate::material::Material;
use crate::params::Plate;
use crate::sweep::input::Input;
use crate::sweep::spec::{PlateObject, PlateSpec};

/// The resolved plate: its name, its numbers (NaN where an axis sets them), its material if
/// D follows from one, and its yield stress if known.
pub(super) struct PlateModel {
    pub name: String,
    pub plate: Plate,
    pub material: Option<Material>,
    pub yield_stress_pa: Option<f64>,
}

/// The inputs of the plate.
const PLATE_INPUTS: [Input; 5] = [
    Input::LengthM,
    Input::ThicknessM,
    Input::DensityKgM3,
    Input::RigidityNM,
    Input::YoungsModulusPa,
];

fn presets() -> String {
    let mut v = Plate::PRESETS.to_vec();
    v.extend(Material::PRESETS);
    v.join(", ")
}

/// `plate.<name>` refused: `why`.
fn refused(name: &str, value: f64, why: String) -> InputError {
    InputError::new(format!("plate.{name}"), value, why)
}

/// The fields of the object other than `allowed` that are given.
fn extra(o: &PlateObject, allowed: &[&str]) -> Option<(&'static str, f64)> {
    let all = [
        ("length_m", o.length_m),
        ("thickness_m", o.thickness_m),
        ("density_kg_m3", o.density_kg_m3),
        ("rigidity_n_m", o.rigidity_n_m),
        ("youngs_modulus_pa", o.youngs_modulus_pa),
        ("poisson_ratio", o.poisson_ratio),
        ("yield_stress_pa", o.yield_stress_pa),
    ];
    all.into_iter()
        .find_map(|(n, v)| v.filter(|_| !allowed.contains(&n)).map(|v| (n, v)))
}

/// An input of the plate: given in `plate`, or on an axis (NaN: the grid sets it), not both.
fn take(input: Input, given: Option<f64>, axes: &[Named; 2]) -> Result<f64, InputError> {
    let name = input.name();
    match (on_axis(axes, input), given) {
        (Some(a), Some(v)) => Err(refused(
            name,
            v,
            format!(
                "is also on {} ({name}): give it on the axis or in the plate, not both",
                a.path
            ),
        )),
        (Some(_), None) => Ok(f64::NAN),
        (None, Some(v)) => Ok(v),
        (None, None) => Err(InputError::new(
            format!("plate.{name}"),
            "missing",
            "give it in the plate or on an axis",
        )),
    }
}

/// An axis over a plate input that this kind of plate fixes: refused, `why`.
fn no_axis(axes: &[Named; 2], inputs: &[Input], why: &str) -> Result<(), InputError> {
    match axes.iter().find(|a| inputs.contains(&a.input)) {
        Some(a) => Err(InputError::new(
            format!("{}.name", a.path),
            format!("{:?}", a.input.name()),
            why,
        )),
        None => Ok(()),
    }
}

/// Resolves the `plate` of a file against its axes.
pub(super) fn resolve(spec: &PlateSpec, axes: &[Named; 2]) -> Result<PlateModel, InputError> {
    let (o, string) = match spec {
        PlateSpec::Preset(s) => (
            PlateObject {
                preset: Some(s.clone()),
                ..Default::default()
            },
            true,
        ),
        PlateSpec::Object(o) => (o.clone(), false),
    };
    let Some(name) = &o.preset else {
        return custom(&o, axes);
    };
    if let Some(p) = Plate::preset(name) {
        if let Some((f, v)) = extra(&o, &["yield_stress_pa"]) {
            return Err(refused(f, v, format!("is fixed by preset {name} (the paper's plate: L, h, rho_S and D); use preset steel with length_m and thickness_m to change it")));
        }
        no_axis(axes, &PLATE_INPUTS, &format!("is fixed by plate preset {name} (L, h, rho_S and D); sweep a material plate, e.g. {{\"preset\": \"steel\", \"length_m\": 2.4}} with thickness_m on an axis"))?;
        return Ok(PlateModel {
            name: name.clone(),
            plate: p,
            material: None,
            yield_stress_pa: o.yield_stress_pa,
        });
    }
    let Some(m) = Material::preset(name) else {
        let field = if string { "plate" } else { "plate.preset" };
        return Err(InputError::new(
            field,
            format!("{name:?}"),
            format!("must be a preset ({}) or an object {{length_m, thickness_m, density_kg_m3, rigidity_n_m}} or a material {{length_m, thickness_m, density_kg_m3, youngs_modulus_pa, poisson_ratio}}", presets()),
        ));
    };
    if let Some((f, v)) = extra(&o, &["length_m", "thickness_m", "yield_stress_pa"]) {
        return Err(refused(f, v, format!("is fixed by preset {name}; give youngs_modulus_pa, poisson_ratio and density_kg_m3 without a preset for another material")));
    }
    no_axis(
        axes,
        &[
            Input::DensityKgM3,
            Input::YoungsModulusPa,
            Input::RigidityNM,
        ],
        &format!("is fixed by preset {name}: give the material without a preset to sweep it"),
    )?;
    let (l, h) = (
        take(Input::LengthM, o.length_m, axes)?,
        take(Input::ThicknessM, o.thickness_m, axes)?,
    );
    let material = Material {
        yield_stress_pa: o.yield_stress_pa.or(m.yield_stress_pa),
        ..m
    };
    Ok(PlateModel {
        name: name.clone(),
        plate: material.plate(l, h),
        material: Some(material),
        yield_stress_pa: material.yield_stress_pa,
    })
}

/// A plate without a preset: by its rigidity D, or by a material.
fn custom(o: &PlateObject, axes: &[Named; 2]) -> Result<PlateModel, InputError> {
    let by_d = o.rigidity_n_m.is_some() || on_axis(axes, Input::RigidityNM).is_some();
    let by_e = o.youngs_modulus_pa.is_some()
        || o.poisson_ratio.is_some()
        || on_axis(axes, Input::YoungsModulusPa).is_some();
    let l = take(Input::LengthM, o.length_m, axes)?;
    let h = take(Input::ThicknessM, o.thickness_m, axes)?;
    let rho = take(Input::DensityKgM3, o.density_kg_m3, axes)?;
    match (by_d, by_e) {
        (true, true) => {
            let (f, v) = extra(o, &["length_m", "thickness_m", "density_kg_m3", "rigidity_n_m", "yield_stress_pa"])
                .unwrap_or(("rigidity_n_m", o.rigidity_n_m.unwrap_or(f64::NAN)));
            Err(refused(f, v, "a plate is given by rigidity_n_m (D) or by youngs_modulus_pa and poisson_ratio (D from E, nu and h), not both".into()))
        }
        (true, false) => Ok(PlateModel {
            name: "custom".into(),
            plate: Plate {
                length_m: l,
                thickness_m: h,
                density_kg_m3: rho,
                rigidity_n_m: take(Input::RigidityNM, o.rigidity_n_m, axes)?,
            },
            material: None,
            yield_stress_pa: o.yield_stress_pa,
        }),
        (false, true) => {
            let e = take(Input::YoungsModulusPa, o.youngs_modulus_pa, axes)?;
            let nu = o.poisson_ratio.ok_or_else(|| InputError::new("plate.poisson_ratio", "missing", "a material plate needs youngs_modulus_pa and poisson_ratio"))?;
            let m = Material { youngs_modulus_pa: e, poisson_ratio: nu, density_kg_m3: rho, yield_stress_pa: o.yield_stress_pa };
            // E and rho_S are checked at the grid's corners when an axis sets them.
            let probe = Material {
                youngs_modulus_pa: if e.is_nan() { 1.0 } else { e },
                density_kg_m3: if rho.is_nan() { 1.0 } else { rho },
                ..m
            };
            probe.validate().map_err(|e| InputError { field: format!("plate.{}", e.field), ..e })?;
            Ok(PlateModel { name: "custom".into(), plate: m.plate(l, h), material: Some(m), yield_stress_pa: m.yield_stress_pa })
        }
        (false, false) => Err(InputError::new(
            "plate",
            serde_json::to_string(o).unwrap_or_default(),
            format!("must give rigidity_n_m (D), or youngs_modulus_pa and poisson_ratio (D from E, nu and h), or a preset ({})", presets()),
        )),
    }
}

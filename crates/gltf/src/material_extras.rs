//! glint's own settings in a glTF material's `extras`: the reflection model and its parameters,
//!
//! ```json
//! "extras": { "glint": { "specular_model": "OrenNayar", "model_params": [0.5, 0, 0, 0] } }
//! ```
//!
//! Both are optional. A name no registered model has, or parameters that are not four finite numbers, get a
//! warning naming the material and are left out (the material keeps Blinn-Phong, or no parameters); other keys
//! are other tools' and are not read.

use glam::DVec4;
use glint_scene::{Material, SpecularModel};
use gltf::json::Value;

use crate::error::{WarningKind, Warnings};

/// `material` with the settings of `json`'s `extras.glint`, if any.
pub(crate) fn with_glint_extras(
    json: &gltf::json::Material,
    at: &str,
    material: Material,
    warnings: &mut Warnings,
) -> Material {
    let Some(raw) = json.extras.as_ref() else {
        return material;
    };
    let Ok(extras) = gltf::json::deserialize::from_str::<Value>(raw.get()) else {
        return material;
    };
    let Some(glint) = extras.get("glint") else {
        return material;
    };
    let at = format!("{at}.extras.glint");
    let mut material = material;
    match glint.get("specular_model") {
        None => {}
        Some(Value::String(name)) => match SpecularModel::named(name) {
            Ok(model) => material = material.with_specular_model(model),
            Err(e) => warnings.push(
                WarningKind::Repaired,
                &at,
                format!("specular_model: {e}: Blinn-Phong kept"),
            ),
        },
        Some(other) => warnings.push(
            WarningKind::Repaired,
            &at,
            format!("specular_model {other} is not a string: Blinn-Phong kept"),
        ),
    }
    if let Some(params) = glint.get("model_params") {
        let numbers: Option<Vec<f64>> = params
            .as_array()
            .filter(|a| a.len() == 4)
            .and_then(|a| a.iter().map(Value::as_f64).collect());
        let accepted = numbers.and_then(|n| material.with_model_params(DVec4::from_slice(&n)).ok());
        match accepted {
            Some(m) => material = m,
            None => warnings.push(
                WarningKind::Repaired,
                &at,
                format!("model_params {params} are not four finite numbers of at most 1e18: none used"),
            ),
        }
    }
    material
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_extras(extras: &str) -> (Material, Vec<String>) {
        let json = gltf::json::Material {
            extras: Some(gltf::json::extras::RawValue::from_string(extras.to_string()).unwrap()),
            ..Default::default()
        };
        let mut warnings = Warnings::default();
        let material = with_glint_extras(&json, "materials[0]", Material::default(), &mut warnings);
        (material, warnings.0.iter().map(ToString::to_string).collect())
    }

    #[test]
    fn extras_choose_the_reflection_model_and_its_parameters() {
        let (m, warnings) = with_extras(r#"{"glint": {"specular_model": "Phong", "model_params": [0.5, 1, 2, 3]}}"#);
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(m.specular_model(), SpecularModel::Phong);
        assert_eq!(m.model_params(), DVec4::new(0.5, 1.0, 2.0, 3.0));
        let (m, warnings) = with_extras(r#"{"other_tool": 1}"#);
        assert!(warnings.is_empty());
        assert_eq!(m, Material::default());
    }

    #[test]
    fn an_unknown_model_or_bad_parameters_are_warned_of_and_left_out() {
        let (m, warnings) = with_extras(r#"{"glint": {"specular_model": "Nope", "model_params": [1, 2]}}"#);
        assert_eq!(m, Material::default());
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(
            warnings[0].starts_with(
                "materials[0].extras.glint: specular_model: unknown reflection model \"Nope\"; registered: Phong"
            ),
            "{}",
            warnings[0]
        );
        assert!(warnings[1].contains("model_params [1,2]"), "{}", warnings[1]);
        let (_, warnings) = with_extras(r#"{"glint": {"specular_model": 3}}"#);
        assert!(warnings[0].contains("is not a string"), "{warnings:?}");
    }
}

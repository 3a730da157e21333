//! Checks on the JSON text itself that the typed glTF structures cannot see: empty arrays (which glTF forbids
//! but which read the same as absent ones), duplicate `extensionsUsed` entries, extensions that are used but not
//! declared, and glint's extensions in places where they mean nothing. All are warnings.

use gltf::json::Value;

use crate::document::SUPPORTED_EXTENSIONS;
use crate::error::{WarningKind, Warnings};

/// Where each supported extension may appear: (extension, the JSON path pattern of its parent object).
const PLACES: [(&str, &str); 3] = [
    ("KHR_lights_punctual", ""),
    ("KHR_lights_punctual", "nodes[]"),
    ("KHR_materials_unlit", "materials[]"),
];

/// Runs every check on the parsed JSON value.
pub(crate) fn check(value: &Value, warnings: &mut Warnings) {
    let Some(root) = value.as_object() else { return };
    for (key, v) in root {
        if v.as_array().is_some_and(Vec::is_empty) {
            warnings.push(
                WarningKind::Data,
                key.as_str(),
                "an empty array (glTF requires at least one element or none at all)",
            );
        }
    }
    let used: Vec<&str> = root
        .get("extensionsUsed")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    for (i, ext) in used.iter().enumerate() {
        if used[..i].contains(ext) {
            warnings.push(WarningKind::Data, "extensionsUsed", format!("{ext} is listed twice"));
        }
    }
    for (array, field) in [("nodes", "children"), ("scenes", "nodes")] {
        for (i, item) in root
            .get(array)
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
            .enumerate()
        {
            if item.get(field).and_then(Value::as_array).is_some_and(Vec::is_empty) {
                warnings.push(WarningKind::Data, format!("{array}[{i}].{field}"), "an empty array");
            }
        }
    }
    let lights = value.pointer("/extensions/KHR_lights_punctual/lights");
    if lights.and_then(Value::as_array).is_some_and(Vec::is_empty) {
        warnings.push(
            WarningKind::Data,
            "extensions.KHR_lights_punctual.lights",
            "an empty array",
        );
    }
    walk_extensions(value, "", "", &used, warnings);
}

/// Visits every `extensions` object; `pattern` is the path with array indices dropped (`nodes[]`).
fn walk_extensions(value: &Value, path: &str, pattern: &str, used: &[&str], warnings: &mut Warnings) {
    match value {
        Value::Object(map) => {
            if let Some(Value::Object(extensions)) = map.get("extensions") {
                for name in extensions.keys() {
                    let at = if path.is_empty() {
                        "extensions".to_string()
                    } else {
                        format!("{path}.extensions")
                    };
                    if !used.contains(&name.as_str()) {
                        warnings.push(
                            WarningKind::Data,
                            &at,
                            format!("{name} is used but not declared in extensionsUsed"),
                        );
                    }
                    let supported = SUPPORTED_EXTENSIONS.contains(&name.as_str());
                    if supported && !PLACES.iter().any(|(ext, place)| ext == name && *place == pattern) {
                        warnings.push(WarningKind::Data, &at, format!("{name} means nothing here: ignored"));
                    }
                }
            }
            for (key, v) in map {
                if key == "extensions" || key == "extras" {
                    continue;
                }
                let sep = if path.is_empty() { "" } else { "." };
                walk_extensions(
                    v,
                    &format!("{path}{sep}{key}"),
                    &format!("{pattern}{sep}{key}"),
                    used,
                    warnings,
                );
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                walk_extensions(v, &format!("{path}[{i}]"), &format!("{pattern}[]"), used, warnings);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn warnings(text: &str) -> Vec<String> {
        let mut w = Warnings::default();
        check(&gltf::json::deserialize::from_str(text).unwrap(), &mut w);
        w.0.iter().map(ToString::to_string).collect()
    }

    #[test]
    fn empty_arrays_duplicates_and_misplaced_extensions_are_reported() {
        assert_eq!(
            warnings(r#"{"asset":{"version":"2.0"},"nodes":[{}]}"#),
            Vec::<String>::new()
        );
        assert_eq!(warnings(r#"{"asset":{"version":"2.0"},"meshes":[]}"#).len(), 1);
        assert_eq!(warnings(r#"{"extensionsUsed":["A","A"]}"#).len(), 1);
        let misplaced = r#"{"extensionsUsed":["KHR_lights_punctual"],"scenes":[{"nodes":[0],"extensions":{"KHR_lights_punctual":{"light":0}}}]}"#;
        assert_eq!(
            warnings(misplaced),
            vec!["scenes[0].extensions: KHR_lights_punctual means nothing here: ignored"]
        );
        let undeclared = r#"{"nodes":[{"extensions":{"KHR_lights_punctual":{"light":0}}}]}"#;
        assert_eq!(warnings(undeclared).len(), 1);
    }
}

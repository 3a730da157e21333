//! The WGSL sources and the one `#include` expander that composes them.
//!
//! A line of the form `#include "name.inc.wgsl"` is replaced by that file's text, once per shader (a second
//! include of the same file is dropped), recursively. Nothing else is rewritten.

use crate::RenderError;

/// Every WGSL file under `shaders/`, by name.
pub const SOURCES: &[(&str, &str)] = &[
    (
        "light_model.inc.wgsl",
        include_str!("../../../shaders/light_model.inc.wgsl"),
    ),
    ("frame.inc.wgsl", include_str!("../../../shaders/frame.inc.wgsl")),
    ("shade_flat.wgsl", include_str!("../../../shaders/shade_flat.wgsl")),
    (
        "shade_gouraud.wgsl",
        include_str!("../../../shaders/shade_gouraud.wgsl"),
    ),
    ("shade_phong.wgsl", include_str!("../../../shaders/shade_phong.wgsl")),
];

/// The entry shaders (those that are not includes).
pub const ENTRY_SHADERS: [&str; 3] = ["shade_flat.wgsl", "shade_gouraud.wgsl", "shade_phong.wgsl"];

fn source(name: &str) -> Option<&'static str> {
    SOURCES.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// The fully expanded text of shader `name`.
pub fn compose(name: &str) -> Result<String, RenderError> {
    let mut out = String::new();
    let mut included = Vec::new();
    expand(name, &mut out, &mut included, 0)?;
    Ok(out)
}

fn expand(name: &str, out: &mut String, included: &mut Vec<String>, depth: usize) -> Result<(), RenderError> {
    let error = |reason: String| RenderError::Shader {
        name: name.to_string(),
        reason,
    };
    if depth > 8 {
        return Err(error("includes nest more than 8 deep".into()));
    }
    let text = source(name).ok_or_else(|| error("no such shader".into()))?;
    for (line_no, line) in text.lines().enumerate() {
        if let Some(rest) = line.trim().strip_prefix("#include") {
            let target = rest.trim().strip_prefix('"').and_then(|r| r.strip_suffix('"'));
            let target = target.ok_or_else(|| error(format!("line {}: malformed #include", line_no + 1)))?;
            if !included.iter().any(|i| i == target) {
                included.push(target.to_string());
                expand(target, out, included, depth + 1)?;
            }
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_entry_shader_composes_and_validates_with_naga() {
        for name in ENTRY_SHADERS {
            let text = compose(name).unwrap();
            assert!(!text.contains("#include"), "{name}");
            let module =
                naga::front::wgsl::parse_str(&text).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&text)));
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
                .validate(&module)
                .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        }
    }

    #[test]
    fn includes_are_expanded_once() {
        let text = compose("shade_phong.wgsl").unwrap();
        assert_eq!(text.matches("fn safe_pow").count(), 1);
    }
}

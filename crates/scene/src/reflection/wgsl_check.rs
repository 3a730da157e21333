//! Checking a reflection model's WGSL with naga before it is registered.

use std::fmt::Write;

use super::{ReflectionModel, registered};

/// The fixed interface every model's WGSL is compiled with: `ReflectionLight`, `ReflectionMaterial`,
/// `Reflected` and the shared math (`shaders/reflection.inc.wgsl`).
pub const INTERFACE_WGSL: &str = include_str!("../../../../shaders/reflection.inc.wgsl");

/// Compiles `model`'s WGSL after the interface and every registered model's, with a probe entry point that calls
/// its function with the fixed signature and takes a `Reflected`; naga parses and validates the whole. Returns
/// naga's message, naming the line and column in the model's own source where it can, on failure.
pub fn check_wgsl(model: &dyn ReflectionModel) -> Result<(), String> {
    let mut text = String::from(INTERFACE_WGSL);
    for (_, other) in registered() {
        if other.wgsl_function() != model.wgsl_function() {
            text.push_str(other.wgsl());
            text.push('\n');
        }
    }
    let model_starts_at = text.lines().count();
    text.push_str(model.wgsl());
    text.push('\n');
    let probe = model.wgsl_function();
    let _ = write!(
        text,
        "@compute @workgroup_size(1)\nfn glint_reflection_probe() {{\n    \
         let light = ReflectionLight(vec3<f32>(0.1), vec3<f32>(0.5), vec3<f32>(1.0));\n    \
         let material = ReflectionMaterial(vec3<f32>(0.1), vec3<f32>(0.5), vec3<f32>(1.0), 20.0, vec4<f32>(0.0));\n    \
         let reflected: Reflected = {probe}(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(0.0, 0.6, 0.8), vec3<f32>(0.0, 0.0, 1.0), light, material);\n    \
         _ = reflected;\n}}\n"
    );
    let module = naga::front::wgsl::parse_str(&text).map_err(|e| {
        let at = e
            .location(&text)
            .map(|l| {
                let line = l.line_number as usize;
                if line > model_starts_at {
                    format!(" (line {} of the model's WGSL)", line - model_starts_at)
                } else {
                    String::new()
                }
            })
            .unwrap_or_default();
        format!("{}{at}", e.emit_to_string(&text))
    })?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .map_err(|e| e.emit_to_string(&text))?;
    Ok(())
}

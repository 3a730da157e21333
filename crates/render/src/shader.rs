//! The WGSL sources and the one `#include` expander that composes them.
//!
//! A line of the form `#include "name.inc.wgsl"` is replaced by that file's text, once per shader (a second
//! include of the same file is dropped), recursively. Lines between `#if NAME` (`#if !NAME`, `#if A || B`) and the matching
//! `#else` / `#endif` are kept only where NAME is (is not, either is) one of the composition's defines: the draw shaders are
//! composed per [`crate::variant::Variant`], so that a pipeline carries no vertex output and runs no branch its
//! objects do not need (`TEXTURED`, `TINTED`, `TWO_SIDED`, `MASKED`, and `CACHED` / `LIT` for where the colours
//! of a vertex-lit mode come from, `DEFERRED` for a Phong or flat draw that writes its surfaces to the G-buffer:
//! [`crate::deferred`]), and per frame for its kinds of light (`DIRECTIONAL_LIGHTS`, `POINT_LIGHTS`,
//! `RANGED_LIGHTS`, `SPOT_LIGHTS`: [`crate::light_kinds`]). Nothing else is rewritten.
//!
//! Besides the files under `shaders/`, three kinds of name resolve to the registered reflection models
//! (`glint_scene::reflection`): `reflection.inc.wgsl` is their fixed interface, `model/NAME.wgsl` is model NAME's
//! own WGSL, and `reflection_models.inc.wgsl` is made here — an `#include` of the model's file and
//! `reflect_with_model`, which calls the model's function (the one piece of WGSL this module writes; a model's text
//! is only ever included, never pasted into a template). The renderer composes each shader for one model
//! ([`compose_for`]): a pipeline per shading mode and model, so a shader does only its own model's work, with no
//! branch on the model per light (lavapipe runs every branch of a `switch` whose value it cannot prove uniform).
//! [`compose`] includes every registered model behind a `switch` on the id, to check them all together.

use std::borrow::Cow;
use std::fmt::Write;

use glint_scene::reflection::{self, INTERFACE_WGSL, ReflectionModel};

use crate::RenderError;

/// Every WGSL file under `shaders/`, by name.
pub const SOURCES: &[(&str, &str)] = &[
    (
        "light_model.inc.wgsl",
        include_str!("../../../shaders/light_model.inc.wgsl"),
    ),
    ("frame.inc.wgsl", include_str!("../../../shaders/frame.inc.wgsl")),
    (
        "mesh_vertex.inc.wgsl",
        include_str!("../../../shaders/mesh_vertex.inc.wgsl"),
    ),
    ("shade_flat.wgsl", include_str!("../../../shaders/shade_flat.wgsl")),
    (
        "shade_gouraud.wgsl",
        include_str!("../../../shaders/shade_gouraud.wgsl"),
    ),
    ("shade_phong.wgsl", include_str!("../../../shaders/shade_phong.wgsl")),
    ("light_cache.wgsl", include_str!("../../../shaders/light_cache.wgsl")),
    ("surface.inc.wgsl", include_str!("../../../shaders/surface.inc.wgsl")),
    (
        "deferred_resolve.wgsl",
        include_str!("../../../shaders/deferred_resolve.wgsl"),
    ),
];

/// The entry shaders (those that are not includes).
pub const ENTRY_SHADERS: [&str; 5] = [
    "shade_flat.wgsl",
    "shade_gouraud.wgsl",
    "shade_phong.wgsl",
    "light_cache.wgsl",
    "deferred_resolve.wgsl",
];

/// The first `count` registered reflection models, in id order.
fn models(count: usize) -> impl Iterator<Item = &'static dyn ReflectionModel> {
    reflection::registered().take(count).map(|(_, m)| m)
}

/// `reflection_models.inc.wgsl` for the first `count` models: each model's file included, then the dispatch on
/// the id (an id without a model, which no material can hold, falls back to Phong's function).
fn models_include(count: usize) -> String {
    let mut text = String::from("// Made by glint_render::shader from the registered reflection models.\n");
    for model in models(count) {
        let _ = writeln!(text, "#include \"model/{}.wgsl\"", model.name());
    }
    text.push_str(
        "\nfn reflect_with_model(model: u32, n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, \
         material: ReflectionMaterial) -> Reflected {\n    switch model {\n",
    );
    for (id, model) in models(count).enumerate().skip(1) {
        let _ = writeln!(
            text,
            "        case {id}u: {{ return {}(n, l, v, light, material); }}",
            model.wgsl_function()
        );
    }
    text.push_str("        default: { return reflect_phong(n, l, v, light, material); }\n    }\n}\n");
    text
}

/// `reflection_models.inc.wgsl` for `model` alone: its file included, and `reflect_with_model` calling it.
fn one_model_include(model: &dyn ReflectionModel) -> String {
    format!(
        "// Made by glint_render::shader for the reflection model {name}.\n#include \"model/{name}.wgsl\"\n\n\
         fn reflect_with_model(model: u32, n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, \
         material: ReflectionMaterial) -> Reflected {{\n    return {function}(n, l, v, light, material);\n}}\n",
        name = model.name(),
        function = model.wgsl_function()
    )
}

/// Which reflection models a composition includes.
#[derive(Clone, Copy)]
enum Models {
    /// The first n registered, behind a switch on the id.
    First(usize),
    /// One, called directly.
    One(glint_scene::SpecularModel),
}

fn source(name: &str, which: Models) -> Option<Cow<'static, str>> {
    if let Some((_, s)) = SOURCES.iter().find(|(n, _)| *n == name) {
        return Some(Cow::Borrowed(*s));
    }
    if name == "reflection.inc.wgsl" {
        return Some(Cow::Borrowed(INTERFACE_WGSL));
    }
    if name == "reflection_models.inc.wgsl" {
        return Some(Cow::Owned(match which {
            Models::First(count) => models_include(count),
            Models::One(model) => one_model_include(model.model()),
        }));
    }
    let wanted = name.strip_prefix("model/")?.strip_suffix(".wgsl")?;
    let found = match which {
        Models::First(count) => models(count).find(|m| m.name() == wanted),
        Models::One(model) => Some(model.model()).filter(|m| m.name() == wanted),
    };
    found.map(|m| Cow::Borrowed(m.wgsl()))
}

/// The fully expanded text of shader `name`, with every reflection model registered now.
pub fn compose(name: &str) -> Result<String, RenderError> {
    compose_with_models(name, reflection::registered_count())
}

/// The fully expanded text of shader `name`, with the first `models_count` registered reflection models.
pub fn compose_with_models(name: &str, models_count: usize) -> Result<String, RenderError> {
    expand_all(name, Models::First(models_count), &EVERY_DEFINE)
}

/// Every define the draw shaders test: composing with all of them keeps every line (the fullest variant).
pub const EVERY_DEFINE: [&str; 10] = [
    "TEXTURED",
    "TINTED",
    "TWO_SIDED",
    "MASKED",
    "CACHED",
    "LIT",
    "DIRECTIONAL_LIGHTS",
    "POINT_LIGHTS",
    "RANGED_LIGHTS",
    "SPOT_LIGHTS",
];

/// The fully expanded text of shader `name` for materials of reflection model `model` alone.
pub fn compose_for(name: &str, model: glint_scene::SpecularModel) -> Result<String, RenderError> {
    compose_variant(name, model, &[])
}

/// The fully expanded text of shader `name` for reflection model `model`, with the `#if` blocks of `defines` kept.
pub fn compose_variant(name: &str, model: glint_scene::SpecularModel, defines: &[&str]) -> Result<String, RenderError> {
    expand_all(name, Models::One(model), defines)
}

/// The shader module of composed `text`, labelled `name`. A validation error is returned as a
/// [`RenderError::Shader`] named by `what` (the shader and what it was composed for).
pub(crate) fn create_module(
    device: &wgpu::Device,
    name: &'static str,
    text: String,
    what: impl FnOnce() -> String,
) -> Result<wgpu::ShaderModule, RenderError> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(name),
        source: wgpu::ShaderSource::Wgsl(text.into()),
    });
    match pollster::block_on(scope.pop()) {
        Some(e) => Err(RenderError::Shader {
            name: what(),
            reason: e.to_string(),
        }),
        None => Ok(module),
    }
}

fn expand_all(name: &str, models: Models, defines: &[&str]) -> Result<String, RenderError> {
    let mut out = String::new();
    let mut included = Vec::new();
    expand(name, models, defines, &mut out, &mut included, 0)?;
    Ok(out)
}

/// One open `#if`: whether its lines are kept, and whether the enclosing block's are.
struct Conditional {
    kept: bool,
    outer: bool,
}

fn expand(
    name: &str,
    models: Models,
    defines: &[&str],
    out: &mut String,
    included: &mut Vec<String>,
    depth: usize,
) -> Result<(), RenderError> {
    let error = |reason: String| RenderError::Shader {
        name: name.to_string(),
        reason,
    };
    if depth > 8 {
        return Err(error("includes nest more than 8 deep".into()));
    }
    let text = source(name, models).ok_or_else(|| error("no such shader".into()))?;
    let mut open: Vec<Conditional> = Vec::new();
    for (line_no, line) in text.lines().enumerate() {
        let keeping = open.last().is_none_or(|c| c.kept);
        let trimmed = line.trim();
        if let Some(rest) = trimmed.strip_prefix("#if ") {
            // `#if A || !B`: any of the terms holds.
            let holds = rest.split("||").any(|term| {
                let term = term.trim();
                match term.strip_prefix('!') {
                    Some(d) => !defines.contains(&d.trim()),
                    None => defines.contains(&term),
                }
            });
            open.push(Conditional {
                kept: keeping && holds,
                outer: keeping,
            });
        } else if trimmed == "#else" {
            let c = open
                .last_mut()
                .ok_or_else(|| error(format!("line {}: #else without #if", line_no + 1)))?;
            c.kept = c.outer && !c.kept;
        } else if trimmed == "#endif" {
            open.pop()
                .ok_or_else(|| error(format!("line {}: #endif without #if", line_no + 1)))?;
        } else if !keeping {
        } else if let Some(rest) = trimmed.strip_prefix("#include") {
            let target = rest.trim().strip_prefix('"').and_then(|r| r.strip_suffix('"'));
            let target = target.ok_or_else(|| error(format!("line {}: malformed #include", line_no + 1)))?;
            if !included.iter().any(|i| i == target) {
                included.push(target.to_string());
                expand(target, models, defines, out, included, depth + 1)?;
            }
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    if !open.is_empty() {
        return Err(error(format!("{} #if without #endif", open.len())));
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

    fn validate(text: &str, what: &str) {
        let module =
            naga::front::wgsl::parse_str(text).unwrap_or_else(|e| panic!("{what}: {}", e.emit_to_string(text)));
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{what}: {e:?}"));
    }

    /// Every variant a draw can ask for: each feature on and off, and the lightings its mode may have, for every
    /// kind of light; and the plainest and fullest of them for each combination of kinds.
    fn variants(name: &str) -> Vec<crate::variant::Variant> {
        use crate::light_kinds::LightKinds;
        use crate::variant::{Lighting, Variant};
        let lightings: &[Lighting] = match name {
            "shade_phong.wgsl" => &[Lighting::Lit],
            "light_cache.wgsl" | "deferred_resolve.wgsl" => return Vec::new(),
            _ => &[Lighting::Lit, Lighting::Cached, Lighting::Either],
        };
        let mut all = Vec::new();
        for bits in 0..16u32 {
            for &lighting in lightings {
                let variant = Variant {
                    textured: bits & 1 != 0,
                    tinted: bits & 2 != 0,
                    two_sided: bits & 4 != 0,
                    masked: bits & 8 != 0,
                    lighting,
                    culled: false,
                    exact_sphere: false,
                    deferred: false,
                    lights: LightKinds::ALL,
                    unrolled: None,
                };
                all.push(variant);
                all.push(Variant {
                    culled: true,
                    ..variant
                });
                if name == "shade_flat.wgsl" && lighting == Lighting::Lit {
                    for culled in [false, true] {
                        all.push(Variant {
                            culled,
                            deferred: true,
                            ..variant
                        });
                    }
                }
                if name == "shade_phong.wgsl" {
                    for (culled, exact_sphere, deferred) in [
                        (false, true, false),
                        (true, true, false),
                        (false, false, true),
                        (true, false, true),
                        (false, true, true),
                        (true, true, true),
                    ] {
                        all.push(Variant {
                            culled,
                            exact_sphere,
                            deferred,
                            ..variant
                        });
                    }
                }
            }
        }
        let ends = [all[0], all[all.len() - 1]];
        for variant in ends {
            all.extend(LightKinds::every().map(|lights| Variant { lights, ..variant }));
        }
        all
    }

    #[test]
    fn every_entry_shader_composes_for_each_built_in_model_alone() {
        for name in ENTRY_SHADERS {
            for model in glint_scene::SpecularModel::BUILT_IN {
                let text = compose_for(name, model).unwrap();
                assert!(!text.contains("switch model"), "{name} {model}: no dispatch");
                if matches!(name, "light_cache.wgsl" | "deferred_resolve.wgsl") {
                    validate(&text, &format!("{name} {model}"));
                    for lights in crate::light_kinds::LightKinds::every() {
                        let defines: Vec<&str> = lights.defines().collect();
                        let text = compose_variant(name, model, &defines).unwrap();
                        validate(&text, &format!("{name} {model} {lights:?}"));
                    }
                }
                for variant in variants(name) {
                    let text = compose_variant(name, model, &variant.defines()).unwrap();
                    validate(&text, &format!("{name} {model} {variant:?}"));
                }
            }
        }
    }

    #[test]
    fn conditional_blocks_keep_only_their_defines_lines() {
        let text = compose_variant("shade_gouraud.wgsl", glint_scene::SpecularModel::Phong, &["CACHED"]).unwrap();
        assert!(!text.contains("#if") && !text.contains("#endif"));
        assert!(!text.contains("back_colour"), "one-sided: no back side");
        assert!(!text.contains("out.uv"), "untextured: no texture coordinates");
        assert!(
            !text.contains("sides = lit_sides"),
            "cached only: no lighting in the vertex stage"
        );
        let full = compose_variant("shade_gouraud.wgsl", glint_scene::SpecularModel::Phong, &EVERY_DEFINE).unwrap();
        assert!(full.contains("back_colour") && full.contains("out.uv") && full.contains("sides = lit_sides"));
    }

    #[test]
    fn includes_are_expanded_once() {
        let text = compose("shade_phong.wgsl").unwrap();
        assert_eq!(text.matches("fn safe_pow").count(), 1);
    }
}

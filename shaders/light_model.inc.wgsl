// The classic light model: the same equations, term for term and in the same order, as
// glint_scene::light_model::shade (f64). All vectors are in eye space.

#include "reflection.inc.wgsl"
#include "reflection_models.inc.wgsl"

// The smallest attenuation denominator (glint_scene::light_model::MIN_ATTENUATION_DENOMINATOR).
const MIN_ATTENUATION_DENOMINATOR: f32 = 1e-6;

// Mirrors glint_render::gpu_types::LightData.
struct Light {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    // w = 1: a point in eye space; w = 0: a unit direction towards the light.
    position: vec4<f32>,
    // (constant, linear, quadratic, range or 0 for none)
    attenuation: vec4<f32>,
    // (unit cone axis, cos cut-off)
    spot_direction: vec4<f32>,
    // (exponent, 1 if the light has a cone else 0, unused, unused)
    spot_params: vec4<f32>,
}

// Mirrors glint_render::gpu_types::MaterialData.
struct Material {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    // (shininess, the reflection model's id as f32 (glint_scene::SpecularModel::index); 1 if two-sided else 0;
    // the object's flags as f32, glint_render::gpu_types::flags)
    params: vec4<f32>,
    // The reflection model's own parameters (glint_scene::Material::model_params).
    model_params: vec4<f32>,
    // Emitted RGB, added whatever the lights; w: the alpha mask's cut-off, or -1 for none.
    emission: vec4<f32>,
}

// Bits of the object flags (glint_render::gpu_types::flags).
const FLAG_TEXTURED: u32 = 1u;
const FLAG_VERTEX_COLOURS: u32 = 2u;
const FLAG_TINTED_EMISSION: u32 = 4u;

fn has_flag(m: Material, flag: u32) -> bool {
    return (u32(m.params.w) & flag) != 0u;
}

// One light's terms: (ambient + diffuse, specular).
struct LightTerms {
    ambient_diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// The unit vector towards a light and its distance attenuation at a point.
struct Towards {
    l: vec3<f32>,
    attenuation: f32,
}

// A light at infinity: its direction, no attenuation.
fn towards_directional(light: Light) -> Towards {
    return Towards(safe_normalize(light.position.xyz), 1.0);
}

// A point light seen from eye-space point p: towards it, 1/(a + b·d + c·d²) times the range window where the frame
// has ranged lights (glint_render::light_kinds).
fn towards_point(p: vec3<f32>, light: Light) -> Towards {
    let to_light = light.position.xyz - p;
    let d = length(to_light);
    let a = light.attenuation;
    let denominator = a.x + a.y * d + a.z * d * d;
    var window = 1.0;
#if RANGED_LIGHTS
    // The range window clamp(1 - (d/range)^4, 0, 1)^2 (glint_scene::light_model::range_window), where the light
    // has a range (a select, not a branch: see light_contribution).
    let ratio = d / a.w;
    let w = clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
    window = select(1.0, w * w, a.w > 0.0);
#endif
    return Towards(safe_normalize(to_light), window / max(denominator, MIN_ATTENUATION_DENOMINATOR));
}

// One light's terms at eye-space point p. The shader is composed for the frame's kinds of light
// (glint_render::light_kinds): only the kinds they hold are worked out.
//
// What depends on the light's fields is chosen by select, never by a branch. A shader that reads the lights from
// the frame's uniform copy (glint_render::unrolled_lights) would otherwise branch on uniform values, and lavapipe
// (Mesa 22.3) then inlines them: it recompiles the shader with their values at every bind of its pipeline and keeps
// every copy, so a long run grew by 0.6 MB a frame (docs/architecture.md, "No shader branches on a uniform's
// value"; tests/long_run.rs). gallivm runs both sides of a branch under a mask whichever way its lanes go.
fn light_contribution(p: vec3<f32>, n: vec3<f32>, v: vec3<f32>, m: Material, light: Light) -> LightTerms {
#if DIRECTIONAL_LIGHTS
#if POINT_LIGHTS
    let directional = towards_directional(light);
    let point = towards_point(p, light);
    let is_directional = light.position.w == 0.0;
    let towards = Towards(
        select(point.l, directional.l, is_directional),
        select(point.attenuation, directional.attenuation, is_directional),
    );
#else
    let towards = towards_directional(light);
#endif
#else
    let towards = towards_point(p, light);
#endif
    let l = towards.l;
    var spot = 1.0;
#if SPOT_LIGHTS
    let cos_angle = -dot(l, light.spot_direction.xyz);
    let cone = select(safe_pow(cos_angle, light.spot_params.x), 0.0, cos_angle < light.spot_direction.w);
    spot = select(1.0, cone, light.spot_params.y != 0.0);
#endif
    let reflected = reflect_with_model(
        u32(m.params.y),
        n,
        l,
        v,
        ReflectionLight(light.ambient.rgb, light.diffuse.rgb, light.specular.rgb),
        ReflectionMaterial(m.ambient.rgb, m.diffuse.rgb, m.specular.rgb, m.params.x, m.model_params),
    );
    let factor = towards.attenuation * spot;
    return LightTerms(factor * reflected.primary, factor * reflected.secondary);
}

// The lit colour split as a texture modulates it (glint_scene::LitColour): the primary part, which the vertex colour
// and base-colour texture multiply, and the secondary part, added after them. Linear, not clamped.
struct LitColour {
    primary: vec3<f32>,
    secondary: vec3<f32>,
    alpha: f32,
}

// What a point shows before any light: the emission and the global ambient term, split into the primary and
// secondary parts.
fn unlit_parts(m: Material) -> LitColour {
    let ambient = frame.global_ambient.rgb * m.ambient.rgb;
    if has_flag(m, FLAG_TINTED_EMISSION) {
        return LitColour(m.emission.rgb + ambient, vec3<f32>(0.0), m.diffuse.a);
    }
    return LitColour(ambient, m.emission.rgb, m.diffuse.a);
}

// The parts with one more light's terms added.
fn with_light(lit: LitColour, terms: LightTerms) -> LitColour {
    return LitColour(lit.primary + terms.ambient_diffuse, lit.secondary + terms.specular, lit.alpha);
}

// Emission + ambient + diffuse + specular at eye-space point p with normal `normal` seen from direction `view`, split
// into the primary and secondary parts. Reads the lights in the light list of object record `object`
// (frame.inc.wgsl): those that can change its colour.
#if UNROLLED_LIGHTS
// Composed for objects whose lists hold every light of the frame, in order (glint_render::unrolled_lights): the
// lights are read from the frame's uniform copy `frame_lights` (frame.inc.wgsl) at constant indices, where gallivm loads
// each word once for all the lanes it shades together (it loads a storage buffer's words lane by lane).
// glint_render::unrolled_lights writes one call per light in place of the marker line.
fn shade_parts(p: vec3<f32>, normal: vec3<f32>, view: vec3<f32>, m: Material, object: u32) -> LitColour {
    let n = safe_normalize(normal);
    let v = safe_normalize(view);
    var lit = unlit_parts(m);
    // EACH LIGHT
    return lit;
}
#else
fn shade_parts(p: vec3<f32>, normal: vec3<f32>, view: vec3<f32>, m: Material, object: u32) -> LitColour {
    let n = safe_normalize(normal);
    let v = safe_normalize(view);
    var lit = unlit_parts(m);
    let list = object * (frame.light_count + 1u);
    let count = light_lists[list];
    for (var k = 0u; k < count; k++) {
        lit = with_light(lit, light_contribution(p, n, v, m, lights[light_lists[list + 1u + k]]));
    }
    return lit;
}
#endif

// The colour under a tint (vertex colour times texture sample): tint.rgb * primary + secondary, alpha tint.a * alpha.
fn tinted(lit: LitColour, tint: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(tint.rgb * lit.primary + lit.secondary, tint.a * lit.alpha);
}

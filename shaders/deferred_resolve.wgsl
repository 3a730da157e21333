// Deferred lighting's resolve (glint_render::deferred): one full-screen triangle lights each pixel that a deferred
// draw covered, once, from the surface it left in the G-buffer (surface.inc.wgsl). Its depth is the far plane's,
// tested `Greater` against the frame's depth, so it runs only where a deferred draw wrote a nearer depth. The colour
// is what the forward fragment gives the same point, normal and object — shade_phong.wgsl's shade_fragment,
// shade_flat.wgsl's lit_here — since a deferred draw is untextured and has no vertex colours or alpha mask: its tint
// is 1.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

// The eye-space point's bits and the object record; the normal's bits (shade_phong.wgsl's Surface).
@group(3) @binding(0) var surface_position: texture_2d<u32>;
@group(3) @binding(1) var surface_normal: texture_2d<u32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 1.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    let pixel = vec2<i32>(at.xy);
    let position = textureLoad(surface_position, pixel, 0);
    let eye = bitcast<vec3<f32>>(position.xyz);
    let normal = bitcast<vec3<f32>>(textureLoad(surface_normal, pixel, 0).xyz);
    let instance = position.w;
    let lit = shade_parts(eye, normal, view_direction(eye), objects[instance].material, instance);
    return clamp_colour(tinted(lit, vec4<f32>(1.0)));
}

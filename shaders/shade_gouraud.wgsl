// Gouraud shading: lighting per vertex (with the vertex's colour), colours interpolated (perspective-correct) across
// the triangle; a texture, sampled per fragment, modulates the interpolated colour before the specular part is added.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
    @location(1) secondary: vec3<f32>,
    // The vertex lit with the flipped normal, used on back faces when the material is two-sided.
    @location(2) back_colour: vec4<f32>,
    @location(3) back_secondary: vec3<f32>,
    @location(4) uv: vec2<f32>,
    @location(5) @interpolate(flat) instance: u32,
}

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    let object = objects[instance];
    let eye = to_eye(object, vertex_position(vertex));
    let normal = object.normal_matrix * vertex_normal(vertex);
    var out: VertexOut;
    out.clip = frame.projection * vec4<f32>(eye, 1.0);
    // Lit by the cache pass where the object is cached (light_cache.wgsl), else here.
    var sides: SideColours;
    if object.cache.z != 0u {
        sides = cached_sides(object, vertex);
    } else {
        sides = shade_sides(eye, normal, object.material, vertex_tint(object, vertex), instance);
    }
    out.colour = sides.front.colour;
    out.secondary = sides.front.secondary;
    out.back_colour = sides.back.colour;
    out.back_secondary = sides.back.secondary;
    out.uv = vertex_uv(object, vertex);
    out.instance = instance;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let front_lit = VertexLit(in.colour, in.secondary);
    let back_lit = VertexLit(in.back_colour, in.back_secondary);
    return vertex_lit_fragment(objects[in.instance].material, in.uv, front, front_lit, back_lit);
}

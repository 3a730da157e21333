// Flat shading: one colour per triangle, lit at its centroid with its face normal and the mean of its corners'
// vertex colours. Drawn unindexed, three vertices per triangle. Where the object is cached (light_cache.wgsl, which
// lights each triangle once, and only when the object, its material or the lights changed), every vertex reads the
// triangle's colour from the cache and the fragments only apply the texture; otherwise, as follows.
//
// Which vertex flat interpolation takes its outputs from (the provoking vertex) depends on the backend — the first
// on Vulkan, Metal and D3D12, the last on OpenGL — so nothing here depends on it: every vertex fetches its whole
// triangle and outputs the same centroid, face normal and tint (the same inputs through the same instructions), and
// `@interpolate(flat, either)` may take any of them. The lighting is done in the fragment stage from those flat
// inputs, so every fragment of a triangle computes the same colour; only the side it shows is lit. Lighting each
// triangle in its first vertex alone is wrong on OpenGL, and lighting it in all three vertices costs 1.1–1.5× that
// on lavapipe; lighting the fragments costs what Phong shading costs, less than either wherever triangles are small
// and lights many (report/render_benchmark.md). The texture coordinates are interpolated: a texture varies across
// the triangle, modulating its one lit colour.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    // The triangle's eye-space centroid, face normal (not normalised) and mean vertex colour.
    @location(0) @interpolate(flat, either) centroid: vec3<f32>,
    @location(1) @interpolate(flat, either) face_normal: vec3<f32>,
    @location(2) @interpolate(flat, either) tint: vec4<f32>,
    @location(3) uv: vec2<f32>,
    @location(4) @interpolate(flat, either) instance: u32,
    // Where the object is cached (light_cache.wgsl): the triangle's colour parts from the cache, the same on its
    // three vertices.
    @location(5) @interpolate(flat, either) cached: u32,
    @location(6) @interpolate(flat, either) front_colour: vec4<f32>,
    @location(7) @interpolate(flat, either) front_secondary: vec3<f32>,
    @location(8) @interpolate(flat, either) back_colour: vec4<f32>,
    @location(9) @interpolate(flat, either) back_secondary: vec3<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    let object = objects[instance];
    var out: VertexOut;
    let first = vertex - vertex % 3u;
    let corner = to_eye(object, vertex_position(indices[vertex]));
    out.clip = frame.projection * vec4<f32>(corner, 1.0);
    out.uv = vertex_uv(object, indices[vertex]);
    out.instance = instance;
    out.cached = object.cache.z;
    if object.cache.z != 0u {
        let sides = cached_sides(object, vertex / 3u);
        out.front_colour = sides.front.colour;
        out.front_secondary = sides.front.secondary;
        out.back_colour = sides.back.colour;
        out.back_secondary = sides.back.secondary;
        return out;
    }
    let ia = indices[first];
    let ib = indices[first + 1u];
    let ic = indices[first + 2u];
    let a = vertex_position(ia);
    let b = vertex_position(ib);
    let c = vertex_position(ic);
    out.centroid = to_eye(object, (a + b + c) / 3.0);
    out.tint = (vertex_tint(object, ia) + vertex_tint(object, ib) + vertex_tint(object, ic)) / 3.0;
    // Right-hand rule on the counter-clockwise front face; the normal matrix maps it to the eye-space face normal.
    out.face_normal = object.normal_matrix * cross(b - a, c - a);
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let material = objects[in.instance].material;
    if in.cached != 0u {
        let front_lit = VertexLit(in.front_colour, in.front_secondary);
        let back_lit = VertexLit(in.back_colour, in.back_secondary);
        return vertex_lit_fragment(material, in.uv, front, front_lit, back_lit);
    }
    // Back faces of a two-sided material are lit with the flipped normal (shade_sides' rule, for the side shown).
    var normal = in.face_normal;
    if is_two_sided(material) && !front {
        normal = -normal;
    }
    let lit = vertex_lit(in.centroid, normal, material, in.tint, in.instance);
    return vertex_lit_fragment(material, in.uv, true, lit, lit);
}

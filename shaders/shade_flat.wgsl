// Flat shading: one colour per triangle, lit once at its centroid with its face normal and the mean of its corners'
// vertex colours. Drawn unindexed, three vertices per triangle; the first (the one flat interpolation takes its
// outputs from) fetches its whole triangle and lights it, the other two only place their corner. The texture
// coordinates are interpolated: a texture varies across the triangle, modulating its one lit colour.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) colour: vec4<f32>,
    @location(1) @interpolate(flat) secondary: vec3<f32>,
    // The colour parts of the back face: lit with the flipped normal when the material is two-sided.
    @location(2) @interpolate(flat) back_colour: vec4<f32>,
    @location(3) @interpolate(flat) back_secondary: vec3<f32>,
    @location(4) uv: vec2<f32>,
    @location(5) @interpolate(flat) instance: u32,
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
    // `@interpolate(flat)` takes the first vertex's outputs: only it lights the triangle.
    if vertex != first {
        return out;
    }
    let ia = indices[first];
    let ib = indices[first + 1u];
    let ic = indices[first + 2u];
    let a = vertex_position(ia);
    let b = vertex_position(ib);
    let c = vertex_position(ic);
    let centroid = to_eye(object, (a + b + c) / 3.0);
    let tint = (vertex_tint(object, ia) + vertex_tint(object, ib) + vertex_tint(object, ic)) / 3.0;
    // Right-hand rule on the counter-clockwise front face; the normal matrix maps it to the eye-space face normal.
    let face_normal = object.normal_matrix * cross(b - a, c - a);
    let sides = shade_sides(centroid, face_normal, object.material, tint);
    out.colour = sides.front.colour;
    out.secondary = sides.front.secondary;
    out.back_colour = sides.back.colour;
    out.back_secondary = sides.back.secondary;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let front_lit = VertexLit(in.colour, in.secondary);
    let back_lit = VertexLit(in.back_colour, in.back_secondary);
    return vertex_lit_fragment(objects[in.instance].material, in.uv, front, front_lit, back_lit);
}

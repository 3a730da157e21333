// Flat shading: one colour per triangle, lit once at its centroid with its face normal. Drawn unindexed, three
// vertices per triangle; the first (the one flat interpolation takes its outputs from) fetches its whole triangle
// and lights it, the other two only place their corner.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) colour: vec4<f32>,
    // The colour of the back face: lit with the flipped normal when the material is two-sided.
    @location(1) @interpolate(flat) back_colour: vec4<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    let object = objects[instance];
    var out: VertexOut;
    let first = vertex - vertex % 3u;
    let corner = to_eye(object, vertex_position(indices[vertex]));
    out.clip = frame.projection * vec4<f32>(corner, 1.0);
    // `@interpolate(flat)` takes the first vertex's outputs: only it lights the triangle.
    if vertex != first {
        return out;
    }
    let a = vertex_position(indices[first]);
    let b = vertex_position(indices[first + 1u]);
    let c = vertex_position(indices[first + 2u]);
    let centroid = to_eye(object, (a + b + c) / 3.0);
    // Right-hand rule on the counter-clockwise front face; the normal matrix maps it to the eye-space face normal.
    let face_normal = object.normal_matrix * cross(b - a, c - a);
    let sides = shade_sides(centroid, face_normal, object.material);
    out.colour = sides.front;
    out.back_colour = sides.back;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return select(in.back_colour, in.colour, front);
}

// Gouraud shading: lighting per vertex, colours interpolated (perspective-correct) across the triangle.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
    // The vertex lit with the flipped normal, used on back faces when the material is two-sided.
    @location(1) back_colour: vec4<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    let object = objects[instance];
    let eye = to_eye(object, vertex_position(vertex));
    let normal = object.normal_matrix * vertex_normal(vertex);
    var out: VertexOut;
    out.clip = frame.projection * vec4<f32>(eye, 1.0);
    let sides = shade_sides(eye, normal, object.material);
    out.colour = sides.front;
    out.back_colour = sides.back;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return select(in.back_colour, in.colour, front);
}

// Phong shading: eye-space positions and normals interpolated (perspective-correct), the normal re-normalised,
// lighting per fragment.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) eye: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) @interpolate(flat) instance: u32,
}

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    let object = objects[instance];
    let eye = to_eye(object, vertex_position(vertex));
    var out: VertexOut;
    out.clip = frame.projection * vec4<f32>(eye, 1.0);
    out.eye = eye;
    out.normal = object.normal_matrix * vertex_normal(vertex);
    out.instance = instance;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let material = objects[in.instance].material;
    var normal = in.normal;
    if is_two_sided(material) && !front {
        normal = -normal;
    }
    return clamp_colour(shade(in.eye, normal, view_direction(in.eye), material));
}

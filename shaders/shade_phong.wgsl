// Phong shading: eye-space positions, normals, vertex colours and texture coordinates interpolated
// (perspective-correct), the normal re-normalised, lighting per fragment with the vertex colour times the texture
// sample tinting the primary part.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) eye: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) @interpolate(flat) instance: u32,
    @location(3) uv: vec2<f32>,
    @location(4) tint: vec4<f32>,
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
    out.uv = vertex_uv(object, vertex);
    out.tint = vertex_tint(object, vertex);
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let material = objects[in.instance].material;
    let tex = texel(material, in.uv);
    var normal = in.normal;
    if is_two_sided(material) && !front {
        normal = -normal;
    }
    let lit = shade_parts(in.eye, normal, view_direction(in.eye), material, in.instance);
    return masked(material, clamp_colour(tinted(lit, in.tint * tex)));
}

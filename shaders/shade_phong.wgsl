// Phong shading: eye-space positions, normals, vertex colours and texture coordinates interpolated
// (perspective-correct), the normal re-normalised, lighting per fragment with the vertex colour times the texture
// sample tinting the primary part. Composed per variant (glint_render::variant): texture coordinates and vertex
// colours are carried only where the objects have them.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"
#include "mesh_vertex.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) eye: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) @interpolate(flat) instance: u32,
#if TEXTURED
    @location(3) uv: vec2<f32>,
#endif
#if TINTED
    @location(4) tint: vec4<f32>,
#endif
}

#if CULLED
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    let at = culled_corner(index);
    return shade_vertex(pulled_vertex(at.y, at.x), at.x);
}
#else
@vertex
fn vs_main(vertex: VertexIn, @builtin(instance_index) instance: u32) -> VertexOut {
    return shade_vertex(vertex, instance);
}
#endif

// A mesh vertex for the object record `instance`.
fn shade_vertex(vertex: VertexIn, instance: u32) -> VertexOut {
    let object = objects[instance];
    let eye = to_eye(object, vertex.position);
    var out: VertexOut;
    out.clip = frame.projection * vec4<f32>(eye, 1.0);
    out.eye = eye;
    out.normal = object.normal_matrix * vertex.normal;
    out.instance = instance;
#if TEXTURED
    out.uv = vertex.uv;
#endif
#if TINTED
    out.tint = vertex.colour;
#endif
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let material = objects[in.instance].material;
    var tint = vec4<f32>(1.0);
#if TINTED
    tint = in.tint;
#endif
#if TEXTURED
    tint *= texel(material, in.uv);
#endif
    var normal = in.normal;
#if TWO_SIDED
    if !front {
        normal = -normal;
    }
#endif
    let lit = shade_parts(in.eye, normal, view_direction(in.eye), material, in.instance);
    var colour = clamp_colour(tinted(lit, tint));
#if MASKED
    colour = masked(material, colour);
#endif
    return colour;
}

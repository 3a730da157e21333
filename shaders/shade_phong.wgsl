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

// A point of an object's exact surface: eye-space position and (unnormalised) outward normal.
struct SurfacePoint {
    position: vec3<f32>,
    normal: vec3<f32>,
}

// Where the pixel's ray through the eye-space mesh point p meets the object's unit sphere (an ellipsoid under a
// non-uniform scale), with the outward normal there (glint_motion::detail::exact_surface): the near side for a front
// face, the far side for a back face. The ray runs from the eye through p under a perspective projection, along -Z
// under an orthographic one. The mesh lies inside the sphere, so the ray meets it; where rounding puts p a hair
// outside, the discriminant is clamped to the tangent point.
fn exact_sphere(object: Object, p: vec3<f32>, front: bool) -> SurfacePoint {
    let m = mat3x3<f32>(object.model_view[0].xyz, object.model_view[1].xyz, object.model_view[2].xyz);
    // The inverse's rows are the columns' cross products over the determinant.
    let r0 = cross(m[1], m[2]);
    let r1 = cross(m[2], m[0]);
    let r2 = cross(m[0], m[1]);
    let inverse_det = 1.0 / dot(m[0], r0);
    var ray = vec3<f32>(0.0, 0.0, -1.0);
    if frame.projection[2].w != 0.0 {
        ray = p;
    }
    let q = p - object.model_view[3].xyz;
    let o = vec3<f32>(dot(r0, q), dot(r1, q), dot(r2, q)) * inverse_det;
    let d = vec3<f32>(dot(r0, ray), dot(r1, ray), dot(r2, ray)) * inverse_det;
    // |o + t d|^2 = 1: a t^2 + 2 b t + c = 0, roots c / k and k / a with k = -(b + sign(b) sqrt(b^2 - a c)).
    let a = dot(d, d);
    let b = dot(o, d);
    let c = dot(o, o) - 1.0;
    let root = sqrt(max(b * b - a * c, 0.0));
    let k = -(b + select(-root, root, b >= 0.0));
    var near = 0.0;
    var far = 0.0;
    if k != 0.0 {
        near = min(c / k, k / a);
        far = max(c / k, k / a);
    }
    let t = select(far, near, front);
    return SurfacePoint(p + t * ray, object.normal_matrix * (o + t * d));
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
    var eye = in.eye;
    var normal = in.normal;
    if has_flag(material, FLAG_EXACT_SPHERE) {
        let exact = exact_sphere(objects[in.instance], in.eye, front);
        eye = exact.position;
        normal = exact.normal;
    }
#if TWO_SIDED
    if !front {
        normal = -normal;
    }
#endif
    let lit = shade_parts(eye, normal, view_direction(eye), material, in.instance);
    var colour = clamp_colour(tinted(lit, tint));
#if MASKED
    colour = masked(material, colour);
#endif
    return colour;
}

// Phong shading: eye-space positions, normals, vertex colours and texture coordinates interpolated
// (perspective-correct), the normal re-normalised, lighting per fragment with the vertex colour times the texture
// sample tinting the primary part. Composed per variant (glint_render::variant): texture coordinates and vertex
// colours are carried only where the objects have them. A DEFERRED draw's fragments write their point and normal to the
// G-buffer instead (surface.inc.wgsl), and deferred_resolve.wgsl lights them, once per pixel (glint_render::deferred).
// An object that held still since its inputs last changed is cached (CACHED, glint_render::light_cache): its
// vertices' eye-space positions and normals come from the cache; LIT and CACHED together pick per object.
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
    return shade_vertex(pulled_vertex(at.y, at.x), at.y, at.x);
}
#else
@vertex
fn vs_main(vertex: VertexIn, @builtin(vertex_index) index: u32, @builtin(instance_index) instance: u32) -> VertexOut {
    return shade_vertex(vertex, index, instance);
}
#endif

// Mesh vertex `index` for the object record `instance`. A cached object's surface (CACHED: its eye-space position
// and normal, light_cache.wgsl) comes from the cache: its model-view and normal matrix are never loaded.
fn shade_vertex(vertex: VertexIn, index: u32, instance: u32) -> VertexOut {
    var out: VertexOut;
#if CACHED
#if LIT
    let object = objects[instance];
    if object.cache.z != 0u {
        out.eye = cached_eye(instance, index);
        out.normal = cached_normal(instance, index);
    } else {
        out.eye = to_eye(object, vertex.position);
        out.normal = object.normal_matrix * vertex.normal;
    }
#else
    out.eye = cached_eye(instance, index);
    out.normal = cached_normal(instance, index);
#endif
#else
    let object = objects[instance];
    out.eye = to_eye(object, vertex.position);
    out.normal = object.normal_matrix * vertex.normal;
#endif
    out.clip = to_clip(out.eye);
    out.instance = instance;
#if TEXTURED
    out.uv = vertex.uv;
#endif
#if TINTED
    out.tint = vertex.colour;
#endif
    return out;
}

#if EXACT_SPHERE
// Where the pixel's ray meets the object's exact sphere (glint_motion::detail::exact_surface): eye-space position,
// (unnormalised) outward normal, and whether it meets it at all.
struct SpherePoint {
    position: vec3<f32>,
    normal: vec3<f32>,
    hit: bool,
}

// Where the ray through the eye-space point p of the object's hull meets its unit sphere (an ellipsoid under a
// non-uniform scale): the near side for a front face, the far side for a back face. The ray runs from the eye
// through p under a perspective projection, along -Z under an orthographic one.
fn exact_sphere(object: Object, p: vec3<f32>, front: bool) -> SpherePoint {
    let m = mat3x3<f32>(object.model_view[0].xyz, object.model_view[1].xyz, object.model_view[2].xyz);
    // The inverse's rows are the columns' cross products over the determinant.
    let r0 = cross(m[1], m[2]);
    let r1 = cross(m[2], m[0]);
    let r2 = cross(m[0], m[1]);
    let inverse_det = 1.0 / dot(m[0], r0);
    // A select, not a branch on the frame's uniform (see light_contribution in light_model.inc.wgsl).
    let ray = select(vec3<f32>(0.0, 0.0, -1.0), p, frame.projection[2].w != 0.0);
    let q = p - object.model_view[3].xyz;
    let o = vec3<f32>(dot(r0, q), dot(r1, q), dot(r2, q)) * inverse_det;
    let d = vec3<f32>(dot(r0, ray), dot(r1, ray), dot(r2, ray)) * inverse_det;
    // |o + t d|^2 = 1: a t^2 + 2 b t + c = 0, roots c / k and k / a with k = -(b + sign(b) sqrt(b^2 - a c)).
    let a = dot(d, d);
    let b = dot(o, d);
    let c = dot(o, o) - 1.0;
    let discriminant = b * b - a * c;
    let root = sqrt(max(discriminant, 0.0));
    let k = -(b + select(-root, root, b >= 0.0));
    var near = 0.0;
    var far = 0.0;
    if k != 0.0 {
        near = min(c / k, k / a);
        far = max(c / k, k / a);
    }
    let t = select(far, near, front);
    return SpherePoint(p + t * ray, object.normal_matrix * (o + t * d), discriminant >= 0.0);
}

// Where a fragment's ray meets the exact sphere; a fragment whose ray misses it is discarded.
fn exact_hit(in: VertexOut, front: bool) -> SpherePoint {
    let exact = exact_sphere(objects[in.instance], in.eye, front);
    if !exact.hit {
        discard;
    }
    return exact;
}

// The depth of eye-space point p.
fn depth_of(p: vec3<f32>) -> f32 {
    let clip = frame.projection * vec4<f32>(p, 1.0);
    return clamp(clip.z / clip.w, 0.0, 1.0);
}
#endif

#if DEFERRED
#include "surface.inc.wgsl"

fn surface(in: VertexOut, front: bool, eye: vec3<f32>, surface_normal: vec3<f32>) -> Surface {
    return surface_of(eye, facing(surface_normal, front), in.instance);
}

#if EXACT_SPHERE
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> Surface {
    let exact = exact_hit(in, front);
    var out = surface(in, front, exact.position, exact.normal);
    out.depth = depth_of(exact.position);
    return out;
}
#else
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> Surface {
    return surface(in, front, in.eye, in.normal);
}
#endif
#else
#if EXACT_SPHERE
struct FragmentOut {
    @location(0) colour: vec4<f32>,
    @builtin(frag_depth) depth: f32,
}

// Lit on the exact sphere and given its depth.
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> FragmentOut {
    let exact = exact_hit(in, front);
    var out: FragmentOut;
    out.colour = shade_fragment(in, front, exact.position, exact.normal);
    out.depth = depth_of(exact.position);
    return out;
}
#else
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return shade_fragment(in, front, in.eye, in.normal);
}
#endif
#endif

// The normal a fragment is lit with: flipped on the back of a two-sided material.
fn facing(normal: vec3<f32>, front: bool) -> vec3<f32> {
#if TWO_SIDED
    if !front {
        return -normal;
    }
#endif
    return normal;
}

// The fragment's colour, lit at eye-space point `eye` with normal `surface_normal` (flipped on the back of a
// two-sided material).
fn shade_fragment(in: VertexOut, front: bool, eye: vec3<f32>, surface_normal: vec3<f32>) -> vec4<f32> {
    let material = objects[in.instance].material;
    var tint = vec4<f32>(1.0);
#if TINTED
    tint = in.tint;
#endif
#if TEXTURED
    tint *= texel(material, in.uv);
#endif
    let lit = shade_parts(eye, facing(surface_normal, front), view_direction(eye), material, in.instance);
    var colour = clamp_colour(tinted(lit, tint));
#if MASKED
    colour = masked(material, colour);
#endif
    return colour;
}

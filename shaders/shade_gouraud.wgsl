// Gouraud shading: lighting per vertex (with the vertex's colour), colours interpolated (perspective-correct) across
// the triangle; a texture, sampled per fragment, modulates the interpolated colour before the specular part is added.
// Composed per variant (glint_render::variant): the colours come from the lighting cache (CACHED, light_cache.wgsl),
// are lit here (LIT) or either, per object; the secondary part and texture coordinates are carried only for a
// texture, the back side's colours only for a two-sided material.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"
#include "mesh_vertex.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
#if TEXTURED
    @location(1) secondary: vec3<f32>,
    @location(4) uv: vec2<f32>,
#endif
#if TWO_SIDED
    // The vertex lit with the flipped normal, used on back faces.
    @location(2) back_colour: vec4<f32>,
#if TEXTURED
    @location(3) back_secondary: vec3<f32>,
#endif
#endif
#if TEXTURED || MASKED
    @location(5) @interpolate(flat) instance: u32,
#endif
}

// The vertex's colour parts lit here, as the cache pass lights them.
fn lit_sides(object: Object, eye: vec3<f32>, vertex: VertexIn, instance: u32) -> SideColours {
    var tint = vec4<f32>(1.0);
#if TINTED
    tint = vertex.colour;
#endif
    let normal = object.normal_matrix * vertex.normal;
#if TWO_SIDED
    return shade_sides(eye, normal, object.material, tint, instance);
#else
    let front = vertex_lit(eye, normal, object.material, tint, instance);
    return SideColours(front, front);
#endif
}

// The vertex's colour parts from the cache.
fn cached(object: Object, index: u32) -> SideColours {
#if TWO_SIDED
    return cached_sides(object, index);
#else
    let front = cached_front(object, index);
    return SideColours(front, front);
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

// Vertex `index` of the mesh for the object record `instance`.
// A cached vertex's eye-space position comes from the cache with its colours: its object's model-view is never
// loaded.
fn shade_vertex(vertex: VertexIn, index: u32, instance: u32) -> VertexOut {
    let object = objects[instance];
    var out: VertexOut;
    var sides: SideColours;
#if CACHED
#if LIT
    if object.cache.z != 0u {
        out.clip = to_clip(cached_eye(instance, index));
        sides = cached(object, index);
    } else {
        let eye = to_eye(object, vertex.position);
        out.clip = to_clip(eye);
        sides = lit_sides(object, eye, vertex, instance);
    }
#else
    out.clip = to_clip(cached_eye(instance, index));
    sides = cached(object, index);
#endif
#else
    let eye = to_eye(object, vertex.position);
    out.clip = to_clip(eye);
    sides = lit_sides(object, eye, vertex, instance);
#endif
    out.colour = sides.front.colour;
#if TEXTURED
    out.secondary = sides.front.secondary;
    out.uv = vertex.uv;
#endif
#if TWO_SIDED
    out.back_colour = sides.back.colour;
#if TEXTURED
    out.back_secondary = sides.back.secondary;
#endif
#endif
#if TEXTURED || MASKED
    out.instance = instance;
#endif
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var lit = VertexLit(in.colour, vec3<f32>(0.0));
#if TEXTURED
    lit.secondary = in.secondary;
#endif
#if TWO_SIDED
    if !front {
        lit.colour = in.back_colour;
#if TEXTURED
        lit.secondary = in.back_secondary;
#endif
    }
#endif
    var instance = 0u;
    var uv = vec2<f32>(0.0);
#if TEXTURED || MASKED
    instance = in.instance;
#endif
#if TEXTURED
    uv = in.uv;
#endif
    return vertex_lit_colour(lit, instance, uv);
}

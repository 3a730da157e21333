// Flat shading: one colour per triangle, lit at its centroid with its face normal and the mean of its corners'
// vertex colours. Drawn indexed over the mesh's flat layout (glint_render::flat_layout): each triangle's provoking
// vertex — the one whose flat outputs the rasteriser gives the whole triangle, first on Vulkan, Metal and D3D12,
// last on OpenGL — is a layout vertex of its own that names the triangle, and the layout is built for the device's
// convention. So a vertex works for the one triangle it provokes: about one vertex invocation per triangle, where
// drawing unindexed took three.
//
// Where the object is cached (CACHED; light_cache.wgsl, which lights each triangle once, and only when the object, its
// material or the lights changed; in a culled draw, only the triangles its list keeps), the vertex reads its triangle's
// colour from the cache and the fragments only apply the texture. Otherwise (LIT), the vertex passes on its triangle's
// centroid, face normal and mean tint and the fragments light it from those flat inputs (the centroid and normal in
// object space from the layout vertex, worked out once at upload: GpuMeshChunk::flat), so every fragment of a triangle
// computes the same colour; only the side it shows is lit. Lighting the fragments costs what Phong shading costs: less
// than lighting every triangle wherever triangles are small (report/render_benchmark.md). Composed per variant
// (glint_render::variant): a draw whose objects are all cached, or none, carries only that path's outputs; a mixed one
// picks per object. The texture coordinates are interpolated: a texture varies across the triangle, modulating its one
// lit colour.
//
// CULLED (glint_render::triangle_culling): a culled draw is drawn from a list of only the layout triangles
// that can colour a pixel, as one instance; each index names the object record and the layout vertex.
//
// DEFERRED (glint_render::deferred): a lit draw's fragments write their triangle's centroid and face normal to the
// G-buffer (surface.inc.wgsl) instead of lighting them, and deferred_resolve.wgsl lights them, once per pixel.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
#if TEXTURED
    @location(3) uv: vec2<f32>,
#endif
#if TEXTURED || MASKED || LIT
    @location(4) @interpolate(flat, either) instance: u32,
#endif
#if LIT
    // The triangle's eye-space centroid, face normal (not normalised) and mean vertex colour.
    @location(0) @interpolate(flat, either) centroid: vec3<f32>,
    @location(1) @interpolate(flat, either) face_normal: vec3<f32>,
#if TINTED
    @location(2) @interpolate(flat, either) tint: vec4<f32>,
#endif
#endif
#if CACHED
#if LIT
    @location(5) @interpolate(flat, either) cached: u32,
#endif
    // The triangle's colour parts from the cache, the same on its three vertices.
    @location(6) @interpolate(flat, either) front_colour: vec4<f32>,
#if TEXTURED
    @location(7) @interpolate(flat, either) front_secondary: vec3<f32>,
#endif
#if TWO_SIDED
    @location(8) @interpolate(flat, either) back_colour: vec4<f32>,
#if TEXTURED
    @location(9) @interpolate(flat, either) back_secondary: vec3<f32>,
#endif
#endif
#endif
}

// A layout vertex: its position, the mesh vertex it is at and the triangle it provokes.
struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) at: vec2<u32>,
}

// The object-space centroid and face normal (not normalised) of the triangle a layout vertex provokes.
struct Face {
    centroid: vec3<f32>,
    normal: vec3<f32>,
}

#if CULLED
// A culled draw (glint_render::triangle_culling) reads the flat layout's vertices from storage (flat_layout in
// frame.inc.wgsl; the second vertex buffer of an unculled draw): its index buffer holds, per kept triangle corner,
// the object record r and the layout vertex v as r * V + v, V being the positions binding's vertex count (the
// layout's).
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    let at = culled_corner(index);
    let pulled = flat_layout[at.y];
    let face = Face(vec3<f32>(pulled.cx, pulled.cy, pulled.cz), vec3<f32>(pulled.nx, pulled.ny, pulled.nz));
    return layout_vertex(VertexIn(vertex_position(at.y), pulled.at), at.x, face);
}
#else
#if LIT
// The face of the triangle a layout vertex provokes: the rest of a lit draw's layout vertex (GpuMeshChunk::flat,
// worked out once at upload).
struct FaceIn {
    @location(5) centroid: vec3<f32>,
    @location(6) normal: vec3<f32>,
}

@vertex
fn vs_main(vertex: VertexIn, face: FaceIn, @builtin(instance_index) instance: u32) -> VertexOut {
    return layout_vertex(vertex, instance, Face(face.centroid, face.normal));
}
#else
@vertex
fn vs_main(vertex: VertexIn, @builtin(instance_index) instance: u32) -> VertexOut {
    return layout_vertex(vertex, instance, Face(vec3<f32>(0.0), vec3<f32>(0.0)));
}
#endif
#endif

// A layout vertex for the object record `instance`; `face` is its triangle's where the draw lights it.
fn layout_vertex(vertex: VertexIn, instance: u32, face: Face) -> VertexOut {
    let object = objects[instance];
    let source = vertex.at.x;
    let triangle = vertex.at.y;
    var out: VertexOut;
#if CACHED
#if LIT
    if object.cache.z != 0u {
        out.clip = to_clip(cached_eye(instance, source));
    } else {
        out.clip = to_clip(to_eye(object, vertex.position));
    }
#else
    // A cached vertex's eye-space position comes from the cache (at the mesh vertex it copies): its object's
    // model-view is never loaded.
    out.clip = to_clip(cached_eye(instance, source));
#endif
#else
    out.clip = to_clip(to_eye(object, vertex.position));
#endif
#if TEXTURED
    out.uv = vertex_uv(object, source);
#endif
#if TEXTURED || MASKED || LIT
    out.instance = instance;
#endif
#if CACHED
#if LIT
    out.cached = object.cache.z;
    if object.cache.z == 0u {
        return lit_triangle(out, object, triangle, face);
    }
#endif
#if TWO_SIDED
    let sides = cached_sides(object, triangle);
#else
    let front = cached_front(object, triangle);
    let sides = SideColours(front, front);
#endif
    out.front_colour = sides.front.colour;
#if TEXTURED
    out.front_secondary = sides.front.secondary;
#endif
#if TWO_SIDED
    out.back_colour = sides.back.colour;
#if TEXTURED
    out.back_secondary = sides.back.secondary;
#endif
#endif
    return out;
#else
    return lit_triangle(out, object, triangle, face);
#endif
}

#if LIT
// What the fragments of `triangle` need to light it: its centroid and face normal in eye space (from `face`), and
// its mean tint.
fn lit_triangle(partial: VertexOut, object: Object, triangle: u32, face: Face) -> VertexOut {
    var out = partial;
    out.centroid = to_eye(object, face.centroid);
#if TINTED
    let first = 3u * triangle;
    let ia = indices[first];
    let ib = indices[first + 1u];
    let ic = indices[first + 2u];
    out.tint = (vertex_tint(object, ia) + vertex_tint(object, ib) + vertex_tint(object, ic)) / 3.0;
#endif
    // Right-hand rule on the counter-clockwise front face; the normal matrix maps it to the eye-space face normal.
    out.face_normal = object.normal_matrix * face.normal;
    return out;
}

// The face normal of the side shown: flipped on the back of a two-sided material (shade_sides' rule, for the side
// shown).
fn shown_normal(in: VertexOut, material: Material, front: bool) -> vec3<f32> {
    if is_two_sided(material) && !front {
        return -in.face_normal;
    }
    return in.face_normal;
}

// The triangle lit here, on the side shown.
fn lit_here(in: VertexOut, front: bool) -> VertexLit {
    let material = objects[in.instance].material;
    var tint = vec4<f32>(1.0);
#if TINTED
    tint = in.tint;
#endif
    return vertex_lit(in.centroid, shown_normal(in, material, front), material, tint, in.instance);
}
#endif

#if CACHED
// The triangle's cached colour parts on the side shown.
fn from_cache(in: VertexOut, front: bool) -> VertexLit {
    var lit = VertexLit(in.front_colour, vec3<f32>(0.0));
#if TEXTURED
    lit.secondary = in.front_secondary;
#endif
#if TWO_SIDED
    if !front {
        lit.colour = in.back_colour;
#if TEXTURED
        lit.secondary = in.back_secondary;
#endif
    }
#endif
    return lit;
}
#endif

#if DEFERRED
#include "surface.inc.wgsl"

// A deferred draw (lit, untextured, untinted, unmasked: glint_render::deferred) leaves its triangle's centroid and
// the face normal of the side shown; the resolve lights them as lit_here would.
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> Surface {
    return surface_of(in.centroid, shown_normal(in, objects[in.instance].material, front), in.instance);
}
#else
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var lit: VertexLit;
#if CACHED
#if LIT
    if in.cached != 0u {
        lit = from_cache(in, front);
    } else {
        lit = lit_here(in, front);
    }
#else
    lit = from_cache(in, front);
#endif
#else
    lit = lit_here(in, front);
#endif
    var instance = 0u;
    var uv = vec2<f32>(0.0);
#if TEXTURED || MASKED || LIT
    instance = in.instance;
#endif
#if TEXTURED
    uv = in.uv;
#endif
    return vertex_lit_colour(lit, instance, uv);
}
#endif

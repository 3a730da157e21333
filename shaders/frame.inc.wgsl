// What every shading mode binds: the frame (projection, global ambient, lights), the objects, and the mesh's
// vertex data as storage buffers (read by the flat mode and the cache pass; Gouraud and Phong take positions and
// normals from the same buffers bound as vertex buffers).

// Mirrors glint_render::gpu_types::FrameUniform.
struct Frame {
    projection: mat4x4<f32>,
    global_ambient: vec4<f32>,
    light_count: u32,
    // 1: the viewer is at infinity along +Z (v = (0, 0, 1)); 0: at the eye (v = -p).
    viewer_infinite: u32,
    pad1: u32,
    pad2: u32,
}

// Mirrors glint_render::gpu_types::ObjectData.
struct Object {
    model_view: mat4x4<f32>,
    // Cofactor of the model-view's 3x3 part, scaled to unit range.
    normal_matrix: mat3x3<f32>,
    material: Material,
    // Cached lighting (light_cache.wgsl): (first unit in lit_cache (a Phong object's: first vertex in
    // normal_cache), units before the back side's or 0 for one side, 1 if cached else 0, first entry in eye_cache).
    cache: vec4<u32>,
}

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> lights: array<Light>;
@group(0) @binding(2) var<storage, read> objects: array<Object>;
// Each object's light list (glint_render::light_lists): for the object record r, at r * (light_count + 1), the
// number of lights that can change its colour, then their indices into `lights`.
@group(0) @binding(3) var<storage, read> light_lists: array<u32>;
// Cached lighting: per object, what shade_sides gives for each vertex (Gouraud) or triangle (flat), packed to 16-bit
// unorm pairs (light_cache.wgsl): each entry one unit (the colour) or, for a textured object, two (then the secondary
// part). Every object of a draw is textured or none is: a TEXTURED draw reads two units an entry.
@group(0) @binding(4) var<storage, read> lit_cache: array<vec2<u32>>;
// Cached eye-space positions (w = 1): per cached object, each mesh vertex's, written by the cache pass with its
// lighting (light_cache.wgsl), so that a cached vertex loads three words where it would load and apply its object's
// model-view. And a cached Phong object's eye-space normals (not normalised), three floats a vertex.
@group(0) @binding(6) var<storage, read> eye_cache: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read> normal_cache: array<f32>;
#if UNROLLED_LIGHTS
// The frame's lights again, as a uniform copy: read at constant indices by shade_parts where every object the
// shader lights lists every light (glint_render::unrolled_lights).
@group(0) @binding(5) var<uniform> frame_lights: array<Light, 64>;
#endif

// Packed xyz triples, one per vertex.
@group(1) @binding(0) var<storage, read> positions: array<f32>;
@group(1) @binding(1) var<storage, read> normals: array<f32>;
// Triangle-list indices (read by the flat mode for a triangle's corners, and by the cache pass).
@group(1) @binding(2) var<storage, read> indices: array<u32>;
// Packed uv pairs, one per vertex (a placeholder unless the object is textured).
@group(1) @binding(3) var<storage, read> uvs: array<f32>;
// Linear RGBA vertex colours (a placeholder unless the mesh has them).
@group(1) @binding(4) var<storage, read> colours: array<vec4<f32>>;
// A flat-layout vertex as GpuMeshChunk::flat holds it (glint_render::flat_layout): the mesh vertex it is at and the
// triangle it provokes, then that triangle's object-space centroid and face normal (worked out once at upload). Read
// by culled flat draws and by the cache pass's listed triangles.
struct LayoutVertex {
    at: vec2<u32>,
    cx: f32,
    cy: f32,
    cz: f32,
    nx: f32,
    ny: f32,
    nz: f32,
}

@group(1) @binding(5) var<storage, read> flat_layout: array<LayoutVertex>;

// The base-colour texture (Rgba8UnormSrgb, decoded to linear before filtering) and its sampler; a white placeholder
// for untextured objects.
@group(2) @binding(0) var base_colour_texture: texture_2d<f32>;
@group(2) @binding(1) var base_colour_sampler: sampler;

fn vertex_position(i: u32) -> vec3<f32> {
    return vec3<f32>(positions[3u * i], positions[3u * i + 1u], positions[3u * i + 2u]);
}

fn vertex_normal(i: u32) -> vec3<f32> {
    return vec3<f32>(normals[3u * i], normals[3u * i + 1u], normals[3u * i + 2u]);
}

fn vertex_uv(object: Object, i: u32) -> vec2<f32> {
    if has_flag(object.material, FLAG_TEXTURED) {
        return vec2<f32>(uvs[2u * i], uvs[2u * i + 1u]);
    }
    return vec2<f32>(0.0);
}

// The object record and the vertex (mesh or flat-layout vertex) a culled draw's `index` names: the index is r * V + v,
// V being the positions binding's vertex count (glint_render::triangle_culling). Read by culled draws and by the
// cache pass's listed vertices.
fn culled_corner(index: u32) -> vec2<u32> {
    let count = arrayLength(&positions) / 3u;
    return vec2<u32>(index / count, index % count);
}

// The vertex colour, or 1 where the mesh has none.
fn vertex_tint(object: Object, i: u32) -> vec4<f32> {
    if has_flag(object.material, FLAG_VERTEX_COLOURS) {
        return colours[i];
    }
    return vec4<f32>(1.0);
}

// The base-colour texture at uv, or 1 for an untextured object (sampled either way: uniform control flow).
fn texel(m: Material, uv: vec2<f32>) -> vec4<f32> {
    let sample = textureSample(base_colour_texture, base_colour_sampler, uv);
    return select(vec4<f32>(1.0), sample, has_flag(m, FLAG_TEXTURED));
}

// A fragment's final colour under the material's alpha mask: discarded where its alpha is below the cut-off,
// alpha 1 elsewhere; unchanged without a mask (cut-off < 0).
fn masked(m: Material, c: vec4<f32>) -> vec4<f32> {
    if m.emission.w < 0.0 {
        return c;
    }
    if c.a < m.emission.w {
        discard;
    }
    return vec4<f32>(c.rgb, 1.0);
}

fn to_eye(object: Object, p: vec3<f32>) -> vec3<f32> {
    return (object.model_view * vec4<f32>(p, 1.0)).xyz;
}

// The clip-space position of eye-space point `eye`: what the vertex stages output.
fn to_clip(eye: vec3<f32>) -> vec4<f32> {
    return frame.projection * vec4<f32>(eye, 1.0);
}

// The cached object record `instance`'s eye-space position of mesh vertex `vertex` (light_cache.wgsl).
fn cached_eye(instance: u32, vertex: u32) -> vec3<f32> {
    return eye_cache[objects[instance].cache.w + vertex].xyz;
}

// The cached Phong object record `instance`'s eye-space normal at mesh vertex `vertex` (light_cache.wgsl).
fn cached_normal(instance: u32, vertex: u32) -> vec3<f32> {
    let at = 3u * (objects[instance].cache.x + vertex);
    return vec3<f32>(normal_cache[at], normal_cache[at + 1u], normal_cache[at + 2u]);
}

// Lit colour with RGB clamped to [0, 1], as the classic pipeline clamps per-vertex colours.
fn clamp_colour(c: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(clamp(c.rgb, vec3<f32>(0.0), vec3<f32>(1.0)), clamp(c.a, 0.0, 1.0));
}

// The direction towards the light model's viewer from eye-space point p (normalised by `shade`).
// A select, not a branch on the frame's uniform (see light_contribution in light_model.inc.wgsl).
fn view_direction(p: vec3<f32>) -> vec3<f32> {
    return select(-p, vec3<f32>(0.0, 0.0, 1.0), frame.viewer_infinite != 0u);
}

// Back faces are lit with the flipped normal.
fn is_two_sided(m: Material) -> bool {
    return m.params.z != 0.0;
}

// What a vertex-lit mode (Gouraud per vertex, flat per triangle) carries to its fragments
// (glint_reference's VertexLit): the clamped colour and, for a textured object, the clamped secondary part added after
// the texture.
struct VertexLit {
    colour: vec4<f32>,
    secondary: vec3<f32>,
}

fn vertex_lit(p: vec3<f32>, normal: vec3<f32>, m: Material, tint: vec4<f32>, object: u32) -> VertexLit {
    let lit = shade_parts(p, normal, view_direction(p), m, object);
    if has_flag(m, FLAG_TEXTURED) {
        let primary = vec4<f32>(tint.rgb * lit.primary, tint.a * lit.alpha);
        return VertexLit(clamp_colour(primary), clamp(lit.secondary, vec3<f32>(0.0), vec3<f32>(1.0)));
    }
    return VertexLit(clamp_colour(tinted(lit, tint)), vec3<f32>(0.0));
}

// A vertex-lit fragment's colour (flat, Gouraud) from the lit colour parts of the side it shows: where TEXTURED, the
// texture at uv modulates the colour and the secondary part is added after it; where MASKED, the alpha mask. The
// object record `instance` and `uv` are read only by those.
fn vertex_lit_colour(lit: VertexLit, instance: u32, uv: vec2<f32>) -> vec4<f32> {
    var colour = lit.colour;
#if TEXTURED
    let tex = texel(objects[instance].material, uv);
    colour = clamp_colour(vec4<f32>(tex.rgb * lit.colour.rgb + lit.secondary, tex.a * lit.colour.a));
#endif
#if MASKED
    colour = masked(objects[instance].material, colour);
#endif
    return colour;
}

// A surface's colour parts on each side: the front lit with `normal`, the back with `-normal` when the material is
// two-sided (else the same as the front). Vertex-lit modes pass both on and pick one per fragment.
struct SideColours {
    front: VertexLit,
    back: VertexLit,
}

// The cached colour parts of the entry at unit `at` of lit_cache.
fn cached_lit(at: u32) -> VertexLit {
    let colour = lit_cache[at];
    var lit = VertexLit(vec4<f32>(unpack2x16unorm(colour.x), unpack2x16unorm(colour.y)), vec3<f32>(0.0));
#if TEXTURED
    let secondary = lit_cache[at + 1u];
    lit.secondary = vec3<f32>(unpack2x16unorm(secondary.x), unpack2x16unorm(secondary.y).x);
#endif
    return lit;
}

// Units of lit_cache per entry in this draw.
fn cache_units() -> u32 {
#if TEXTURED
    return 2u;
#else
    return 1u;
#endif
}

// An object's cached colour parts for entry `entry` (a vertex or a triangle), front side.
fn cached_front(object: Object, entry: u32) -> VertexLit {
    return cached_lit(object.cache.x + cache_units() * entry);
}

// An object's cached colour parts for entry `entry` (a vertex or a triangle), both sides.
fn cached_sides(object: Object, entry: u32) -> SideColours {
    let front = cached_front(object, entry);
    var back = front;
    if object.cache.y != 0u {
        back = cached_lit(object.cache.x + object.cache.y + cache_units() * entry);
    }
    return SideColours(front, back);
}

fn shade_sides(p: vec3<f32>, normal: vec3<f32>, m: Material, tint: vec4<f32>, object: u32) -> SideColours {
    let front = vertex_lit(p, normal, m, tint, object);
    var back = front;
    if is_two_sided(m) {
        back = vertex_lit(p, -normal, m, tint, object);
    }
    return SideColours(front, back);
}

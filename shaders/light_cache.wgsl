// Cached lighting (glint_render::light_cache): a compute pass that lights, once, what the vertex-lit modes would
// light every frame — each vertex of a Gouraud object, each triangle of a flat one — and keeps the results between
// frames; it runs only for the objects whose model-view, material or lights changed. Each entry is what
// `shade_sides` gives (the clamped colour and secondary part of the front, and of the back for a two-sided
// material), packed as 16-bit unsigned normalised pairs: colours are clamped to [0, 1] before they are packed, and
// are then kept to 1/65535 (1/257 of 1/255).
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

// One dispatch: the dirty objects dirty[first..first + count], each with `entries` vertices or triangles.
struct Job {
    first: u32,
    count: u32,
    entries: u32,
    pad: u32,
}

@group(3) @binding(0) var<storage, read_write> cache: array<vec4<u32>>;
@group(3) @binding(1) var<storage, read> dirty: array<u32>;
@group(3) @binding(2) var<uniform> job: Job;

fn pack_lit(lit: VertexLit) -> vec4<u32> {
    return vec4<u32>(
        pack2x16unorm(lit.colour.rg),
        pack2x16unorm(lit.colour.ba),
        pack2x16unorm(lit.secondary.rg),
        pack2x16unorm(vec2<f32>(lit.secondary.b, 0.0)),
    );
}

fn store(object: Object, entry: u32, sides: SideColours) {
    cache[object.cache.x + entry] = pack_lit(sides.front);
    if object.cache.y != 0u {
        cache[object.cache.x + object.cache.y + entry] = pack_lit(sides.back);
    }
}

// Both sides' colour parts (shade_sides), or the front's twice where the dispatch lights one-sided objects alone
// (ONE_SIDED): gallivm runs a branch's code under a mask whichever way its lanes go, so shade_sides' test for a back
// side would cost a one-sided object its lighting a second time, wherever the lights are read at constant indices.
fn sides_lit(p: vec3<f32>, normal: vec3<f32>, m: Material, tint: vec4<f32>, slot: u32) -> SideColours {
#if ONE_SIDED
    let front = vertex_lit(p, normal, m, tint, slot);
    return SideColours(front, front);
#else
    return shade_sides(p, normal, m, tint, slot);
#endif
}

// Gouraud: every vertex, as shade_gouraud.wgsl's vertex stage lights it.
@compute @workgroup_size(64)
fn cache_vertices(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= job.entries || id.y >= job.count {
        return;
    }
    cache_vertex(dirty[job.first + id.y], id.x);
}

// Vertex `vertex` of the object record `slot`, lit as shade_gouraud.wgsl's vertex stage lights it.
fn cache_vertex(slot: u32, vertex: u32) {
    let object = objects[slot];
    let eye = to_eye(object, vertex_position(vertex));
    let normal = object.normal_matrix * vertex_normal(vertex);
    store(object, vertex, sides_lit(eye, normal, object.material, vertex_tint(object, vertex), slot));
}

// Gouraud, only the vertices a culled draw keeps (glint_render::triangle_culling): dirty[first..first + count] holds
// each as the culled index lists name it (culled_corner).
@compute @workgroup_size(64)
fn cache_listed_vertices(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= job.count {
        return;
    }
    let at = culled_corner(dirty[job.first + id.x]);
    cache_vertex(at.x, at.y);
}

// Flat: every triangle, lit at its centroid with its face normal and mean vertex colour, as shade_flat.wgsl does.
@compute @workgroup_size(64)
fn cache_triangles(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= job.entries || id.y >= job.count {
        return;
    }
    let slot = dirty[job.first + id.y];
    let object = objects[slot];
    let ia = indices[3u * id.x];
    let ib = indices[3u * id.x + 1u];
    let ic = indices[3u * id.x + 2u];
    let a = vertex_position(ia);
    let b = vertex_position(ib);
    let c = vertex_position(ic);
    let centroid = to_eye(object, (a + b + c) / 3.0);
    let tint = (vertex_tint(object, ia) + vertex_tint(object, ib) + vertex_tint(object, ic)) / 3.0;
    let face_normal = object.normal_matrix * cross(b - a, c - a);
    store(object, id.x, sides_lit(centroid, face_normal, object.material, tint, slot));
}

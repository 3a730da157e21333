// Cached lighting (glint_render::light_cache): a compute pass that lights, once, what the vertex-lit modes would
// light every frame — each vertex of a Gouraud object, each triangle of a flat one — and keeps the results between
// frames; it runs only for the objects whose model-view, material or lights changed. Each entry is what
// `shade_sides` gives (the clamped colour and secondary part of the front, and of the back for a two-sided
// material), packed as 16-bit unsigned normalised pairs, in units of two words: the colour, and for a textured
// object the secondary part (0 untextured) in a second unit. Colours are clamped to [0, 1] before they are packed,
// and are then kept to 1/65535 (1/257 of 1/255). With them it keeps each of a cached object's mesh vertices'
// eye-space position (`eyes`, read by the draws as eye_cache), and a Phong object's eye-space normals (`eye_normals`,
// normal_cache), so that a cached vertex neither loads nor applies its object's model-view: gallivm loads a storage
// word lane by lane where the index is not a constant.
#include "light_model.inc.wgsl"
#include "frame.inc.wgsl"

// One dispatch: the dirty objects dirty[first..first + count], each with `entries` vertices or triangles.
struct Job {
    first: u32,
    count: u32,
    entries: u32,
    pad: u32,
}

@group(3) @binding(0) var<storage, read_write> cache: array<vec2<u32>>;
@group(3) @binding(1) var<storage, read> dirty: array<u32>;
@group(3) @binding(2) var<uniform> job: Job;
@group(3) @binding(3) var<storage, read_write> eyes: array<vec4<f32>>;
@group(3) @binding(4) var<storage, read_write> eye_normals: array<f32>;

// One side's colour parts at unit `at`: the colour, and for a textured object the secondary part in the next unit
// (untextured, it is 0).
fn store_lit(at: u32, lit: VertexLit, textured: bool) {
    cache[at] = vec2<u32>(pack2x16unorm(lit.colour.rg), pack2x16unorm(lit.colour.ba));
    if textured {
        cache[at + 1u] = vec2<u32>(pack2x16unorm(lit.secondary.rg), pack2x16unorm(vec2<f32>(lit.secondary.b, 0.0)));
    }
}

fn store(object: Object, entry: u32, sides: SideColours) {
    let textured = has_flag(object.material, FLAG_TEXTURED);
    let at = select(1u, 2u, textured) * entry;
    store_lit(object.cache.x + at, sides.front, textured);
    if object.cache.y != 0u {
        store_lit(object.cache.x + object.cache.y + at, sides.back, textured);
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

// Keeps mesh vertex `vertex`'s eye-space position for `object`, as the draws work it out; returns it.
fn store_eye(object: Object, vertex: u32) -> vec3<f32> {
    return store_eye_of(object, vertex, vertex_position(vertex));
}

// Keeps mesh vertex `vertex`'s eye-space position for `object`, from its object-space `position`; returns it.
fn store_eye_of(object: Object, vertex: u32, position: vec3<f32>) -> vec3<f32> {
    let eye = to_eye(object, position);
    eyes[object.cache.w + vertex] = vec4<f32>(eye, 1.0);
    return eye;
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
    let eye = store_eye(object, vertex);
    let normal = object.normal_matrix * vertex_normal(vertex);
    store(object, vertex, sides_lit(eye, normal, object.material, vertex_tint(object, vertex), slot));
}

// Flat: the eye-space position of every mesh vertex (the flat layout's added vertices are copies of mesh vertices,
// and read their copy's), as shade_flat.wgsl's vertex stage would work it out.
@compute @workgroup_size(64)
fn cache_eyes(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= job.entries || id.y >= job.count {
        return;
    }
    store_eye(objects[dirty[job.first + id.y]], id.x);
}

// Phong: the eye-space position and normal of every mesh vertex, as shade_phong.wgsl's vertex stage would work them
// out (its fragments light them).
@compute @workgroup_size(64)
fn cache_surfaces(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= job.entries || id.y >= job.count {
        return;
    }
    let object = objects[dirty[job.first + id.y]];
    store_eye(object, id.x);
    let normal = object.normal_matrix * vertex_normal(id.x);
    let at = 3u * (object.cache.x + id.x);
    eye_normals[at] = normal.x;
    eye_normals[at + 1u] = normal.y;
    eye_normals[at + 2u] = normal.z;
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
    cache_triangle(slot, objects[slot], id.x);
}

// Flat, only the triangles a culled draw keeps (glint_render::triangle_culling): dirty[first..first + count] holds
// each one's provoking corner as the culled index lists name it (culled_corner), the layout vertex that names the
// triangle (glint_render::flat_layout). Keeps its three corners' eye-space positions, which its draw reads from the
// cache, as well as its colour.
@compute @workgroup_size(64)
fn cache_listed_triangles(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= job.count {
        return;
    }
    let at = culled_corner(dirty[job.first + id.x]);
    let object = objects[at.x];
    let triangle = flat_layout[at.y].at.y;
    // The corners are read once for both: NIR does not merge a second read with the first across the stores
    // between them, and gallivm loads a storage buffer's words lane by lane.
    let i = corners(triangle);
    let a = vertex_position(i.x);
    let b = vertex_position(i.y);
    let c = vertex_position(i.z);
    store_eye_of(object, i.x, a);
    store_eye_of(object, i.y, b);
    store_eye_of(object, i.z, c);
    light_triangle(at.x, object, triangle, i, a, b, c);
}

// The mesh vertices at triangle `triangle`'s corners.
fn corners(triangle: u32) -> vec3<u32> {
    return vec3<u32>(indices[3u * triangle], indices[3u * triangle + 1u], indices[3u * triangle + 2u]);
}

// Triangle `triangle` of the object record `slot` (`object`), lit at its centroid with its face normal and mean
// vertex colour, as shade_flat.wgsl does.
fn cache_triangle(slot: u32, object: Object, triangle: u32) {
    let i = corners(triangle);
    light_triangle(slot, object, triangle, i, vertex_position(i.x), vertex_position(i.y), vertex_position(i.z));
}

// cache_triangle's lighting, given the triangle's corners `i` and their object-space positions a, b and c.
fn light_triangle(slot: u32, object: Object, triangle: u32, i: vec3<u32>, a: vec3<f32>, b: vec3<f32>, c: vec3<f32>) {
    let centroid = to_eye(object, (a + b + c) / 3.0);
    let tint = (vertex_tint(object, i.x) + vertex_tint(object, i.y) + vertex_tint(object, i.z)) / 3.0;
    let face_normal = object.normal_matrix * cross(b - a, c - a);
    store(object, triangle, sides_lit(centroid, face_normal, object.material, tint, slot));
}

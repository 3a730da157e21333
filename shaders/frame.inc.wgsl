// What every shading mode binds: the frame (projection, global ambient, lights), the objects, and the mesh's
// vertex data, read from storage buffers by index.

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
}

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> lights: array<Light>;
@group(0) @binding(2) var<storage, read> objects: array<Object>;

// Packed xyz triples, one per vertex.
@group(1) @binding(0) var<storage, read> positions: array<f32>;
@group(1) @binding(1) var<storage, read> normals: array<f32>;
// Triangle-list indices (read by the flat mode, which draws unindexed).
@group(1) @binding(2) var<storage, read> indices: array<u32>;

fn vertex_position(i: u32) -> vec3<f32> {
    return vec3<f32>(positions[3u * i], positions[3u * i + 1u], positions[3u * i + 2u]);
}

fn vertex_normal(i: u32) -> vec3<f32> {
    return vec3<f32>(normals[3u * i], normals[3u * i + 1u], normals[3u * i + 2u]);
}

fn to_eye(object: Object, p: vec3<f32>) -> vec3<f32> {
    return (object.model_view * vec4<f32>(p, 1.0)).xyz;
}

// Lit colour with RGB clamped to [0, 1], as the classic pipeline clamps per-vertex colours.
fn clamp_colour(c: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(clamp(c.rgb, vec3<f32>(0.0), vec3<f32>(1.0)), clamp(c.a, 0.0, 1.0));
}

// The direction towards the light model's viewer from eye-space point p (normalised by `shade`).
fn view_direction(p: vec3<f32>) -> vec3<f32> {
    if frame.viewer_infinite != 0u {
        return vec3<f32>(0.0, 0.0, 1.0);
    }
    return -p;
}

// Back faces are lit with the flipped normal.
fn is_two_sided(m: Material) -> bool {
    return m.params.z != 0.0;
}

// A surface's clamped colour on each side: the front lit with `normal`, the back with `-normal` when the material
// is two-sided (else the same as the front). Vertex-lit modes pass both on and pick one per fragment.
struct SideColours {
    front: vec4<f32>,
    back: vec4<f32>,
}

fn shade_sides(p: vec3<f32>, normal: vec3<f32>, m: Material) -> SideColours {
    let view = view_direction(p);
    let front = clamp_colour(shade(p, normal, view, m));
    var back = front;
    if is_two_sided(m) {
        back = clamp_colour(shade(p, -normal, view, m));
    }
    return SideColours(front, back);
}

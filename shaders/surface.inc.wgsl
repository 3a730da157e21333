// What a deferred draw's fragment writes to the G-buffer (glint_render::deferred): the eye-space point and normal its
// forward fragment would be lit with, as their bits, and the object record. deferred_resolve.wgsl lights it. Phong
// writes the interpolated (or exact-sphere) point and normal, flat its triangle's centroid and face normal.
struct Surface {
    @location(0) position: vec4<u32>,
    @location(1) normal: vec4<u32>,
#if EXACT_SPHERE
    @builtin(frag_depth) depth: f32,
#endif
}

// The surface at eye-space point p with (unnormalised) normal n, for object record `instance`.
fn surface_of(p: vec3<f32>, n: vec3<f32>, instance: u32) -> Surface {
    var out: Surface;
    out.position = vec4<u32>(bitcast<vec3<u32>>(p), instance);
    out.normal = vec4<u32>(bitcast<vec3<u32>>(n), 0u);
    return out;
}

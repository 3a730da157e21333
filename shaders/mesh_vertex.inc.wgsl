// A mesh vertex as the Gouraud and Phong vertex stages take it: from the mesh's vertex buffers (the same buffers as
// the storage bindings of frame.inc.wgsl), or, in a culled draw (CULLED, glint_render::triangle_culling), pulled
// from those storage bindings. A culled draw's index buffer holds, per kept triangle corner, the object record r and
// the mesh vertex v as r * V + v, V being the positions binding's vertex count; it is drawn as one instance.
struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
#if TEXTURED
    @location(2) uv: vec2<f32>,
#endif
#if TINTED
    @location(3) colour: vec4<f32>,
#endif
}

#if CULLED
// Vertex `i` of the mesh, read from the storage bindings for the object record `instance`.
fn pulled_vertex(i: u32, instance: u32) -> VertexIn {
    var vertex: VertexIn;
    vertex.position = vertex_position(i);
    vertex.normal = vertex_normal(i);
#if TEXTURED
    vertex.uv = vertex_uv(objects[instance], i);
#endif
#if TINTED
    vertex.colour = vertex_tint(objects[instance], i);
#endif
    return vertex;
}
#endif

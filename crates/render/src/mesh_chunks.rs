//! Splitting a mesh whose vertex arrays exceed the adapter's largest storage-buffer binding into chunks that fit.
//!
//! The flat mode and the cache pass read vertices from storage buffers by index, and a binding may be no larger than
//! `max_storage_buffer_binding_size` (128 MiB on lavapipe). A mesh over it is cut by
//! [`Mesh::split_into_parts`] into runs of whole triangles, each with its own copy of the vertices it uses, so the
//! chunks draw exactly the triangles of the whole: the same pixels, one draw per chunk.

use glint_scene::Mesh;

/// Bytes one vertex takes in the mesh's largest per-vertex array (positions and normals 12, texture coordinates 8,
/// colours 16).
fn largest_vertex_stride(mesh: &Mesh) -> u64 {
    if mesh.colours().is_some() { 16 } else { 12 }
}

/// Bytes of one flat layout vertex (`GpuMeshChunk::flat`): the mesh vertex, the triangle it provokes, and that
/// triangle's centroid and face normal.
const LAYOUT_VERTEX_BYTES: u64 = 32;

/// Bytes of the mesh's largest storage binding: its index list, its largest per-vertex array or its flat layout.
pub fn largest_binding(mesh: &Mesh) -> u64 {
    let indices = 4 * mesh.indices().len() as u64;
    let vertices = largest_vertex_stride(mesh) * mesh.positions().len() as u64;
    // The positions binding and the flat layout also hold the layout's added vertices: at most one per triangle.
    let layout_vertices = (mesh.positions().len() + mesh.triangle_count()) as u64;
    indices
        .max(vertices)
        .max(12 * layout_vertices)
        .max(LAYOUT_VERTEX_BYTES * layout_vertices)
}

/// The mesh cut into chunks whose every binding is at most `max_binding` bytes ([`Mesh::split_into_parts`]), or
/// `None` where it fits whole. Every adapter's limit holds millions of vertices.
pub fn split(mesh: &Mesh, max_binding: u64) -> Option<Vec<Mesh>> {
    if largest_binding(mesh) <= max_binding {
        return None;
    }
    // Half the limit each, so that the positions binding and the flat layout (vertices plus the layout's added
    // ones, at most one per triangle) fit too.
    let layout_half = max_binding / LAYOUT_VERTEX_BYTES / 2;
    let max_vertices = (max_binding / largest_vertex_stride(mesh) / 2).min(layout_half) as usize;
    let max_triangles = (max_binding / 24).min(layout_half) as usize;
    Some(mesh.split_into_parts(max_vertices, max_triangles))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_scene::mesh::primitives;

    #[test]
    fn a_mesh_within_the_limit_is_not_split() {
        let mesh = primitives::uv_sphere(16, 8).unwrap();
        assert!(split(&mesh, largest_binding(&mesh)).is_none());
    }

    #[test]
    fn every_chunk_fits_the_limit() {
        let mesh = primitives::uv_sphere(64, 32).unwrap();
        let limit = largest_binding(&mesh) / 5;
        let chunks = split(&mesh, limit).expect("the mesh is over the limit");
        assert!(chunks.len() >= 5, "{} chunks", chunks.len());
        assert!(chunks.iter().all(|c| largest_binding(c) <= limit));
        let triangles: usize = chunks.iter().map(Mesh::triangle_count).sum();
        assert_eq!(triangles, mesh.triangle_count());
    }
}

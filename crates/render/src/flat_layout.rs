//! Flat shading drawn indexed, lit once per triangle: each triangle's provoking vertex — the one whose flat outputs
//! the rasteriser gives the whole triangle — is made a vertex of its own, which carries that triangle's colour.
//!
//! A closed mesh has about twice as many triangles as vertices, so a vertex shared by several triangles can provoke
//! only one of them. [`FlatLayout::new`] walks the triangles and lets each take a corner no earlier triangle took;
//! where all three are taken it adds a copy of one corner. The draw then runs about one vertex invocation per
//! triangle (the 32×16 sphere of the benchmarks: 960 triangles, 561 vertices, 964 layout vertices) instead of three per
//! triangle unindexed, and its vertex outputs are the triangle's colour alone. The mesh's own arrays stay as they
//! are: a layout vertex names the mesh vertex it is at and the triangle it provokes.
//!
//! Which corner provokes depends on the backend (the first on Vulkan, Metal and D3D12; the last on OpenGL, where
//! wgpu leaves the GL default), so each triangle's indices are rotated — the winding kept — to put its own vertex
//! where the device looks ([`Provoking`]).

/// Which of a triangle's three vertices gives its flat-interpolated outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Provoking {
    /// The first (Vulkan, Metal, D3D12).
    First,
    /// The last (OpenGL).
    Last,
}

impl Provoking {
    /// The convention of a wgpu backend.
    pub fn of(backend: wgpu::Backend) -> Self {
        if backend == wgpu::Backend::Gl {
            Self::Last
        } else {
            Self::First
        }
    }
}

/// A mesh's flat-shading layout: the index list of the indexed flat draw and, per layout vertex, the mesh vertex
/// it is at and the triangle it provokes.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatLayout {
    /// Three layout-vertex indices per triangle, in the mesh's triangle order and winding.
    pub indices: Vec<u32>,
    /// Per layout vertex: `[mesh vertex, triangle it provokes]` (triangle 0 for a vertex that provokes none).
    pub vertices: Vec<[u32; 2]>,
}

impl FlatLayout {
    /// The layout of the triangle list `indices` over `vertex_count` vertices for the `provoking` convention.
    pub fn new(indices: &[u32], vertex_count: usize, provoking: Provoking) -> Self {
        let mut vertices: Vec<[u32; 2]> = (0..vertex_count as u32).map(|v| [v, 0]).collect();
        let mut taken = vec![false; vertex_count];
        let mut out = Vec::with_capacity(indices.len());
        for (t, tri) in indices.chunks_exact(3).enumerate() {
            let t = t as u32;
            let mut corners = [tri[0], tri[1], tri[2]];
            let own = match (0..3).find(|&k| !taken[corners[k] as usize]) {
                Some(k) => {
                    taken[corners[k] as usize] = true;
                    vertices[corners[k] as usize][1] = t;
                    k
                }
                None => {
                    vertices.push([corners[0], t]);
                    corners[0] = vertices.len() as u32 - 1;
                    0
                }
            };
            // Rotations keep the winding: own vertex first, or last.
            let start = match provoking {
                Provoking::First => own,
                Provoking::Last => (own + 1) % 3,
            };
            out.extend((0..3).map(|i| corners[(start + i) % 3]));
        }
        Self { indices: out, vertices }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_scene::mesh::primitives;

    fn check(mesh: &glint_scene::Mesh, provoking: Provoking) -> FlatLayout {
        let layout = FlatLayout::new(mesh.indices(), mesh.positions().len(), provoking);
        let at = match provoking {
            Provoking::First => 0,
            Provoking::Last => 2,
        };
        for (t, (tri, original)) in layout
            .indices
            .chunks_exact(3)
            .zip(mesh.indices().chunks_exact(3))
            .enumerate()
        {
            assert_eq!(
                layout.vertices[tri[at] as usize][1], t as u32,
                "triangle {t} provoked by its own vertex"
            );
            let corners: Vec<u32> = tri.iter().map(|&v| layout.vertices[v as usize][0]).collect();
            let rotations = [0, 1, 2].map(|r| [original[r], original[(r + 1) % 3], original[(r + 2) % 3]]);
            assert!(
                rotations.iter().any(|r| r[..] == corners[..]),
                "triangle {t}: same corners, same winding"
            );
        }
        layout
    }

    #[test]
    fn every_triangle_is_provoked_by_a_vertex_of_its_own_with_its_winding_kept() {
        for mesh in [
            primitives::uv_sphere(32, 16).unwrap(),
            primitives::torus(1.0, 0.4, 12, 8).unwrap(),
            primitives::cube(),
        ] {
            for provoking in [Provoking::First, Provoking::Last] {
                check(&mesh, provoking);
            }
        }
    }

    #[test]
    fn about_one_layout_vertex_per_triangle() {
        let mesh = primitives::uv_sphere(32, 16).unwrap();
        let layout = check(&mesh, Provoking::First);
        let (v, t) = (mesh.positions().len(), mesh.triangle_count());
        assert!(
            layout.vertices.len() >= t && layout.vertices.len() < t + v / 4,
            "{} for {t} triangles",
            layout.vertices.len()
        );
    }

    #[test]
    fn the_backend_decides_the_convention() {
        assert_eq!(Provoking::of(wgpu::Backend::Vulkan), Provoking::First);
        assert_eq!(Provoking::of(wgpu::Backend::Gl), Provoking::Last);
    }
}

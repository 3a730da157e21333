//! Cutting a mesh into parts of bounded size: runs of whole triangles, in their order, each part with its own copy
//! of the vertices it uses (a vertex on a cut is copied into both parts, bit for bit), so the parts together draw
//! exactly the triangles of the whole. The renderer uses it for meshes over a GPU's storage-binding limit.

use std::collections::HashMap;

use super::Mesh;

impl Mesh {
    /// The mesh cut into parts of at most `max_vertices` vertices and `max_triangles` triangles each (both at least
    /// 3 and 1: smaller bounds are raised to them), in triangle order. A mesh within both bounds gives one part
    /// equal to itself.
    pub fn split_into_parts(&self, max_vertices: usize, max_triangles: usize) -> Vec<Mesh> {
        let (max_vertices, max_triangles) = (max_vertices.max(3), max_triangles.max(1));
        if self.positions.len() <= max_vertices && self.triangle_count() <= max_triangles {
            return vec![self.clone()];
        }
        let mut parts = Vec::new();
        let mut part = Part::default();
        for triangle in self.triangles() {
            let new_vertices = triangle.iter().filter(|v| !part.local.contains_key(v)).count();
            if part.local.len() + new_vertices > max_vertices || part.indices.len() / 3 >= max_triangles {
                parts.push(std::mem::take(&mut part).into_mesh(self));
            }
            for v in triangle {
                let next = part.local.len() as u32;
                let local = *part.local.entry(v).or_insert_with(|| {
                    part.vertices.push(v);
                    next
                });
                part.indices.push(local);
            }
        }
        if !part.indices.is_empty() || parts.is_empty() {
            parts.push(part.into_mesh(self));
        }
        parts
    }
}

/// A part being filled: the source vertices it holds in order, their local numbers, and its local indices.
#[derive(Default)]
struct Part {
    vertices: Vec<u32>,
    local: HashMap<u32, u32>,
    indices: Vec<u32>,
}

impl Part {
    /// The part as a mesh: the values of its vertices copied unchanged (no re-normalising), its indices local.
    fn into_mesh(self, source: &Mesh) -> Mesh {
        fn pick<T: Copy>(values: &[T], vertices: &[u32]) -> Vec<T> {
            vertices.iter().map(|&v| values[v as usize]).collect()
        }
        Mesh {
            positions: pick(&source.positions, &self.vertices),
            normals: pick(&source.normals, &self.vertices),
            indices: self.indices,
            texture_coordinates: source.texture_coordinates.as_deref().map(|t| pick(t, &self.vertices)),
            colours: source.colours.as_deref().map(|c| pick(c, &self.vertices)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::primitives;
    use glam::Vec4;

    #[test]
    fn a_mesh_within_the_bounds_is_one_part_equal_to_itself() {
        let mesh = primitives::uv_sphere(16, 8).unwrap();
        assert_eq!(mesh.split_into_parts(usize::MAX, usize::MAX), vec![mesh]);
    }

    #[test]
    fn parts_keep_their_bounds_and_every_triangle_once_bit_for_bit_in_order() {
        let sphere = primitives::uv_sphere(64, 32).unwrap();
        let colours = vec![Vec4::new(0.2, 0.4, 0.6, 1.0); sphere.positions().len()];
        let mesh = sphere.with_colours(colours).unwrap();
        let parts = mesh.split_into_parts(500, 700);
        assert!(parts.len() >= 6, "{} parts", parts.len());
        let corners = |m: &super::Mesh| -> Vec<_> {
            m.indices()
                .iter()
                .map(|&i| {
                    let i = i as usize;
                    let uv = m.texture_coordinates().unwrap()[i];
                    (m.positions()[i], m.normals()[i], uv, m.colours().unwrap()[i])
                })
                .collect()
        };
        let mut drawn = Vec::new();
        for part in &parts {
            assert!(part.positions().len() <= 500 && part.triangle_count() <= 700);
            drawn.extend(corners(part));
        }
        let whole = corners(&mesh);
        assert_eq!(drawn.len(), whole.len(), "every triangle once");
        let first_difference = drawn.iter().zip(&whole).position(|(a, b)| a != b);
        assert_eq!(first_difference, None, "the same corners, bit for bit, in order");
    }
}

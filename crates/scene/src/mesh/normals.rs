//! Face normals by cross product and vertex normals averaged from the faces around each vertex, in f64.

use glam::{DVec3, Vec3};

/// How the faces around a vertex are weighted when their normals are averaged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum VertexNormalWeighting {
    /// Every adjacent face's unit normal counts once (Gouraud's original average).
    Uniform,
    /// Each face counts with its area (the unnormalised cross product).
    Area,
    /// Each face counts with its interior angle at the vertex: independent of how polygons are split into
    /// triangles.
    #[default]
    Angle,
}

/// The face normal `(b − a) × (c − a)`, not normalised: its length is twice the triangle's area, and it points
/// out of the front face of a counter-clockwise triangle (right-hand rule).
pub fn face_normal([a, b, c]: [Vec3; 3]) -> DVec3 {
    let (a, b, c) = (a.as_dvec3(), b.as_dvec3(), c.as_dvec3());
    (b - a).cross(c - a)
}

/// The unit face normal, or zero for a zero-area triangle.
pub fn unit_face_normal(tri: [Vec3; 3]) -> Vec3 {
    face_normal(tri).normalize_or_zero().as_vec3()
}

/// The interior angle at `a` of triangle (a, b, c), radians; zero when an adjacent edge has zero length.
fn angle_at(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (u, v) = (b - a, c - a);
    if u.length_squared() == 0.0 || v.length_squared() == 0.0 {
        return 0.0;
    }
    // atan2(|u×v|, u·v) is accurate for angles near 0 and π, unlike acos of the normalised dot product.
    u.cross(v).length().atan2(u.dot(v))
}

/// Vertex normals: the normalised weighted sum of the normals of the faces around each vertex. Zero-area faces
/// contribute nothing; a vertex whose faces sum to zero gets a zero normal (never NaN).
pub fn vertex_normals(positions: &[Vec3], indices: &[u32], weighting: VertexNormalWeighting) -> Vec<Vec3> {
    let mut sums = vec![DVec3::ZERO; positions.len()];
    for tri in indices.chunks_exact(3) {
        let [ia, ib, ic] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
        let cross = face_normal([positions[ia], positions[ib], positions[ic]]);
        let unit = cross.normalize_or_zero();
        if unit == DVec3::ZERO {
            continue;
        }
        let p = [ia, ib, ic].map(|i| positions[i].as_dvec3());
        for k in 0..3 {
            let weight = match weighting {
                VertexNormalWeighting::Uniform => 1.0,
                VertexNormalWeighting::Area => cross.length(),
                VertexNormalWeighting::Angle => angle_at(p[k], p[(k + 1) % 3], p[(k + 2) % 3]),
            };
            sums[[ia, ib, ic][k]] += weight * unit;
        }
    }
    sums.into_iter().map(|s| s.normalize_or_zero().as_vec3()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_normal_follows_the_right_hand_rule() {
        let n = face_normal([Vec3::ZERO, Vec3::X, Vec3::Y]);
        assert_eq!(n, DVec3::Z);
        let n = face_normal([Vec3::ZERO, Vec3::Y, Vec3::X]);
        assert_eq!(n, DVec3::NEG_Z);
        let n = face_normal([Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -3.0)]);
        assert_eq!(n, DVec3::new(0.0, 6.0, 0.0), "length is twice the area");
    }

    /// A cube with 8 shared corners whose square faces are split along a chosen diagonal each.
    fn split_cube(flip: [bool; 6]) -> (Vec<Vec3>, Vec<u32>) {
        let positions: Vec<Vec3> = (0..8)
            .map(|i| Vec3::new((i & 1) as f32, ((i >> 1) & 1) as f32, ((i >> 2) & 1) as f32) * 2.0 - 1.0)
            .collect();
        // Each face as a counter-clockwise quad seen from outside.
        let quads: [[u32; 4]; 6] = [
            [1, 3, 7, 5],
            [0, 4, 6, 2],
            [2, 6, 7, 3],
            [0, 1, 5, 4],
            [4, 5, 7, 6],
            [0, 2, 3, 1],
        ];
        let mut indices = Vec::new();
        for (q, f) in quads.iter().zip(flip) {
            if f {
                indices.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
            } else {
                indices.extend([q[1], q[2], q[3], q[1], q[3], q[0]]);
            }
        }
        for t in indices.chunks_exact(3) {
            let tri = [0, 1, 2].map(|k| positions[t[k] as usize]);
            let centroid = (tri[0] + tri[1] + tri[2]).as_dvec3() / 3.0;
            assert!(
                face_normal(tri).dot(centroid) > 0.0,
                "split cube faces wind counter-clockwise"
            );
        }
        (positions, indices)
    }

    #[test]
    fn angle_weighted_cube_corner_normals_point_along_the_diagonal_whatever_the_split() {
        let diagonal = DVec3::ONE.normalize();
        let mut worst_uniform: f64 = 0.0;
        for split in 0..64u32 {
            let flip = [0, 1, 2, 3, 4, 5].map(|b| split >> b & 1 == 1);
            let (p, i) = split_cube(flip);
            let angle = vertex_normals(&p, &i, VertexNormalWeighting::Angle);
            let corner = angle[7].as_dvec3(); // (1, 1, 1)
            assert!((corner - diagonal).length() < 1e-6, "split {split}: {corner}");
            let uniform = vertex_normals(&p, &i, VertexNormalWeighting::Uniform)[7].as_dvec3();
            worst_uniform = worst_uniform.max(uniform.angle_between(diagonal).to_degrees());
        }
        println!("plain per-triangle average: up to {worst_uniform:.2}° off the corner diagonal");
        assert!(
            worst_uniform > 5.0,
            "the uniform average depends on the split ({worst_uniform}°)"
        );
    }

    #[test]
    fn zero_area_triangles_contribute_nothing() {
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::new(2.0, 0.0, 0.0)];
        // A proper triangle and a degenerate one (0, 1, 3 are collinear) sharing vertices 0 and 1.
        let i = vec![0, 1, 2, 0, 1, 3, 3, 3, 3];
        for w in [
            VertexNormalWeighting::Uniform,
            VertexNormalWeighting::Area,
            VertexNormalWeighting::Angle,
        ] {
            let n = vertex_normals(&p, &i, w);
            assert_eq!(n[0], Vec3::Z, "{w:?}");
            assert_eq!(n[3], Vec3::ZERO, "{w:?}: only degenerate faces touch vertex 3");
            assert!(n.iter().all(|v| v.is_finite()));
        }
    }
}

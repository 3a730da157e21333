//! Primitive meshes with tessellation parameters and analytic normals where the surface is known.

use std::f64::consts::{PI, TAU};

use glam::{DVec3, Vec2, Vec3};

use super::{Mesh, MeshError};

/// Most segments accepted along one parameter of a primitive.
pub const MAX_SEGMENTS: u32 = 4096;

fn check_segments(primitive: &'static str, name: &str, value: u32, min: u32) -> Result<(), MeshError> {
    if value < min || value > MAX_SEGMENTS {
        return Err(MeshError::Parameters {
            primitive,
            reason: format!("{name} = {value} is not in {min}..={MAX_SEGMENTS}"),
        });
    }
    Ok(())
}

/// Why [`uv_sphere`] would refuse these parameters, if it would.
pub(crate) fn check_sphere(sectors: u32, stacks: u32) -> Result<(), MeshError> {
    check_segments("uv_sphere", "sectors", sectors, 3)?;
    check_segments("uv_sphere", "stacks", stacks, 2)
}

/// Why [`torus`] would refuse these parameters, if it would.
pub(crate) fn check_torus(major: f64, minor: f64, major_segments: u32, minor_segments: u32) -> Result<(), MeshError> {
    if !(minor > 0.0 && major > minor && major.is_finite()) {
        return Err(MeshError::Parameters {
            primitive: "torus",
            reason: format!("radii must satisfy 0 < minor < major (got major {major}, minor {minor})"),
        });
    }
    check_segments("torus", "major_segments", major_segments, 3)?;
    check_segments("torus", "minor_segments", minor_segments, 3)
}

/// Why [`plane`] would refuse these parameters, if it would.
pub(crate) fn check_plane(size: f64, subdivisions: u32) -> Result<(), MeshError> {
    if !(size > 0.0 && size.is_finite()) {
        return Err(MeshError::Parameters {
            primitive: "plane",
            reason: format!("size {size} must be > 0"),
        });
    }
    check_segments("plane", "subdivisions", subdivisions, 1)
}

/// Builds a mesh from a (rows + 1) × (cols + 1) grid of vertices, two counter-clockwise triangles per cell, where
/// `vertex(i, j)` gives position and normal for row i and column j (rows run down the front face, columns right).
/// Texture coordinates span the grid: u = j/cols, v = i/rows.
fn grid(rows: u32, cols: u32, vertex: impl Fn(u32, u32) -> (DVec3, DVec3)) -> Mesh {
    let mut positions = Vec::with_capacity(((rows + 1) * (cols + 1)) as usize);
    let mut normals = Vec::with_capacity(positions.capacity());
    let mut uvs = Vec::with_capacity(positions.capacity());
    for i in 0..=rows {
        for j in 0..=cols {
            let (p, n) = vertex(i, j);
            positions.push(p.as_vec3());
            normals.push(n.normalize_or_zero().as_vec3());
            uvs.push(Vec2::new(j as f32 / cols as f32, i as f32 / rows as f32));
        }
    }
    let at = |i: u32, j: u32| i * (cols + 1) + j;
    let mut indices = Vec::with_capacity((rows * cols * 6) as usize);
    for i in 0..rows {
        for j in 0..cols {
            let (tl, tr, bl, br) = (at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
            indices.extend([tl, bl, br, tl, br, tr]);
        }
    }
    Mesh {
        positions,
        normals,
        indices,
        texture_coordinates: Some(uvs),
        colours: None,
    }
}

/// A unit sphere centred on the origin with `sectors` segments around +Y and `stacks` from pole to pole; every
/// normal is the analytic one, n = p/|p|, computed in f64. Texture coordinates are equirectangular: u around
/// from +X, v from the north pole (v = 0) to the south pole. Triangles at the poles have zero area (the pole is
/// repeated per sector) and draw nothing.
pub fn uv_sphere(sectors: u32, stacks: u32) -> Result<Mesh, MeshError> {
    check_sphere(sectors, stacks)?;
    Ok(grid(stacks, sectors, |i, j| {
        let theta = PI * f64::from(i) / f64::from(stacks);
        let phi = TAU * f64::from(j) / f64::from(sectors);
        let p = DVec3::new(theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin());
        (p, p)
    }))
}

/// How much [`uv_sphere`]`(sectors, stacks)` must be scaled to contain the unit sphere: 1 over the least distance
/// from the centre to a facet's plane (√3 for the octahedron `(4, 2)`). Each quad between two rings is planar, and
/// its plane's nearest point lies in the meridian half-way across it, where the rings' chords are at
/// `(sin θ · cos(Δφ/2), cos θ)`: the distance is that of the line through two such points. `None` for parameters
/// [`uv_sphere`] refuses.
pub fn sphere_hull_scale(sectors: u32, stacks: u32) -> Option<f64> {
    check_sphere(sectors, stacks).ok()?;
    let half = (PI / f64::from(sectors)).cos();
    let ring = |i: u32| {
        let theta = PI * f64::from(i) / f64::from(stacks);
        glam::DVec2::new(theta.sin() * half, theta.cos())
    };
    let nearest = (0..stacks)
        .map(|i| {
            let (a, b) = (ring(i), ring(i + 1));
            a.perp_dot(b).abs() / (b - a).length()
        })
        .fold(f64::INFINITY, f64::min);
    Some(1.0 / nearest)
}

/// [`uv_sphere`]`(sectors, stacks)` scaled by [`sphere_hull_scale`] (and a millionth more, for the f32
/// positions), so that the unit sphere lies wholly inside it, touching its nearest facets: every ray that meets
/// the sphere passes through a front facet first. Error-bounded detail draws a sphere on its exact surface with
/// it, discarding the fragments whose ray misses (`glint_motion::detail::exact_surface`). Normals and texture
/// coordinates are the sphere's.
pub fn sphere_hull(sectors: u32, stacks: u32) -> Result<Mesh, MeshError> {
    let mut mesh = uv_sphere(sectors, stacks)?;
    let scale = sphere_hull_scale(sectors, stacks).unwrap_or(1.0) * (1.0 + 1e-6);
    for p in &mut mesh.positions {
        *p = (p.as_dvec3() * scale).as_vec3();
    }
    Ok(mesh)
}

/// A torus around +Y: ring radius `major` (centre to tube centre), tube radius `minor` < `major`, with
/// `major_segments` around the ring and `minor_segments` around the tube. Normals are analytic: from the nearest
/// point of the ring's centre circle to the surface point.
pub fn torus(major: f64, minor: f64, major_segments: u32, minor_segments: u32) -> Result<Mesh, MeshError> {
    check_torus(major, minor, major_segments, minor_segments)?;
    Ok(grid(minor_segments, major_segments, |i, j| {
        // Rows run around the tube starting at its top (towards +Y, then outward), columns around the ring.
        let psi = TAU * f64::from(i) / f64::from(minor_segments);
        let phi = TAU * f64::from(j) / f64::from(major_segments);
        let radial = DVec3::new(phi.cos(), 0.0, -phi.sin());
        let n = psi.cos() * DVec3::Y + psi.sin() * radial;
        (major * radial + minor * n, n)
    }))
}

/// A flat square of side `size` in the XZ plane facing +Y, split into `subdivisions`² cells; texture
/// coordinates run from (0, 0) at (−x, −z) to (1, 1) at (+x, +z), the image upright when seen from above with −Z
/// up.
pub fn plane(size: f64, subdivisions: u32) -> Result<Mesh, MeshError> {
    check_plane(size, subdivisions)?;
    let s = f64::from(subdivisions);
    Ok(grid(subdivisions, subdivisions, |i, j| {
        let p = DVec3::new(f64::from(j) / s - 0.5, 0.0, f64::from(i) / s - 0.5) * size;
        (p, DVec3::Y)
    }))
}

/// A cube from −1 to 1 on each axis: 24 vertices (4 per face) so that each face has its own normal; each face
/// shows the whole texture.
pub fn cube() -> Mesh {
    let mut positions = Vec::with_capacity(24);
    let mut normals = Vec::with_capacity(24);
    let mut uvs = Vec::with_capacity(24);
    let mut indices = Vec::with_capacity(36);
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let n = Vec3::from_array(std::array::from_fn(|k| if k == axis { sign } else { 0.0 }));
            // Two tangents with u × v = n, so that (−u−v, u−v, u+v, −u+v) is counter-clockwise around n.
            let u = Vec3::from_array(std::array::from_fn(|k| if k == (axis + 1) % 3 { 1.0 } else { 0.0 }));
            let v = n.cross(u);
            let base = positions.len() as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                positions.push(n + a * u + b * v);
                normals.push(n);
                uvs.push(Vec2::new((a + 1.0) / 2.0, (1.0 - b) / 2.0));
            }
            indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    Mesh {
        positions,
        normals,
        indices,
        texture_coordinates: Some(uvs),
        colours: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::normals::face_normal;

    #[test]
    fn a_sphere_hull_holds_the_unit_sphere_and_touches_it() {
        assert!(
            (sphere_hull_scale(4, 2).unwrap() - 3f64.sqrt()).abs() < 1e-12,
            "the octahedron"
        );
        assert_eq!(sphere_hull_scale(2, 8), None);
        for (sectors, stacks) in [(4, 2), (8, 4), (16, 8), (32, 16), (5, 3)] {
            let hull = sphere_hull(sectors, stacks).unwrap();
            let p = hull.positions();
            // The least distance from the centre to a facet's plane, over the triangles with an area.
            let nearest = hull
                .triangles()
                .filter_map(|[a, b, c]| {
                    let [a, b, c] = [a, b, c].map(|i| p[i as usize].as_dvec3());
                    let n = (b - a).cross(c - a);
                    (n.length() > 1e-9).then(|| n.normalize().dot(a))
                })
                .fold(f64::INFINITY, f64::min);
            assert!((1.0..1.0 + 1e-5).contains(&nearest), "{sectors}×{stacks}: {nearest}");
        }
    }

    /// Every non-degenerate triangle faces away from `inside(centroid)`.
    fn assert_outward(mesh: &Mesh, inside: impl Fn(DVec3) -> DVec3) {
        for tri in mesh.triangles() {
            let p = tri.map(|v| mesh.positions()[v as usize]);
            let n = face_normal(p);
            if n.length() < 1e-9 {
                continue;
            }
            let c = (p[0] + p[1] + p[2]).as_dvec3() / 3.0;
            assert!(n.dot(c - inside(c)) > 0.0, "triangle {tri:?} winds inward");
        }
    }

    #[test]
    fn uv_sphere_normals_equal_the_position() {
        let s = uv_sphere(16, 8).unwrap();
        for (p, n) in s.positions().iter().zip(s.normals()) {
            assert!((p.as_dvec3() - n.as_dvec3()).length() < 1e-6);
            assert!((p.length() - 1.0).abs() < 1e-6);
        }
        assert_outward(&s, |_| DVec3::ZERO);
    }

    #[test]
    fn torus_normals_are_analytic_and_triangles_face_out() {
        let (major, minor) = (1.0, 0.4);
        let t = torus(major, minor, 24, 12).unwrap();
        let ring = |p: DVec3| DVec3::new(p.x, 0.0, p.z).normalize() * major;
        for (p, n) in t.positions().iter().zip(t.normals()) {
            let p = p.as_dvec3();
            let expected = (p - ring(p)) / minor;
            assert!((expected - n.as_dvec3()).length() < 1e-6);
        }
        assert_outward(&t, ring);
    }

    #[test]
    fn cube_and_plane_face_out() {
        let c = cube();
        assert_eq!(c.triangle_count(), 12);
        assert_outward(&c, |_| DVec3::ZERO);
        for tri in c.triangles() {
            let n = face_normal(tri.map(|v| c.positions()[v as usize])).normalize();
            assert!((n - c.normals()[tri[0] as usize].as_dvec3()).length() < 1e-9);
        }
        let p = plane(2.0, 3).unwrap();
        assert_outward(&p, |c| c - DVec3::Y);
    }

    #[test]
    fn bad_parameters_are_rejected() {
        assert!(uv_sphere(2, 8).is_err());
        assert!(uv_sphere(8, 1).is_err());
        assert!(torus(0.5, 1.0, 8, 8).is_err());
        assert!(plane(0.0, 1).is_err());
        let error = uv_sphere(MAX_SEGMENTS + 1, 8).unwrap_err().to_string();
        assert!(error.contains("sectors = 4097") && error.contains("4096"), "{error}");
    }
}

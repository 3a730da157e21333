//! Clipping against the near and far planes in wgpu clip space (D3D style: visible depth is 0 ≤ z ≤ w).
//!
//! Sutherland–Hodgman, one plane after the other; new vertices interpolate every attribute linearly in clip
//! space, as a GPU's clipper does. x and y need no clipping: the rasteriser bounds its loop to the image.

use glam::{DVec2, DVec3, DVec4};

/// A vertex after the vertex stage: its clip-space position and the attributes the shading modes interpolate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ClipVertex {
    /// Clip-space position (eye → clip by the camera's projection).
    pub clip: DVec4,
    /// Eye-space position (Phong).
    pub eye: DVec3,
    /// Eye-space normal, not normalised (Phong).
    pub normal: DVec3,
    /// Texture coordinates (zero without).
    pub uv: DVec2,
    /// The vertex colour, linear RGBA (1 without).
    pub tint: DVec4,
    /// Lit, clamped vertex colour, linear RGBA (Gouraud; the tinted primary part for a textured object).
    pub colour: DVec4,
    /// The clamped secondary part added after the texture (Gouraud, textured; zero otherwise).
    pub secondary: DVec3,
    /// `colour` lit with the flipped normal (Gouraud, back faces of two-sided materials).
    pub back_colour: DVec4,
    /// `secondary` lit with the flipped normal.
    pub back_secondary: DVec3,
}

impl ClipVertex {
    /// The point a fraction `t` of the way from `self` to `other`, every attribute linear in clip space.
    fn lerp(&self, other: &Self, t: f64) -> Self {
        Self {
            clip: self.clip.lerp(other.clip, t),
            eye: self.eye.lerp(other.eye, t),
            normal: self.normal.lerp(other.normal, t),
            uv: self.uv.lerp(other.uv, t),
            tint: self.tint.lerp(other.tint, t),
            colour: self.colour.lerp(other.colour, t),
            secondary: self.secondary.lerp(other.secondary, t),
            back_colour: self.back_colour.lerp(other.back_colour, t),
            back_secondary: self.back_secondary.lerp(other.back_secondary, t),
        }
    }
}

/// Room for a clipped triangle: each plane adds at most one vertex to a convex polygon (3 → 4 → 5); the extra
/// slack covers rounding making a polygon numerically non-convex.
const CAPACITY: usize = 8;

/// A convex polygon in clip space, at most [`CAPACITY`] vertices, stored inline (no allocation per triangle).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Polygon {
    vertices: [ClipVertex; CAPACITY],
    len: usize,
}

impl Polygon {
    fn empty() -> Self {
        Self {
            vertices: [ClipVertex::default(); CAPACITY],
            len: 0,
        }
    }

    fn push(&mut self, v: ClipVertex) {
        // Never full for a triangle clipped by two planes; dropping a vertex beats panicking if it ever were.
        if self.len < CAPACITY {
            self.vertices[self.len] = v;
            self.len += 1;
        }
    }

    /// The polygon's vertices, in the triangle's winding order.
    pub fn vertices(&self) -> &[ClipVertex] {
        &self.vertices[..self.len]
    }

    /// The polygon as a fan of triangles around its first vertex (none when fewer than 3 vertices remain).
    pub fn fan(&self) -> impl Iterator<Item = [ClipVertex; 3]> + '_ {
        let v = self.vertices();
        (1..v.len().saturating_sub(1)).map(move |i| [v[0], v[i], v[i + 1]])
    }
}

/// A clip-space half-space `distance(v) ≥ 0`, with the coordinate that lies exactly on it snapped after
/// interpolation (so clipped depths are exactly 0 or 1).
#[derive(Debug, Clone, Copy)]
enum Plane {
    /// z ≥ 0: in front of the near plane.
    Near,
    /// z ≤ w: before the far plane.
    Far,
}

impl Plane {
    fn distance(self, clip: DVec4) -> f64 {
        match self {
            Self::Near => clip.z,
            Self::Far => clip.w - clip.z,
        }
    }

    fn snap(self, v: &mut ClipVertex) {
        match self {
            Self::Near => v.clip.z = 0.0,
            Self::Far => v.clip.z = v.clip.w,
        }
    }

    /// `polygon ∩ {distance ≥ 0}`; each crossing vertex is interpolated from the inside vertex towards the
    /// outside one, so two triangles sharing an edge get the same new vertex.
    fn clip(self, polygon: &Polygon) -> Polygon {
        let mut out = Polygon::empty();
        let v = polygon.vertices();
        for (i, a) in v.iter().enumerate() {
            let b = &v[(i + 1) % v.len()];
            let (da, db) = (self.distance(a.clip), self.distance(b.clip));
            if da >= 0.0 {
                out.push(*a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                let (inside, outside, d_in, d_out) = if da >= 0.0 { (a, b, da, db) } else { (b, a, db, da) };
                let mut crossing = inside.lerp(outside, d_in / (d_in - d_out));
                self.snap(&mut crossing);
                out.push(crossing);
            }
        }
        out
    }
}

/// The part of triangle `triangle` (in its winding order) between the near and far planes.
pub(crate) fn clip_triangle(triangle: [ClipVertex; 3]) -> Polygon {
    let mut polygon = Polygon::empty();
    for v in triangle {
        polygon.push(v);
    }
    for plane in [Plane::Near, Plane::Far] {
        let d = triangle.map(|v| plane.distance(v.clip));
        if d.iter().all(|&d| d < 0.0) {
            return Polygon::empty();
        }
        if d.iter().any(|&d| d < 0.0) {
            polygon = plane.clip(&polygon);
        }
    }
    polygon
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(clip: DVec4, colour: f64) -> ClipVertex {
        ClipVertex {
            clip,
            eye: DVec3::splat(colour),
            normal: DVec3::ZERO,
            colour: DVec4::splat(colour),
            back_colour: DVec4::splat(colour),
            ..Default::default()
        }
    }

    #[test]
    fn triangle_between_the_planes_is_kept_unchanged() {
        let t = [
            vertex(DVec4::new(0.0, 0.0, 0.5, 1.0), 0.0),
            vertex(DVec4::new(1.0, 0.0, 0.5, 1.0), 1.0),
            vertex(DVec4::new(0.0, 1.0, 0.0, 1.0), 2.0),
        ];
        let p = clip_triangle(t);
        assert_eq!(p.vertices(), &t);
        assert_eq!(p.fan().count(), 1);
    }

    #[test]
    fn triangle_wholly_behind_the_near_plane_or_beyond_the_far_plane_is_dropped() {
        let behind = [0.0, 1.0, 2.0].map(|x| vertex(DVec4::new(x, 0.0, -0.1, 1.0), 0.0));
        assert!(clip_triangle(behind).vertices().is_empty());
        let beyond = [0.0, 1.0, 2.0].map(|x| vertex(DVec4::new(x, x * x, 1.5, 1.0), 0.0));
        assert!(clip_triangle(beyond).vertices().is_empty());
    }

    #[test]
    fn one_vertex_behind_the_near_plane_gives_a_quad_with_interpolated_attributes() {
        // Vertex 0 at z = −1; edges to z = 1 cross z = 0 half way.
        let t = [
            vertex(DVec4::new(0.0, 0.0, -1.0, 1.0), 0.0),
            vertex(DVec4::new(2.0, 0.0, 1.0, 3.0), 1.0),
            vertex(DVec4::new(0.0, 2.0, 1.0, 3.0), 3.0),
        ];
        let p = clip_triangle(t);
        let v = p.vertices();
        assert_eq!(v.len(), 4);
        assert_eq!(p.fan().count(), 2);
        // Winding kept: the crossing on edge 0→1 comes first, then 1, 2, then the crossing on edge 2→0.
        assert_eq!(v[0].clip, DVec4::new(1.0, 0.0, 0.0, 2.0));
        assert_eq!(v[0].colour, DVec4::splat(0.5));
        assert_eq!(v[1], t[1]);
        assert_eq!(v[2], t[2]);
        assert_eq!(v[3].clip, DVec4::new(0.0, 1.0, 0.0, 2.0));
        assert_eq!(v[3].eye, DVec3::splat(1.5));
        assert!(v.iter().all(|v| v.clip.z >= 0.0 && v.clip.z <= v.clip.w));
    }

    #[test]
    fn triangle_through_both_planes_keeps_only_the_slab_between_them() {
        // z runs from −1 to 2 with w = 1: near cut at z = 0, far cut at z = 1.
        let t = [
            vertex(DVec4::new(0.0, 0.0, -1.0, 1.0), 0.0),
            vertex(DVec4::new(1.0, 0.0, 2.0, 1.0), 0.0),
            vertex(DVec4::new(0.0, 1.0, 0.5, 1.0), 0.0),
        ];
        let p = clip_triangle(t);
        assert_eq!(p.vertices().len(), 5);
        for v in p.vertices() {
            assert!((0.0..=1.0).contains(&v.clip.z), "{v:?}");
        }
        assert!(p.vertices().iter().any(|v| v.clip.z == 0.0));
        assert!(p.vertices().iter().any(|v| v.clip.z == 1.0));
    }
}

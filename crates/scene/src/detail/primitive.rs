//! The analytic primitives whose tessellation error-bounded detail may choose, and their levels.

use std::f64::consts::{PI, TAU};

use bevy_ecs::component::Component;

use crate::mesh::primitives;
use crate::{Mesh, MeshError};

/// How many detail levels each primitive has: level `l` has `8·2^l` segments around (sphere sectors, torus ring
/// and tube; sphere stacks half that; plane `2^l` subdivisions), so level 7 is a 1024×512 sphere.
pub const DETAIL_LEVELS: u8 = 8;

/// A primitive's segment counts: (sectors, stacks) of a sphere, (ring, tube) segments of a torus,
/// (subdivisions, subdivisions) of a plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Tessellation(pub u32, pub u32);

/// Which analytic surface a primitive is, with its size, object units, placed as `mesh::primitives` places it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PrimitiveShape {
    /// The unit sphere of `primitives::uv_sphere`.
    Sphere,
    /// The torus of `primitives::torus` around +Y.
    Torus {
        /// Ring radius (centre to tube centre), > minor.
        major: f64,
        /// Tube radius, > 0.
        minor: f64,
    },
    /// The square of `primitives::plane` in the XZ plane.
    Plane {
        /// Side length, > 0.
        size: f64,
    },
}

impl PrimitiveShape {
    /// The tessellation of detail level `level` (clamped to the finest, `DETAIL_LEVELS − 1`).
    pub fn level_tessellation(self, level: u8) -> Tessellation {
        let n = 8u32 << level.min(DETAIL_LEVELS - 1);
        match self {
            Self::Sphere => Tessellation(n, n / 2),
            Self::Torus { .. } => Tessellation(n, n),
            Self::Plane { .. } => Tessellation(n / 8, n / 8),
        }
    }

    /// The largest angle, radians, the exact normal turns across one facet of `tessellation` (along either
    /// parameter): 0 for the plane, whose normal is the same everywhere.
    pub fn facet_angle(self, tessellation: Tessellation) -> f64 {
        let Tessellation(a, b) = tessellation;
        match self {
            Self::Sphere => (TAU / f64::from(a.max(1))).max(PI / f64::from(b.max(1))),
            Self::Torus { .. } => (TAU / f64::from(a.max(1))).max(TAU / f64::from(b.max(1))),
            Self::Plane { .. } => 0.0,
        }
    }

    /// The radius, object units, of a sphere about the object-space origin that holds the whole surface.
    pub fn bounding_radius(self) -> f64 {
        match self {
            Self::Sphere => 1.0,
            Self::Torus { major, minor } => major + minor,
            Self::Plane { size } => size * std::f64::consts::FRAC_1_SQRT_2,
        }
    }

    /// The largest distance, object units, between the surface and a facet of `tessellation` (the sagitta):
    /// r (1 − cos(h/2)) for each curved direction, the larger one.
    pub fn sagitta(self, tessellation: Tessellation) -> f64 {
        let Tessellation(a, b) = tessellation;
        let sag = |radius: f64, angle: f64| radius * (1.0 - (0.5 * angle).cos());
        match self {
            Self::Sphere => sag(1.0, TAU / f64::from(a.max(1))).max(sag(1.0, PI / f64::from(b.max(1)))),
            Self::Torus { major, minor } => {
                sag(major + minor, TAU / f64::from(a.max(1))).max(sag(minor, TAU / f64::from(b.max(1))))
            }
            Self::Plane { .. } => 0.0,
        }
    }

    /// The mesh of this shape at `tessellation`, from `mesh::primitives`.
    pub fn mesh(self, tessellation: Tessellation) -> Result<Mesh, MeshError> {
        let Tessellation(a, b) = tessellation;
        match self {
            Self::Sphere => primitives::uv_sphere(a, b),
            Self::Torus { major, minor } => primitives::torus(major, minor, a, b),
            Self::Plane { size } => primitives::plane(size, a),
        }
    }
}

/// Marks a drawable as an analytic primitive: its mesh is `shape` at some tessellation, `authored` the one it was
/// given. A camera with `Detail::MaxError` may draw it at another tessellation (`glint_motion::detail`); with
/// `Detail::Fixed` it is drawn as authored. The scene-file loader attaches it to `Sphere`, `Torus` and `Plane`
/// meshes; glTF meshes never have it. Build it with the checked constructors.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
pub struct AnalyticPrimitive {
    shape: PrimitiveShape,
    authored: Tessellation,
}

impl AnalyticPrimitive {
    /// A `primitives::uv_sphere(sectors, stacks)`, checked as that function checks.
    pub fn sphere(sectors: u32, stacks: u32) -> Result<Self, MeshError> {
        primitives::check_sphere(sectors, stacks)?;
        Ok(Self {
            shape: PrimitiveShape::Sphere,
            authored: Tessellation(sectors, stacks),
        })
    }

    /// A `primitives::torus(major, minor, ring, tube)`, checked as that function checks.
    pub fn torus(major: f64, minor: f64, ring: u32, tube: u32) -> Result<Self, MeshError> {
        primitives::check_torus(major, minor, ring, tube)?;
        Ok(Self {
            shape: PrimitiveShape::Torus { major, minor },
            authored: Tessellation(ring, tube),
        })
    }

    /// A `primitives::plane(size, subdivisions)`, checked as that function checks.
    pub fn plane(size: f64, subdivisions: u32) -> Result<Self, MeshError> {
        primitives::check_plane(size, subdivisions)?;
        Ok(Self {
            shape: PrimitiveShape::Plane { size },
            authored: Tessellation(subdivisions, subdivisions),
        })
    }

    /// The surface and its size.
    pub fn shape(&self) -> PrimitiveShape {
        self.shape
    }

    /// The tessellation it was given.
    pub fn authored(&self) -> Tessellation {
        self.authored
    }

    /// The mesh as authored.
    pub fn authored_mesh(&self) -> Result<Mesh, MeshError> {
        self.shape.mesh(self.authored)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_double_the_segments_and_halve_the_facet_angle() {
        let torus = PrimitiveShape::Torus { major: 1.0, minor: 0.4 };
        for shape in [PrimitiveShape::Sphere, torus] {
            let coarse = shape.level_tessellation(0);
            let fine = shape.level_tessellation(DETAIL_LEVELS - 1);
            assert_eq!(coarse.0, 8);
            assert_eq!(fine.0, 1024);
            let ratio = shape.facet_angle(coarse) / shape.facet_angle(shape.level_tessellation(1));
            assert!((ratio - 2.0).abs() < 1e-12, "{ratio}");
            assert!(shape.sagitta(fine) < shape.sagitta(coarse) / 1000.0);
        }
        assert_eq!(PrimitiveShape::Sphere.level_tessellation(200), Tessellation(1024, 512));
        assert_eq!(
            PrimitiveShape::Plane { size: 2.0 }.level_tessellation(3),
            Tessellation(8, 8)
        );
    }

    #[test]
    fn constructors_check_as_the_primitives_do() {
        assert!(AnalyticPrimitive::sphere(2, 8).is_err());
        assert!(AnalyticPrimitive::torus(0.5, 1.0, 8, 8).is_err());
        assert!(AnalyticPrimitive::torus(f64::NAN, 0.3, 8, 8).is_err());
        assert!(AnalyticPrimitive::plane(-1.0, 4).is_err());
        let torus = AnalyticPrimitive::torus(1.0, 0.4, 24, 12).unwrap();
        assert_eq!(torus.authored(), Tessellation(24, 12));
        assert_eq!(torus.authored_mesh().unwrap().triangle_count(), 2 * 24 * 12);
    }
}

//! Analytic surfaces in object space and where a ray meets them, in f64.

use bevy_ecs::component::Component;
use glam::DVec3;

use super::roots::real_roots;

/// The exact surface a drawable's mesh approximates, in the drawable's object space (before its model-view), with
/// the same placement as the matching `glint_scene::mesh::primitives` mesh. A non-uniform scale in the model-view
/// turns the sphere into an ellipsoid; the exact renderer handles any affine model-view.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
pub enum ExactSurface {
    /// A sphere centred on the origin (`primitives::uv_sphere` is radius 1). Closed, seen from outside.
    Sphere {
        /// Radius, object units, > 0.
        radius: f64,
    },
    /// A torus around +Y centred on the origin, as `primitives::torus(major, minor, …)`. Closed, seen from outside.
    Torus {
        /// Ring radius (centre to tube centre), object units, > minor.
        major: f64,
        /// Tube radius, object units, > 0.
        minor: f64,
    },
    /// A square of side `size` in the XZ plane, centred on the origin, facing +Y: one-sided, as
    /// `primitives::plane(size, …)`.
    Plane {
        /// Side length, object units, > 0.
        size: f64,
    },
}

/// Where a ray meets a surface: the ray parameter and the outward object-space normal there (not normalised).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RayHit {
    /// The hit is `origin + t · direction`, in the units of the ray's direction.
    pub t: f64,
    /// Outward normal in object space, not normalised.
    pub normal: DVec3,
}

impl ExactSurface {
    /// Why the parameters describe no surface, if they do not: radii and sizes finite and positive, minor < major.
    pub fn check(&self) -> Result<(), String> {
        let ok = match *self {
            Self::Sphere { radius } => radius > 0.0 && radius.is_finite(),
            Self::Torus { major, minor } => minor > 0.0 && major > minor && major.is_finite(),
            Self::Plane { size } => size > 0.0 && size.is_finite(),
        };
        if ok {
            Ok(())
        } else {
            Err(format!(
                "{self:?} is not a valid surface (sizes must be finite and positive, minor < major)"
            ))
        }
    }

    /// The radius of a sphere about the object-space origin that holds the whole surface.
    pub fn bounding_radius(&self) -> f64 {
        match *self {
            Self::Sphere { radius } => radius,
            Self::Torus { major, minor } => major + minor,
            Self::Plane { size } => size * std::f64::consts::FRAC_1_SQRT_2,
        }
    }

    /// Every point where the ray `origin + t · direction` (object space) meets the surface with `t > 0`, in
    /// ascending `t`. A zero or non-finite direction meets nothing.
    pub(crate) fn intersect(&self, origin: DVec3, direction: DVec3) -> Vec<RayHit> {
        let length = direction.length();
        if !(length > 0.0 && length.is_finite() && origin.is_finite()) {
            return Vec::new();
        }
        // Solve along the unit direction (distance τ = t · length) for well-scaled coefficients.
        let u = direction / length;
        let hits = match *self {
            Self::Sphere { radius } => sphere(origin, u, radius),
            Self::Torus { major, minor } => torus(origin, u, major, minor),
            Self::Plane { size } => plane(origin, u, size),
        };
        hits.into_iter()
            .filter(|h| h.t > 0.0)
            .map(|h| RayHit {
                t: h.t / length,
                normal: h.normal,
            })
            .collect()
    }
}

/// The distances τ where the unit ray `o + τ·u` meets the sphere |p| = r, ascending: computed from the distance of
/// the centre to the ray (no cancellation in the discriminant) and the stable quadratic formula.
fn sphere_distances(o: DVec3, u: DVec3, r: f64) -> Option<(f64, f64)> {
    let b = o.dot(u);
    let closest = o - b * u;
    let disc = (r - closest.length()) * (r + closest.length());
    if disc < 0.0 {
        return None;
    }
    let c = o.length_squared() - r * r;
    let q = -b - b.signum() * disc.sqrt();
    let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q, c / q) };
    Some((t0.min(t1), t0.max(t1)))
}

fn sphere(o: DVec3, u: DVec3, r: f64) -> Vec<RayHit> {
    let Some((t0, t1)) = sphere_distances(o, u, r) else {
        return Vec::new();
    };
    [t0, t1].into_iter().map(|t| RayHit { t, normal: o + t * u }).collect()
}

/// The quartic `(|p|² + R² − r²)² − 4R²(x² + z²) = 0` along the ray, solved inside the bounding sphere of radius
/// R + r from its entry point (so the coefficients stay small); each root refined to the last bit.
fn torus(o: DVec3, u: DVec3, major: f64, minor: f64) -> Vec<RayHit> {
    let Some((enter, exit)) = sphere_distances(o, u, major + minor) else {
        return Vec::new();
    };
    let start = enter.max(0.0);
    if exit <= start {
        return Vec::new();
    }
    let p0 = o + start * u;
    let (r2, m2) = (major * major, minor * minor);
    let a = p0.dot(u);
    let c0 = p0.length_squared() + r2 - m2;
    let uxz = u.x * u.x + u.z * u.z;
    let pu_xz = p0.x * u.x + p0.z * u.z;
    let p_xz = p0.x * p0.x + p0.z * p0.z;
    let coefficients = [
        c0 * c0 - 4.0 * r2 * p_xz,
        4.0 * a * c0 - 8.0 * r2 * pu_xz,
        4.0 * a * a + 2.0 * c0 - 4.0 * r2 * uxz,
        4.0 * a,
        1.0,
    ];
    real_roots(&coefficients, 0.0, exit - start)
        .into_iter()
        .map(|s| {
            let p = p0 + s * u;
            let ring = DVec3::new(p.x, 0.0, p.z).normalize_or_zero() * major;
            RayHit {
                t: start + s,
                normal: p - ring,
            }
        })
        .collect()
}

/// The one-sided square |x|, |z| ≤ size/2 in the plane y = 0, facing +Y; rays from below never see it.
fn plane(o: DVec3, u: DVec3, size: f64) -> Vec<RayHit> {
    if u.y == 0.0 {
        return Vec::new();
    }
    let t = -o.y / u.y;
    let p = o + t * u;
    let half = 0.5 * size;
    if p.x.abs() <= half && p.z.abs() <= half {
        vec![RayHit { t, normal: DVec3::Y }]
    } else {
        Vec::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_through_a_sphere_meets_it_twice_at_the_exact_distances() {
        let s = ExactSurface::Sphere { radius: 2.0 };
        let hits = s.intersect(DVec3::new(0.0, 0.0, 10.0), DVec3::new(0.0, 0.0, -2.0));
        assert_eq!(hits.len(), 2);
        assert_eq!(
            (hits[0].t, hits[1].t),
            (4.0, 6.0),
            "t in units of the direction's length"
        );
        assert_eq!(hits[0].normal, DVec3::new(0.0, 0.0, 2.0));
        assert!(s.intersect(DVec3::new(0.0, 3.0, 10.0), DVec3::NEG_Z).is_empty());
        assert!(
            s.intersect(DVec3::new(0.0, 0.0, 10.0), DVec3::Z).is_empty(),
            "behind the origin"
        );
    }

    #[test]
    fn ray_along_the_torus_axis_of_symmetry_misses_and_through_the_tube_meets_it_four_times() {
        let t = ExactSurface::Torus {
            major: 1.0,
            minor: 0.25,
        };
        assert!(
            t.intersect(DVec3::new(0.0, 5.0, 0.0), DVec3::NEG_Y).is_empty(),
            "through the hole"
        );
        let hits = t.intersect(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let ts: Vec<f64> = hits.iter().map(|h| h.t).collect();
        let expected = [3.75, 4.25, 5.75, 6.25];
        assert_eq!(ts.len(), 4, "{ts:?}");
        for (a, b) in ts.iter().zip(expected) {
            assert!((a - b).abs() < 1e-12, "{ts:?}");
        }
        assert!(hits[0].normal.normalize().abs_diff_eq(DVec3::NEG_X, 1e-12));
        assert!(
            hits[1].normal.normalize().abs_diff_eq(DVec3::X, 1e-12),
            "inside of the tube, facing the hole"
        );
    }

    #[test]
    fn plane_is_met_inside_its_square_only() {
        let p = ExactSurface::Plane { size: 2.0 };
        assert_eq!(p.intersect(DVec3::new(0.5, 3.0, 0.5), DVec3::NEG_Y)[0].t, 3.0);
        assert!(p.intersect(DVec3::new(1.5, 3.0, 0.0), DVec3::NEG_Y).is_empty());
        assert!(p.intersect(DVec3::new(0.0, 3.0, 0.0), DVec3::X).is_empty(), "parallel");
    }

    #[test]
    fn bad_parameters_are_reported() {
        assert!(ExactSurface::Sphere { radius: 0.0 }.check().is_err());
        assert!(ExactSurface::Torus { major: 0.5, minor: 1.0 }.check().is_err());
        assert!(ExactSurface::Plane { size: f64::NAN }.check().is_err());
        assert!(ExactSurface::Torus { major: 1.0, minor: 0.4 }.check().is_ok());
    }
}

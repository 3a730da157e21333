//! Picking: the ray through a viewport pixel, cast in f64 against every drawable's triangles.

use bevy_ecs::{entity::Entity, world::World};
use glam::{DVec2, DVec3, DVec4};
use glint_scene::{Camera, GlobalTransform, MeshHandle, Meshes};

use crate::bounds::entity_sphere;

/// A ray `origin + t·direction`, world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Where it starts (on the near side of the view).
    pub origin: DVec3,
    /// Where it goes (not normalised).
    pub direction: DVec3,
}

/// The ray from `camera` through the point `ndc` of its image (normalised device coordinates: x right, y up,
/// both in [−1, 1]); `None` when the camera is missing or degenerate.
pub fn camera_ray(world: &World, camera: Entity, ndc: DVec2) -> Option<Ray> {
    let inverse = world.get::<Camera>(camera)?.projection().inverse();
    let global = world.get::<GlobalTransform>(camera)?.0;
    let unproject = |z: f64| {
        let p = inverse * DVec4::new(ndc.x, ndc.y, z, 1.0);
        (p.w != 0.0).then(|| p.truncate() / p.w)
    };
    let (near, far) = (unproject(0.0)?, unproject(0.5)?);
    let ray = Ray {
        origin: global.transform_point3(near),
        direction: global.transform_vector3(far - near),
    };
    (ray.origin.is_finite() && ray.direction.is_finite() && ray.direction != DVec3::ZERO).then_some(ray)
}

/// The nearest drawable `ray` hits and the ray parameter of the hit, or `None`. Triangles are tested in each
/// object's own space (the ray moved by the inverse world transform, so the parameter is the world ray's).
pub fn pick(world: &mut World, ray: &Ray) -> Option<(Entity, f64)> {
    let drawables: Vec<(Entity, MeshHandle, glam::DAffine3)> = world
        .query::<(Entity, &MeshHandle, &GlobalTransform)>()
        .iter(world)
        .map(|(e, h, g)| (e, *h, g.0))
        .collect();
    let meshes = world.get_resource::<Meshes>()?;
    let mut best: Option<(Entity, f64)> = None;
    for (entity, handle, global) in drawables {
        let Some(sphere) = entity_sphere(world, entity) else {
            continue;
        };
        if !ray_meets_sphere(ray, sphere.centre, sphere.radius) {
            continue;
        }
        let Some(mesh) = meshes.get(handle) else { continue };
        if global.matrix3.determinant() == 0.0 {
            continue;
        }
        let inverse = global.inverse();
        let local = Ray {
            origin: inverse.transform_point3(ray.origin),
            direction: inverse.transform_vector3(ray.direction),
        };
        let positions = mesh.positions();
        for [a, b, c] in mesh.triangles() {
            let corner = |i: u32| positions.get(i as usize).map(|p| p.as_dvec3());
            let (Some(a), Some(b), Some(c)) = (corner(a), corner(b), corner(c)) else {
                continue;
            };
            if let Some(t) = ray_triangle(&local, a, b, c)
                && best.is_none_or(|(_, nearest)| t < nearest)
            {
                best = Some((entity, t));
            }
        }
    }
    best
}

fn ray_meets_sphere(ray: &Ray, centre: DVec3, radius: f64) -> bool {
    let d = ray.direction.normalize();
    let to_centre = centre - ray.origin;
    let along = to_centre.dot(d);
    let off = to_centre.length_squared() - along * along;
    off <= radius * radius * (1.0 + 1e-9) && (along >= -radius)
}

/// Möller–Trumbore in f64: the parameter where `ray` crosses the triangle (either face), if it does ahead of the
/// origin.
pub fn ray_triangle(ray: &Ray, a: DVec3, b: DVec3, c: DVec3) -> Option<f64> {
    let (e1, e2) = (b - a, c - a);
    let p = ray.direction.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-300 {
        return None;
    }
    let inv = 1.0 / det;
    let s = ray.origin - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = ray.direction.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0 && t.is_finite()).then_some(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_hits_a_triangle_inside_and_misses_outside() {
        let ray = Ray {
            origin: DVec3::new(0.2, 0.2, 5.0),
            direction: DVec3::new(0.0, 0.0, -2.0),
        };
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        assert_eq!(ray_triangle(&ray, a, b, c), Some(2.5));
        let outside = Ray {
            origin: DVec3::new(0.8, 0.8, 5.0),
            ..ray
        };
        assert_eq!(ray_triangle(&outside, a, b, c), None);
        let behind = Ray {
            direction: DVec3::Z,
            ..ray
        };
        assert_eq!(ray_triangle(&behind, a, b, c), None);
    }
}

//! World-space bounding spheres of drawables, in f64: what "frame the selection" and "frame the scene" aim at.

use bevy_ecs::{entity::Entity, world::World};
use glam::DVec3;
use glint_scene::{GlobalTransform, MeshHandle, Meshes};

/// A sphere in world space: centre and radius (world units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre, world space.
    pub centre: DVec3,
    /// Radius, world units (≥ 0).
    pub radius: f64,
}

impl Sphere {
    /// The smallest sphere holding both.
    pub fn union(self, other: Sphere) -> Sphere {
        let d = other.centre - self.centre;
        let dist = d.length();
        if dist + other.radius <= self.radius {
            return self;
        }
        if dist + self.radius <= other.radius {
            return other;
        }
        let radius = 0.5 * (dist + self.radius + other.radius);
        let centre = self.centre + d * ((radius - self.radius) / dist);
        Sphere { centre, radius }
    }
}

/// The world bounding sphere of `entity`'s mesh (its mesh's sphere moved by its world transform, the radius scaled
/// by the largest column), or `None` when it is not a drawable with a propagated transform.
pub fn entity_sphere(world: &World, entity: Entity) -> Option<Sphere> {
    let handle = *world.get::<MeshHandle>(entity)?;
    let global = world.get::<GlobalTransform>(entity)?.0;
    let mesh = world.get_resource::<Meshes>()?.get(handle)?;
    let (centre, radius) = mesh.bounding_sphere();
    let m = global.matrix3;
    let scale = m.x_axis.length().max(m.y_axis.length()).max(m.z_axis.length());
    let sphere = Sphere {
        centre: global.transform_point3(centre.as_dvec3()),
        radius: f64::from(radius) * scale,
    };
    (sphere.centre.is_finite() && sphere.radius.is_finite()).then_some(sphere)
}

/// The sphere holding every drawable of the world, or `None` when it has none.
pub fn scene_sphere(world: &mut World) -> Option<Sphere> {
    let entities: Vec<Entity> = world
        .query::<(Entity, &MeshHandle)>()
        .iter(world)
        .map(|(e, _)| e)
        .collect();
    entities
        .into_iter()
        .filter_map(|e| entity_sphere(world, e))
        .reduce(Sphere::union)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_union_of_two_spheres_holds_both() {
        let a = Sphere {
            centre: DVec3::ZERO,
            radius: 1.0,
        };
        let b = Sphere {
            centre: DVec3::new(4.0, 0.0, 0.0),
            radius: 1.0,
        };
        let u = a.union(b);
        assert!((u.centre - DVec3::new(2.0, 0.0, 0.0)).length() < 1e-12);
        assert!((u.radius - 3.0).abs() < 1e-12);
        let inner = Sphere {
            centre: DVec3::new(0.5, 0.0, 0.0),
            radius: 0.1,
        };
        assert_eq!(a.union(inner), a);
        assert_eq!(inner.union(a), a);
    }
}

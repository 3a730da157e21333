//! The cached tessellations of analytic primitives: one mesh per (shape, parameters, tessellation), shared by
//! every drawable that draws it.

use std::collections::HashMap;

use bevy_ecs::resource::Resource;
use glint_scene::{MeshError, MeshHandle, Meshes, PrimitiveShape, Tessellation};

/// A shape and its parameters bit for bit, for use as a key.
type ShapeKey = (u8, u64, u64);

fn shape_key(shape: PrimitiveShape) -> ShapeKey {
    match shape {
        PrimitiveShape::Sphere => (0, 0, 0),
        PrimitiveShape::Torus { major, minor } => (1, major.to_bits(), minor.to_bits()),
        PrimitiveShape::Plane { size } => (2, size.to_bits(), 0),
    }
}

/// The meshes error-bounded detail made, by shape, parameters and tessellation. They live in the world's
/// [`Meshes`] under its lifetime rule: a variant no drawable uses any more is freed there, and made again here when
/// asked for again.
#[derive(Resource, Debug, Default)]
pub struct DetailMeshes {
    handles: HashMap<(ShapeKey, Tessellation, bool), MeshHandle>,
}

impl DetailMeshes {
    /// The handle of `shape` at `tessellation` in `meshes`, or with `hull` of the sphere's hull at it
    /// (`primitives::sphere_hull`, for a sphere drawn on its exact surface): the cached one while it lives, else a
    /// new mesh.
    pub fn handle(
        &mut self,
        meshes: &mut Meshes,
        shape: PrimitiveShape,
        tessellation: Tessellation,
        hull: bool,
    ) -> Result<MeshHandle, MeshError> {
        let hull = hull && matches!(shape, PrimitiveShape::Sphere);
        let key = (shape_key(shape), tessellation, hull);
        if let Some(&handle) = self.handles.get(&key)
            && meshes.get(handle).is_some()
        {
            return Ok(handle);
        }
        let mesh = if hull {
            glint_scene::mesh::primitives::sphere_hull(tessellation.0, tessellation.1)?
        } else {
            shape.mesh(tessellation)?
        };
        let handle = meshes.add(mesh);
        // New variants are rare (a level changed): forget the freed ones then, so the map stays as small as the
        // set of live variants.
        self.handles.retain(|_, h| meshes.get(*h).is_some());
        self.handles.insert(key, handle);
        Ok(handle)
    }

    /// How many variants are cached and still alive in `meshes`.
    pub fn live(&self, meshes: &Meshes) -> usize {
        self.handles.values().filter(|h| meshes.get(**h).is_some()).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_variant_is_made_once_shared_and_made_again_once_freed() {
        let mut meshes = Meshes::default();
        let mut cache = DetailMeshes::default();
        let torus = PrimitiveShape::Torus { major: 1.0, minor: 0.4 };
        let t = Tessellation(16, 16);
        let a = cache.handle(&mut meshes, torus, t, false).unwrap();
        assert_eq!(cache.handle(&mut meshes, torus, t, false).unwrap(), a);
        let other = PrimitiveShape::Torus { major: 1.0, minor: 0.3 };
        assert_ne!(
            cache.handle(&mut meshes, other, t, false).unwrap(),
            a,
            "other parameters, another mesh"
        );
        assert_ne!(cache.handle(&mut meshes, torus, Tessellation(8, 8), false).unwrap(), a);
        assert_eq!((meshes.len(), cache.live(&meshes)), (3, 3));
        meshes.remove(a);
        let b = cache.handle(&mut meshes, torus, t, false).unwrap();
        assert_ne!(a, b);
        assert_eq!(meshes.get(b).unwrap().triangle_count(), 2 * 16 * 16);
        assert_eq!(cache.handles.len(), 3, "the freed entry was forgotten");
        let sphere = PrimitiveShape::Sphere;
        let (uv, hull) = (Tessellation(8, 4), true);
        let plain = cache.handle(&mut meshes, sphere, uv, false).unwrap();
        let hulled = cache.handle(&mut meshes, sphere, uv, hull).unwrap();
        assert_ne!(plain, hulled, "the hull is another mesh");
        let radius = |h| meshes.get(h).unwrap().positions()[1].length();
        assert!(radius(hulled) > 1.05 * radius(plain), "and holds the sphere");
    }
}

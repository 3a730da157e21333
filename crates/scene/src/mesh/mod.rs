//! Triangle meshes: positions, normals and indices, shared between entities through the `Meshes` store.

pub mod normals;
pub mod primitives;
mod split;

use std::path::{Path, PathBuf};

use bevy_ecs::{component::Component, lifecycle::HookContext, resource::Resource, world::DeferredWorld};
use glam::{Vec2, Vec3, Vec4};
use thiserror::Error;

pub use normals::VertexNormalWeighting;

use crate::shared_store::{RawHandle, SharedStore};

/// What is wrong with mesh data or a mesh file.
#[derive(Debug, Error)]
pub enum MeshError {
    /// The arrays do not describe a triangle mesh.
    #[error("invalid mesh: {0}")]
    Invalid(String),
    /// A primitive was asked for with parameters out of range.
    #[error("invalid {primitive} parameters: {reason}")]
    Parameters {
        /// Which primitive.
        primitive: &'static str,
        /// What is out of range.
        reason: String,
    },
    /// A mesh file could not be read or is malformed.
    #[error("{path}: {reason}")]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong, and where in the file.
        reason: String,
    },
}

/// An indexed triangle mesh in object space. Front faces wind counter-clockwise (right-hand rule: the face normal
/// `(b − a) × (c − a)` points out of the front). Normals are unit length, or zero where none is defined.
///
/// A mesh may also carry texture coordinates (glTF's convention: (0, 0) the top-left corner of the image, u to
/// the right, v down) and vertex colours (linear RGBA in [0, 1], which tint the material's ambient and diffuse
/// terms and its alpha); a mesh without them stores nothing for them.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    indices: Vec<u32>,
    texture_coordinates: Option<Vec<Vec2>>,
    colours: Option<Vec<Vec4>>,
}

impl Mesh {
    /// A checked mesh: as many normals as positions, every value finite, a whole number of triangles, every index
    /// in range. Normals are re-normalised (zero stays zero).
    pub fn new(positions: Vec<Vec3>, normals: Vec<Vec3>, indices: Vec<u32>) -> Result<Self, MeshError> {
        if normals.len() != positions.len() {
            return Err(MeshError::Invalid(format!(
                "{} normals for {} positions",
                normals.len(),
                positions.len()
            )));
        }
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::Invalid(format!("position {i} is not finite")));
        }
        if let Some(i) = normals.iter().position(|n| !n.is_finite()) {
            return Err(MeshError::Invalid(format!("normal {i} is not finite")));
        }
        if !indices.len().is_multiple_of(3) {
            return Err(MeshError::Invalid(format!(
                "{} indices is not a whole number of triangles",
                indices.len()
            )));
        }
        if let Some(i) = indices.iter().position(|&i| i as usize >= positions.len()) {
            return Err(MeshError::Invalid(format!(
                "index {i} is {} but there are {} vertices",
                indices[i],
                positions.len()
            )));
        }
        let normals = normals.into_iter().map(Vec3::normalize_or_zero).collect();
        Ok(Self {
            positions,
            normals,
            indices,
            texture_coordinates: None,
            colours: None,
        })
    }

    /// This mesh with texture coordinates, one per position, every one finite.
    pub fn with_texture_coordinates(self, uvs: Vec<Vec2>) -> Result<Self, MeshError> {
        if uvs.len() != self.positions.len() {
            return Err(MeshError::Invalid(format!(
                "{} texture coordinates for {} positions",
                uvs.len(),
                self.positions.len()
            )));
        }
        if let Some(i) = uvs.iter().position(|t| !t.is_finite()) {
            return Err(MeshError::Invalid(format!("texture coordinate {i} is not finite")));
        }
        Ok(Self {
            texture_coordinates: Some(uvs),
            ..self
        })
    }

    /// This mesh with vertex colours, linear RGBA, one per position, every component in [0, 1].
    pub fn with_colours(self, colours: Vec<Vec4>) -> Result<Self, MeshError> {
        if colours.len() != self.positions.len() {
            return Err(MeshError::Invalid(format!(
                "{} colours for {} positions",
                colours.len(),
                self.positions.len()
            )));
        }
        if let Some(i) = colours
            .iter()
            .position(|c| !(c.cmpge(Vec4::ZERO).all() && c.cmple(Vec4::ONE).all()))
        {
            return Err(MeshError::Invalid(format!(
                "colour {i} ({}) is not in [0, 1]",
                colours[i]
            )));
        }
        Ok(Self {
            colours: Some(colours),
            ..self
        })
    }

    /// A checked mesh whose vertex normals are averaged from the faces around each vertex.
    pub fn with_generated_normals(
        positions: Vec<Vec3>,
        indices: Vec<u32>,
        weighting: VertexNormalWeighting,
    ) -> Result<Self, MeshError> {
        let placeholder = vec![Vec3::ZERO; positions.len()];
        let mut mesh = Self::new(positions, placeholder, indices)?;
        mesh.normals = normals::vertex_normals(&mesh.positions, &mesh.indices, weighting);
        Ok(mesh)
    }

    /// The same triangles with no vertex shared, each vertex carrying its face's normal (flat normals, as glTF
    /// requires for meshes that have none) and its texture coordinates and colour.
    pub fn unwelded_with_face_normals(&self) -> Self {
        let mut positions = Vec::with_capacity(self.indices.len());
        let mut normals = Vec::with_capacity(self.indices.len());
        for tri in self.triangles() {
            let n = normals::unit_face_normal(tri.map(|v| self.positions[v as usize]));
            for v in tri {
                positions.push(self.positions[v as usize]);
                normals.push(n);
            }
        }
        let indices = (0..positions.len() as u32).collect();
        Self {
            positions,
            normals,
            indices,
            texture_coordinates: self.texture_coordinates.as_deref().map(|t| self.unweld(t)),
            colours: self.colours.as_deref().map(|c| self.unweld(c)),
        }
    }

    /// The same triangles, texture coordinates and colours with new positions and normals (one each per vertex,
    /// finite; normals re-normalised, zero stays zero): a deformed pose of this mesh (skinning, morph targets).
    pub fn with_positions_and_normals(&self, positions: Vec<Vec3>, normals: Vec<Vec3>) -> Result<Self, MeshError> {
        let n = self.positions.len();
        if positions.len() != n || normals.len() != n {
            return Err(MeshError::Invalid(format!(
                "{} positions and {} normals for a mesh of {n} vertices",
                positions.len(),
                normals.len()
            )));
        }
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::Invalid(format!("position {i} is not finite")));
        }
        if let Some(i) = normals.iter().position(|n| !n.is_finite()) {
            return Err(MeshError::Invalid(format!("normal {i} is not finite")));
        }
        Ok(Self {
            positions,
            normals: normals.into_iter().map(Vec3::normalize_or_zero).collect(),
            indices: self.indices.clone(),
            texture_coordinates: self.texture_coordinates.clone(),
            colours: self.colours.clone(),
        })
    }

    /// A per-vertex array in triangle-corner order.
    fn unweld<T: Copy>(&self, values: &[T]) -> Vec<T> {
        self.indices.iter().map(|&i| values[i as usize]).collect()
    }

    /// Object-space vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Unit (or zero) object-space vertex normals, one per position.
    pub fn normals(&self) -> &[Vec3] {
        &self.normals
    }

    /// Texture coordinates, one per position, if the mesh has them.
    pub fn texture_coordinates(&self) -> Option<&[Vec2]> {
        self.texture_coordinates.as_deref()
    }

    /// Vertex colours (linear RGBA in [0, 1]), one per position, if the mesh has them.
    pub fn colours(&self) -> Option<&[Vec4]> {
        self.colours.as_deref()
    }

    /// Triangle list indices, three per triangle.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// The vertex indices of each triangle.
    pub fn triangles(&self) -> impl Iterator<Item = [u32; 3]> + '_ {
        self.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]])
    }

    /// A sphere containing every vertex: the centre of the bounding box and the largest distance from it (zero
    /// radius for an empty mesh).
    pub fn bounding_sphere(&self) -> (Vec3, f32) {
        let Some(first) = self.positions.first() else {
            return (Vec3::ZERO, 0.0);
        };
        let (lo, hi) = self
            .positions
            .iter()
            .fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let centre = (lo + hi) * 0.5;
        let radius = self.positions.iter().map(|p| p.distance(centre)).fold(0.0, f32::max);
        (centre, radius)
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// A reference to a mesh in the [`Meshes`] store; the component that makes an entity drawable.
///
/// Immutable (replace it with `insert` to draw another mesh), so that the store's count of the entities using each
/// mesh is kept by the component's hooks: a mesh is freed once the last entity using it lets go (see
/// [`Meshes`]).
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[component(immutable, on_insert = count_mesh_user, on_discard = uncount_mesh_user)]
#[require(crate::Transform, crate::Material, crate::ShadingMode)]
pub struct MeshHandle(RawHandle);

impl MeshHandle {
    /// The handle's slot in its store (a freed mesh's slot is reused by a later one, under a new handle).
    pub fn index(self) -> usize {
        self.0.index as usize
    }
}

fn count_mesh_user(mut world: DeferredWorld, context: HookContext) {
    let Some(&handle) = world.get::<MeshHandle>(context.entity) else {
        return;
    };
    if let Some(mut meshes) = world.get_resource_mut::<Meshes>() {
        meshes.store.acquire(handle.0);
    }
}

fn uncount_mesh_user(mut world: DeferredWorld, context: HookContext) {
    let Some(&handle) = world.get::<MeshHandle>(context.entity) else {
        return;
    };
    if let Some(mut meshes) = world.get_resource_mut::<Meshes>() {
        meshes.store.release(handle.0);
    }
}

/// Reads the mesh file a scene file names (`Gltf(path: …)`): glint_gltf's `GltfPlugin` registers its reader of
/// the file's first mesh. Without this resource such scenes fail with an error that says so.
#[derive(Resource, Debug, Clone, Copy)]
pub struct MeshFileReader(pub fn(&Path) -> Result<Mesh, MeshError>);

/// Stores `mesh` in the world's [`Meshes`] (made if missing) and spawns a drawable of it: the mesh's handle,
/// `transform`, `material` and `mode`. Returns the drawable.
pub fn spawn_drawable(
    world: &mut bevy_ecs::world::World,
    mesh: Mesh,
    transform: crate::Transform,
    material: crate::Material,
    mode: crate::ShadingMode,
) -> bevy_ecs::entity::Entity {
    let handle = world.get_resource_or_init::<Meshes>().add(mesh);
    world.spawn((handle, transform, material, mode)).id()
}

/// Every mesh of the world, uploaded once and shared by all entities that reference it.
///
/// A mesh lives until the last entity using it (through its [`MeshHandle`]) is despawned or lets go of it, and is
/// freed at the next frame's start (`release_unused_assets`) — on the CPU here, and on the GPU by the renderer, which
/// follows [`Meshes::released`]. A mesh that no entity has used yet stays until one does, or until [`Meshes::remove`].
#[derive(Resource, Debug, Default)]
pub struct Meshes {
    store: SharedStore<Mesh>,
}

impl Meshes {
    /// Stores a mesh and returns its handle.
    pub fn add(&mut self, mesh: Mesh) -> MeshHandle {
        MeshHandle(self.store.add(mesh))
    }

    /// The mesh behind a handle, if it belongs to this store and was not freed.
    pub fn get(&self, handle: MeshHandle) -> Option<&Mesh> {
        self.store.get(handle.0)
    }

    /// All live meshes with their handles.
    pub fn iter(&self) -> impl Iterator<Item = (MeshHandle, &Mesh)> {
        self.store.iter().map(|(h, m)| (MeshHandle(h), m))
    }

    /// Number of live meshes.
    pub fn len(&self) -> usize {
        self.store.len()
    }

    /// True when no mesh is stored.
    pub fn is_empty(&self) -> bool {
        self.store.len() == 0
    }

    /// How many entities draw the mesh behind `handle` now.
    pub fn users(&self, handle: MeshHandle) -> u32 {
        self.store.users(handle.0)
    }

    /// Frees a mesh now, whoever still draws it (they then fail to render with an error naming the entity).
    pub fn remove(&mut self, handle: MeshHandle) -> Option<Mesh> {
        self.store.remove(handle.0)
    }

    /// Frees every mesh whose last user let go of it since the last call; returns how many. Costs nothing when no
    /// mesh lost its last user.
    pub fn release_unused(&mut self) -> usize {
        self.store.release_unused()
    }

    /// How many meshes were ever freed: a cache of meshes by handle (the renderer's GPU buffers) sweeps itself when
    /// this changes.
    pub fn released(&self) -> u64 {
        self.store.released()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_arrays_are_rejected() {
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y];
        assert!(Mesh::new(p.clone(), vec![Vec3::Z; 2], vec![0, 1, 2]).is_err());
        assert!(Mesh::new(p.clone(), vec![Vec3::Z; 3], vec![0, 1]).is_err());
        assert!(Mesh::new(p.clone(), vec![Vec3::Z; 3], vec![0, 1, 3]).is_err());
        let mut bad = p.clone();
        bad[1].x = f32::NAN;
        assert!(Mesh::new(bad, vec![Vec3::Z; 3], vec![0, 1, 2]).is_err());
        assert!(Mesh::new(p, vec![Vec3::Z; 3], vec![0, 1, 2]).is_ok());
    }

    #[test]
    fn texture_coordinates_and_colours_are_checked_and_kept_by_unwelding() {
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y];
        let mesh = Mesh::new(p, vec![Vec3::Z; 3], vec![0, 1, 2]).unwrap();
        assert!(mesh.clone().with_texture_coordinates(vec![Vec2::ZERO; 2]).is_err());
        assert!(mesh.clone().with_texture_coordinates(vec![Vec2::NAN; 3]).is_err());
        assert!(mesh.clone().with_colours(vec![Vec4::splat(1.5); 3]).is_err());
        assert!(mesh.clone().with_colours(vec![Vec4::ONE; 4]).is_err());
        let uv = [Vec2::ZERO, Vec2::X, Vec2::Y];
        let colours = [Vec4::X, Vec4::Y, Vec4::Z];
        let full = mesh
            .with_texture_coordinates(uv.to_vec())
            .unwrap()
            .with_colours(colours.to_vec())
            .unwrap();
        let flat = full.unwelded_with_face_normals();
        assert_eq!(flat.texture_coordinates(), Some(&uv[..]));
        assert_eq!(flat.colours(), Some(&colours[..]));
    }

    #[test]
    fn unwelding_gives_every_vertex_its_face_normal() {
        let cube = primitives::cube();
        let flat = cube.unwelded_with_face_normals();
        assert_eq!(flat.positions().len(), cube.indices().len());
        for (tri, orig) in flat.triangles().zip(cube.triangles()) {
            let n = flat.normals()[tri[0] as usize];
            assert_eq!(n, cube.normals()[orig[0] as usize]);
        }
    }

    #[test]
    fn a_mesh_is_freed_once_its_last_user_lets_go_and_not_while_one_holds_it() {
        use bevy_ecs::world::World;
        let mut world = World::new();
        world.init_resource::<Meshes>();
        let handle = world.resource_mut::<Meshes>().add(primitives::cube());
        let unused = world.resource_mut::<Meshes>().add(primitives::cube());
        let a = world.spawn(handle).id();
        let b = world.spawn(handle).id();
        assert_eq!(world.resource::<Meshes>().users(handle), 2);
        world.despawn(a);
        // Removed and inserted again within a frame: still used at the release.
        world.entity_mut(b).remove::<MeshHandle>();
        world.entity_mut(b).insert(handle);
        assert_eq!(world.resource_mut::<Meshes>().release_unused(), 0);
        assert_eq!(world.resource::<Meshes>().users(handle), 1);
        world.despawn(b);
        assert!(
            world.resource::<Meshes>().get(handle).is_some(),
            "freed at the release, not before"
        );
        assert_eq!(world.resource_mut::<Meshes>().release_unused(), 1);
        let meshes = world.resource::<Meshes>();
        assert!(meshes.get(handle).is_none());
        assert!(meshes.get(unused).is_some(), "a mesh no entity used yet stays");
        assert_eq!((meshes.len(), meshes.released()), (1, 1));
    }

    #[test]
    fn replacing_an_entitys_mesh_moves_its_count() {
        use bevy_ecs::world::World;
        let mut world = World::new();
        world.init_resource::<Meshes>();
        let first = world.resource_mut::<Meshes>().add(primitives::cube());
        let second = world.resource_mut::<Meshes>().add(primitives::cube());
        let entity = world.spawn(first).id();
        world.entity_mut(entity).insert(second);
        let meshes = world.resource::<Meshes>();
        assert_eq!((meshes.users(first), meshes.users(second)), (0, 1));
        assert_eq!(world.resource_mut::<Meshes>().release_unused(), 1);
        assert!(world.resource::<Meshes>().get(second).is_some());
    }
}

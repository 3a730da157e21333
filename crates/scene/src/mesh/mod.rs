//! Triangle meshes: positions, normals and indices, shared between entities through the `Meshes` store.

pub mod normals;
pub mod primitives;

use std::path::{Path, PathBuf};

use bevy_ecs::{component::Component, resource::Resource};
use glam::Vec3;
use thiserror::Error;

pub use normals::VertexNormalWeighting;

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
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    indices: Vec<u32>,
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
    /// requires for meshes that have none).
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
        }
    }

    /// Object-space vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Unit (or zero) object-space vertex normals, one per position.
    pub fn normals(&self) -> &[Vec3] {
        &self.normals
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
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[require(crate::Transform, crate::Material, crate::ShadingMode)]
pub struct MeshHandle(u32);

impl MeshHandle {
    /// The handle's index in its store.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Reads the mesh file a scene file names (`Gltf(path: …)`): glint_gltf's `GltfPlugin` registers its reader of
/// the file's first mesh. Without this resource such scenes fail with an error that says so.
#[derive(Resource, Debug, Clone, Copy)]
pub struct MeshFileReader(pub fn(&Path) -> Result<Mesh, MeshError>);

/// Every mesh of the world, uploaded once and shared by all entities that reference it.
#[derive(Resource, Debug, Default)]
pub struct Meshes {
    meshes: Vec<Mesh>,
}

impl Meshes {
    /// Stores a mesh and returns its handle.
    pub fn add(&mut self, mesh: Mesh) -> MeshHandle {
        let handle = MeshHandle(u32::try_from(self.meshes.len()).expect("fewer than 2³² meshes"));
        self.meshes.push(mesh);
        handle
    }

    /// The mesh behind a handle, if it belongs to this store.
    pub fn get(&self, handle: MeshHandle) -> Option<&Mesh> {
        self.meshes.get(handle.index())
    }

    /// All meshes with their handles.
    pub fn iter(&self) -> impl Iterator<Item = (MeshHandle, &Mesh)> {
        self.meshes.iter().enumerate().map(|(i, m)| (MeshHandle(i as u32), m))
    }

    /// Number of stored meshes.
    pub fn len(&self) -> usize {
        self.meshes.len()
    }

    /// True when no mesh is stored.
    pub fn is_empty(&self) -> bool {
        self.meshes.is_empty()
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
    fn unwelding_gives_every_vertex_its_face_normal() {
        let cube = primitives::cube();
        let flat = cube.unwelded_with_face_normals();
        assert_eq!(flat.positions().len(), cube.indices().len());
        for (tri, orig) in flat.triangles().zip(cube.triangles()) {
            let n = flat.normals()[tri[0] as usize];
            assert_eq!(n, cube.normals()[orig[0] as usize]);
        }
    }
}

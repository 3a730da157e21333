//! The rest pose of a deformable mesh: the mesh as stored (topology, texture coordinates, colours), its joint
//! influences and its morph targets, checked against each other once, when it is made.

use glint_scene::Mesh;
use thiserror::Error;

use super::morph::{MAX_MORPH_TARGETS, MorphTarget};
use super::skin::Influences;

/// Why skin or morph data cannot deform a mesh.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DeformError {
    /// Joint influences are inconsistent (counts, negative or all-zero weights).
    #[error("invalid joint influences: {0}")]
    Influences(String),
    /// A skin's joints and inverse bind matrices do not match, or a vertex names a joint the skin lacks.
    #[error("invalid skin: {0}")]
    Skin(String),
    /// Morph targets are inconsistent (count, lengths, non-finite values).
    #[error("invalid morph targets: {0}")]
    Targets(String),
}

/// A mesh with what deforms it: joint influences (skinning) and morph targets, one entry per vertex of `mesh`.
#[derive(Debug, Clone, PartialEq)]
pub struct RestPose {
    mesh: Mesh,
    influences: Option<Influences>,
    targets: Vec<MorphTarget>,
    face_normals: bool,
}

impl RestPose {
    /// A rest pose of `mesh` with nothing that deforms it yet. `face_normals`: the mesh's normals are face
    /// normals of its (unwelded) triangles, to be recomputed from the deformed corners rather than deformed.
    pub fn new(mesh: Mesh, face_normals: bool) -> Self {
        Self {
            mesh,
            influences: None,
            targets: Vec::new(),
            face_normals,
        }
    }

    /// This rest pose skinned by `influences`, one vertex each.
    pub fn with_influences(self, influences: Influences) -> Result<Self, DeformError> {
        let n = self.mesh.positions().len();
        if influences.vertex_count() != n {
            return Err(DeformError::Influences(format!(
                "{} vertices of influences for a mesh of {n}",
                influences.vertex_count()
            )));
        }
        Ok(Self {
            influences: Some(influences),
            ..self
        })
    }

    /// This rest pose with morph targets: at most [`MAX_MORPH_TARGETS`], each attribute one finite value per
    /// vertex.
    pub fn with_targets(self, targets: Vec<MorphTarget>) -> Result<Self, DeformError> {
        if targets.len() > MAX_MORPH_TARGETS {
            return Err(DeformError::Targets(format!(
                "{} targets, more than the {MAX_MORPH_TARGETS} glint allows",
                targets.len()
            )));
        }
        let n = self.mesh.positions().len();
        for (k, t) in targets.iter().enumerate() {
            for (what, values) in [
                ("positions", &t.positions),
                ("normals", &t.normals),
                ("tangents", &t.tangents),
            ] {
                let Some(values) = values else { continue };
                if values.len() != n {
                    return Err(DeformError::Targets(format!(
                        "target {k} has {} {what} for a mesh of {n} vertices",
                        values.len()
                    )));
                }
                if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                    return Err(DeformError::Targets(format!("target {k}: {what} {i} is not finite")));
                }
            }
        }
        Ok(Self { targets, ..self })
    }

    /// The mesh in its rest pose.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The joint influences, if the mesh is skinned.
    pub fn influences(&self) -> Option<&Influences> {
        self.influences.as_ref()
    }

    /// The morph targets.
    pub fn targets(&self) -> &[MorphTarget] {
        &self.targets
    }

    /// Whether normals are recomputed per face from the deformed corners.
    pub fn face_normals(&self) -> bool {
        self.face_normals
    }
}

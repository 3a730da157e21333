//! Joint influences per vertex and the joints (entities) with their inverse bind matrices.

use std::sync::Arc;

use bevy_ecs::entity::Entity;
use glam::DAffine3;

use super::rest_pose::DeformError;

/// Per-vertex joint influences: `per_vertex` (joint index, weight) pairs for every vertex, weights
/// non-negative and summing to 1 (renormalised on construction).
#[derive(Debug, Clone, PartialEq)]
pub struct Influences {
    per_vertex: usize,
    joints: Vec<u16>,
    weights: Vec<f64>,
}

impl Influences {
    /// Checked influences: `joints` and `weights` of equal length, a multiple of `per_vertex` (≥ 1); every weight
    /// finite and ≥ 0; every vertex with a positive sum (its weights are divided by it).
    pub fn new(per_vertex: usize, joints: Vec<u16>, mut weights: Vec<f64>) -> Result<Self, DeformError> {
        if per_vertex == 0 || joints.len() != weights.len() || !joints.len().is_multiple_of(per_vertex) {
            return Err(DeformError::Influences(format!(
                "{} joints and {} weights for {per_vertex} influences per vertex",
                joints.len(),
                weights.len()
            )));
        }
        for (v, w) in weights.chunks_exact_mut(per_vertex).enumerate() {
            if w.iter().any(|x| !x.is_finite() || *x < 0.0) {
                return Err(DeformError::Influences(format!(
                    "vertex {v} has a negative or non-finite weight"
                )));
            }
            let sum: f64 = w.iter().sum();
            if sum <= 0.0 {
                return Err(DeformError::Influences(format!("vertex {v}'s weights are all zero")));
            }
            w.iter_mut().for_each(|x| *x /= sum);
        }
        Ok(Self {
            per_vertex,
            joints,
            weights,
        })
    }

    /// Influences per vertex.
    pub fn per_vertex(&self) -> usize {
        self.per_vertex
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.joints.len() / self.per_vertex
    }

    /// The (joint index, weight) pairs of vertex `v`.
    pub fn of(&self, v: usize) -> impl Iterator<Item = (u16, f64)> + '_ {
        let range = v * self.per_vertex..(v + 1) * self.per_vertex;
        self.joints[range.clone()]
            .iter()
            .copied()
            .zip(self.weights[range].iter().copied())
    }

    /// The largest joint index with a weight, or `None` when there is none.
    pub fn max_joint(&self) -> Option<u16> {
        self.joints
            .iter()
            .zip(&self.weights)
            .filter(|(_, w)| **w > 0.0)
            .map(|(j, _)| *j)
            .max()
    }
}

/// The joints that drive a skinned mesh, with the inverse bind matrix of each (which takes the mesh's bind pose
/// into the joint's frame; identity when a file gives none).
#[derive(Debug, Clone, PartialEq)]
pub struct Skin {
    joints: Vec<Entity>,
    inverse_bind_matrices: Arc<[DAffine3]>,
}

impl Skin {
    /// A skin of `joints` with one inverse bind matrix each, every one finite.
    pub fn new(joints: Vec<Entity>, inverse_bind_matrices: Arc<[DAffine3]>) -> Result<Self, DeformError> {
        if joints.is_empty() || joints.len() != inverse_bind_matrices.len() {
            return Err(DeformError::Skin(format!(
                "{} joints and {} inverse bind matrices",
                joints.len(),
                inverse_bind_matrices.len()
            )));
        }
        if let Some(i) = inverse_bind_matrices.iter().position(|m| !m.is_finite()) {
            return Err(DeformError::Skin(format!("inverse bind matrix {i} is not finite")));
        }
        Ok(Self {
            joints,
            inverse_bind_matrices,
        })
    }

    /// The joint entities, in the order vertex joint indices refer to.
    pub fn joints(&self) -> &[Entity] {
        &self.joints
    }

    /// The inverse bind matrices, one per joint.
    pub fn inverse_bind_matrices(&self) -> &[DAffine3] {
        &self.inverse_bind_matrices
    }
}

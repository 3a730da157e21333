//! Morph targets (per-vertex displacements of a rest pose) and the weights that blend them.

use bevy_ecs::prelude::*;
use glam::DVec3;

/// The most morph targets a mesh may have; more is an error (glTF sets no limit, most tools stop at 8–64).
pub const MAX_MORPH_TARGETS: usize = 64;

/// One morph target: displacements added to the rest pose's positions and normals, one per vertex (`None`: the
/// target does not move that attribute). Tangent displacements are kept for completeness; glint draws no
/// tangents.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MorphTarget {
    /// Position displacements, object units.
    pub positions: Option<Vec<DVec3>>,
    /// Normal displacements (added before renormalising).
    pub normals: Option<Vec<DVec3>>,
    /// Tangent displacements (not used in drawing).
    pub tangents: Option<Vec<DVec3>>,
}

/// The weight of each morph target of the meshes that read this entity's weights (glTF: the node's `weights`,
/// animated by `weights` channels). Weights are not clamped; missing entries count as 0, extra ones are ignored.
#[derive(Component, Debug, Clone, PartialEq, Default)]
pub struct MorphWeights(pub Vec<f64>);

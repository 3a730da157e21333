//! The deformable component and the system that keeps its drawn mesh in its current pose.

use std::sync::Arc;

use bevy_ecs::prelude::*;
use glam::DAffine3;
use glint_scene::{GlobalTransform, Meshes};

use super::evaluate::deform_vertices;
use super::morph::MorphWeights;
use super::rest_pose::{DeformError, RestPose};
use super::skin::Skin;

/// The pose a deformable was last drawn in: its skin matrices and morph weights.
#[derive(Debug, Clone, PartialEq)]
struct Pose {
    joints: Vec<DAffine3>,
    weights: Vec<f64>,
}

/// Makes an entity's drawn mesh (its `MeshHandle`) the deformed pose of `rest`: skinned by `skin`'s joints and
/// morphed by the [`MorphWeights`] of `weights_from` (or of the entity itself when `None`). Written by users or
/// importers; [`deform_meshes`] keeps the `MeshHandle` in step.
#[derive(Component, Debug, Clone)]
pub struct Deformable {
    rest: Arc<RestPose>,
    skin: Option<Skin>,
    weights_from: Option<Entity>,
    drawn: Option<Pose>,
}

impl Deformable {
    /// A deformable of `rest`, checked: a skinned rest pose needs a skin whose joints cover every joint index
    /// its influences use (a skin on an unskinned rest pose is ignored).
    pub fn new(rest: Arc<RestPose>, skin: Option<Skin>, weights_from: Option<Entity>) -> Result<Self, DeformError> {
        if let Some(influences) = rest.influences() {
            let Some(skin) = &skin else {
                return Err(DeformError::Skin("the mesh has joint influences but no skin".into()));
            };
            if let Some(j) = influences
                .max_joint()
                .filter(|&j| usize::from(j) >= skin.joints().len())
            {
                return Err(DeformError::Skin(format!(
                    "a vertex names joint {j} but the skin has {} joints",
                    skin.joints().len()
                )));
            }
        }
        Ok(Self {
            rest,
            skin,
            weights_from,
            drawn: None,
        })
    }

    /// The rest pose.
    pub fn rest(&self) -> &RestPose {
        &self.rest
    }

    /// The skin, if any.
    pub fn skin(&self) -> Option<&Skin> {
        self.skin.as_ref()
    }

    /// The entity whose [`MorphWeights`] are read (`None`: this entity's own).
    pub fn weights_from(&self) -> Option<Entity> {
        self.weights_from
    }
}

/// Deforms the meshes whose pose changed and gives their entities the new mesh.
///
/// For each [`Deformable`] whose own `GlobalTransform`, a joint's `GlobalTransform` or whose weights changed
/// since the last run (or that was never drawn): composes `J_i = G_mesh⁻¹ · G_joint_i · IBM_i` in f64 and, where
/// the skin matrices or the weights differ from the pose last drawn, evaluates [`deform_vertices`], adds the mesh
/// to `Meshes` and inserts its `MeshHandle` (the previous mesh is released by the store's counting hooks). A mesh
/// entity with a singular world transform, or a skin with a joint that no longer exists, keeps its last pose, as
/// does a pose whose deformed mesh is not finite (with a warning).
///
/// Reads `GlobalTransform` (mesh entities and joints), `MorphWeights`; writes `Deformable` (the pose drawn),
/// `Meshes`, `MeshHandle` (through commands). Set: [`crate::MotionSystems::Deform`].
pub fn deform_meshes(
    mut commands: Commands,
    meshes: Option<ResMut<Meshes>>,
    mut deformables: Query<(Entity, &mut Deformable, Ref<GlobalTransform>)>,
    globals: Query<Ref<GlobalTransform>>,
    weights: Query<Ref<MorphWeights>>,
) {
    let Some(mut meshes) = meshes else { return };
    for (entity, mut deformable, global) in &mut deformables {
        let weights_entity = deformable.weights_from.unwrap_or(entity);
        let source = weights.get(weights_entity).ok();
        let joints_changed = deformable.skin.as_ref().is_some_and(|s| {
            s.joints()
                .iter()
                .any(|&j| globals.get(j).map_or(true, |g| g.is_changed()))
        });
        let changed = deformable.drawn.is_none()
            || global.is_changed()
            || joints_changed
            || source.as_ref().is_some_and(|w| w.is_changed());
        if !changed {
            continue;
        }
        let Some(pose) = current_pose(&deformable, &global, &globals, source.as_deref()) else {
            continue;
        };
        if deformable.drawn.as_ref() == Some(&pose) {
            continue;
        }
        let (positions, normals) = deform_vertices(&deformable.rest, &pose.joints, &pose.weights);
        match deformable.rest.mesh().with_positions_and_normals(positions, normals) {
            Ok(mesh) => {
                let handle = meshes.add(mesh);
                commands.entity(entity).insert(handle);
                deformable.drawn = Some(pose);
            }
            Err(e) => {
                tracing::warn!("entity {entity}: the deformed mesh is not drawn ({e}): its last pose is kept");
                deformable.drawn = Some(pose);
            }
        }
    }
}

/// The skin matrices and weights of a deformable now; `None` when they cannot be had (a singular mesh transform,
/// a joint gone).
fn current_pose(
    deformable: &Deformable,
    global: &GlobalTransform,
    globals: &Query<Ref<GlobalTransform>>,
    source: Option<&MorphWeights>,
) -> Option<Pose> {
    let joints = match &deformable.skin {
        Some(skin) if deformable.rest.influences().is_some() => {
            let det = global.0.matrix3.determinant();
            if !det.is_finite() || det == 0.0 {
                return None;
            }
            let to_mesh = global.0.inverse();
            let mut joints = Vec::with_capacity(skin.joints().len());
            for (&joint, ibm) in skin.joints().iter().zip(skin.inverse_bind_matrices()) {
                let g = globals.get(joint).ok()?;
                joints.push(to_mesh * g.0 * *ibm);
            }
            joints
        }
        _ => Vec::new(),
    };
    let targets = deformable.rest.targets().len();
    let mut weights = vec![0.0; targets];
    if let Some(source) = source {
        weights
            .iter_mut()
            .zip(&source.0)
            .for_each(|(w, s)| *w = if s.is_finite() { *s } else { 0.0 });
    }
    Some(Pose { joints, weights })
}

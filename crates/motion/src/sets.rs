//! The motion crate's system sets.

use bevy_ecs::schedule::SystemSet;

/// The stages of deriving a frame's state, in order, all in `PostUpdate`.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MotionSystems {
    /// Animation and procedural motion write local `Transform`s.
    Animate,
    /// Local transforms become `GlobalTransform`s.
    Propagate,
    /// Skinned and morphed meshes whose pose changed are deformed into new meshes (`crate::deform`): after
    /// `Propagate` (joints' world transforms are final) and before `EyeSpace` (which sees the new `MeshHandle`).
    Deform,
    /// Error-bounded detail picks analytic primitives' tessellations (`crate::detail`): after `Propagate` (world
    /// transforms are final) and before `EyeSpace` (which sees the new `MeshHandle`).
    Detail,
    /// Per camera: view matrix, model-view and normal matrices, eye-space lights.
    EyeSpace,
}

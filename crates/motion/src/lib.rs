//! glint_motion: the systems that derive world and eye-space state from what users author.
//!
//! One rule covers every light-motion mode: `p_eye = V · G_light · p_local`. A light that moves with an object is
//! its child; a headlight is a child of the camera; animated lights and objects just have changing `Transform`s.

pub mod animation;
pub mod deform;
pub mod detail;
mod eye_space;
mod plugin;
mod procedural;
mod propagate;
mod sets;
mod time;
mod translucency;

pub use animation::{AnimationClip, AnimationPlayer, Repeat};
pub use deform::{Deformable, MorphWeights, RestPose, Skin, deform_meshes};
pub use detail::{ChosenDetail, DetailMeshes, DetailStats, choose_detail_levels};
pub use eye_space::{
    EyeLights, MeshBounds, ModelViews, ObjectView, ViewMatrices, collect_eye_lights, compute_model_views,
    compute_view_matrices, frustum_planes, in_view, normal_matrix,
};
pub use plugin::MotionPlugin;
pub use procedural::{Bob, MotionError, Orbit, Spin, apply_procedural_motion};
pub use propagate::{TransformTreeState, mark_dirty_trees, propagate_transforms, reparent_keeping_world};
pub use sets::MotionSystems;
pub use time::{SceneTime, TimeStep, advance_scene_time};
pub use translucency::{Shell, ShellSide, TranslucentShells, is_translucent, sort_translucent_shells};

/// The types most programs need.
pub mod prelude {
    pub use crate::{
        AnimationClip, AnimationPlayer, Bob, ChosenDetail, Deformable, DetailStats, EyeLights, ModelViews,
        MorphWeights, MotionPlugin, MotionSystems, Orbit, Repeat, SceneTime, Spin, TimeStep, ViewMatrices,
    };
}

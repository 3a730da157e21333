//! The motion crate's plugin.

use bevy_app::{App, First, Plugin, PostUpdate};
use bevy_ecs::schedule::IntoScheduleConfigs;
use glint_scene::{Camera, Transform};

use crate::{
    DetailMeshes, DetailStats, EyeLights, ModelViews, MotionSystems, SceneTime, TransformTreeState, TranslucentShells,
    ViewMatrices, advance_scene_time, animation, apply_procedural_motion, choose_detail_levels, collect_eye_lights,
    compute_model_views, compute_view_matrices, deform_meshes, mark_dirty_trees, propagate_transforms,
    sort_translucent_shells,
};

/// Adds the scene clock (`First`), animation and procedural motion, propagation, error-bounded detail and the
/// per-camera eye-space systems to `PostUpdate`, ordered `Animate → Propagate → Deform → Detail → EyeSpace`, and
/// makes every `Camera` carry its derived components.
#[derive(Debug, Default, Clone, Copy)]
pub struct MotionPlugin;

impl Plugin for MotionPlugin {
    fn build(&self, app: &mut App) {
        app.register_required_components::<Transform, TransformTreeState>()
            .register_required_components::<Camera, ViewMatrices>()
            .register_required_components::<Camera, ModelViews>()
            .register_required_components::<Camera, EyeLights>()
            .register_required_components::<Camera, TranslucentShells>()
            .configure_sets(
                PostUpdate,
                (
                    MotionSystems::Animate,
                    MotionSystems::Propagate,
                    MotionSystems::Deform,
                    MotionSystems::Detail,
                    MotionSystems::EyeSpace,
                )
                    .chain(),
            )
            .init_resource::<SceneTime>()
            .init_resource::<DetailMeshes>()
            .init_resource::<DetailStats>()
            .add_systems(First, advance_scene_time)
            .add_systems(
                PostUpdate,
                (animation::play_animations, apply_procedural_motion)
                    .chain()
                    .in_set(MotionSystems::Animate),
            )
            .add_systems(
                PostUpdate,
                (mark_dirty_trees, propagate_transforms)
                    .chain()
                    .in_set(MotionSystems::Propagate),
            )
            .add_systems(PostUpdate, deform_meshes.in_set(MotionSystems::Deform))
            .add_systems(PostUpdate, choose_detail_levels.in_set(MotionSystems::Detail))
            .add_systems(
                PostUpdate,
                (
                    compute_view_matrices,
                    (compute_model_views, collect_eye_lights),
                    sort_translucent_shells,
                )
                    .chain()
                    .in_set(MotionSystems::EyeSpace),
            );
    }
}

//! The motion crate's plugin.

use bevy_app::{App, Plugin, PostUpdate};
use bevy_ecs::schedule::IntoScheduleConfigs;
use glint_scene::{Camera, Transform};

use crate::{
    EyeLights, ModelViews, MotionSystems, TransformTreeState, ViewMatrices, collect_eye_lights, compute_model_views,
    compute_view_matrices, mark_dirty_trees, propagate_transforms,
};

/// Adds propagation and the per-camera eye-space systems to `PostUpdate`, ordered
/// `Animate → Propagate → EyeSpace`, and makes every `Camera` carry its derived components.
#[derive(Debug, Default, Clone, Copy)]
pub struct MotionPlugin;

impl Plugin for MotionPlugin {
    fn build(&self, app: &mut App) {
        app.register_required_components::<Transform, TransformTreeState>()
            .register_required_components::<Camera, ViewMatrices>()
            .register_required_components::<Camera, ModelViews>()
            .register_required_components::<Camera, EyeLights>()
            .configure_sets(
                PostUpdate,
                (
                    MotionSystems::Animate,
                    MotionSystems::Propagate,
                    MotionSystems::EyeSpace,
                )
                    .chain(),
            )
            .add_systems(
                PostUpdate,
                (mark_dirty_trees, propagate_transforms)
                    .chain()
                    .in_set(MotionSystems::Propagate),
            )
            .add_systems(
                PostUpdate,
                (compute_view_matrices, (compute_model_views, collect_eye_lights))
                    .chain()
                    .in_set(MotionSystems::EyeSpace),
            );
    }
}

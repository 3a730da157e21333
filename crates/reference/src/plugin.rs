//! The reference crate's plugin: renders cameras that ask for it on the CPU, in f64, at the end of every frame.

use bevy_app::{App, Last, Plugin};
use bevy_ecs::prelude::*;

use crate::ReferenceImage;

/// Put on a camera to have the f64 reference renderer draw it at the end of every `App::update`.
#[derive(Component, Debug, Default)]
pub struct ReferenceFrame {
    /// The last reference image, if the last render succeeded.
    pub image: Option<ReferenceImage>,
    /// Why the last render failed, if it did.
    pub error: Option<String>,
}

/// Adds [`render_reference_frames`] to `Last`.
#[derive(Debug, Default, Clone, Copy)]
pub struct ReferencePlugin;

impl Plugin for ReferencePlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(Last, render_reference_frames);
    }
}

/// Renders every camera that has a [`ReferenceFrame`] into it.
///
/// Reads what [`crate::render`] reads; writes `ReferenceFrame`. Schedule: `Last`.
pub fn render_reference_frames(world: &mut World) {
    let cameras: Vec<Entity> = world
        .query_filtered::<Entity, With<ReferenceFrame>>()
        .iter(world)
        .collect();
    for camera in cameras {
        let result = crate::render(world, camera);
        if let Some(mut frame) = world.get_mut::<ReferenceFrame>(camera) {
            (frame.image, frame.error) = match result {
                Ok(image) => (Some(image), None),
                Err(e) => (None, Some(e.to_string())),
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixture::TestScene;
    use glam::DVec3;
    use glint_scene::{Light, Material, ShadingMode, Transform, mesh::primitives};

    #[test]
    fn reference_plugin_fills_the_frame_of_a_camera_every_update() {
        let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 4.0), 0.8, 64, 64);
        let mesh = scene.add_mesh(primitives::uv_sphere(16, 8).unwrap());
        scene.spawn_object(mesh, Transform::IDENTITY, Material::default(), ShadingMode::Phong);
        scene.spawn_light(Light::point(), Transform::from_xyz(0.0, 0.0, 3.0));
        scene.app.add_plugins(ReferencePlugin);
        scene
            .app
            .world_mut()
            .entity_mut(scene.camera)
            .insert(ReferenceFrame::default());
        let direct = scene.render();
        let frame = scene.app.world().get::<ReferenceFrame>(scene.camera).unwrap();
        assert_eq!(frame.error, None);
        assert_eq!(
            frame.image.as_ref().map(ReferenceImage::to_rgba8),
            Some(direct.to_rgba8())
        );
    }
}

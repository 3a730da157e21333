//! The scene crate's plugin.

use bevy_app::{App, First, Plugin};
use bevy_ecs::{change_detection::DetectChangesMut, system::ResMut};

use crate::{GlobalAmbient, Meshes, Textures};

/// Registers the scene's resources: the mesh and texture stores and the global ambient term; and frees, at the
/// start of every frame, the meshes and textures whose last user let go of them.
#[derive(Debug, Default, Clone, Copy)]
pub struct ScenePlugin;

impl Plugin for ScenePlugin {
    fn build(&self, app: &mut App) {
        app.init_resource::<Meshes>()
            .init_resource::<Textures>()
            .init_resource::<GlobalAmbient>()
            .add_systems(First, release_unused_assets);
    }
}

/// Frees the meshes and textures that no entity has used since the last frame (the lifetime rule of [`Meshes`]).
///
/// Reads and writes the `Meshes` and `Textures` stores; costs nothing when no mesh or texture lost its last user.
/// Schedule: `First`, so that everything a frame's systems and renderers saw stays valid through that frame.
pub fn release_unused_assets(mut meshes: ResMut<Meshes>, mut textures: ResMut<Textures>) {
    // Through `bypass_change_detection`: a frame that frees nothing must not mark the stores changed.
    meshes.bypass_change_detection().release_unused();
    textures.bypass_change_detection().release_unused();
}

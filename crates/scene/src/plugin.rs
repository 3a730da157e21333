//! The scene crate's plugin.

use bevy_app::{App, Plugin};

use crate::{GlobalAmbient, Meshes, Textures};

/// Registers the scene's resources: the mesh and texture stores and the global ambient term.
#[derive(Debug, Default, Clone, Copy)]
pub struct ScenePlugin;

impl Plugin for ScenePlugin {
    fn build(&self, app: &mut App) {
        app.init_resource::<Meshes>()
            .init_resource::<Textures>()
            .init_resource::<GlobalAmbient>();
    }
}

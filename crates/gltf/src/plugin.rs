//! The glTF crate's plugin.

use bevy_app::{App, Plugin};
use glint_scene::MeshFileReader;

/// Registers the glTF importer as the reader of scene files' `Gltf(path: …)` meshes ([`MeshFileReader`]).
/// Files themselves are loaded with [`crate::GltfScene::load`] and spawned with [`crate::GltfScene::spawn`].
#[derive(Debug, Default, Clone, Copy)]
pub struct GltfPlugin;

impl Plugin for GltfPlugin {
    fn build(&self, app: &mut App) {
        app.insert_resource(MeshFileReader(crate::read_first_mesh));
    }
}

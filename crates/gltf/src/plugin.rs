//! The glTF crate's plugin.

use bevy_app::{App, Plugin};
use glint_scene::{MeshFileReader, TextureFileReader};

/// Registers the glTF importer as the reader of scene files' `Gltf(path: …)` meshes ([`MeshFileReader`]) and
/// its image decoder as the reader of their `File(path: …)` textures ([`TextureFileReader`]).
/// Files themselves are loaded with [`crate::GltfScene::load`] and spawned with [`crate::GltfScene::spawn`].
#[derive(Debug, Default, Clone, Copy)]
pub struct GltfPlugin;

impl Plugin for GltfPlugin {
    fn build(&self, app: &mut App) {
        app.insert_resource(MeshFileReader(crate::read_first_mesh))
            .insert_resource(TextureFileReader(crate::image::read_texture_file));
    }
}

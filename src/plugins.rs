//! The plugin group and the headless scene app.

use bevy_app::{App, PluginGroup, PluginGroupBuilder};
use glint_scene::{SceneError, SceneFile, SpawnedScene};

/// Every glint plugin: the scene's resources, propagation and the eye-space systems, and the glTF importer (the
/// reader of scene files' glTF meshes).
#[derive(Debug, Default, Clone, Copy)]
pub struct DefaultPlugins;

impl PluginGroup for DefaultPlugins {
    fn build(self) -> PluginGroupBuilder {
        PluginGroupBuilder::start::<Self>()
            .add(glint_scene::ScenePlugin)
            .add(glint_motion::MotionPlugin)
            .add(glint_gltf::GltfPlugin)
    }
}

/// An app with [`DefaultPlugins`] and `scene` spawned, its systems run once so that every camera's derived state
/// is ready to render.
pub fn scene_app(scene: &SceneFile) -> Result<(App, SpawnedScene), SceneError> {
    let mut app = App::new();
    app.add_plugins(DefaultPlugins);
    let spawned = scene.spawn(app.world_mut())?;
    app.update();
    Ok((app, spawned))
}

/// An app with [`DefaultPlugins`] and nothing in it.
pub fn headless_app() -> App {
    let mut app = App::new();
    app.add_plugins(DefaultPlugins);
    app
}

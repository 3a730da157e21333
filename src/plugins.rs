//! The plugin group and the headless scene app.

use bevy_app::{App, PluginGroup, PluginGroupBuilder};
use glint_scene::{SceneError, SceneFile, SpawnedScene};

/// Every glint plugin: the scene's resources, then propagation and the eye-space systems.
#[derive(Debug, Default, Clone, Copy)]
pub struct DefaultPlugins;

impl PluginGroup for DefaultPlugins {
    fn build(self) -> PluginGroupBuilder {
        PluginGroupBuilder::start::<Self>()
            .add(glint_scene::ScenePlugin)
            .add(glint_motion::MotionPlugin)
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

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

/// Stores `mesh` in the world's `Meshes` and spawns a drawable of it.
pub fn spawn_drawable(
    world: &mut bevy_ecs::world::World,
    mesh: glint_scene::Mesh,
    transform: glint_scene::Transform,
    material: glint_scene::Material,
    mode: glint_scene::ShadingMode,
) -> bevy_ecs::entity::Entity {
    let handle = world.get_resource_or_init::<glint_scene::Meshes>().add(mesh);
    world.spawn((handle, transform, material, mode)).id()
}

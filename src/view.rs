//! Opening scenes in the interactive viewer: `glint view [FILE]` and the examples' `--window`.

use std::path::Path;

use bevy_app::{App, AppExit};
use glint_render::BackendChoice;
use glint_scene::SceneFile;
use glint_viewer::ViewerPlugin;
use glint_viewer::document::{Document, is_gltf};

/// Opens `path` (a RON scene, a .gltf/.glb model, or the embedded default scene for `None`) in a window of `size`
/// pixels drawn on `backend`, and returns when it is closed.
pub fn view_file(path: Option<&Path>, size: (u32, u32), backend: BackendChoice) -> anyhow::Result<()> {
    let mut app = crate::headless_app();
    let title = match path {
        Some(path) => {
            glint_viewer::document::open(app.world_mut(), path)?;
            format!("glint — {}", path.display())
        }
        None => {
            let scene = SceneFile::default_scene();
            let spawned = scene.spawn(app.world_mut())?;
            let document = Document::embedded(app.world_mut(), scene, spawned.entities);
            app.insert_resource(document);
            "glint — the default scene".to_string()
        }
    };
    if path.is_some_and(is_gltf) {
        tracing::info!("opened a glTF model: saving is for RON scenes only");
    }
    run_in_viewer(app, title, size, backend)
}

/// Adds the viewer to `app` and runs it until its window is closed.
pub fn run_in_viewer(mut app: App, title: String, size: (u32, u32), backend: BackendChoice) -> anyhow::Result<()> {
    app.add_plugins(ViewerPlugin {
        title,
        size,
        backend,
        ..ViewerPlugin::default()
    });
    match app.run() {
        AppExit::Success => Ok(()),
        AppExit::Error(code) => anyhow::bail!("the viewer stopped with exit code {code}"),
    }
}

//! `ViewerPlugin`: add it to an app and `app.run()` opens the scene in a window with the viewer's panels.

use bevy_app::{App, Plugin};
use glint_render::{AdapterPreference, BackendChoice};

use crate::state::ViewerState;

/// Opens the app's scene interactively: `App::new().add_plugins((DefaultPlugins, ViewerPlugin::default()))`, then
/// `app.run()`. The plugin sets the app's runner to [`crate::run_viewer`], which owns the winit event loop; each
/// redraw runs the panels, then `app.update()`, then draws the viewport camera's frame with the panels over it.
#[derive(Debug, Clone)]
pub struct ViewerPlugin {
    /// The window's title.
    pub title: String,
    /// The window's first inner size, physical pixels.
    pub size: (u32, u32),
    /// Which backend draws (`Auto`: Vulkan where present, else OpenGL).
    pub backend: BackendChoice,
    /// Which adapter of the backend.
    pub adapter: AdapterPreference,
}

impl Default for ViewerPlugin {
    fn default() -> Self {
        Self {
            title: "glint".into(),
            size: (1280, 720),
            backend: BackendChoice::Auto,
            adapter: AdapterPreference::HighPerformance,
        }
    }
}

impl Plugin for ViewerPlugin {
    fn build(&self, app: &mut App) {
        app.init_resource::<ViewerState>();
        app.insert_resource(crate::runner::ViewerOptions(self.clone()));
        app.set_runner(crate::runner::run_viewer);
    }
}

//! The viewport's screenshot: the viewport camera's frame rendered headless at the window's size (without the
//! panels), written as a PNG.

use std::path::{Path, PathBuf};

use bevy_ecs::{entity::Entity, world::World};
use glint_render::Renderer;

/// Where the window's screenshots go (relative to the working folder).
pub const SCREENSHOT_DIR: &str = "out";

/// Renders `camera`'s frame and writes it to `dir/screenshot-N.png` (the first N not taken; the folder is made).
/// Returns the path.
pub fn write_screenshot(renderer: &mut Renderer, world: &World, camera: Entity, dir: &Path) -> Result<PathBuf, String> {
    let image = renderer.render(world, camera).map_err(|e| e.to_string())?;
    let dir = dir.to_path_buf();
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = (1..)
        .map(|n| dir.join(format!("screenshot-{n}.png")))
        .find(|p| !p.exists())
        .unwrap_or_else(|| dir.join("screenshot.png"));
    image.save(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

//! Renders the default scene once per shading mode — every object flat, then Gouraud, then Phong — into
//! `out/shading-<mode>.png`, on the GPU where there is one and on the CPU reference renderer otherwise.
//!
//! `cargo run --release --example shading_modes` (`-- --window`: the default scene in the interactive viewer, where
//! the inspector's "All flat", "All Gouraud" and "All Phong" switch every object's mode)

use glint::prelude::*;
use glint::scene::SceneFile;

fn main() -> anyhow::Result<()> {
    if std::env::args().any(|a| a == "--window") {
        return glint::view::view_file(None, (1280, 720), glint::render::BackendChoice::Auto);
    }
    let mut renderer = FrameRenderer::open(Backend::Auto)?;
    println!("rendering with {}", renderer.describe());
    std::fs::create_dir_all("out")?;
    for mode in ShadingMode::ALL {
        let mut scene = SceneFile::default_scene();
        scene.desc_mut().override_shading(mode);
        let (app, spawned) = scene_app(&scene)?;
        let image = renderer.render(app.world(), spawned.cameras[0])?;
        let path = format!("out/shading-{}.png", mode.name());
        image.save(&path)?;
        println!("{path}");
    }
    Ok(())
}

//! Renders the default scene once per shading mode — every object flat, then Gouraud, then Phong — into
//! `out/shading-<mode>.png`, on the GPU where there is one and on the CPU reference renderer otherwise.
//!
//! `cargo run --release --example shading_modes`

use glint::prelude::*;
use glint::scene::SceneFile;

fn main() -> anyhow::Result<()> {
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

//! The glTF side of the command line: `glint render model.gltf [--frames A..B --fps F]` and `glint inspect`.

use std::path::{Path, PathBuf};

use glint::{FrameRenderer, GltfViewOptions, gltf_app};
use glint_gltf::GltfScene;

use crate::frames::FrameRange;

/// True for a path the glTF importer reads (by extension).
pub fn is_gltf(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"))
}

/// What `glint render` was asked for a glTF file.
pub struct GltfRender<'a> {
    /// The file.
    pub path: &'a Path,
    /// Where to write: a PNG for one frame; for a frame range, a folder, or an animated .png or .gif.
    pub out: Option<PathBuf>,
    /// The frames to render; `None`: one frame at time 0.
    pub frames: Option<FrameRange>,
    /// Frames per second (scene time of frame n is n / fps).
    pub fps: f64,
    /// How the file is set up.
    pub view: GltfViewOptions,
    /// The renderer.
    pub renderer: &'a mut FrameRenderer,
}

/// Renders a glTF file: one PNG, or a frame range (numbered PNGs or one animated file, with a progress bar).
/// Prints each path written.
pub fn render(job: GltfRender) -> anyhow::Result<()> {
    anyhow::ensure!(
        job.fps.is_finite() && job.fps > 0.0,
        "--fps must be positive, not {}",
        job.fps
    );
    let scene = GltfScene::load(job.path)?;
    for w in scene.warnings() {
        tracing::info!("{}: {w}", job.path.display());
    }
    let (mut app, view) = gltf_app(&scene, &job.view)?;
    if view.framed {
        tracing::info!(
            "{}: no camera in the file: framing the scene's bounds",
            job.path.display()
        );
    }
    let stem = job
        .path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("model")
        .to_string();
    let Some(frames) = job.frames else {
        let out = job.out.unwrap_or_else(|| Path::new("out").join(format!("{stem}.png")));
        let image = job.renderer.render(app.world(), view.camera)?;
        glint::write_png(&image, &out)?;
        println!("{}", out.display());
        return Ok(());
    };
    let out = job.out.unwrap_or_else(|| Path::new("out").join(&stem));
    crate::frames::render_frames(&mut app, view.camera, job.renderer, (frames, job.fps), &out, &stem)
}

/// Prints what a file holds and what glint does not support in it; for a scene file (.ron), what error-bounded
/// detail chose for its analytic primitives.
pub fn inspect(path: &Path) -> anyhow::Result<()> {
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ron")) {
        let scene = glint::scene::SceneFile::load(path)?;
        let (mut app, _) = glint::scene_app(&scene)?;
        print!("{}", glint::detail_summary::detail_summary(app.world_mut()));
        return Ok(());
    }
    let scene = GltfScene::load(path)?;
    print!("{}", scene.inspect());
    Ok(())
}

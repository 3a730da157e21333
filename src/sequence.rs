//! Headless frame sequences: step an app's scene time frame by frame and write each camera image as a PNG.

use std::path::{Path, PathBuf};

use anyhow::Context;
use bevy_app::App;
use bevy_ecs::entity::Entity;
use glint_motion::{SceneTime, TimeStep};

use crate::FrameRenderer;

/// Renders `frames` frames at `fps` frames per second through `camera` into `dir/frame_0000.png`, … (the folder
/// is created). Scene time is set to `frame / fps` before each update, so the sequence is deterministic. Returns
/// the paths written.
pub fn render_sequence(
    app: &mut App,
    camera: Entity,
    renderer: &mut FrameRenderer,
    frames: u32,
    fps: f64,
    dir: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    anyhow::ensure!(
        fps.is_finite() && fps > 0.0,
        "frames per second must be positive, not {fps}"
    );
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    app.world_mut().resource_mut::<SceneTime>().set_step(TimeStep::Manual);
    let mut written = Vec::with_capacity(frames as usize);
    for frame in 0..frames {
        app.world_mut()
            .resource_mut::<SceneTime>()
            .set_elapsed(f64::from(frame) / fps);
        app.update();
        let image = renderer.render(app.world(), camera)?;
        let path = dir.join(format!("frame_{frame:04}.png"));
        image
            .save(&path)
            .with_context(|| format!("{}: cannot write", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

/// The examples' camera: 320×240, 0.8 rad vertical field of view, at `eye` looking at the origin with +Y up.
pub fn spawn_example_camera(app: &mut App, eye: glam::DVec3) -> anyhow::Result<Entity> {
    let camera = glint_scene::Camera::perspective(0.8, 0.1, 50.0, 320, 240)?;
    let pose = glint_scene::Transform::looking_at(eye, glam::DVec3::ZERO, glam::DVec3::Y)?;
    Ok(app.world_mut().spawn((camera, pose)).id())
}

/// Renders `frames` frames at `fps` into `out/<name>/` on the GPU if there is one (the CPU reference renderer
/// otherwise) and prints where they went: the end of every example program.
pub fn record_example(app: &mut App, camera: Entity, name: &str, frames: u32, fps: f64) -> anyhow::Result<()> {
    let mut renderer = FrameRenderer::open(crate::Backend::Auto)?;
    let dir = Path::new("out").join(name);
    let written = render_sequence(app, camera, &mut renderer, frames, fps, &dir)?;
    println!(
        "{} frames in {}/ ({})",
        written.len(),
        dir.display(),
        renderer.describe()
    );
    Ok(())
}

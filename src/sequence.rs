//! Headless frame sequences: step an app's scene time frame by frame and write each camera image as a PNG, or all of
//! them as one animated PNG or GIF.

use std::path::{Path, PathBuf};

use anyhow::Context;
use bevy_app::App;
use bevy_ecs::entity::Entity;
use glint_motion::{SceneTime, TimeStep};

use crate::FrameRenderer;

/// Renders the frames `range` at `fps` frames per second through `camera`, handing each to `sink` with its number:
/// scene time is set to `frame / fps` (manual stepping) before each update, so the sequence is deterministic.
pub fn for_each_frame(
    app: &mut App,
    camera: Entity,
    renderer: &mut FrameRenderer,
    (range, fps): (std::ops::Range<u32>, f64),
    mut sink: impl FnMut(u32, &image::RgbaImage) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    anyhow::ensure!(
        fps.is_finite() && fps > 0.0,
        "frames per second must be positive, not {fps}"
    );
    app.world_mut().resource_mut::<SceneTime>().set_step(TimeStep::Manual);
    for frame in range {
        app.world_mut()
            .resource_mut::<SceneTime>()
            .set_elapsed(f64::from(frame) / fps);
        app.update();
        let image = renderer.render(app.world(), camera)?;
        sink(frame, &image)?;
    }
    Ok(())
}

/// Renders `frames` frames at `fps` frames per second through `camera` into `dir/frame_0000.png`, … (the folder
/// is created). Returns the paths written.
pub fn render_sequence(
    app: &mut App,
    camera: Entity,
    renderer: &mut FrameRenderer,
    frames: u32,
    fps: f64,
    dir: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    let mut written = Vec::with_capacity(frames as usize);
    for_each_frame(app, camera, renderer, (0..frames, fps), |frame, image| {
        let path = dir.join(format!("frame_{frame:04}.png"));
        crate::write_png(image, &path)?;
        written.push(path);
        Ok(())
    })?;
    Ok(written)
}

/// Renders `frames` frames at `fps` through `camera` into one animated PNG or GIF at `path` (by its extension).
pub fn render_animation(
    app: &mut App,
    camera: Entity,
    renderer: &mut FrameRenderer,
    (frames, fps): (u32, f64),
    path: &Path,
) -> anyhow::Result<PathBuf> {
    let cam = app
        .world()
        .get::<glint_scene::Camera>(camera)
        .context("the entity is not a camera")?;
    let mut writer = crate::AnimationWriter::create(path, cam.width(), cam.height(), frames, fps)?;
    for_each_frame(app, camera, renderer, (0..frames, fps), |_, image| writer.push(image))?;
    writer.finish()
}

/// The examples' camera: 320×240, 0.8 rad vertical field of view, at `eye` looking at the origin with +Y up.
pub fn spawn_example_camera(app: &mut App, eye: glam::DVec3) -> anyhow::Result<Entity> {
    let camera = glint_scene::Camera::perspective(0.8, 0.1, 50.0, 320, 240)?;
    let pose = glint_scene::Transform::looking_at(eye, glam::DVec3::ZERO, glam::DVec3::Y)?;
    Ok(app.world_mut().spawn((camera, pose)).id())
}

/// Renders `frames` frames at `fps` on the GPU if there is one (the CPU reference renderer otherwise) and prints
/// where they went: the end of every example program. They go into `out/<name>/` as numbered PNGs, or, when the
/// program was run with `--out FILE.png` or `--out FILE.gif`, into that one animated file; `--frames N` renders the
/// first N frames only; `--window` opens the scene in the interactive viewer instead (writing nothing).
pub fn record_example(app: &mut App, camera: Entity, name: &str, frames: u32, fps: f64) -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--window") {
        let app = std::mem::take(app);
        let title = format!("glint — {name}");
        return crate::view::run_in_viewer(app, title, (1280, 720), glint_render::BackendChoice::Auto);
    }
    let mut renderer = FrameRenderer::open(crate::Backend::Auto)?;
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1));
    let frames = match value("--frames") {
        Some(n) => n
            .parse::<u32>()
            .ok()
            .filter(|&n| n > 0)
            .with_context(|| format!("--frames {n}: expected a frame count above 0"))?
            .min(frames),
        None => frames,
    };
    let out = value("--out");
    if let Some(out) = out {
        let path = render_animation(app, camera, &mut renderer, (frames, fps), Path::new(out))?;
        println!("{frames} frames in {} ({})", path.display(), renderer.describe());
        return Ok(());
    }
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

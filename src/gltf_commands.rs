//! The glTF side of the command line: `glint render model.gltf [--frames A..B --fps F]` and `glint inspect`.

use std::path::{Path, PathBuf};

use anyhow::Context;
use glint::{FrameRenderer, GltfViewOptions, gltf_app};
use glint_gltf::GltfScene;
use glint_motion::SceneTime;
use indicatif::{ProgressBar, ProgressStyle};

/// A half-open range of frame numbers, `A..B` (frames A to B − 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameRange {
    /// The first frame.
    pub start: u32,
    /// One past the last frame.
    pub end: u32,
}

/// Parses `A..B` with A < B.
pub fn parse_frames(text: &str) -> Result<FrameRange, String> {
    let (a, b) = text.split_once("..").ok_or("expected START..END, e.g. 0..120")?;
    let number = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|e| format!("{s:?} is not a frame number: {e}"))
    };
    let (start, end) = (number(a)?, number(b)?);
    if start >= end {
        return Err(format!(
            "{start}..{end} is empty: the end is not counted, so it must be above the start"
        ));
    }
    Ok(FrameRange { start, end })
}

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
    /// Where to write: a PNG for one frame, a folder for a frame range.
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

/// Renders a glTF file: one PNG, or a numbered PNG per frame with a progress bar. Prints each path written.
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
        crate::cli::write_png(&image, &out)?;
        println!("{}", out.display());
        return Ok(());
    };
    let dir = job.out.unwrap_or_else(|| Path::new("out").join(&stem));
    std::fs::create_dir_all(&dir).with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    let bar = ProgressBar::new(u64::from(frames.end - frames.start));
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} frames, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_message(format!("rendering {stem}"));
    for frame in frames.start..frames.end {
        app.world_mut()
            .resource_mut::<SceneTime>()
            .set_elapsed(f64::from(frame) / job.fps);
        app.update();
        let image = job.renderer.render(app.world(), view.camera)?;
        let path = dir.join(format!("frame_{frame:04}.png"));
        crate::cli::write_png(&image, &path)?;
        bar.suspend(|| println!("{}", path.display()));
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(())
}

/// Prints what a file holds and what glint does not support in it.
pub fn inspect(path: &Path) -> anyhow::Result<()> {
    let scene = GltfScene::load(path)?;
    print!("{}", scene.inspect());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_ranges_are_half_open_and_never_empty() {
        assert_eq!(parse_frames("0..120"), Ok(FrameRange { start: 0, end: 120 }));
        assert!(parse_frames("5..5").is_err());
        assert!(parse_frames("9..2").is_err());
        assert!(parse_frames("0-10").is_err());
        assert!(parse_frames("a..3").is_err());
    }
}

//! `--frames A..B`: a frame range rendered to numbered PNGs in a folder, or to one animated PNG or GIF, for scene
//! files and glTF models alike.

use std::path::Path;

use anyhow::Context;
use bevy_app::App;
use bevy_ecs::entity::Entity;
use glint::{AnimationFormat, AnimationWriter, FrameRenderer};
use glint_scene::Camera;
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

/// Renders `frames` through `camera`, scene time `frame / fps` for each, into `out`: one animated file where `out`
/// ends in `.png` or `.gif`, else the folder `out` of `frame_NNNN.png`s. Shows a progress bar; prints each path
/// written.
pub fn render_frames(
    app: &mut App,
    camera: Entity,
    renderer: &mut FrameRenderer,
    (frames, fps): (FrameRange, f64),
    out: &Path,
    label: &str,
) -> anyhow::Result<()> {
    let count = frames.end - frames.start;
    let mut animation = match AnimationFormat::for_path(out) {
        Some(_) => {
            let cam = app.world().get::<Camera>(camera).context("the camera is gone")?;
            Some(AnimationWriter::create(out, cam.width(), cam.height(), count, fps)?)
        }
        None => {
            std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create the folder", out.display()))?;
            None
        }
    };
    let bar = ProgressBar::new(u64::from(count));
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} frames, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_message(format!("rendering {label}"));
    glint::for_each_frame(
        app,
        camera,
        renderer,
        (frames.start..frames.end, fps),
        |frame, image| {
            match animation.as_mut() {
                Some(writer) => writer.push(image)?,
                None => {
                    let path = out.join(format!("frame_{frame:04}.png"));
                    glint::write_png(image, &path)?;
                    bar.suspend(|| println!("{}", path.display()));
                }
            }
            bar.inc(1);
            Ok(())
        },
    )?;
    bar.finish_and_clear();
    if let Some(writer) = animation {
        println!("{}", writer.finish()?.display());
    }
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

//! Animated output a user can share: a frame sequence written as one animated PNG (APNG) or animated GIF, frame by
//! frame as it is rendered (nothing but the file being written is kept in memory), through a temporary file renamed
//! into place when the last frame is in, so a failure leaves any earlier file untouched.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use anyhow::Context;
use image::RgbaImage;

/// Which animated format a path asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnimationFormat {
    /// Animated PNG (`.png`): lossless, full RGBA, every viewer shows at least its first frame.
    Apng,
    /// Animated GIF (`.gif`): 256 colours a frame (quantised by `image`'s encoder), delays in 1/100 s.
    Gif,
}

impl AnimationFormat {
    /// The format for `path`'s extension (`.png`, `.apng`, `.gif`, any case), `None` for anything else.
    pub fn for_path(path: &Path) -> Option<Self> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "png" | "apng" => Some(Self::Apng),
            "gif" => Some(Self::Gif),
            _ => None,
        }
    }
}

enum Encoder {
    Apng(png::Writer<BufWriter<File>>),
    Gif(image::codecs::gif::GifEncoder<BufWriter<File>>),
}

/// An animation being written: `push` each frame in order, then `finish`.
pub struct AnimationWriter {
    /// `None` once finished.
    encoder: Option<Encoder>,
    path: PathBuf,
    partial: PathBuf,
    size: (u32, u32),
    frames: u32,
    pushed: u32,
    /// Each frame's delay, milliseconds (GIF rounds it to 1/100 s).
    delay_ms: u32,
}

impl AnimationWriter {
    /// Starts `path` as an animation of `frames` frames of `width`×`height` pixels shown at `fps`, looping forever.
    pub fn create(path: &Path, width: u32, height: u32, frames: u32, fps: f64) -> anyhow::Result<Self> {
        let format = AnimationFormat::for_path(path)
            .with_context(|| format!("{}: an animation is written as .png (APNG) or .gif", path.display()))?;
        anyhow::ensure!(frames > 0, "{}: an animation needs at least one frame", path.display());
        anyhow::ensure!(
            fps.is_finite() && fps > 0.0,
            "frames per second must be positive, not {fps}"
        );
        crate::output::create_parent_folder(path)?;
        let partial = path.with_extension("partial");
        let file = File::create(&partial).with_context(|| format!("{}: cannot write", partial.display()))?;
        let delay_ms = ((1000.0 / fps).round() as u32).clamp(1, u32::from(u16::MAX));
        let out = BufWriter::new(file);
        let encoder = match format {
            AnimationFormat::Apng => {
                let mut encoder = png::Encoder::new(out, width, height);
                encoder.set_color(png::ColorType::Rgba);
                encoder.set_depth(png::BitDepth::Eight);
                encoder.set_animated(frames, 0)?;
                encoder.set_frame_delay(delay_ms as u16, 1000)?;
                Encoder::Apng(encoder.write_header()?)
            }
            AnimationFormat::Gif => {
                let mut encoder = image::codecs::gif::GifEncoder::new(out);
                encoder.set_repeat(image::codecs::gif::Repeat::Infinite)?;
                Encoder::Gif(encoder)
            }
        };
        Ok(Self {
            encoder: Some(encoder),
            path: path.to_path_buf(),
            partial,
            size: (width, height),
            frames,
            pushed: 0,
            delay_ms,
        })
    }

    /// Appends the next frame, which must have the animation's size.
    pub fn push(&mut self, frame: &RgbaImage) -> anyhow::Result<()> {
        anyhow::ensure!(
            frame.dimensions() == self.size && self.pushed < self.frames,
            "{}: frame {} is {}×{}, the animation {}×{} of {} frames",
            self.path.display(),
            self.pushed,
            frame.width(),
            frame.height(),
            self.size.0,
            self.size.1,
            self.frames
        );
        let written = match self.encoder.as_mut().expect("only finish takes the encoder") {
            Encoder::Apng(writer) => writer.write_image_data(frame.as_raw()).map_err(anyhow::Error::from),
            Encoder::Gif(encoder) => {
                let delay = image::Delay::from_numer_denom_ms(self.delay_ms, 1);
                let frame = image::Frame::from_parts(frame.clone(), 0, 0, delay);
                encoder.encode_frame(frame).map_err(anyhow::Error::from)
            }
        };
        written.with_context(|| format!("{}: cannot write frame {}", self.partial.display(), self.pushed))?;
        self.pushed += 1;
        Ok(())
    }

    /// Ends the file after the last frame and renames it into place; fails if fewer frames came than announced.
    pub fn finish(mut self) -> anyhow::Result<PathBuf> {
        anyhow::ensure!(
            self.pushed == self.frames,
            "{}: {} of {} frames were written",
            self.path.display(),
            self.pushed,
            self.frames
        );
        match self.encoder.take().expect("only finish takes the encoder") {
            Encoder::Apng(writer) => writer.finish()?,
            // The GIF trailer is written when the encoder drops.
            Encoder::Gif(encoder) => drop(encoder),
        }
        std::fs::rename(&self.partial, &self.path).with_context(|| format!("{}: cannot write", self.path.display()))?;
        Ok(self.path.clone())
    }
}

impl Drop for AnimationWriter {
    /// An animation abandoned before `finish` leaves no partial file behind.
    fn drop(&mut self) {
        if self.encoder.take().is_some() {
            let _ = std::fs::remove_file(&self.partial);
        }
    }
}

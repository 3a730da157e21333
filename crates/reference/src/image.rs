//! The reference renderer's output: linear colours plus, per pixel, which object and triangle won.

use glam::DVec4;
use glint_scene::OutputEncoding;
use image::{Rgba, RgbaImage};

/// A rendered reference image. Pixel (x, y) is column x, row y, row 0 at the top; every per-pixel vector is
/// row-major, top row first, `width · height` long, indexed `y · width + x`.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceImage {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Final colour per pixel, RGBA in the output's linear space, each channel clamped to [0, 1]; uncovered
    /// pixels hold the background as given (unclamped).
    pub colour: Vec<DVec4>,
    /// Depth per pixel: NDC z in [0, 1) (0 at the near plane) of the winning fragment, 1 where uncovered.
    pub depth: Vec<f64>,
    /// The winning object per pixel: its index in the camera's `ModelViews`, `None` where uncovered.
    pub object: Vec<Option<u32>>,
    /// The winning triangle per pixel: its index within its mesh (`Mesh::triangles` order); `u32::MAX` where
    /// uncovered.
    pub triangle: Vec<u32>,
    /// How [`Self::to_rgba8`] encodes RGB.
    pub encoding: OutputEncoding,
    /// The clear colour, RGBA in the output's linear space.
    pub background: DVec4,
}

/// Bytes a reference image takes per pixel: its f64 colour, depth, object and triangle, and the 8-bit image made
/// from it.
pub const BYTES_PER_PIXEL: u64 = (size_of::<DVec4>() + size_of::<f64>() + size_of::<Option<u32>>() + 4 + 4) as u64;

/// The most memory a reference image may take, bytes (2 GiB: about 6,200×6,200 pixels); `render` refuses larger
/// images with [`crate::ReferenceError::ImageTooLarge`] before allocating anything.
pub const MAX_REFERENCE_IMAGE_BYTES: u64 = 2 << 30;

/// Checks a `width`×`height` image against [`MAX_REFERENCE_IMAGE_BYTES`].
pub fn check_image_size(width: u32, height: u32) -> Result<(), crate::ReferenceError> {
    let bytes = u64::from(width) * u64::from(height) * BYTES_PER_PIXEL;
    if bytes > MAX_REFERENCE_IMAGE_BYTES {
        return Err(crate::ReferenceError::ImageTooLarge {
            width,
            height,
            bytes,
            budget: MAX_REFERENCE_IMAGE_BYTES,
        });
    }
    Ok(())
}

impl ReferenceImage {
    /// An image of `width`×`height` pixels with nothing drawn: background colour, depth 1, no object.
    pub fn cleared(width: u32, height: u32, encoding: OutputEncoding, background: DVec4) -> Self {
        let n = width as usize * height as usize;
        Self {
            width,
            height,
            colour: vec![background; n],
            depth: vec![1.0; n],
            object: vec![None; n],
            triangle: vec![u32::MAX; n],
            encoding,
            background,
        }
    }

    /// The index of pixel (x, y) in the per-pixel vectors, or `None` outside the image.
    pub fn index(&self, x: u32, y: u32) -> Option<usize> {
        (x < self.width && y < self.height).then(|| y as usize * self.width as usize + x as usize)
    }

    /// True where some object's fragment won pixel (x, y); false where uncovered or outside the image.
    pub fn covered(&self, x: u32, y: u32) -> bool {
        self.index(x, y).is_some_and(|i| self.object[i].is_some())
    }

    /// Number of covered pixels.
    pub fn covered_count(&self) -> usize {
        self.object.iter().filter(|o| o.is_some()).count()
    }

    /// The 8-bit image a unorm render target would hold: RGB through `encoding.to_u8` (clamped, encoded,
    /// rounded), alpha `round(clamp(a, 0, 1) · 255)`; uncovered pixels are the background, encoded the same way.
    pub fn to_rgba8(&self) -> RgbaImage {
        let mut out = RgbaImage::new(self.width, self.height);
        for (i, pixel) in out.pixels_mut().enumerate() {
            let c = if self.object[i].is_some() {
                self.colour[i]
            } else {
                self.background
            };
            *pixel = encode_rgba8(self.encoding, c);
        }
        out
    }
}

/// One linear RGBA colour as an 8-bit pixel: RGB encoded by `encoding`, alpha clamped and rounded (NaN → 0).
pub fn encode_rgba8(encoding: OutputEncoding, c: DVec4) -> Rgba<u8> {
    let alpha = if c.w.is_nan() { 0.0 } else { c.w.clamp(0.0, 1.0) };
    Rgba([
        encoding.to_u8(c.x),
        encoding.to_u8(c.y),
        encoding.to_u8(c.z),
        (alpha * 255.0).round() as u8,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_image_over_the_budget_is_refused_naming_its_size_and_the_budget() {
        assert!(check_image_size(4096, 4096).is_ok());
        let error = check_image_size(16384, 16384).unwrap_err().to_string();
        let bytes = 16384u64 * 16384 * BYTES_PER_PIXEL;
        for part in [
            "16384×16384".to_string(),
            bytes.to_string(),
            MAX_REFERENCE_IMAGE_BYTES.to_string(),
        ] {
            assert!(error.contains(&part), "'{part}' is missing from: {error}");
        }
    }

    #[test]
    fn uncovered_pixels_encode_the_background_and_covered_ones_their_colour() {
        let background = DVec4::new(0.5, 2.0, -1.0, 0.25);
        let mut image = ReferenceImage::cleared(2, 1, OutputEncoding::Srgb, background);
        image.colour[1] = DVec4::new(0.0, 0.215_860_5, 1.0, 1.0);
        image.object[1] = Some(0);
        image.triangle[1] = 7;
        let rgba = image.to_rgba8();
        assert_eq!(rgba.get_pixel(0, 0).0, [188, 255, 0, 64]);
        assert_eq!(rgba.get_pixel(1, 0).0, [0, 128, 255, 255]);
        assert!(!image.covered(0, 0));
        assert!(image.covered(1, 0));
        assert!(!image.covered(2, 0), "outside the image");
        assert_eq!(image.covered_count(), 1);
    }
}

//! Pixel masks that select where two renderings are compared: covered pixels, eroded away from silhouettes,
//! object boundaries or triangle edges, where GPU and reference legitimately disagree by a pixel.

use crate::{ReferenceError, ReferenceImage};

/// A set of pixels of a `width`×`height` image: one flag per pixel, row-major, top row first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mask {
    bits: Vec<bool>,
    width: u32,
    height: u32,
}

/// Keeps pixel i where `labels[i]` is `Some` and every pixel within Chebyshev distance `radius` is inside the
/// image and has the same label.
fn uniform_neighbourhoods<L: PartialEq>(width: u32, height: u32, radius: u32, labels: &[Option<L>]) -> Vec<bool> {
    let (w, h, r) = (width as usize, height as usize, radius as usize);
    let mut bits = vec![false; w * h];
    for y in r..h.saturating_sub(r) {
        for x in r..w.saturating_sub(r) {
            let Some(centre) = &labels[y * w + x] else {
                continue;
            };
            bits[y * w + x] =
                (y - r..=y + r).all(|ny| (x - r..=x + r).all(|nx| labels[ny * w + nx].as_ref() == Some(centre)));
        }
    }
    bits
}

impl Mask {
    /// A mask from one flag per pixel (row-major, top row first); an error unless `bits` has `width · height`
    /// entries.
    pub fn new(width: u32, height: u32, bits: Vec<bool>) -> Result<Self, ReferenceError> {
        if bits.len() != width as usize * height as usize {
            return Err(ReferenceError::MaskLength {
                width,
                height,
                found: bits.len(),
            });
        }
        Ok(Self { bits, width, height })
    }

    /// Every pixel of a `width`×`height` image.
    pub fn all(width: u32, height: u32) -> Self {
        Self {
            bits: vec![true; width as usize * height as usize],
            width,
            height,
        }
    }

    /// The pixels some object covers in `image`.
    pub fn covered(image: &ReferenceImage) -> Self {
        Self {
            bits: image.object.iter().map(Option::is_some).collect(),
            width: image.width,
            height: image.height,
        }
    }

    /// This mask without the pixels within Chebyshev distance `radius` (pixels) of a pixel outside it or of the
    /// image border; `radius` 0 keeps it as is.
    pub fn eroded(&self, radius: u32) -> Self {
        let labels: Vec<Option<()>> = self.bits.iter().map(|&b| b.then_some(())).collect();
        Self {
            bits: uniform_neighbourhoods(self.width, self.height, radius, &labels),
            width: self.width,
            height: self.height,
        }
    }

    /// The covered pixels of `image` whose whole neighbourhood of Chebyshev `radius` lies in the image and is
    /// covered by the same object: silhouettes and object-object boundaries eroded.
    pub fn object_interiors(image: &ReferenceImage, radius: u32) -> Self {
        Self {
            bits: uniform_neighbourhoods(image.width, image.height, radius, &image.object),
            width: image.width,
            height: image.height,
        }
    }

    /// The covered pixels of `image` whose whole neighbourhood of Chebyshev `radius` lies in the image and is
    /// covered by the same triangle of the same object (for flat shading, where GPU and reference may give a pixel
    /// on a shared edge to different triangles).
    pub fn triangle_interiors(image: &ReferenceImage, radius: u32) -> Self {
        let labels: Vec<Option<(u32, u32)>> = image
            .object
            .iter()
            .zip(&image.triangle)
            .map(|(o, &t)| o.map(|o| (o, t)))
            .collect();
        Self {
            bits: uniform_neighbourhoods(image.width, image.height, radius, &labels),
            width: image.width,
            height: image.height,
        }
    }

    /// Width, pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height, pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Whether pixel (x, y) is in the mask (false outside the image).
    pub fn contains(&self, x: u32, y: u32) -> bool {
        x < self.width && y < self.height && self.bits[y as usize * self.width as usize + x as usize]
    }

    /// One flag per pixel, row-major, top row first.
    pub fn bits(&self) -> &[bool] {
        &self.bits
    }

    /// Number of pixels in the mask.
    pub fn count(&self) -> usize {
        self.bits.iter().filter(|&&b| b).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;
    use glint_scene::OutputEncoding;

    /// Row strings: '.' uncovered, a digit d covered by object d, triangle 0; a letter covered by object 0,
    /// triangle (letter − 'a').
    fn image(rows: &[&str]) -> ReferenceImage {
        let (w, h) = (rows[0].len() as u32, rows.len() as u32);
        let mut img = ReferenceImage::cleared(w, h, OutputEncoding::Classic, DVec4::ZERO);
        for (y, row) in rows.iter().enumerate() {
            for (x, ch) in row.chars().enumerate() {
                let i = y * w as usize + x;
                match ch {
                    '0'..='9' => (img.object[i], img.triangle[i]) = (Some(ch as u32 - '0' as u32), 0),
                    'a'..='z' => (img.object[i], img.triangle[i]) = (Some(0), ch as u32 - 'a' as u32),
                    _ => {}
                }
            }
        }
        img
    }

    fn pattern(mask: &Mask) -> Vec<String> {
        (0..mask.height())
            .map(|y| {
                (0..mask.width())
                    .map(|x| if mask.contains(x, y) { '#' } else { '.' })
                    .collect()
            })
            .collect()
    }

    fn rows(rows: &[&str]) -> Vec<String> {
        rows.iter().map(|r| r.to_string()).collect()
    }

    #[test]
    fn erosion_removes_exactly_the_ring_next_to_uncovered_pixels_and_the_border() {
        let img = image(&["0000000", "0000000", "0000000", "0000.00", "0000000"]);
        let covered = Mask::covered(&img);
        assert_eq!(covered.count(), 34);
        assert_eq!(covered.eroded(0), covered);
        let eroded = covered.eroded(1);
        assert_eq!(
            pattern(&eroded),
            rows(&[".......", ".#####.", ".##....", ".##....", "......."])
        );
        assert_eq!(eroded.count(), 9);
        assert_eq!(
            covered.eroded(2).count(),
            0,
            "every radius-2 neighbourhood reaches the hole"
        );
        assert_eq!(Mask::all(7, 5).eroded(2).count(), 3, "only the border ring goes");
    }

    #[test]
    fn object_interiors_erode_boundaries_between_objects() {
        let img = image(&["0000111", "0000111", "0000111"]);
        assert_eq!(
            pattern(&Mask::object_interiors(&img, 1)),
            rows(&[".......", ".##..#.", "......."])
        );
        assert_eq!(Mask::object_interiors(&img, 0), Mask::covered(&img));
    }

    #[test]
    fn triangle_interiors_also_erode_edges_between_triangles_of_one_object() {
        let img = image(&["aaabbbb", "aaabbbb", "aaabbbb"]);
        assert_eq!(
            pattern(&Mask::triangle_interiors(&img, 1)),
            rows(&[".......", ".#..##.", "......."])
        );
        assert_eq!(
            pattern(&Mask::object_interiors(&img, 1)),
            rows(&[".......", ".#####.", "......."])
        );
    }

    #[test]
    fn mask_of_the_wrong_length_is_rejected() {
        assert!(Mask::new(3, 2, vec![true; 5]).is_err());
        let m = Mask::new(3, 2, vec![true, false, true, false, false, true]).unwrap();
        assert_eq!(m.count(), 3);
        assert!(m.contains(2, 1) && !m.contains(1, 1) && !m.contains(3, 0));
    }
}

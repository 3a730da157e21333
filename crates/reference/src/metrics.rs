//! Differences between two 8-bit images, in 1/255 units: per pixel the largest absolute difference over the R, G
//! and B channels (alpha is ignored), summarised over the pixels of a [`Mask`].

use std::fmt;

use image::{Rgba, RgbaImage};

use crate::{Mask, ReferenceError};

/// Summary of per-pixel differences over a mask, in 1/255 units (differences of 8-bit values).
#[derive(Debug, Clone, PartialEq)]
pub struct DiffStats {
    /// Number of pixels compared (those in the mask).
    pub pixels: usize,
    /// Largest difference; 0 for an empty mask.
    pub max: f64,
    /// Mean difference; 0 for an empty mask.
    pub mean: f64,
    /// 99th percentile (nearest rank: at least 99 % of pixels differ by no more); 0 for an empty mask.
    pub p99: f64,
    sorted: Vec<f64>,
}

impl DiffStats {
    fn from_diffs(mut diffs: Vec<f64>) -> Self {
        diffs.sort_by(f64::total_cmp);
        let pixels = diffs.len();
        let mean = if pixels == 0 {
            0.0
        } else {
            diffs.iter().sum::<f64>() / pixels as f64
        };
        let mut stats = Self {
            pixels,
            max: diffs.last().copied().unwrap_or(0.0),
            mean,
            p99: 0.0,
            sorted: diffs,
        };
        stats.p99 = stats.percentile(0.99);
        stats
    }

    /// The nearest-rank percentile: the smallest difference that at least `fraction` (in [0, 1]) of the pixels
    /// do not exceed; 0 for an empty mask.
    pub fn percentile(&self, fraction: f64) -> f64 {
        let n = self.sorted.len();
        if n == 0 {
            return 0.0;
        }
        let rank = (fraction.clamp(0.0, 1.0) * n as f64).ceil() as usize;
        self.sorted[rank.clamp(1, n) - 1]
    }

    /// The fraction of compared pixels whose difference exceeds `threshold` (1/255 units); 0 for an empty mask.
    pub fn share_over(&self, threshold: f64) -> f64 {
        if self.pixels == 0 {
            return 0.0;
        }
        let within = self.sorted.partition_point(|&d| d <= threshold);
        (self.pixels - within) as f64 / self.pixels as f64
    }

    /// The fraction of compared pixels whose difference is at most `threshold` (1/255 units); 0 for an empty
    /// mask.
    pub fn share_within(&self, threshold: f64) -> f64 {
        if self.pixels == 0 {
            return 0.0;
        }
        self.sorted.partition_point(|&d| d <= threshold) as f64 / self.pixels as f64
    }

    /// The root mean square of the compared pixels' differences (1/255 units); 0 for an empty mask.
    pub fn rmse(&self) -> f64 {
        if self.pixels == 0 {
            return 0.0;
        }
        (self.sorted.iter().map(|d| d * d).sum::<f64>() / self.pixels as f64).sqrt()
    }

    /// Every compared pixel's difference, ascending.
    pub fn sorted_diffs(&self) -> &[f64] {
        &self.sorted
    }
}

impl fmt::Display for DiffStats {
    /// One line: `N px: max M/255, mean m/255, p99 P/255, S% over 1/255`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} px: max {}/255, mean {:.3}/255, p99 {}/255, {:.2}% over 1/255",
            self.pixels,
            self.max,
            self.mean,
            self.p99,
            100.0 * self.share_over(1.0)
        )
    }
}

/// The difference of two pixels: the largest |a − b| over R, G and B, in 1/255 units.
pub fn pixel_difference(a: &Rgba<u8>, b: &Rgba<u8>) -> f64 {
    (0..3).map(|c| a.0[c].abs_diff(b.0[c])).max().map_or(0.0, f64::from)
}

/// Compares `a` and `b` over the pixels of `mask`; an error unless all three have the same size.
pub fn compare(a: &RgbaImage, b: &RgbaImage, mask: &Mask) -> Result<DiffStats, ReferenceError> {
    for (found_width, found_height) in [b.dimensions(), (mask.width(), mask.height())] {
        if (found_width, found_height) != a.dimensions() {
            return Err(ReferenceError::SizeMismatch {
                expected_width: a.width(),
                expected_height: a.height(),
                found_width,
                found_height,
            });
        }
    }
    let diffs = a
        .pixels()
        .zip(b.pixels())
        .zip(mask.bits())
        .filter(|(_, in_mask)| **in_mask)
        .map(|((pa, pb), _)| pixel_difference(pa, pb))
        .collect();
    Ok(DiffStats::from_diffs(diffs))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 100×1 pair whose pixel i differs by i in one channel (rotating R, G, B) and by less in the others.
    fn ramp_pair() -> (RgbaImage, RgbaImage) {
        let a = RgbaImage::from_pixel(100, 1, Rgba([100, 100, 100, 255]));
        let b = RgbaImage::from_fn(100, 1, |x, _| {
            let d = x as u8;
            let mut p = [100 - d / 2, 100 + d / 3, 100, 0];
            p[x as usize % 3] = if x % 2 == 0 { 100 + d } else { 100 - d };
            Rgba(p)
        });
        (a, b)
    }

    #[test]
    fn ramp_of_differences_gives_exact_max_mean_percentile_and_shares() {
        let (a, b) = ramp_pair();
        let stats = compare(&a, &b, &Mask::all(100, 1)).unwrap();
        assert_eq!(stats.pixels, 100);
        assert_eq!(stats.max, 99.0);
        assert_eq!(stats.mean, 49.5);
        assert_eq!(stats.p99, 98.0, "the 99th of 100 sorted values 0..=99");
        assert_eq!(stats.percentile(0.5), 49.0);
        assert_eq!(stats.percentile(0.0), 0.0);
        assert_eq!(stats.share_over(1.0), 0.98);
        assert_eq!(stats.share_within(1.0), 0.02);
        assert_eq!(stats.share_over(99.0), 0.0);
        // √(Σ i² / 100) for i in 0..100 = √3283.5
        assert!((stats.rmse() - 3283.5f64.sqrt()).abs() < 1e-12);
        assert_eq!(
            stats.to_string(),
            "100 px: max 99/255, mean 49.500/255, p99 98/255, 98.00% over 1/255"
        );
    }

    #[test]
    fn only_masked_pixels_are_compared() {
        let (a, b) = ramp_pair();
        let bits = (0..100).map(|x| x < 10).collect();
        let stats = compare(&a, &b, &Mask::new(100, 1, bits).unwrap()).unwrap();
        assert_eq!((stats.pixels, stats.max, stats.mean), (10, 9.0, 4.5));
        assert_eq!(
            stats.sorted_diffs(),
            &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
        );
        let empty = compare(&a, &b, &Mask::new(100, 1, vec![false; 100]).unwrap()).unwrap();
        assert_eq!((empty.pixels, empty.max, empty.mean, empty.p99), (0, 0.0, 0.0, 0.0));
        assert_eq!(empty.share_over(0.0), 0.0);
    }

    #[test]
    fn alpha_is_ignored_and_identical_images_differ_by_zero() {
        let a = RgbaImage::from_pixel(4, 4, Rgba([10, 20, 30, 0]));
        let b = RgbaImage::from_pixel(4, 4, Rgba([10, 20, 30, 255]));
        let stats = compare(&a, &b, &Mask::all(4, 4)).unwrap();
        assert_eq!(
            (stats.max, stats.share_over(0.0), stats.share_within(0.0)),
            (0.0, 0.0, 1.0)
        );
    }

    #[test]
    fn images_or_mask_of_different_sizes_are_an_error() {
        let a = RgbaImage::new(4, 4);
        assert!(matches!(
            compare(&a, &RgbaImage::new(4, 3), &Mask::all(4, 4)),
            Err(ReferenceError::SizeMismatch { found_height: 3, .. })
        ));
        assert!(compare(&a, &a, &Mask::all(3, 4)).is_err());
    }
}

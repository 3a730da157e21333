//! Model error: a GPU image against the exact reference (`glint_reference::render_exact`), by the metric of
//! `glint report`: per pixel the largest RGB difference, 1/255 units, over the pixels both cover, one pixel away
//! from the exact silhouette.

use glint_reference::{DiffStats, Mask, ReferenceError, ReferenceImage, compare};
use image::RgbaImage;

/// What one GPU image's comparison with the exact reference measured.
#[derive(Debug, Clone)]
pub struct ModelError {
    /// Differences over the compared pixels, 1/255 units.
    pub stats: DiffStats,
    /// Pixels of the exact interior (one pixel away from its silhouette) the GPU image leaves uncovered: the
    /// mesh's polygonal silhouette lies inside the true one there.
    pub missed: usize,
    /// Pixels of the exact interior.
    pub interior: usize,
}

/// Compares `gpu` with the exact reference `exact` (same camera) over the pixels of the exact surface's interior,
/// one pixel away from its silhouette, that the GPU image covers (not the background colour `background`, 8-bit
/// RGB; the scenes measured have an ambient term, so a lit pixel is never exactly the background).
pub fn model_error(gpu: &RgbaImage, exact: &ReferenceImage, background: [u8; 3]) -> Result<ModelError, ReferenceError> {
    let interior = Mask::object_interiors(exact, 1);
    let both: Vec<bool> = interior
        .bits()
        .iter()
        .zip(gpu.pixels())
        .map(|(inside, p)| *inside && p.0[..3] != background)
        .collect();
    let covered = both.iter().filter(|b| **b).count();
    let mask = Mask::new(interior.width(), interior.height(), both)?;
    let stats = compare(gpu, &exact.to_rgba8(), &mask)?;
    Ok(ModelError {
        stats,
        missed: interior.count() - covered,
        interior: interior.count(),
    })
}

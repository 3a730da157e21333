//! glint_reference: a CPU rasteriser in f64 that produces what the GPU renderer produces, up to rounding, and the
//! image-difference metrics that compare the two; and the exact references ([`render_exact`]): analytic surfaces
//! ray cast per pixel, the truth every tessellation and shading mode approximates.
//!
//! Conventions shared with `glint_render`: wgpu clip space (y up, depth 0..1), near/far clipping in clip space,
//! counter-clockwise front faces in NDC (clockwise for mirroring model-views), top-left coverage at pixel centres,
//! a less-than depth test against 1.0, perspective-correct attributes, and the light model `glint_scene::shade`.

mod clip;
mod error;
mod exact;
pub mod image;
mod mask;
mod metrics;
mod plugin;
mod raster;
mod render;
mod shading;

#[cfg(test)]
mod fixture;

pub use error::ReferenceError;
pub use exact::{ExactHits, ExactSurface, SurfaceHit, exact_hits, render_exact};
pub use image::{ReferenceImage, encode_rgba8};
pub use mask::Mask;
pub use metrics::{DiffStats, compare, pixel_difference};
pub use plugin::{ReferenceFrame, ReferencePlugin, render_reference_frames};
pub use render::render;

/// The types most programs need, for `use glint_reference::prelude::*`.
pub mod prelude {
    pub use crate::{DiffStats, ExactSurface, Mask, ReferenceError, ReferenceImage, compare, render, render_exact};
}

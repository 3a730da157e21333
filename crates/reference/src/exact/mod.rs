//! Exact references: every pixel's ray cast against the analytic surface a mesh approximates, in f64, with the
//! exact eye-space position and normal at the hit, lit by `glint_scene::shade`.
//!
//! This is the truth a tessellated mesh in any shading mode approximates: the same-mesh rasteriser measures
//! implementation error (GPU f32 against f64 on one mesh and mode), this measures model error (a mode and a
//! tessellation against the surface itself). Conventions are the rasteriser's: the ray through the centre of
//! pixel (x, y) at (x + 0.5, y + 0.5), depth NDC z in [0, 1) with a less-than test, back faces culled (a hit
//! whose normal faces away from the viewer is skipped, and the ray goes on), the same colour clamp and encoding.

mod cast;
mod roots;
mod surface;

#[cfg(test)]
use cast::exact_hits_cast;
pub use cast::{ExactHits, SurfaceHit, exact_hits, render_exact};
pub use surface::ExactSurface;

#[cfg(test)]
mod tests;

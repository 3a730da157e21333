//! One configuration's numbers: the wall time of `Renderer::render` and the error against the exact reference.

use std::time::{Duration, Instant};

use glint_reference::{DiffStats, Mask, compare};
use glint_render::Renderer;
use image::RgbaImage;

use super::scenes::{Config, build};

/// How many frames are timed.
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    /// Frames rendered and thrown away first (the first also uploads the mesh).
    pub warm_up: usize,
    /// Frames timed at least.
    pub min_frames: usize,
    /// Frames timed at most.
    pub max_frames: usize,
    /// Once this much time has gone into timed frames, stop at `min_frames`.
    pub budget: Duration,
}

/// The exact reference of a group: its 8-bit image and the pixels to compare (the exact surface's interior, one
/// pixel away from its silhouette).
pub struct Exact {
    /// The exact image, encoded as the GPU's target stores it.
    pub image: RgbaImage,
    /// Covered by the exact surface and not next to its silhouette.
    pub interior: Mask,
}

/// What one configuration measured.
#[derive(Debug, Clone)]
pub struct Measurement {
    /// The configuration.
    pub config: Config,
    /// Median frame time, milliseconds: the render pass's GPU time from timestamp queries where the adapter has
    /// them, else the wall time of one `Renderer::render` (upload, draw, read-back).
    pub frame_ms: f64,
    /// Frames timed.
    pub frames: usize,
    /// Differences against the exact image over the pixels both cover, 1/255 units.
    pub error: DiffStats,
    /// Share of the exact interior the mesh does not cover (its silhouette lies inside the true one).
    pub missed: f64,
}

/// The exact reference for the group of `config`, at `size`×`size` pixels.
pub fn exact_reference(config: &Config, size: u32) -> anyhow::Result<Exact> {
    let (app, camera) = build(config, size)?;
    let image = glint_reference::render_exact(app.world(), camera)?;
    let interior = Mask::object_interiors(&image, 1);
    Ok(Exact {
        image: image.to_rgba8(),
        interior,
    })
}

/// The median of `values` (sorted in place); 0 for none.
pub fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    match values.len() {
        0 => 0.0,
        n if n % 2 == 1 => values[n / 2],
        n => 0.5 * (values[n / 2 - 1] + values[n / 2]),
    }
}

/// Renders `config` on the GPU, times it and compares the last frame with `exact`.
pub fn measure(
    renderer: &mut Renderer,
    config: &Config,
    size: u32,
    timing: Timing,
    exact: &Exact,
) -> anyhow::Result<Measurement> {
    let (app, camera) = build(config, size)?;
    let mut image = renderer.render(app.world(), camera)?;
    for _ in 1..timing.warm_up {
        image = renderer.render(app.world(), camera)?;
    }
    let mut times = Vec::with_capacity(timing.max_frames);
    let started = Instant::now();
    while times.len() < timing.max_frames && (times.len() < timing.min_frames || started.elapsed() < timing.budget) {
        let t = Instant::now();
        image = renderer.render(app.world(), camera)?;
        // The render pass's GPU time where the adapter has timestamp queries, the whole call's wall time otherwise.
        let wall = t.elapsed();
        times.push(renderer.last_stats().gpu_pass.unwrap_or(wall).as_secs_f64() * 1e3);
    }
    // Shading error where both cover; the background is black and every lit pixel has an ambient term.
    let drawn: Vec<bool> = image.pixels().map(|p| p.0[..3] != [0, 0, 0]).collect();
    let both: Vec<bool> = exact
        .interior
        .bits()
        .iter()
        .zip(&drawn)
        .map(|(a, b)| *a && *b)
        .collect();
    let missed = exact.interior.count() - both.iter().filter(|b| **b).count();
    let mask = Mask::new(size, size, both)?;
    let error = compare(&image, &exact.image, &mask)?;
    Ok(Measurement {
        config: *config,
        frame_ms: median(&mut times),
        frames: times.len(),
        error,
        missed: missed as f64 / exact.interior.count().max(1) as f64,
    })
}

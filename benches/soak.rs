//! The soak run: thousands of frames of the churning scene (`benches/churn`: objects spawned and despawned every
//! frame, a mesh and a texture made and dropped every five, a light switched every frame, a glTF model loaded and
//! despawned every hundred), rendered at 128×128 through lavapipe, recording every two hundred frames the process's
//! resident memory, the renderer's GPU memory and the frame time. After a warm-up (the first tenth of the run) it
//! reports each series' spread and trend, and writes `report/soak.md` and `report/soak.png`.
//!
//! `cargo bench --bench soak` (10,000 frames); `GLINT_SOAK_FRAMES=2000` for a shorter run, `GLINT_SOAK_SIZE=WxH` for
//! another image size, `GLINT_SOAK_OUT=DIR` to write elsewhere. The process keeps the memory a frame frees mapped for
//! the next, as the glint CLI's does (`glint::render::host_memory::retain_freed_memory`), so a run measures what a
//! long session holds; `GLINT_SOAK_ALLOCATOR=default` leaves glibc's allocator as it comes. A benchmark, not a test:
//! it asserts nothing about time; `tests/churn.rs` checks the stores.

#[path = "churn/mod.rs"]
mod churn;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use glint::render::{AdapterPreference, Renderer};
use glint::report::glyphs;
use image::{Rgba, RgbaImage};
use plotters::prelude::*;

/// Frames between samples: two of the model's hundred-frame periods (and forty of the meshes' five-frame one), so
/// every sample sees the churn in the same phase and the series compare like with like.
const EVERY: usize = 200;

/// One sample: the state after `frame` frames.
#[derive(Debug, Clone, Copy)]
struct Sample {
    frame: usize,
    resident_mib: f64,
    gpu_kib: f64,
    frame_ms: f64,
    meshes: usize,
    textures: usize,
    entities: u32,
}

/// A series' behaviour after the warm-up: its range relative to its mean, and its least-squares trend over the
/// whole post-warm-up run relative to its mean.
#[derive(Debug, Clone, Copy)]
struct Spread {
    min: f64,
    max: f64,
    mean: f64,
    range_percent: f64,
    trend_percent: f64,
}

fn spread(points: &[(f64, f64)]) -> Spread {
    let n = points.len() as f64;
    let mean = points.iter().map(|p| p.1).sum::<f64>() / n;
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for &(x, y) in points {
        sxy += (x - mean_x) * (y - mean);
        sxx += (x - mean_x) * (x - mean_x);
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let span = points.last().map_or(0.0, |p| p.0) - points.first().map_or(0.0, |p| p.0);
    let (min, max) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
        (lo.min(p.1), hi.max(p.1))
    });
    Spread {
        min,
        max,
        mean,
        range_percent: 100.0 * (max - min) / mean,
        trend_percent: 100.0 * slope * span / mean,
    }
}

fn median_ms(times: &mut [Duration]) -> f64 {
    times.sort();
    times[times.len() / 2].as_secs_f64() * 1e3
}

/// How the process's allocator was set for the run (`GLINT_SOAK_ALLOCATOR`), as the report says it.
fn allocator() -> anyhow::Result<&'static str> {
    match std::env::var("GLINT_SOAK_ALLOCATOR").as_deref() {
        Ok("retain") | Err(_) => Ok(if glint::render::host_memory::retain_freed_memory() {
            "freed memory kept mapped for the next frame, as the glint CLI's process keeps it"
        } else {
            "the C allocator as it comes (this one has no settings to keep freed memory)"
        }),
        Ok("default") => Ok("glibc's allocator as it comes"),
        Ok(other) => anyhow::bail!("GLINT_SOAK_ALLOCATOR={other}: expected retain or default"),
    }
}

/// The image size (`GLINT_SOAK_SIZE=WxH`, 128×128 by default).
fn size() -> anyhow::Result<(u32, u32)> {
    let Ok(text) = std::env::var("GLINT_SOAK_SIZE") else {
        return Ok((128, 128));
    };
    let parsed = text
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
        .filter(|&(w, h)| (1..=8192).contains(&w) && (1..=8192).contains(&h));
    parsed.ok_or_else(|| anyhow::anyhow!("GLINT_SOAK_SIZE={text}: expected WxH, each 1 to 8192"))
}

fn main() -> anyhow::Result<()> {
    // `cargo bench` passes `--bench`; this harness takes no other arguments.
    let allocator = allocator()?;
    let (width, height) = size()?;
    let frames: usize = match std::env::var("GLINT_SOAK_FRAMES") {
        Err(_) => 10_000,
        Ok(text) => text
            .parse()
            .ok()
            .filter(|&n| n >= EVERY)
            .ok_or_else(|| anyhow::anyhow!("GLINT_SOAK_FRAMES={text}: expected a whole number from {EVERY}"))?,
    };
    let out = PathBuf::from(std::env::var("GLINT_SOAK_OUT").unwrap_or_else(|_| "report".into()));
    let mut renderer = Renderer::new(AdapterPreference::Cpu)?;
    eprintln!(
        "soak: {frames} frames at {width}x{height} on {}; {allocator}",
        renderer.context().describe()
    );
    let mut scene = churn::Churn::new(width, height);
    let mut samples = Vec::new();
    let mut times = Vec::with_capacity(EVERY);
    let started = Instant::now();
    for frame in 1..=frames {
        let start = Instant::now();
        scene.step();
        renderer.render(scene.app.world(), scene.camera)?;
        times.push(start.elapsed());
        if frame % EVERY == 0 {
            let sizes = scene.sizes();
            samples.push(Sample {
                frame,
                resident_mib: churn::resident_bytes() as f64 / f64::from(1 << 20),
                gpu_kib: renderer.gpu_memory().total() as f64 / 1024.0,
                frame_ms: median_ms(&mut times),
                meshes: sizes.meshes,
                textures: sizes.textures,
                entities: sizes.entities,
            });
            times.clear();
            if frame % (EVERY * 10) == 0 {
                let s = samples.last().expect("just pushed");
                eprintln!(
                    "frame {frame}: {:.1} MiB resident, {:.1} KiB on the GPU, {:.2} ms a frame",
                    s.resident_mib, s.gpu_kib, s.frame_ms
                );
            }
        }
    }
    let total = started.elapsed();
    let warm = samples.len() / 10;
    let after: &[Sample] = &samples[warm.min(samples.len().saturating_sub(2))..];
    let series = |f: fn(&Sample) -> f64| spread(&after.iter().map(|s| (s.frame as f64, f(s))).collect::<Vec<_>>());
    let resident = series(|s| s.resident_mib);
    let gpu = series(|s| s.gpu_kib);
    let time = series(|s| s.frame_ms);
    std::fs::create_dir_all(&out)?;
    let run = Run {
        frames,
        size: (width, height),
        allocator,
        total,
    };
    let markdown = report(&run, &renderer, &samples, warm, [resident, gpu, time]);
    std::fs::write(out.join("soak.md"), &markdown)?;
    plot(&out.join("soak.png"), &samples)?;
    println!("{markdown}");
    println!("{}\n{}", out.join("soak.md").display(), out.join("soak.png").display());
    Ok(())
}

/// What was run: frames, image size, the allocator's setting and the wall time it took.
struct Run {
    frames: usize,
    size: (u32, u32),
    allocator: &'static str,
    total: Duration,
}

fn report(
    &Run {
        frames,
        size: (width, height),
        allocator,
        total,
    }: &Run,
    renderer: &Renderer,
    samples: &[Sample],
    warm: usize,
    [resident, gpu, time]: [Spread; 3],
) -> String {
    let mut md = String::new();
    let warm_frames = warm.checked_sub(1).and_then(|i| samples.get(i)).map_or(0, |s| s.frame);
    let _ = writeln!(md, "# Soak run (cargo bench --bench soak)\n");
    let _ = writeln!(
        md,
        "{frames} frames of the churning scene (benches/churn: objects in and out every frame, a mesh and a texture \
         made and dropped every five frames, a light switched every frame, a glTF model loaded and despawned every \
         hundred) at {width}×{height} on {}, in {:.0} s, with {allocator}. Sampled every {EVERY} frames; the \
         statistics below leave out the first {warm_frames} frames (warm-up). Range = (max − min) / mean; trend = \
         the least-squares line's rise over the run after the warm-up, / mean. The frame time moves with the \
         load of the machine the run shares, from run to run and within one; the memory series are what tells a \
         long run that grows.\n",
        renderer.context().describe(),
        total.as_secs_f64()
    );
    let _ = writeln!(md, "| series | min | max | mean | range | trend |");
    let _ = writeln!(md, "|---|---|---|---|---|---|");
    for (name, unit, s) in [
        ("resident memory", "MiB", resident),
        ("GPU memory (renderer)", "KiB", gpu),
        ("frame time (median of 200)", "ms", time),
    ] {
        let _ = writeln!(
            md,
            "| {name} | {:.2} {unit} | {:.2} {unit} | {:.2} {unit} | {:.2}% | {:+.2}% |",
            s.min, s.max, s.mean, s.range_percent, s.trend_percent
        );
    }
    let _ = writeln!(
        md,
        "\n![resident memory, GPU memory and frame time over the run](soak.png)\n"
    );
    let _ = writeln!(
        md,
        "| frame | resident MiB | GPU KiB | frame ms | meshes | textures | entities |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|");
    for s in samples
        .iter()
        .filter(|s| s.frame % (EVERY * 5) == 0 || s.frame == EVERY)
    {
        let _ = writeln!(
            md,
            "| {} | {:.1} | {:.1} | {:.2} | {} | {} | {} |",
            s.frame, s.resident_mib, s.gpu_kib, s.frame_ms, s.meshes, s.textures, s.entities
        );
    }
    md
}

const PANEL_W: u32 = 900;
const PANEL_H: u32 = 220;

/// Three panels, one per series, against the frame number.
fn plot(path: &Path, samples: &[Sample]) -> anyhow::Result<()> {
    let height = PANEL_H * 3;
    let mut buffer = vec![255u8; (PANEL_W * height * 3) as usize];
    let panels: [(&str, fn(&Sample) -> f64, RGBColor); 3] = [
        ("RESIDENT MEMORY, MIB", |s| s.resident_mib, RGBColor(30, 110, 200)),
        ("GPU MEMORY, KIB", |s| s.gpu_kib, RGBColor(200, 90, 20)),
        ("FRAME TIME, MS (MEDIAN OF 200)", |s| s.frame_ms, RGBColor(30, 150, 60)),
    ];
    let last = samples.last().map_or(1, |s| s.frame) as f64;
    let mut labels = Vec::new();
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (PANEL_W, height)).into_drawing_area();
        for (k, (area, (title, value, colour))) in root.split_evenly((3, 1)).iter().zip(panels).enumerate() {
            let (lo, hi) = samples
                .iter()
                .map(value)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
            // Zero-based axes, so a flat line looks flat and a 1% change looks like 1%.
            let top = if hi > 0.0 { hi * 1.15 } else { 1.0 };
            let mut chart = ChartBuilder::on(area)
                .margin_left(70)
                .margin_right(20)
                .margin_top(30)
                .margin_bottom(24)
                .build_cartesian_2d(0.0..last, 0.0..top)
                .map_err(|e| anyhow::anyhow!("plot: {e}"))?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .y_labels(0)
                .x_labels(0)
                .draw()
                .map_err(|e| anyhow::anyhow!("plot: {e}"))?;
            chart
                .draw_series(LineSeries::new(
                    samples.iter().map(|s| (s.frame as f64, value(s))),
                    colour.stroke_width(2),
                ))
                .map_err(|e| anyhow::anyhow!("plot: {e}"))?;
            let y0 = (k as u32 * PANEL_H) as i64;
            labels.push((70, y0 + 8, format!("{title}: {lo:.2} TO {hi:.2}")));
            labels.push((4, y0 + 30, format!("{top:.1}")));
            labels.push((4, y0 + PANEL_H as i64 - 34, "0".to_string()));
            labels.push((
                PANEL_W as i64 - 150,
                y0 + PANEL_H as i64 - 16,
                format!("FRAME {last:.0}"),
            ));
        }
        root.present().map_err(|e| anyhow::anyhow!("plot: {e}"))?;
    }
    let rgb = image::RgbImage::from_raw(PANEL_W, height, buffer).ok_or_else(|| anyhow::anyhow!("plot buffer size"))?;
    let mut image: RgbaImage = image::DynamicImage::ImageRgb8(rgb).to_rgba8();
    for (x, y, text) in labels {
        glyphs::draw_text(&mut image, x, y, 2, Rgba([20, 20, 20, 255]), &text);
    }
    image.save(path)?;
    Ok(())
}

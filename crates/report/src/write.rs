//! The report's files: the CSV of every measurement and the Markdown tables and findings.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Context;

use super::analysis::{bound_sentences, mode_title, tessellation_text};
use super::measure::Measurement;
use super::scenes::{Group, triangle_count};

/// The CSV header; one row per measurement follows.
pub const CSV_HEADER: &str = "shape,lights,light_kind,specular,mode,tessellation,triangles,frame_ms,frames,rmse,p99,max,share_over_2,compared_px,missed_share,pareto";

/// Writes `text` to `path` through a temporary file renamed into place.
pub fn write_file(path: &Path, text: &[u8]) -> anyhow::Result<()> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text).with_context(|| format!("{}: cannot write", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("{}: cannot write", path.display()))?;
    Ok(())
}

/// The CSV text: numbers in plain decimal, errors in 1/255 units, times in milliseconds, shares in [0, 1].
pub fn csv(measurements: &[Measurement], pareto: &[bool]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for (m, on_front) in measurements.iter().zip(pareto) {
        let g = &m.config.group;
        let (a, b) = m.config.tessellation;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{a}x{b},{},{:.4},{},{:.4},{},{},{:.5},{},{:.5},{}",
            g.shape.name(),
            g.lights,
            g.kind.name(),
            g.specular_name(),
            m.config.mode.name(),
            triangle_count(m.config.tessellation),
            m.frame_ms,
            m.frames,
            m.error.rmse(),
            m.error.p99,
            m.error.max,
            m.error.share_over(2.0),
            m.error.pixels,
            m.missed,
            on_front,
        );
    }
    out
}

/// What the Markdown header says about how the numbers were made.
pub struct Provenance {
    /// The adapter, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), Vulkan, Cpu".
    pub adapter: String,
    /// Image side, pixels.
    pub size: u32,
    /// The command that made the report.
    pub command: String,
    /// The build profile.
    pub profile: &'static str,
    /// Frame times are GPU pass times from timestamp queries (else wall times).
    pub gpu_timestamps: bool,
    /// The plot's file name, beside the Markdown.
    pub plot_file: String,
}

/// The Markdown report: how to read it, the headline bound sentences, the plot, and one table per group.
pub fn markdown(
    measurements: &[Measurement],
    pareto: &[bool],
    groups: &[Group],
    headline: &[Group],
    provenance: &Provenance,
) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# Speed against error\n");
    let _ = writeln!(
        out,
        "Made by `{}` ({} build) on {}, {}×{} pixels. Frame time is the median, after warm-up, of {}; error is the per-pixel largest RGB difference, \
         in 1/255 units, between the GPU image and the exact reference (analytic surface ray cast per pixel in f64, \
         lit by the same light model), over the pixels both cover, one pixel away from the exact silhouette. \
         `missed` is the share of the exact surface's interior the mesh leaves uncovered (its polygonal silhouette \
         lies inside the true one). On the Pareto front (`*`) no configuration of the same scene is both faster \
         and more accurate (RMSE).\n",
        provenance.command,
        provenance.profile,
        provenance.adapter,
        provenance.size,
        provenance.size,
        if provenance.gpu_timestamps {
            "the render pass's GPU time, from timestamp queries"
        } else {
            "the wall time of one `Renderer::render` (upload, draw, read-back)"
        }
    );
    let _ = writeln!(out, "## Cheapest configuration per error bound (p99)\n");
    for group in headline {
        for sentence in bound_sentences(measurements, group) {
            let _ = writeln!(out, "- {sentence}");
        }
        out.push('\n');
    }
    let _ = writeln!(
        out,
        "![Error against frame time]({})\n\n*RMSE error (1/255, log scale) against frame time \
         (ms, log scale), one series per shading mode joining its tessellations from coarse (left) to fine; ringed \
         points are on the Pareto front.*\n",
        provenance.plot_file
    );
    let _ = writeln!(out, "## All measurements\n");
    for group in groups {
        let _ = writeln!(out, "### {group}\n");
        let _ = writeln!(
            out,
            "| mode | tessellation | triangles | ms | RMSE | p99 | max | > 2/255 | missed | front |"
        );
        let _ = writeln!(out, "|---|---|--:|--:|--:|--:|--:|--:|--:|:-:|");
        for (m, on_front) in measurements
            .iter()
            .zip(pareto)
            .filter(|(m, _)| m.config.group == *group)
        {
            let _ = writeln!(
                out,
                "| {} | {} | {} | {:.2} | {:.2} | {} | {} | {:.1}% | {:.1}% | {} |",
                mode_title(m.config.mode),
                tessellation_text(m.config.tessellation),
                triangle_count(m.config.tessellation),
                m.frame_ms,
                m.error.rmse(),
                m.error.p99,
                m.error.max,
                100.0 * m.error.share_over(2.0),
                100.0 * m.missed,
                if *on_front { "*" } else { "" }
            );
        }
        out.push('\n');
    }
    out
}

//! The plot: RMSE error against frame time, log-log, one panel per headline scene, one series per shading mode,
//! the Pareto front ringed. plotters draws the chart; labels use the built-in bitmap font ([`super::glyphs`]).

use std::path::Path;

use anyhow::Context;
use glint_scene::ShadingMode;
use image::{Rgba, RgbaImage};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::analysis::mode_title;
use super::glyphs::{draw_text, text_width};
use super::measure::Measurement;
use super::scenes::Group;

const PANEL_WIDTH: u32 = 620;
const HEIGHT: u32 = 560;
/// Space around each chart for ticks and labels, pixels.
const LEFT: i32 = 84;
const RIGHT: i32 = 24;
const TOP: i32 = 70;
const BOTTOM: i32 = 70;
const TEXT: Rgba<u8> = Rgba([20, 20, 20, 255]);

fn mode_colour(mode: ShadingMode) -> RGBColor {
    match mode {
        ShadingMode::Flat => RGBColor(200, 90, 20),
        ShadingMode::Gouraud => RGBColor(30, 110, 200),
        ShadingMode::Phong => RGBColor(30, 150, 60),
    }
}

/// A label to draw after plotters is done: position (pixels), scale, text.
struct Label {
    x: i64,
    y: i64,
    scale: u32,
    text: String,
}

/// The powers of ten, and 2× and 5× them, within [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi {
        for m in [1.0, 2.0, 5.0] {
            let v = decade * m;
            if v >= lo && v <= hi {
                out.push(v);
            }
        }
        decade *= 10.0;
    }
    out
}

fn tick_text(v: f64) -> String {
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let digits = (-v.log10()).ceil() as usize;
        format!("{v:.digits$}")
    }
}

/// A plotters error as an `anyhow` one.
fn plot_error(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("drawing the plot: {e}")
}

/// Draws one panel for `group` into `area` (which starts at pixel x `left` of the whole image); returns its labels,
/// in the whole image's pixel coordinates.
fn panel(
    area: &DrawingArea<BitMapBackend, Shift>,
    left: i64,
    group: &Group,
    points: &[(&Measurement, bool)],
) -> anyhow::Result<Vec<Label>> {
    let times: Vec<f64> = points.iter().map(|(m, _)| m.frame_ms.max(1e-3)).collect();
    let errors: Vec<f64> = points.iter().map(|(m, _)| m.error.rmse().max(0.01)).collect();
    let fold = |v: &[f64], f: fn(f64, f64) -> f64, start| v.iter().copied().fold(start, f);
    let (t0, t1) = (
        fold(&times, f64::min, f64::INFINITY) / 1.4,
        fold(&times, f64::max, 0.0) * 1.4,
    );
    let (e0, e1) = (
        fold(&errors, f64::min, f64::INFINITY) / 1.6,
        fold(&errors, f64::max, 0.0) * 1.6,
    );
    let mut chart = ChartBuilder::on(area)
        .margin_left(LEFT as u32)
        .margin_right(RIGHT as u32)
        .margin_top(TOP as u32)
        .margin_bottom(BOTTOM as u32)
        .build_cartesian_2d((t0..t1).log_scale(), (e0..e1).log_scale())
        .map_err(plot_error)?;
    let grid = RGBColor(225, 225, 225);
    let (xs, ys) = (ticks(t0, t1), ticks(e0, e1));
    for &x in &xs {
        chart
            .draw_series(LineSeries::new([(x, e0), (x, e1)], grid))
            .map_err(plot_error)?;
    }
    for &y in &ys {
        chart
            .draw_series(LineSeries::new([(t0, y), (t1, y)], grid))
            .map_err(plot_error)?;
    }
    let frame = [(t0, e0), (t1, e0), (t1, e1), (t0, e1), (t0, e0)];
    chart.draw_series(LineSeries::new(frame, BLACK)).map_err(plot_error)?;
    for mode in ShadingMode::ALL {
        let colour = mode_colour(mode);
        let mut series: Vec<(f64, f64, bool, u32)> = points
            .iter()
            .zip(times.iter().zip(&errors))
            .filter(|((m, _), _)| m.config.mode == mode)
            .map(|((m, front), (&t, &e))| (t, e, *front, m.config.tessellation.0))
            .collect();
        series.sort_by_key(|p| p.3);
        chart
            .draw_series(LineSeries::new(
                series.iter().map(|p| (p.0, p.1)),
                colour.stroke_width(2),
            ))
            .map_err(plot_error)?;
        chart
            .draw_series(series.iter().map(|p| Circle::new((p.0, p.1), 4, colour.filled())))
            .map_err(plot_error)?;
        chart
            .draw_series(
                series
                    .iter()
                    .filter(|p| p.2)
                    .map(|p| Circle::new((p.0, p.1), 8, BLACK.stroke_width(2))),
            )
            .map_err(plot_error)?;
    }
    let mut labels = Vec::new();
    for &x in &xs {
        let (px, py) = chart.backend_coord(&(x, e0));
        let text = tick_text(x);
        labels.push(Label {
            x: i64::from(px) - i64::from(text_width(&text, 2)) / 2,
            y: i64::from(py) + 8,
            scale: 2,
            text,
        });
    }
    for &y in &ys {
        let (px, py) = chart.backend_coord(&(t0, y));
        let text = tick_text(y);
        let w = i64::from(text_width(&text, 2));
        labels.push(Label {
            x: i64::from(px) - w - 8,
            y: i64::from(py) - 7,
            scale: 2,
            text,
        });
    }
    let (x_left, y_bottom) = chart.backend_coord(&(t0, e0));
    let (x_right, y_top) = chart.backend_coord(&(t1, e1));
    let title = group.to_string().to_uppercase();
    let centre = i64::from(x_left + x_right) / 2;
    labels.push(Label {
        x: centre - i64::from(text_width(&title, 2)) / 2,
        y: 10,
        scale: 2,
        text: title,
    });
    let x_title = "FRAME TIME (MS)";
    labels.push(Label {
        x: centre - i64::from(text_width(x_title, 2)) / 2,
        y: i64::from(y_bottom) + 34,
        scale: 2,
        text: x_title.into(),
    });
    labels.push(Label {
        x: left + 8,
        y: i64::from(y_top) - 22,
        scale: 2,
        text: "RMSE (1/255)".into(),
    });
    // Legend, top right inside the chart.
    for (k, mode) in ShadingMode::ALL.iter().enumerate() {
        let y = i64::from(y_top) + 12 + k as i64 * 22;
        labels.push(Label {
            x: i64::from(x_right) - 120,
            y,
            scale: 2,
            text: mode_title(*mode).to_uppercase(),
        });
    }
    labels.push(Label {
        x: i64::from(x_right) - 120,
        y: i64::from(y_top) + 12 + 3 * 22,
        scale: 2,
        text: "O FRONT".into(),
    });
    Ok(labels)
}

/// Writes the PNG plot of `groups` (one panel each) to `path`.
pub fn write_plot(path: &Path, measurements: &[Measurement], pareto: &[bool], groups: &[Group]) -> anyhow::Result<()> {
    let width = PANEL_WIDTH * groups.len().max(1) as u32;
    let mut buffer = vec![255u8; (width * HEIGHT * 3) as usize];
    let mut labels = Vec::new();
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, HEIGHT)).into_drawing_area();
        let panels = root.split_evenly((1, groups.len().max(1)));
        for (k, (area, group)) in panels.iter().zip(groups).enumerate() {
            let points: Vec<(&Measurement, bool)> = measurements
                .iter()
                .zip(pareto.iter().copied())
                .filter(|(m, _)| m.config.group == *group)
                .collect();
            if points.is_empty() {
                continue;
            }
            labels.extend(panel(area, (k as u32 * PANEL_WIDTH) as i64, group, &points)?);
            // Legend swatches, drawn with plotters next to the legend's labels.
            let (x_right, y_top) = (PANEL_WIDTH as i32 - RIGHT, TOP);
            for (i, mode) in ShadingMode::ALL.iter().enumerate() {
                let y = y_top + 19 + i as i32 * 22;
                let x = x_right - 140;
                area.draw(&Rectangle::new(
                    [(x, y - 2), (x + 14, y + 2)],
                    mode_colour(*mode).filled(),
                ))
                .map_err(|e| anyhow::anyhow!("drawing the legend: {e}"))?;
            }
        }
        root.present().map_err(|e| anyhow::anyhow!("drawing the plot: {e}"))?;
    }
    let rgb = image::RgbImage::from_raw(width, HEIGHT, buffer).context("plot buffer has the wrong size")?;
    let mut image: RgbaImage = image::DynamicImage::ImageRgb8(rgb).to_rgba8();
    for label in &labels {
        draw_text(&mut image, label.x, label.y, label.scale, TEXT, &label.text);
    }
    let tmp = path.with_extension("png.partial");
    image
        .save_with_format(&tmp, image::ImageFormat::Png)
        .with_context(|| format!("{}: cannot write", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("{}: cannot write", path.display()))?;
    Ok(())
}

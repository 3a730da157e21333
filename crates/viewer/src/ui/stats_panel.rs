//! Frame statistics: a plot of the last frames' CPU parts (update, extraction, upload, encoding, UI) stacked, the
//! GPU pass from timestamp queries where the adapter has them, and what the frame drew.

use bevy_ecs::world::World;
use glint_scene::{Light, MeshHandle, Meshes};

use crate::state::ViewerState;
use crate::stats::FrameSample;

/// The plot's height, points.
const PLOT_HEIGHT: f32 = 60.0;

/// Draws the statistics.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    let frames: Vec<FrameSample> = world.resource::<ViewerState>().stats.frames().copied().collect();
    let objects = world.query::<&MeshHandle>().iter(world).count();
    let triangles: usize = {
        let handles: Vec<MeshHandle> = world.query::<&MeshHandle>().iter(world).copied().collect();
        world.get_resource::<Meshes>().map_or(0, |m| {
            handles
                .iter()
                .filter_map(|&h| m.get(h))
                .map(|m| m.triangle_count())
                .sum()
        })
    };
    let lights = world.query::<&Light>().iter(world).filter(|l| l.is_enabled()).count();
    let last = frames.last().copied().unwrap_or_default();
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
    ui.horizontal_wrapped(|ui| {
        ui.label(format!(
            "CPU {:.2} ms: update {:.2}, extract {:.2}, upload {:.2}, encode {:.2}, UI {:.2}",
            ms(last.cpu()),
            ms(last.update),
            ms(last.render.extract),
            ms(last.render.upload),
            ms(last.render.encode),
            ms(last.ui)
        ));
        ui.label(match last.render.gpu_pass {
            Some(gpu) => format!("GPU pass {:.2} ms", ms(gpu)),
            None => "GPU pass: no timestamp queries".to_string(),
        });
        ui.label(format!(
            "{objects} objects, {triangles} triangles, {lights} lights on, {} drawn in {} draws, {} records uploaded",
            last.render.objects, last.render.draws, last.render.records_uploaded
        ));
    });
    plot(ui, &frames);
}

/// The stacked bars of the CPU parts per frame (oldest left) and the GPU pass as a line.
fn plot(ui: &mut egui::Ui, frames: &[FrameSample]) {
    let width = ui.available_width().max(100.0);
    let (rect, _) = ui.allocate_exact_size(egui::vec2(width, PLOT_HEIGHT), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, ui.visuals().extreme_bg_color);
    let top = frames
        .iter()
        .map(|f| f.cpu().max(f.render.gpu_pass.unwrap_or_default()).as_secs_f64())
        .fold(1e-3, f64::max);
    let bar = rect.width() / crate::stats::HISTORY as f32;
    let colours = [
        egui::Color32::from_rgb(90, 160, 230),
        egui::Color32::from_rgb(230, 160, 60),
        egui::Color32::from_rgb(120, 200, 120),
        egui::Color32::from_rgb(200, 110, 200),
        egui::Color32::from_rgb(230, 90, 90),
    ];
    let y = |seconds: f64| rect.bottom() - (seconds / top) as f32 * rect.height();
    let mut gpu_line = Vec::new();
    for (i, f) in frames.iter().enumerate() {
        let x = rect.left() + i as f32 * bar;
        let mut base = 0.0;
        for (part, colour) in [f.update, f.render.extract, f.render.upload, f.render.encode, f.ui]
            .into_iter()
            .zip(colours)
        {
            let next = base + part.as_secs_f64();
            let r = egui::Rect::from_min_max(egui::pos2(x, y(next)), egui::pos2(x + bar.max(1.0), y(base)));
            painter.rect_filled(r, 0.0, colour);
            base = next;
        }
        if let Some(gpu) = f.render.gpu_pass {
            gpu_line.push(egui::pos2(x + 0.5 * bar, y(gpu.as_secs_f64())));
        }
    }
    if gpu_line.len() > 1 {
        painter.add(egui::Shape::line(
            gpu_line,
            egui::Stroke::new(1.5, egui::Color32::WHITE),
        ));
    }
    // The scale and legend, on a backdrop so that the bars under it leave it readable.
    let legend = painter.layout_no_wrap(
        format!(
            "{:.1} ms — update, extract, upload, encode, UI; white: GPU pass",
            top * 1e3
        ),
        egui::FontId::proportional(11.0),
        ui.visuals().text_color(),
    );
    let at = rect.left_top() + egui::vec2(4.0, 2.0);
    painter.rect_filled(
        egui::Rect::from_min_size(at, legend.size()).expand(2.0),
        2.0,
        ui.visuals().extreme_bg_color.gamma_multiply(0.85),
    );
    painter.galley(at, legend, ui.visuals().text_color());
}

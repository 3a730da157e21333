//! The error view's window: the reference's progress while it renders, then the heatmap of |GPU − reference| with
//! its max, p99 and RMSE in 1/255.

use bevy_ecs::world::World;

use crate::state::ViewerState;

/// The heatmap's legend: colour and what it means.
const LEGEND: [([u8; 3], &str); 5] = [
    ([0, 0, 0], "0"),
    ([40, 60, 200], "≤ 1"),
    ([40, 190, 60], "≤ 2"),
    ([230, 210, 40], "≤ 4"),
    ([230, 40, 40], "> 4 (1/255)"),
];

/// The menu's toggle.
pub fn toggle(ui: &mut egui::Ui, world: &mut World) {
    let mut state = world.resource_mut::<ViewerState>();
    let view = &mut state.error_view;
    let was = view.enabled;
    ui.toggle_value(&mut view.enabled, "Error view");
    if view.enabled && !was {
        view.requested = true;
        state.redraw = true;
    }
}

/// Draws the window while the view is on.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    if !world.resource::<ViewerState>().error_view.enabled {
        return;
    }
    let ctx = ui.ctx().clone();
    let mut open = true;
    egui::Window::new("Error view")
        .open(&mut open)
        .default_width(320.0)
        .anchor(egui::Align2::RIGHT_BOTTOM, egui::vec2(-12.0, -12.0))
        .show(&ctx, |ui| {
            let mut state = world.resource_mut::<ViewerState>();
            if let Some(since) = state.error_view.running_since() {
                ui.horizontal(|ui| {
                    ui.spinner();
                    ui.label(format!(
                        "rendering the f64 reference… {:.1} s",
                        since.elapsed().as_secs_f64()
                    ));
                });
                // The spinner and the seconds move: look again soon, without spinning the CPU the reference needs.
                ui.ctx().request_repaint_after(std::time::Duration::from_millis(100));
                return;
            }
            let view = &mut state.error_view;
            match &view.result {
                None => {
                    ui.label("waiting for the next frame…");
                }
                Some(Err(e)) => {
                    ui.colored_label(ui.visuals().error_fg_color, format!("the comparison failed: {e}"));
                }
                Some(Ok(report)) => {
                    ui.label(format!(
                        "|GPU − reference|: max {:.0}/255, p99 {:.0}/255, RMSE {:.3}/255",
                        report.max, report.p99, report.rmse
                    ));
                    ui.label(format!(
                        "away from edges ({} of {} pixels); with edges: max {:.0}/255",
                        report.pixels.0, report.pixels.1, report.max_all
                    ));
                    ui.label(format!(
                        "{}×{} pixels, reference rendered in {:.2} s",
                        report.size.0,
                        report.size.1,
                        report.elapsed.as_secs_f64()
                    ));
                    let texture = view.texture.get_or_insert_with(|| {
                        let image = egui::ColorImage::from_rgba_unmultiplied(
                            [report.size.0 as usize, report.size.1 as usize],
                            report.heatmap.as_raw(),
                        );
                        ui.ctx()
                            .load_texture("glint error heatmap", image, egui::TextureOptions::NEAREST)
                    });
                    let width = ui.available_width().min(report.size.0 as f32);
                    let height = width * report.size.1 as f32 / report.size.0.max(1) as f32;
                    ui.add(egui::Image::new((texture.id(), egui::vec2(width, height))));
                    ui.horizontal_wrapped(|ui| {
                        for (c, meaning) in LEGEND {
                            let (rect, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
                            ui.painter()
                                .rect_filled(rect, 0.0, egui::Color32::from_rgb(c[0], c[1], c[2]));
                            ui.label(meaning);
                        }
                    });
                }
            }
            if ui.button("Again").clicked() {
                view.requested = true;
                state.redraw = true;
            }
        });
    if !open {
        world.resource_mut::<ViewerState>().error_view.enabled = false;
    }
}

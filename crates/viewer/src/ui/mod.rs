//! The panels: a menu bar, the scene tree (left), the inspector (right), the timeline and stats (bottom), the
//! viewport (the rest, transparent: the scene is drawn under it). [`viewer_ui`] draws them all into any `Ui`, so the
//! window and the tests (egui_kittest) run the same code.

mod edit;
mod error_panel;
mod file_menu;
mod inspector;
mod light_editor;
mod material_editor;
mod menu;
mod scene_settings;
mod stats_panel;
mod timeline_panel;
mod tree;
mod viewport;

use bevy_ecs::world::World;

use crate::state::ViewerState;

pub use light_editor::{LightMotion, light_motion, set_light_motion};

/// Draws every open panel into `ui` (the whole window) and applies what the user did to `world`.
pub fn viewer_ui(ui: &mut egui::Ui, world: &mut World) {
    world.init_resource::<ViewerState>();
    let panels = world.resource::<ViewerState>().panels;
    // The side panels never take the viewport: at most a quarter and two fifths of the width.
    let width = ui.available_width();
    egui::Panel::top("glint menu").show(ui, |ui| menu::show(ui, world));
    if panels.tree {
        egui::Panel::left("glint tree")
            .default_size(160.0)
            .max_size((0.25 * width).max(80.0))
            .resizable(true)
            .show(ui, |ui| tree::show(ui, world));
    }
    if panels.inspector {
        egui::Panel::right("glint inspector")
            .default_size(280.0)
            .max_size((0.4 * width).max(120.0))
            .resizable(true)
            .show(ui, |ui| {
                egui::ScrollArea::both().show(ui, |ui| inspector::show(ui, world));
            });
    }
    if panels.timeline {
        egui::Panel::bottom("glint timeline").show(ui, |ui| timeline_panel::show(ui, world));
    }
    if panels.stats {
        egui::Panel::bottom("glint stats").show(ui, |ui| stats_panel::show(ui, world));
    }
    egui::CentralPanel::default()
        .frame(egui::Frame::NONE)
        .show(ui, |ui| viewport::show(ui, world));
    error_panel::show(ui, world);
    menu::quit_dialog(ui, world);
}

//! The menu bar (panels, cameras, framing) and the dialog that asks before quitting with unsaved edits.

use bevy_ecs::{entity::Entity, world::World};
use glint_scene::Camera;

use crate::camera_control::{frame_selection, reset_camera};
use crate::label::label_of;
use crate::state::{ViewerState, select_camera};

/// Draws the menu bar.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    ui.horizontal_wrapped(|ui| {
        super::file_menu::show(ui, world);
        ui.separator();
        let mut panels = world.resource::<ViewerState>().panels;
        ui.toggle_value(&mut panels.tree, "Tree");
        ui.toggle_value(&mut panels.inspector, "Inspector");
        ui.toggle_value(&mut panels.timeline, "Timeline");
        ui.toggle_value(&mut panels.stats, "Stats");
        world.resource_mut::<ViewerState>().panels = panels;
        super::error_panel::toggle(ui, world);
        ui.separator();
        if ui.button("Frame (F)").clicked() {
            frame_selection(world);
        }
        if ui.button("Reset camera (H)").clicked() {
            reset_camera(world);
        }
        let mut cameras: Vec<Entity> = world.query::<(Entity, &Camera)>().iter(world).map(|(e, _)| e).collect();
        cameras.sort();
        let current = world.resource::<ViewerState>().camera;
        let mut chosen = current;
        let name = current.map_or_else(|| "none".to_string(), |c| label_of(world, c));
        egui::ComboBox::from_id_salt("viewport camera")
            .selected_text(format!("Camera: {name}"))
            .show_ui(ui, |ui| {
                for &c in &cameras {
                    ui.selectable_value(&mut chosen, Some(c), label_of(world, c));
                }
            })
            .response
            .accessible_name("Viewport camera");
        if chosen != current
            && let Some(c) = chosen
        {
            select_camera(world, c);
        }
        if world.resource::<ViewerState>().edited {
            ui.label("(edited)");
        }
    });
}

/// Asks whether to quit when the window was closed with unsaved edits.
pub fn quit_dialog(ui: &mut egui::Ui, world: &mut World) {
    if !world.resource::<ViewerState>().quit_asked {
        return;
    }
    egui::Modal::new(egui::Id::unique("glint quit")).show(ui.ctx(), |ui| {
        ui.heading("Unsaved edits");
        ui.label("The scene was edited since it was opened or saved. Quit anyway?");
        ui.horizontal(|ui| {
            if ui.button("Quit without saving").clicked() {
                let mut state = world.resource_mut::<ViewerState>();
                state.quit_confirmed = true;
                state.redraw = true;
            }
            if ui.button("Cancel").clicked() {
                world.resource_mut::<ViewerState>().quit_asked = false;
            }
        });
    });
}

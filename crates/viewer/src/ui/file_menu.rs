//! The file menu: save the scene, open another by its path, write a screenshot of the viewport, and what is open.

use std::path::PathBuf;

use bevy_ecs::world::World;

use crate::document::{Document, EMBEDDED_SAVE_DIR, open, save};
use crate::state::ViewerState;

/// The file menu: save the scene, open another by its path, write a screenshot of the viewport, and what is open.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    let path = world.get_resource::<Document>().map(|d| {
        if d.is_embedded() {
            format!("{} (built in; Save writes {EMBEDDED_SAVE_DIR}/)", d.path().display())
        } else {
            d.path().display().to_string()
        }
    });
    let savable = world.get_resource::<Document>().is_some_and(Document::is_savable);
    if ui.add_enabled(savable, egui::Button::new("Save")).clicked() {
        let result = save(world, None);
        let mut state = world.resource_mut::<ViewerState>();
        state.message = Some(match result {
            Ok(p) => format!("saved {}", p.display()),
            Err(e) => format!("save failed: {e}"),
        });
    }
    let id = egui::Id::unique("glint open path");
    let mut typed: String = ui.data_mut(|d| d.get_temp(id)).unwrap_or_default();
    let field = ui
        .add(
            egui::TextEdit::singleline(&mut typed)
                .hint_text("path to open")
                .desired_width(140.0),
        )
        .accessible_name("Path to open");
    let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
    if (ui.button("Open").clicked() || entered) && !typed.trim().is_empty() {
        let path = PathBuf::from(typed.trim());
        let result = open(world, &path);
        world.resource_mut::<ViewerState>().message = match result {
            Ok(()) => None,
            Err(e) => Some(format!("cannot open: {e}")),
        };
    }
    ui.data_mut(|d| d.insert_temp(id, typed));
    if ui.button("Screenshot").clicked() {
        world.resource_mut::<ViewerState>().screenshot_asked = true;
    }
    match path {
        Some(p) => ui.label(p),
        None => ui.label("drop a .ron, .gltf or .glb file to open it"),
    };
}

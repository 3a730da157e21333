//! The scene's global settings: output encoding (classic or sRGB) and background of every camera, the global
//! ambient light, and one shading mode for every object.

use bevy_ecs::{entity::Entity, world::World};
use glint_scene::{Camera, GlobalAmbient, OutputEncoding, ShadingMode};

use super::edit::rgba_row;
use super::inspector::{refuse, write};
use crate::state::ViewerState;

/// Draws the scene's settings.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    egui::CollapsingHeader::new("Scene").default_open(true).show(ui, |ui| {
        let cameras: Vec<(Entity, Camera)> = world
            .query::<(Entity, &Camera)>()
            .iter(world)
            .map(|(e, c)| (e, *c))
            .collect();
        let Some(&(_, first)) = cameras.first() else { return };
        let mut encoding = first.encoding();
        ui.horizontal(|ui| {
            ui.label("Encoding");
            ui.selectable_value(&mut encoding, OutputEncoding::Classic, "Classic");
            ui.selectable_value(&mut encoding, OutputEncoding::Srgb, "sRGB");
        });
        if encoding != first.encoding() {
            for &(e, c) in &cameras {
                write(world, e, c.with_encoding(encoding));
            }
        }
        let mut background = first.background();
        if rgba_row(ui, "Background", &mut background) {
            for &(e, c) in &cameras {
                match c.with_background(background) {
                    Ok(c) => write(world, e, c),
                    Err(err) => refuse(world, "background", err),
                }
            }
        }
        let ambient = world.get_resource::<GlobalAmbient>().copied().unwrap_or_default();
        let mut colour = ambient.0;
        if rgba_row(ui, "Global ambient", &mut colour) {
            if colour.is_finite() && colour.min_element() >= 0.0 {
                world.insert_resource(GlobalAmbient(colour));
                let mut state = world.resource_mut::<ViewerState>();
                state.edited = true;
                state.redraw = true;
            } else {
                refuse(world, "global ambient", "every component must be finite and ≥ 0");
            }
        }
        ui.horizontal(|ui| {
            ui.label("Every object");
            let mut chosen = world.resource::<ViewerState>().global_shading;
            for (m, name) in [
                (ShadingMode::Flat, "All flat"),
                (ShadingMode::Gouraud, "All Gouraud"),
                (ShadingMode::Phong, "All Phong"),
            ] {
                ui.selectable_value(&mut chosen, Some(m), name);
            }
            if chosen != world.resource::<ViewerState>().global_shading
                && let Some(mode) = chosen
            {
                let objects: Vec<Entity> = world
                    .query::<(Entity, &ShadingMode)>()
                    .iter(world)
                    .map(|(e, _)| e)
                    .collect();
                for e in objects {
                    write(world, e, mode);
                }
                world.resource_mut::<ViewerState>().global_shading = Some(mode);
            }
        });
    });
}

//! The viewport: the part of the window no panel covers, where the scene is drawn (under this transparent area). Left drag orbits, right or
//! middle drag (or shift + left) pans, the wheel zooms, a click selects what is under the cursor (nothing: clears
//! the selection), F frames the selection or the scene, H resets the camera.

use bevy_ecs::world::World;
use glam::DVec2;

use crate::camera_control::{frame_selection, move_camera, reset_camera};
use crate::pick::{camera_ray, pick};
use crate::state::{ViewerState, viewport_camera};

/// Wheel points per zoom notch.
const SCROLL_PER_NOTCH: f64 = 50.0;

/// Draws the viewport's interaction area and applies the mouse and keys.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    let rect = ui.max_rect();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    let ppp = ui.ctx().pixels_per_point();
    world.resource_mut::<ViewerState>().viewport = Some([
        rect.min.x * ppp,
        rect.min.y * ppp,
        rect.width() * ppp,
        rect.height() * ppp,
    ]);
    let Some(camera) = viewport_camera(world) else {
        ui.label("The scene has no camera.");
        return;
    };
    // The camera's image fills this rectangle.
    let screen = rect;
    if response.dragged() {
        let d = response.drag_delta();
        let (dx, dy) = (f64::from(d.x), f64::from(d.y));
        let shift = ui.input(|i| i.modifiers.shift);
        let pan = response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
            || (shift && response.dragged_by(egui::PointerButton::Primary));
        let height = f64::from(screen.height());
        if pan {
            move_camera(world, |orbit, fov| orbit.pan(dx, dy, height, fov));
        } else if response.dragged_by(egui::PointerButton::Primary) {
            move_camera(world, |orbit, _| orbit.rotate(dx, dy));
        }
    }
    if response.hovered() {
        let scroll = f64::from(ui.input(|i| i.smooth_scroll_delta.y));
        if scroll != 0.0 {
            move_camera(world, |orbit, _| orbit.zoom(scroll / SCROLL_PER_NOTCH));
        }
    }
    if response.clicked()
        && let Some(pos) = response.interact_pointer_pos()
    {
        let ndc = DVec2::new(
            f64::from((pos.x - screen.min.x) / screen.width()) * 2.0 - 1.0,
            1.0 - f64::from((pos.y - screen.min.y) / screen.height()) * 2.0,
        );
        let hit = camera_ray(world, camera, ndc).and_then(|ray| pick(world, &ray));
        let mut state = world.resource_mut::<ViewerState>();
        state.selection = hit.map(|(entity, _)| entity);
        state.redraw = true;
    }
    let typing = ui.ctx().egui_wants_keyboard_input();
    if !typing {
        if ui.input(|i| i.key_pressed(egui::Key::F)) {
            frame_selection(world);
        }
        if ui.input(|i| i.key_pressed(egui::Key::H)) {
            reset_camera(world);
        }
    }
}

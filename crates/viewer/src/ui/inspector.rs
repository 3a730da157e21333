//! The inspector: the selection's transform, shading mode, material, light and camera, each edited live and
//! written back through the world (only when valid: a refused value leaves the component as it was and the reason
//! shows above); then the scene's global settings.

use bevy_ecs::{component::Component, entity::Entity, world::World};
use glam::{DQuat, DVec3, EulerRot};
use glint_scene::{Camera, Light, Material, ShadingMode, Transform, Viewer};

use super::edit::{number, vec3_row};
use crate::state::ViewerState;

/// Writes `value` into `entity` if it differs, marking the scene edited and asking for a redraw.
pub(crate) fn write<C: Component + PartialEq>(world: &mut World, entity: Entity, value: C) {
    if world.get::<C>(entity) == Some(&value) {
        return;
    }
    world.entity_mut(entity).insert(value);
    let mut state = world.resource_mut::<ViewerState>();
    state.edited = true;
    state.redraw = true;
}

/// Shows why an edit was refused (until the next refusal or dismissal).
pub(crate) fn refuse(world: &mut World, what: &str, reason: impl std::fmt::Display) {
    world.resource_mut::<ViewerState>().message = Some(format!("{what}: {reason}"));
}

/// Draws the inspector.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    let message = world.resource::<ViewerState>().message.clone();
    if let Some(message) = message {
        ui.horizontal_wrapped(|ui| {
            ui.colored_label(ui.visuals().error_fg_color, message);
            if ui.small_button("Dismiss").clicked() {
                world.resource_mut::<ViewerState>().message = None;
            }
        });
        ui.separator();
    }
    let selection = world
        .resource::<ViewerState>()
        .selection
        .filter(|&e| world.get_entity(e).is_ok());
    match selection {
        Some(entity) => {
            ui.heading(crate::label::label_of(world, entity));
            transform_section(ui, world, entity);
            if world.get::<ShadingMode>(entity).is_some() {
                shading_section(ui, world, entity);
            }
            if world.get::<Material>(entity).is_some() {
                super::material_editor::show(ui, world, entity);
            }
            if world.get::<Light>(entity).is_some() {
                super::light_editor::show(ui, world, entity);
            }
            if world.get::<Camera>(entity).is_some() {
                camera_section(ui, world, entity);
            }
        }
        None => {
            ui.label("Nothing selected: click an object in the viewport or the tree.");
        }
    }
    ui.separator();
    super::scene_settings::show(ui, world);
}

fn transform_section(ui: &mut egui::Ui, world: &mut World, entity: Entity) {
    let Some(&transform) = world.get::<Transform>(entity) else {
        return;
    };
    egui::CollapsingHeader::new("Transform")
        .default_open(true)
        .show(ui, |ui| {
            let mut t = transform;
            let (ry, rx, rz) = t.rotation.to_euler(EulerRot::YXZ);
            let mut degrees = DVec3::new(rx, ry, rz) * (180.0 / std::f64::consts::PI);
            let mut changed = vec3_row(ui, "Translation", &mut t.translation, 0.01);
            let turned = vec3_row(ui, "Rotation °", &mut degrees, 0.5);
            changed |= vec3_row(ui, "Scale", &mut t.scale, 0.01);
            if turned {
                let r = degrees * (std::f64::consts::PI / 180.0);
                t.rotation = DQuat::from_euler(EulerRot::YXZ, r.y, r.x, r.z);
            }
            if changed || turned {
                match t.validate() {
                    Ok(()) => write(world, entity, t),
                    Err(e) => refuse(world, "transform", e),
                }
            }
        });
}

/// The shading mode's buttons, named by the mode ("Flat", "Gouraud", "Phong").
fn shading_section(ui: &mut egui::Ui, world: &mut World, entity: Entity) {
    let Some(&mode) = world.get::<ShadingMode>(entity) else {
        return;
    };
    ui.horizontal(|ui| {
        ui.label("Shading");
        let mut chosen = mode;
        for (m, name) in [
            (ShadingMode::Flat, "Flat"),
            (ShadingMode::Gouraud, "Gouraud"),
            (ShadingMode::Phong, "Phong"),
        ] {
            ui.selectable_value(&mut chosen, m, name);
        }
        if chosen != mode {
            write(world, entity, chosen);
        }
    });
}

fn camera_section(ui: &mut egui::Ui, world: &mut World, entity: Entity) {
    let Some(&camera) = world.get::<Camera>(entity) else {
        return;
    };
    egui::CollapsingHeader::new("Camera").default_open(true).show(ui, |ui| {
        let viewing = world.resource::<ViewerState>().camera == Some(entity);
        if !viewing && ui.button("View through this camera").clicked() {
            crate::state::select_camera(world, entity);
        }
        let (mut near, mut far) = (camera.near(), camera.far());
        let mut fov = camera.fov_y().map(f64::to_degrees);
        let mut changed = false;
        if let Some(fov) = fov.as_mut() {
            changed |= ui
                .add(egui::Slider::new(fov, 1.0..=170.0).text("Field of view °"))
                .changed();
        }
        changed |= number(ui, "Near", &mut near, 0.01);
        changed |= number(ui, "Far", &mut far, 0.1);
        let mut viewer = camera.viewer();
        let mut msaa = camera.msaa();
        ui.horizontal(|ui| {
            ui.label("Viewer");
            ui.selectable_value(&mut viewer, Viewer::Local, "Local");
            ui.selectable_value(&mut viewer, Viewer::Infinite, "Infinite");
        });
        ui.horizontal(|ui| {
            ui.label("MSAA");
            ui.selectable_value(&mut msaa, 1, "Off");
            ui.selectable_value(&mut msaa, 4, "4×");
        });
        if changed {
            let rebuilt = match fov {
                Some(fov) => Camera::perspective(fov.to_radians(), near, far, camera.width(), camera.height()),
                None => camera_with_depth(camera, near, far),
            };
            match rebuilt.and_then(|c| c.with_background(camera.background())) {
                Ok(c) => {
                    let c = c
                        .with_encoding(camera.encoding())
                        .with_viewer(camera.viewer())
                        .with_msaa(camera.msaa())
                        .and_then(|c| c.with_detail(camera.detail()));
                    match c {
                        Ok(c) => write(world, entity, c),
                        Err(e) => refuse(world, "camera", e),
                    }
                }
                Err(e) => refuse(world, "camera", e),
            }
        }
        if viewer != camera.viewer() {
            write(world, entity, camera.with_viewer(viewer));
        }
        if msaa != camera.msaa() {
            match camera.with_msaa(msaa) {
                Ok(c) => write(world, entity, c),
                Err(e) => refuse(world, "MSAA", e),
            }
        }
    });
}

/// The same kind of camera with new depth planes (an orthographic one keeps its extent), checked by its
/// constructor.
fn camera_with_depth(camera: Camera, near: f64, far: f64) -> Result<Camera, glint_scene::CameraError> {
    match camera.kind() {
        glint_scene::Projection::Orthographic { xmag, ymag } => {
            Camera::orthographic(xmag, ymag, near, far, camera.width(), camera.height())
        }
        glint_scene::Projection::Perspective { fov_y } => {
            Camera::perspective(fov_y, near, far, camera.width(), camera.height())
        }
    }
}

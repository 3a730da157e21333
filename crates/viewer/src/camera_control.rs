//! What the viewport's mouse and keys do to its camera, as functions of the world: orbit, pan, zoom, frame the
//! selection (or the scene), reset to the camera's own pose.

use bevy_ecs::world::World;
use glint_scene::Camera;

use crate::bounds::{entity_sphere, scene_sphere};
use crate::orbit::{Orbit, apply_orbit};
use crate::state::{ViewerState, viewport_camera};

/// The vertical field of view used for panning and framing when the camera has none (orthographic), radians.
const FALLBACK_FOV: f64 = 0.8;

/// Changes the viewport camera's orbit with `change` and moves the camera there. Does nothing without a camera.
pub fn move_camera(world: &mut World, change: impl FnOnce(&mut Orbit, f64)) {
    let Some(camera) = viewport_camera(world) else { return };
    let fov = world
        .get::<Camera>(camera)
        .and_then(Camera::fov_y)
        .unwrap_or(FALLBACK_FOV);
    let Some(mut orbit) = world.resource::<ViewerState>().orbit else {
        return;
    };
    change(&mut orbit, fov);
    apply_orbit(world, camera, &orbit);
    let mut state = world.resource_mut::<ViewerState>();
    state.orbit = Some(orbit);
    state.redraw = true;
}

/// Orbits the viewport camera by a drag of `dx`, `dy` pixels.
pub fn orbit_camera(world: &mut World, dx: f64, dy: f64) {
    move_camera(world, |orbit, _| orbit.rotate(dx, dy));
}

/// Frames the selection's bounding sphere, or the whole scene's when nothing drawable is selected ("F").
pub fn frame_selection(world: &mut World) {
    let selected = world
        .resource::<ViewerState>()
        .selection
        .and_then(|e| entity_sphere(world, e));
    let Some(sphere) = selected.or_else(|| scene_sphere(world)) else {
        return;
    };
    let aspect = viewport_camera(world)
        .and_then(|c| world.get::<Camera>(c))
        .map_or(1.0, Camera::aspect);
    // Fit the narrower of the two fields of view.
    move_camera(world, |orbit, fov_y| {
        let fov_x = 2.0 * ((0.5 * fov_y).tan() * aspect).atan();
        orbit.frame(sphere, fov_y.min(fov_x));
    });
}

/// Puts the viewport camera back where the scene had it, with its own settings (the image size kept).
pub fn reset_camera(world: &mut World) {
    let Some(camera) = viewport_camera(world) else { return };
    let Some(&(pose, cam)) = world.resource::<ViewerState>().homes.get(&camera) else {
        return;
    };
    let size = world.get::<Camera>(camera).map(|c| (c.width(), c.height()));
    let cam = size.and_then(|(w, h)| cam.with_size(w, h).ok()).unwrap_or(cam);
    world.entity_mut(camera).insert((pose, cam));
    let global = pose.to_affine();
    let focus = crate::orbit::scene_focus(world);
    let mut state = world.resource_mut::<ViewerState>();
    state.orbit = Some(Orbit::from_pose(&global, focus));
    state.redraw = true;
}

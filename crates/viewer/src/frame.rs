//! One viewer frame without the window: the timeline moves the scene time, the viewport camera takes the
//! viewport's size, and the app's systems run. The runner, the tests and the benchmark share it.

use std::time::{Duration, Instant};

use bevy_app::App;
use bevy_ecs::world::World;
use glint_scene::Camera;

use crate::state::{ViewerState, viewport_camera};
use crate::timeline::{Motions, write_scene_time};

/// Advances the timeline by `wall_seconds` (if it plays), sizes the viewport camera to `width`×`height` pixels,
/// and runs `app.update()`. Returns how long the update took.
pub fn frame_step(app: &mut App, wall_seconds: f64, width: u32, height: u32) -> Duration {
    let world = app.world_mut();
    world.init_resource::<ViewerState>();
    let length = Motions::of(world).length();
    let time = {
        let mut state = world.resource_mut::<ViewerState>();
        state.timeline.advance(wall_seconds, length);
        state.timeline.time
    };
    write_scene_time(world, time);
    if let Some(camera) = viewport_camera(world) {
        size_camera(world, camera, width, height);
    }
    let started = Instant::now();
    app.update();
    started.elapsed()
}

/// Gives `camera` an image of `width`×`height` pixels (for its aspect ratio), if it has another.
fn size_camera(world: &mut World, camera: bevy_ecs::entity::Entity, width: u32, height: u32) {
    let Some(cam) = world.get::<Camera>(camera).copied() else {
        return;
    };
    if (cam.width(), cam.height()) == (width, height) {
        return;
    }
    if let Ok(sized) = cam.with_size(width.max(1), height.max(1)) {
        world.entity_mut(camera).insert(sized);
    }
}

/// The viewer should draw again at once: the timeline plays something, or the UI asked (a drag in progress, an
/// edit just made, a background job's result).
pub fn wants_continuous_redraw(world: &mut World) -> bool {
    let playing = world.get_resource::<ViewerState>().is_some_and(|s| s.timeline.playing);
    let asked = world
        .get_resource_mut::<ViewerState>()
        .is_some_and(|mut s| std::mem::take(&mut s.redraw));
    asked || (playing && !Motions::of(world).is_empty())
}

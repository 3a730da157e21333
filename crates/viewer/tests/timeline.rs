//! The timeline drives the scene time: pausing stops it, the time slider scrubs it (and the spinning object with
//! it), playing advances it at the chosen speed and loops; the panel lists what animates.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use glam::DVec3;
use glint_motion::{SceneTime, Spin};
use glint_scene::mesh::primitives;
use glint_scene::{Camera, Material, Meshes, ShadingMode, Transform};
use glint_viewer::{NodeLabel, ViewerState, frame_step};

fn spinning_app() -> bevy_app::App {
    let mut app = plugins_app();
    let world = app.world_mut();
    let mesh = world.resource_mut::<Meshes>().add(primitives::cube());
    let spin = Spin::new(DVec3::Y, 1.0).expect("a spin");
    world.spawn((
        mesh,
        Transform::IDENTITY,
        Material::default(),
        ShadingMode::Phong,
        spin,
        NodeLabel("top".into()),
    ));
    let camera = Camera::perspective(0.8, 0.1, 50.0, WIDTH, HEIGHT).expect("a camera");
    let pose = Transform::looking_at(DVec3::new(0.0, 1.0, 4.0), DVec3::ZERO, DVec3::Y).expect("a pose");
    world.spawn((camera, pose));
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    app
}

#[test]
fn pausing_scrubbing_and_playing_drive_the_scene_time() {
    let mut h = harness(spinning_app(), 1000.0, 700.0);
    h.run();
    h.get_by_label_contains("spin on top");
    h.get_by_label("Pause").click();
    h.run();
    assert!(!h.state().world().resource::<ViewerState>().timeline.playing);
    h.get_by_role_and_label(glint_viewer::egui::Role::Slider, "Time")
        .set_value_accesskit(2.5);
    h.run();
    let world = h.state().world();
    assert_eq!(world.resource::<SceneTime>().elapsed(), 2.5);
    let top = named(h.state_mut(), "top");
    let rotation = h.state().world().get::<Transform>(top).map(|t| t.rotation);
    let expected = glam::DQuat::from_axis_angle(DVec3::Y, 2.5);
    assert!(
        rotation.is_some_and(|r| r.angle_between(expected) < 1e-9),
        "the spin follows the scrubbed time: {rotation:?}"
    );
    // Playing at speed 2: a second of wall time is two of scene time, looping at the default length (10 s).
    h.get_by_label("Play").click();
    h.run();
    let app = h.state_mut();
    app.world_mut().resource_mut::<ViewerState>().timeline.speed = 2.0;
    frame_step(app, 1.0, WIDTH, HEIGHT);
    assert!((app.world().resource::<SceneTime>().elapsed() - 4.5).abs() < 1e-9);
    frame_step(app, 3.0, WIDTH, HEIGHT);
    assert!(
        (app.world().resource::<SceneTime>().elapsed() - 0.5).abs() < 1e-9,
        "looped at 10 s"
    );
}

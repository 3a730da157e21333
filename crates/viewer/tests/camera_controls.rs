//! The viewport camera's controls keep the scene in view: orbiting, panning back and forth, zooming, framing the
//! scene or the selection, and resetting to the scene's own camera.

mod common;

use common::*;
use glint_scene::Transform;
use glint_viewer::camera_control::{frame_selection, move_camera, orbit_camera, reset_camera};
use glint_viewer::{ViewerState, frame_step};

/// Pixels that are not the background.
fn drawn(image: &image::RgbaImage) -> usize {
    let background = *image.get_pixel(0, 0);
    image.pixels().filter(|p| **p != background).count()
}

#[test]
fn orbiting_framing_and_resetting_keep_the_scene_in_view() {
    let mut renderer = gpu();
    let mut app = default_scene_app();
    let camera = glint_viewer::state::viewport_camera(app.world_mut()).expect("a camera");
    let home = *app.world().get::<Transform>(camera).expect("a pose");
    let first = drawn(&viewport_image(&mut renderer, &mut app));
    println!("home: {first} pixels drawn");
    assert!(first > 1000);

    orbit_camera(app.world_mut(), 120.0, 40.0);
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    let orbited = drawn(&viewport_image(&mut renderer, &mut app));
    println!("orbited: {orbited} pixels drawn");
    assert!(orbited > 1000, "the scene stays in view while orbiting");

    move_camera(app.world_mut(), |orbit, fov| {
        orbit.pan(30.0, 0.0, f64::from(HEIGHT), fov)
    });
    move_camera(app.world_mut(), |orbit, _| orbit.zoom(2.0));
    frame_selection(app.world_mut());
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    let framed = drawn(&viewport_image(&mut renderer, &mut app));
    println!("framed: {framed} pixels drawn");
    assert!(framed > 1000, "framing the scene shows it");

    let torus = named(&mut app, "gouraud torus");
    app.world_mut().resource_mut::<ViewerState>().selection = Some(torus);
    frame_selection(app.world_mut());
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    let close = drawn(&viewport_image(&mut renderer, &mut app));
    println!("framed the torus: {close} pixels drawn");
    assert!(
        close > first,
        "the framed torus fills more of the view than the whole scene did"
    );

    reset_camera(app.world_mut());
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    assert_eq!(
        app.world().get::<Transform>(camera),
        Some(&home),
        "reset: the scene's own pose"
    );
}

#[test]
fn dragging_in_the_viewport_orbits_the_camera_the_wheel_zooms_and_f_frames_the_selection() {
    let mut h = harness(default_scene_app(), 1000.0, 700.0);
    h.run();
    let camera = glint_viewer::state::viewport_camera(h.state_mut().world_mut()).expect("a camera");
    let [x, y, w, hgt] = h
        .state()
        .world()
        .resource::<ViewerState>()
        .viewport
        .expect("the viewport's rectangle");
    let start = glint_viewer::egui::pos2(x + 0.5 * w, y + 0.5 * hgt);
    let orbit = |h: &egui_kittest::Harness<'_, bevy_app::App>| {
        h.state().world().resource::<ViewerState>().orbit.expect("an orbit")
    };
    let before = orbit(&h);
    let pose = *h.state().world().get::<Transform>(camera).expect("a pose");
    h.hover_at(start);
    h.drag_at(start);
    h.run();
    for step in 1..=4 {
        h.hover_at(start + glint_viewer::egui::vec2(10.0 * step as f32, 0.0));
        h.run();
    }
    h.drop_at(start + glint_viewer::egui::vec2(40.0, 0.0));
    h.run();
    let after = orbit(&h);
    println!("yaw {} → {}", before.yaw, after.yaw);
    assert!((after.yaw - (before.yaw - 40.0 * glint_viewer::orbit::RADIANS_PER_PIXEL)).abs() < 1e-9);
    assert!(
        (after.distance - before.distance).abs() < 1e-12,
        "orbiting keeps the distance"
    );
    assert_ne!(
        h.state().world().get::<Transform>(camera),
        Some(&pose),
        "the camera moved"
    );

    h.hover_at(start);
    h.event(glint_viewer::egui::Event::MouseWheel {
        unit: glint_viewer::egui::MouseWheelUnit::Point,
        delta: glint_viewer::egui::vec2(0.0, 50.0),
        phase: glint_viewer::egui::TouchPhase::Move,
        modifiers: glint_viewer::egui::Modifiers::NONE,
        source: glint_viewer::egui::MouseWheelSource::Wheel,
    });
    h.run();
    let zoomed = orbit(&h);
    assert!(
        zoomed.distance < after.distance,
        "the wheel zoomed in: {} → {}",
        after.distance,
        zoomed.distance
    );

    let torus = named(h.state_mut(), "gouraud torus");
    h.state_mut().world_mut().resource_mut::<ViewerState>().selection = Some(torus);
    h.key_press(glint_viewer::egui::Key::F);
    h.run();
    let framed = orbit(&h);
    let torus_at = h
        .state()
        .world()
        .get::<glint_scene::GlobalTransform>(torus)
        .map(|g| g.translation());
    assert!(
        (framed.target - torus_at.unwrap_or_default()).length() < 0.5,
        "F aimed at the torus: {:?}",
        framed.target
    );
}

//! Propagation and eye-space state through a real App.

use bevy_app::App;
use bevy_ecs::prelude::*;
use glam::{DQuat, DVec3, DVec4};
use glint_motion::{EyeLights, ModelViews, MotionPlugin};
use glint_scene::prelude::*;

fn app() -> App {
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    app
}

#[test]
fn child_world_transform_composes_parent_and_local() {
    let mut app = app();
    let parent = app
        .world_mut()
        .spawn(Transform::from_xyz(1.0, 0.0, 0.0).with_rotation(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2)))
        .id();
    let child = app
        .world_mut()
        .spawn((Transform::from_xyz(0.0, 0.0, 2.0), ChildOf(parent)))
        .id();
    app.update();
    let g = app.world().get::<GlobalTransform>(child).unwrap();
    assert!(
        (g.translation() - DVec3::new(3.0, 0.0, 0.0)).length() < 1e-12,
        "{}",
        g.translation()
    );
}

#[test]
fn light_child_of_camera_is_fixed_in_eye_space() {
    let mut app = app();
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    for eye in [DVec3::new(0.0, 0.0, 5.0), DVec3::new(7.0, 3.0, -2.0)] {
        let pose = Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap();
        let cam = app.world_mut().spawn((camera, pose)).id();
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(0.5, 1.0, 0.0), ChildOf(cam)));
        app.update();
        let lights = &app.world().get::<EyeLights>(cam).unwrap().0;
        let headlight = lights
            .iter()
            .find(|l| (l.position - DVec4::new(0.5, 1.0, 0.0, 1.0)).length() < 1e-12);
        assert!(
            headlight.is_some(),
            "headlight at (0.5, 1, 0) in eye space from {eye}: {lights:?}"
        );
    }
}

#[test]
fn model_view_is_composed_in_f64_far_from_the_origin() {
    let mut app = app();
    let far = DVec3::new(1e7, -3e7, 2e7);
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    let cam = app
        .world_mut()
        .spawn((
            camera,
            Transform::looking_at(far + DVec3::Z * 10.0, far, DVec3::Y).unwrap(),
        ))
        .id();
    let mesh = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(glint_scene::mesh::primitives::cube());
    app.world_mut()
        .spawn((mesh, Transform::from_translation(far + DVec3::new(0.25, 0.0, 0.0))));
    app.update();
    let views = &app.world().get::<ModelViews>(cam).unwrap().0;
    let t = views[0].model_view.translation;
    assert!((t - DVec3::new(0.25, 0.0, -10.0)).length() < 1e-8, "{t}");
}

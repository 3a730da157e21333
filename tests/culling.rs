//! Frustum culling: drawables wholly outside a camera's view are neither drawn nor lit — the frame holds only what
//! the camera sees, and its picture is the same pixel for pixel as without them — and a drawable entering the view
//! appears in that frame.

mod common;

use common::*;
use glam::DVec3;
use glint_motion::ModelViews;
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

/// Three spheres in view (one per mode) under a point light, seen from +Z.
fn visible_scene() -> (bevy_app::App, bevy_ecs::entity::Entity) {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 6.0));
    for (i, mode) in ShadingMode::ALL.into_iter().enumerate() {
        spawn_object(
            &mut app,
            primitives::uv_sphere(24, 12).unwrap(),
            Transform::from_xyz(i as f64 * 1.3 - 1.3, 0.0, 0.0).with_scale(DVec3::splat(0.5)),
            shiny(SpecularModel::Phong, 30.0),
            mode,
        );
    }
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(1.0, 2.0, 4.0)));
    (app, camera)
}

fn objects_seen(app: &bevy_app::App, camera: bevy_ecs::entity::Entity) -> usize {
    app.world().get::<ModelViews>(camera).unwrap().views().len()
}

fn objects_outside_the_view_are_not_drawn_and_change_no_pixel() {
    let mut renderer = gpu();
    let (mut plain, camera) = visible_scene();
    plain.update();
    let before = renderer.render(plain.world(), camera).unwrap();
    let (mut crowded, crowded_camera) = visible_scene();
    // 200 spheres behind the camera, beside the view, above it and beyond the far plane (20).
    for k in 0..200 {
        let at = match k % 4 {
            0 => DVec3::new(0.0, 0.0, 8.0 + k as f64 * 0.1),
            1 => DVec3::new(-30.0 - k as f64 * 0.1, 0.0, 0.0),
            2 => DVec3::new(0.0, 25.0, 0.0),
            _ => DVec3::new(0.0, 0.0, -30.0 - k as f64 * 0.1),
        };
        spawn_object(
            &mut crowded,
            primitives::uv_sphere(24, 12).unwrap(),
            Transform::from_xyz(at.x, at.y, at.z),
            shiny(SpecularModel::BlinnPhong, 10.0),
            ShadingMode::Gouraud,
        );
    }
    crowded.update();
    assert_eq!(
        objects_seen(&crowded, crowded_camera),
        3,
        "only the three in view are in the frame"
    );
    let after = renderer.render(crowded.world(), crowded_camera).unwrap();
    assert_eq!(renderer.last_stats().objects, 3, "only they were uploaded and drawn");
    let everywhere = Mask::all(WIDTH, HEIGHT);
    let stats = glint_reference::compare(&after, &before, &everywhere).unwrap();
    println!("with 200 objects outside the view against without: {stats}");
    assert_eq!(stats.max, 0.0, "{stats}");
}

fn a_drawable_moving_into_the_view_appears_in_that_frame() {
    let mut renderer = gpu();
    let (mut app, camera) = visible_scene();
    let mover = spawn_object(
        &mut app,
        primitives::cube(),
        Transform::from_xyz(0.0, 40.0, 0.0).with_scale(DVec3::splat(0.4)),
        shiny(SpecularModel::Phong, 20.0),
        ShadingMode::Phong,
    );
    app.update();
    assert_eq!(objects_seen(&app, camera), 3);
    renderer.render(app.world(), camera).unwrap();
    app.world_mut()
        .entity_mut(mover)
        .insert(Transform::from_xyz(0.0, 1.2, 0.0).with_scale(DVec3::splat(0.4)));
    app.update();
    assert_eq!(objects_seen(&app, camera), 4, "the cube entered the view");
    let (image, reference) = render_both(&mut renderer, &app, camera);
    let mask = Mask::object_interiors(&reference, 1);
    let stats = compare("after the cube came in", &image, &reference, &mask);
    assert!(stats.max <= 1.0, "{stats}");
    let views = app.world().get::<ModelViews>(camera).unwrap().views();
    let slot = views.iter().position(|v| v.entity == mover).unwrap() as u32;
    let cube_pixels = reference.object.iter().filter(|&&o| o == Some(slot)).count();
    assert!(cube_pixels > 100, "the cube is on screen ({cube_pixels} pixels)");
}

on_each_backend!(
    objects_outside_the_view_are_not_drawn_and_change_no_pixel,
    a_drawable_moving_into_the_view_appears_in_that_frame,
);

//! The four light-motion modes and the headlight, proved by invariants on computed and rendered results: all are
//! shapes of one scene graph under `p_eye = V · G_light · p_local`.

mod common;

use std::sync::Arc;

use bevy_app::App;
use bevy_ecs::prelude::*;
use common::*;
use glam::{DQuat, DVec3, DVec4};
use glint_motion::animation::{Channel, Interpolation, Keys};
use glint_motion::{
    AnimationClip, AnimationPlayer, EyeLights, ModelViews, Orbit, Repeat, SceneTime, Spin, TimeStep, ViewMatrices,
};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;
use glint_scene::{SurfacePoint, shade};

fn manual_time(app: &mut App) {
    app.world_mut().resource_mut::<SceneTime>().set_step(TimeStep::Manual);
}

fn at(app: &mut App, t: f64) {
    app.world_mut().resource_mut::<SceneTime>().set_elapsed(t);
    app.update();
}

fn matte() -> Material {
    Material::new(
        DVec4::new(0.1, 0.1, 0.1, 1.0),
        DVec4::new(0.7, 0.6, 0.5, 1.0),
        DVec4::new(0.0, 0.0, 0.0, 1.0),
        1.0,
        SpecularModel::Phong,
    )
    .unwrap()
}

/// Gouraud's vertex stage in f64: each vertex lit with its eye-space position and normal.
fn vertex_colours(app: &App, camera: Entity, object: Entity, mesh: &Mesh) -> Vec<DVec4> {
    let world = app.world();
    let view = *world.get::<ModelViews>(camera).unwrap().get(object).unwrap();
    let lights = &world.get::<EyeLights>(camera).unwrap().0;
    let material = world.get::<Material>(object).unwrap();
    let ambient = world.resource::<GlobalAmbient>().0;
    mesh.positions()
        .iter()
        .zip(mesh.normals())
        .map(|(p, n)| {
            let point = SurfacePoint::local_viewer(
                view.model_view.transform_point3(p.as_dvec3()),
                view.normal_matrix * n.as_dvec3(),
            );
            shade(&point, material, lights, ambient).clamp(DVec4::ZERO, DVec4::ONE)
        })
        .collect()
}

/// Mode 1: the light is a child of the object, so it turns with it. (Specular is off: it depends on where the
/// viewer is relative to the object, which changes as the object turns.)
fn light_child_of_a_spinning_object_keeps_every_gouraud_vertex_colour() {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 1.0, 5.0));
    manual_time(&mut app);
    let mesh = primitives::uv_sphere(16, 8).unwrap();
    let object = spawn_object(
        &mut app,
        mesh.clone(),
        Transform::IDENTITY,
        matte(),
        ShadingMode::Gouraud,
    );
    app.world_mut()
        .entity_mut(object)
        .insert(Spin::new(DVec3::new(0.3, 1.0, 0.2), 1.3).unwrap());
    let light = Light::point().with_attenuation(Attenuation::new(1.0, 0.1, 0.0).unwrap());
    app.world_mut()
        .spawn((light, Transform::from_xyz(1.5, 1.0, 1.0), ChildOf(object)));
    at(&mut app, 0.0);
    let first = vertex_colours(&app, camera, object, &mesh);
    let mut renderer = gpu();
    let mut images = Vec::new();
    for t in [0.4, 1.1, 2.9] {
        at(&mut app, t);
        let colours = vertex_colours(&app, camera, object, &mesh);
        let worst = first
            .iter()
            .zip(&colours)
            .map(|(a, b)| (*a - *b).abs().max_element())
            .fold(0.0, f64::max);
        println!("t = {t}: largest vertex colour change {worst:.2e}");
        assert!(worst < 1e-9, "t = {t}: {worst}");
        images.push(renderer.render(app.world(), camera).unwrap());
    }
    assert_ne!(images[0], images[1], "the object does turn on screen");
}

/// The point of the unit sphere centred at the origin where the light at `light` reflects towards `eye`: n bisects
/// l and v (fixed-point iteration, converges for lights and eye outside the sphere).
fn reflection_point(light: DVec3, eye: DVec3) -> DVec3 {
    let mut p = (light.normalize() + eye.normalize()).normalize();
    for _ in 0..200 {
        p = ((light - p).normalize() + (eye - p).normalize()).normalize();
    }
    p
}

fn to_pixel(app: &App, camera: Entity, p: DVec3) -> (f64, f64) {
    let m = app.world().get::<ViewMatrices>(camera).unwrap();
    let clip = m.projection * m.view.transform_point3(p).extend(1.0);
    (
        (clip.x / clip.w + 1.0) / 2.0 * f64::from(WIDTH),
        (1.0 - clip.y / clip.w) / 2.0 * f64::from(HEIGHT),
    )
}

fn brightest(image: &image::RgbaImage) -> (f64, f64) {
    let (x, y, _) = image
        .enumerate_pixels()
        .max_by_key(|(_, _, p)| p.0[..3].iter().map(|&c| u32::from(c)).sum::<u32>())
        .unwrap();
    (f64::from(x) + 0.5, f64::from(y) + 0.5)
}

/// Mode 2: objects fixed, the light moves.
fn orbiting_light_moves_the_highlight_along_the_exact_reflection_point() {
    let eye = DVec3::new(0.0, 0.0, 5.0);
    let (mut app, camera) = app_with_camera(eye);
    manual_time(&mut app);
    let shiny = Material::new(
        DVec4::new(0.05, 0.0, 0.0, 1.0),
        DVec4::new(0.3, 0.05, 0.05, 1.0),
        DVec4::ONE,
        120.0,
        SpecularModel::Phong,
    )
    .unwrap();
    spawn_object(
        &mut app,
        primitives::uv_sphere(96, 48).unwrap(),
        Transform::IDENTITY,
        shiny,
        ShadingMode::Phong,
    );
    let orbit = Orbit::new(DVec3::ZERO, DVec3::new(0.0, 1.5, 4.0), DVec3::new(0.2, 1.0, 0.0), 0.8).unwrap();
    let light = app.world_mut().spawn((Light::point(), orbit)).id();
    let mut renderer = gpu();
    for t in [0.0, 0.5, 1.0, 1.6] {
        at(&mut app, t);
        let position = app.world().get::<GlobalTransform>(light).unwrap().translation();
        let exact = to_pixel(&app, camera, reflection_point(position, eye));
        let found = brightest(&renderer.render(app.world(), camera).unwrap());
        let distance = ((exact.0 - found.0).powi(2) + (exact.1 - found.1).powi(2)).sqrt();
        println!(
            "t = {t}: exact highlight ({:.1}, {:.1}), brightest pixel ({:.1}, {:.1}): {distance:.2} px",
            exact.0, exact.1, found.0, found.1
        );
        assert!(distance <= 2.0, "t = {t}: {distance:.2} px");
    }
}

/// Worst difference over the interior of the object (1-pixel erosion of its silhouette).
fn interior_difference(
    a: &image::RgbaImage,
    b: &image::RgbaImage,
    app: &App,
    camera: Entity,
) -> glint_reference::DiffStats {
    let reference = glint_reference::render(app.world(), camera).unwrap();
    glint_reference::compare(a, b, &Mask::object_interiors(&reference, 1)).unwrap()
}

/// Mode 3: the light fixed, the object moves: a sphere with analytic normals turning about its centre looks the
/// same at every angle.
fn static_light_on_a_sphere_spinning_about_its_centre_gives_an_unchanging_image() {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.5, 5.0));
    manual_time(&mut app);
    let object = spawn_object(
        &mut app,
        primitives::uv_sphere(256, 128).unwrap(),
        Transform::IDENTITY,
        shiny(SpecularModel::BlinnPhong, 16.0),
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(object)
        .insert(Spin::new(DVec3::new(1.0, 2.0, 0.5), 0.9).unwrap());
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(2.0, 2.0, 3.0)));
    let mut renderer = gpu();
    at(&mut app, 0.0);
    let first = renderer.render(app.world(), camera).unwrap();
    for t in [0.37, 1.3, 4.0] {
        at(&mut app, t);
        let image = renderer.render(app.world(), camera).unwrap();
        let stats = interior_difference(&first, &image, &app, camera);
        println!("t = {t}: {stats}");
        assert!(stats.max <= 1.0, "t = {t}: {stats}");
    }
}

fn clip() -> Arc<AnimationClip> {
    let translation = Channel::new(
        vec![0.0, 1.0, 2.0],
        Keys::Translation(vec![
            DVec3::new(-1.0, 0.0, 0.0),
            DVec3::new(0.5, 0.6, -0.5),
            DVec3::new(1.0, -0.3, 0.2),
        ]),
        Interpolation::Linear,
    )
    .unwrap();
    let rotation = Channel::new(
        vec![0.0, 2.0],
        Keys::Rotation(vec![DQuat::IDENTITY, DQuat::from_rotation_y(2.5)]),
        Interpolation::Linear,
    )
    .unwrap();
    Arc::new(AnimationClip::new("wander", vec![translation, rotation]))
}

/// Mode 4: both animated independently. Stepping the schedule frame by frame to time t gives the same image as a
/// scene built directly in the state at t.
fn stepping_to_time_t_gives_the_image_of_the_scene_built_at_t() {
    let eye = DVec3::new(0.0, 1.0, 6.0);
    let orbit = Orbit::new(DVec3::ZERO, DVec3::new(3.0, 1.0, 2.0), DVec3::Y, 1.7).unwrap();
    let material = shiny(SpecularModel::Phong, 30.0);
    let (mut stepped, camera) = app_with_camera(eye);
    stepped
        .world_mut()
        .resource_mut::<SceneTime>()
        .set_step(TimeStep::Fixed(1.0 / 30.0));
    let object = spawn_object(
        &mut stepped,
        primitives::torus(1.0, 0.35, 48, 24).unwrap(),
        Transform::IDENTITY,
        material,
        ShadingMode::Gouraud,
    );
    stepped
        .world_mut()
        .entity_mut(object)
        .insert(AnimationPlayer::playing(clip(), Repeat::Loop));
    stepped.world_mut().spawn((Light::point(), orbit));
    for _ in 0..37 {
        stepped.update();
    }
    let t = stepped.world().resource::<SceneTime>().elapsed();
    assert!((t - 37.0 / 30.0).abs() < 1e-9);

    let (mut direct, direct_camera) = app_with_camera(eye);
    let mut pose = Transform::IDENTITY;
    clip().apply(t, &mut pose);
    spawn_object(
        &mut direct,
        primitives::torus(1.0, 0.35, 48, 24).unwrap(),
        pose,
        material,
        ShadingMode::Gouraud,
    );
    direct
        .world_mut()
        .spawn((Light::point(), Transform::from_translation(orbit.translation_at(t))));
    direct.update();

    let mut renderer = gpu();
    let a = renderer.render(stepped.world(), camera).unwrap();
    let b = renderer.render(direct.world(), direct_camera).unwrap();
    assert_eq!(a, b, "t = {t}");
}

/// The headlight: a light that is a child of the camera is fixed in eye space, so a camera orbiting a sphere sees
/// the same image from every angle.
fn headlight_image_is_independent_of_camera_orbit() {
    let mut app = App::new();
    app.add_plugins(glint::DefaultPlugins);
    manual_time(&mut app);
    let camera = Camera::perspective(0.7, 0.5, 20.0, WIDTH, HEIGHT).unwrap();
    let axis = DVec3::new(0.3, 1.0, -0.2).normalize();
    let offset = axis.any_orthonormal_vector() * 5.0;
    let pose = Transform::looking_at(offset, DVec3::ZERO, axis).unwrap();
    let orbit = Orbit::new(DVec3::ZERO, offset, axis, 0.7).unwrap();
    let spin = Spin::new(axis, 0.7).unwrap().with_start(0.0, pose.rotation).unwrap();
    let cam = app.world_mut().spawn((camera, orbit, spin)).id();
    let headlight = Light::point().with_attenuation(Attenuation::new(0.5, 0.1, 0.0).unwrap());
    app.world_mut()
        .spawn((headlight, Transform::from_xyz(0.8, 0.6, 0.0), ChildOf(cam)));
    spawn_object(
        &mut app,
        primitives::uv_sphere(256, 128).unwrap(),
        Transform::IDENTITY,
        shiny(SpecularModel::Phong, 20.0),
        ShadingMode::Phong,
    );
    let mut renderer = gpu();
    at(&mut app, 0.0);
    let first = renderer.render(app.world(), cam).unwrap();
    for t in [0.5, 2.0, 5.5] {
        at(&mut app, t);
        let eye = app.world().get::<GlobalTransform>(cam).unwrap().translation();
        let image = renderer.render(app.world(), cam).unwrap();
        let stats = interior_difference(&first, &image, &app, cam);
        println!("t = {t}: camera at {eye:.2}: {stats}");
        assert!(stats.max <= 1.0, "t = {t}: {stats}");
    }
}

on_each_backend!(
    light_child_of_a_spinning_object_keeps_every_gouraud_vertex_colour,
    orbiting_light_moves_the_highlight_along_the_exact_reflection_point,
    static_light_on_a_sphere_spinning_about_its_centre_gives_an_unchanging_image,
    stepping_to_time_t_gives_the_image_of_the_scene_built_at_t,
    headlight_image_is_independent_of_camera_orbit,
);

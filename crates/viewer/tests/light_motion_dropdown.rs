//! The light-motion dropdown re-parents a light live, keeping where it is in the world: as a headlight (a child of
//! the viewport camera) the viewport stays the same while the camera orbits a sphere, where a light fixed in the
//! world lights another side from each angle.

mod common;

use bevy_ecs::hierarchy::ChildOf;
use common::*;
use egui_kittest::kittest::Queryable;
use glam::{DVec3, DVec4};
use glint_scene::mesh::primitives;
use glint_scene::{Camera, GlobalTransform, Light, Material, Meshes, ShadingMode, SpecularModel, Transform};
use glint_viewer::camera_control::orbit_camera;
use glint_viewer::orbit::RADIANS_PER_PIXEL;
use glint_viewer::{NodeLabel, frame_step};

/// Sectors of the sphere about +Y: an orbit by a multiple of 2π/SECTORS about it maps the mesh onto itself.
const SECTORS: u32 = 64;

/// A shiny sphere at the origin, a point light off to one side, a camera on +Z looking at the sphere.
fn sphere_app() -> bevy_app::App {
    let mut app = plugins_app();
    let world = app.world_mut();
    let mesh = world
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(SECTORS, 32).expect("a sphere"));
    let material = Material::new(
        DVec4::new(0.1, 0.1, 0.1, 1.0),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::new(0.8, 0.8, 0.8, 1.0),
        30.0,
        SpecularModel::Phong,
    )
    .expect("a valid material");
    world.spawn((
        mesh,
        Transform::IDENTITY,
        material,
        ShadingMode::Phong,
        NodeLabel("ball".into()),
    ));
    world.spawn((
        Light::point(),
        Transform::from_xyz(2.0, 1.5, 3.0),
        NodeLabel("lamp".into()),
    ));
    let camera = Camera::perspective(0.6, 0.5, 20.0, WIDTH, HEIGHT).expect("a valid camera");
    let pose = Transform::looking_at(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y).expect("a valid pose");
    world.spawn((camera, pose, NodeLabel("eye".into())));
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    app
}

/// Orbits the viewport camera by an eighth of a turn (8 of the sphere's sectors) and runs a frame.
fn orbit_an_eighth(app: &mut bevy_app::App) {
    let pixels = -(std::f64::consts::TAU * 8.0 / f64::from(SECTORS)) / RADIANS_PER_PIXEL;
    orbit_camera(app.world_mut(), pixels, 0.0);
    frame_step(app, 0.0, WIDTH, HEIGHT);
}

#[test]
fn headlight_reparents_the_light_to_the_camera_and_the_viewport_stays_the_same_while_orbiting() {
    let mut renderer = gpu();
    let mut h = harness(sphere_app(), 1000.0, 700.0);
    h.run();
    let lamp = named(h.state_mut(), "lamp");
    let eye = named(h.state_mut(), "eye");

    // Fixed in the world: orbiting shows another side of the lighting.
    let fixed_before = viewport_image(&mut renderer, h.state_mut());
    orbit_an_eighth(h.state_mut());
    let fixed_after = viewport_image(&mut renderer, h.state_mut());
    let fixed_change = max_difference(&fixed_before, &fixed_after);
    println!("fixed light: orbiting changed pixels by up to {fixed_change}/255");
    assert!(fixed_change > 20, "a light fixed in the world lights another side");

    let world_position = h.state().world().get::<GlobalTransform>(lamp).map(|g| g.translation());
    h.get_by_label("lamp").click();
    h.run();
    h.get_by_label("Light motion").click();
    h.run();
    h.get_by_label("Headlight").click();
    h.run();
    let parent = h.state().world().get::<ChildOf>(lamp).map(ChildOf::parent);
    assert_eq!(parent, Some(eye), "the headlight is a child of the viewport camera");
    let kept = h.state().world().get::<GlobalTransform>(lamp).map(|g| g.translation());
    let moved = (kept.unwrap_or(DVec3::NAN) - world_position.unwrap_or(DVec3::NAN)).length();
    assert!(
        moved < 1e-9,
        "re-parenting kept the light's world position (moved by {moved})"
    );

    let head_before = viewport_image(&mut renderer, h.state_mut());
    orbit_an_eighth(h.state_mut());
    let head_after = viewport_image(&mut renderer, h.state_mut());
    let head_change = max_difference(&head_before, &head_after);
    println!("headlight: orbiting changed pixels by up to {head_change}/255");
    assert!(
        head_change <= 1,
        "the headlight's image is the same from every orbit angle"
    );
}

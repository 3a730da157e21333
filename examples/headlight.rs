//! The headlight — a light fixed in eye space: the light is a child of the camera, and the camera orbits a torus;
//! wherever the camera goes, the lit side faces it. Writes `out/headlight/`.
//!
//! `cargo run --release --example headlight`

use bevy_ecs::hierarchy::ChildOf;
use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    let start = DVec3::new(0.0, 2.0, 6.0);
    let pose = Transform::looking_at(start, DVec3::ZERO, DVec3::Y)?;
    let orbit = Orbit::new(DVec3::ZERO, start, DVec3::Y, 0.5)?;
    let spin = Spin::new(DVec3::Y, 0.5)?.with_start(0.0, pose.rotation)?;
    let cam = app
        .world_mut()
        .spawn((Camera::perspective(0.8, 0.1, 50.0, 320, 240)?, orbit, spin))
        .id();
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(0.5, 0.5, 0.0), ChildOf(cam)));
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.9, 0.8, 0.3, 1.0),
        DVec4::ONE,
        40.0,
        SpecularModel::Phong,
    )?;
    spawn_drawable(
        app.world_mut(),
        primitives::torus(1.2, 0.45, 64, 32)?,
        Transform::IDENTITY,
        material,
        ShadingMode::Phong,
    );
    record_example(&mut app, cam, "headlight", 24, 2.0)
}

//! Light motion 3 — the light fixed, the objects move: a spinning cube and a bobbing sphere pass under a fixed
//! directional light. Writes `out/objects_move_under_static_light/`.
//!
//! `cargo run --release --example objects_move_under_static_light`

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 2.0, 7.0))?;
    let material = Material::new(
        DVec4::splat(0.2),
        DVec4::new(0.4, 0.8, 0.4, 1.0),
        DVec4::splat(0.8),
        30.0,
        SpecularModel::Phong,
    )?;
    let cube = spawn_drawable(
        app.world_mut(),
        primitives::cube(),
        Transform::IDENTITY.with_scale(DVec3::splat(0.7)),
        material,
        ShadingMode::Gouraud,
    );
    app.world_mut().entity_mut(cube).insert((
        Transform::from_xyz(1.3, 0.0, 0.0).with_scale(DVec3::splat(0.7)),
        Spin::new(DVec3::new(1.0, 1.0, 0.0), 1.5)?,
    ));
    let sphere = spawn_drawable(
        app.world_mut(),
        primitives::uv_sphere(48, 24)?,
        Transform::IDENTITY,
        material,
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(sphere)
        .insert(Bob::new(DVec3::new(-1.3, 0.0, 0.0), DVec3::Y, 0.8, 0.5)?);
    app.world_mut().spawn(Light::directional(DVec3::new(0.5, 1.0, 0.8))?);
    record_example(&mut app, cam, "objects_move_under_static_light", 24, 12.0)
}

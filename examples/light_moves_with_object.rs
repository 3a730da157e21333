//! Light motion 1 — the light moves with its object: a lamp that is a child of a spinning torus turns with it, so
//! the lit side of the torus stays the same while the torus turns. Writes `out/light_moves_with_object/`.
//!
//! `cargo run --release --example light_moves_with_object`

use bevy_ecs::hierarchy::ChildOf;
use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 2.0, 6.0))?;
    let material = Material::new(
        DVec4::splat(0.2),
        DVec4::new(0.9, 0.5, 0.2, 1.0),
        DVec4::ONE,
        40.0,
        SpecularModel::Phong,
    )?;
    let torus = spawn_drawable(
        app.world_mut(),
        primitives::torus(1.2, 0.45, 64, 32)?,
        Transform::IDENTITY,
        material,
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(torus)
        .insert(Spin::new(DVec3::new(0.4, 1.0, 0.0), 1.0)?);
    let lamp = Light::point().with_attenuation(Attenuation::new(1.0, 0.2, 0.0)?);
    app.world_mut()
        .spawn((lamp, Transform::from_xyz(2.0, 1.0, 0.0), ChildOf(torus)));
    record_example(&mut app, cam, "light_moves_with_object", 24, 12.0)
}

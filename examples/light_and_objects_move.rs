//! Light motion 4 — both move independently: a torus follows a keyframe clip (translation and rotation, LINEAR,
//! looping) while a light orbits on its own. Writes `out/light_and_objects_move/`.
//!
//! `cargo run --release --example light_and_objects_move`

use std::sync::Arc;

use glam::{DQuat, DVec3, DVec4};
use glint::motion::animation::{Channel, Interpolation, Keys};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 2.5, 7.0))?;
    let path = Keys::Translation(vec![
        DVec3::new(-1.5, 0.0, 0.0),
        DVec3::new(0.0, 0.8, -1.0),
        DVec3::new(1.5, 0.0, 0.0),
        DVec3::new(-1.5, 0.0, 0.0),
    ]);
    let turn = Keys::Rotation(vec![
        DQuat::IDENTITY,
        DQuat::from_rotation_x(3.0),
        DQuat::from_rotation_x(6.0),
    ]);
    let clip = AnimationClip::new(
        "wander",
        vec![
            Channel::new(vec![0.0, 1.0, 2.0, 3.0], path, Interpolation::Linear)?,
            Channel::new(vec![0.0, 1.5, 3.0], turn, Interpolation::Linear)?,
        ],
    );
    let material = Material::new(
        DVec4::splat(0.2),
        DVec4::new(0.8, 0.3, 0.6, 1.0),
        DVec4::ONE,
        50.0,
        SpecularModel::BlinnPhong,
    )?;
    let torus = spawn_drawable(
        app.world_mut(),
        primitives::torus(0.8, 0.3, 48, 24)?,
        Transform::IDENTITY,
        material,
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(torus)
        .insert(AnimationPlayer::playing(Arc::new(clip), Repeat::Loop));
    app.world_mut().spawn((
        Light::point(),
        Orbit::new(DVec3::ZERO, DVec3::new(3.0, 2.0, 0.0), DVec3::Y, -1.2)?,
    ));
    record_example(&mut app, cam, "light_and_objects_move", 24, 8.0)
}

//! Light motion 2 — objects fixed, the light moves: a point light orbits a sphere and a cube; the highlights
//! slide across them. Writes `out/light_orbits_static_objects/`.
//!
//! `cargo run --release --example light_orbits_static_objects`

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 2.0, 7.0))?;
    let material = Material::new(
        DVec4::splat(0.15),
        DVec4::new(0.3, 0.5, 0.9, 1.0),
        DVec4::ONE,
        60.0,
        SpecularModel::BlinnPhong,
    )?;
    spawn_drawable(
        app.world_mut(),
        primitives::uv_sphere(64, 32)?,
        Transform::from_xyz(-1.3, 0.0, 0.0),
        material,
        ShadingMode::Phong,
    );
    spawn_drawable(
        app.world_mut(),
        primitives::cube(),
        Transform::from_xyz(1.3, 0.0, 0.0).with_scale(DVec3::splat(0.7)),
        material,
        ShadingMode::Flat,
    );
    let orbit = Orbit::new(DVec3::ZERO, DVec3::new(0.0, 1.5, 3.0), DVec3::Y, 0.8)?;
    app.world_mut().spawn((Light::point(), orbit));
    record_example(&mut app, cam, "light_orbits_static_objects", 24, 3.0)
}

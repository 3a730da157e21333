//! Base-colour textures and vertex colours: three spinning checkerboard globes, one per shading mode (flat,
//! Gouraud, Phong from left to right), above a floor whose vertex colours blend red, green and blue. The texture
//! tints ambient and diffuse light; the white highlight is added after it. Writes `out/textured/`.
//!
//! `cargo run --release --example textured`

use glam::{DVec3, DVec4, Vec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint::scene::{BaseColourTexture, Sampler};

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    let pose = Transform::looking_at(DVec3::new(0.0, 1.5, 6.5), DVec3::new(0.0, 0.2, 0.0), DVec3::Y)?;
    let camera = app
        .world_mut()
        .spawn((Camera::perspective(0.7, 0.1, 50.0, 480, 240)?, pose))
        .id();
    let light = Light::point().with_colours(DVec4::splat(0.15), DVec4::ONE, DVec4::ONE)?;
    app.world_mut().spawn((light, Transform::from_xyz(2.0, 4.0, 5.0)));

    let checker = Texture::checkerboard(256, 16, [235, 235, 225, 255], [200, 60, 40, 255])?;
    let texture = BaseColourTexture {
        texture: app.world_mut().resource_mut::<Textures>().add(checker),
        sampler: Sampler::default(),
    };
    let material = Material::new(
        DVec4::ONE,
        DVec4::ONE,
        DVec4::splat(0.6),
        40.0,
        SpecularModel::BlinnPhong,
    )?;
    let modes = [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong];
    for (k, mode) in modes.into_iter().enumerate() {
        let x = 2.4 * (k as f64 - 1.0);
        let globe = spawn_drawable(
            app.world_mut(),
            primitives::uv_sphere(24, 12)?,
            Transform::from_xyz(x, 0.5, 0.0),
            material,
            mode,
        );
        let spin = Spin::new(DVec3::Y, 0.6)?;
        app.world_mut().entity_mut(globe).insert((texture, spin));
    }

    let floor = primitives::plane(8.0, 16)?;
    let colours = floor
        .positions()
        .iter()
        .map(|p| {
            let (u, v) = ((p.x / 8.0 + 0.5).clamp(0.0, 1.0), (p.z / 8.0 + 0.5).clamp(0.0, 1.0));
            Vec4::new(1.0 - u, u * v, (1.0 - v) * u.max(0.3), 1.0)
        })
        .collect();
    let floor = floor.with_colours(colours)?;
    let matte = Material::new(
        DVec4::splat(0.4),
        DVec4::splat(0.9),
        DVec4::ZERO,
        1.0,
        SpecularModel::Phong,
    )?;
    spawn_drawable(
        app.world_mut(),
        floor,
        Transform::from_xyz(0.0, -0.6, 0.0),
        matte,
        ShadingMode::Gouraud,
    );
    record_example(&mut app, camera, "textured", 12, 4.0)
}

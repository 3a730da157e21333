//! A reflection model of your own, as a plugin: Oren–Nayar diffuse for rough surfaces (clay, plaster, the moon)
//! with a Blinn-Phong highlight, in `models/oren_nayar.rs` (its WGSL beside it). Four spheres of roughness
//! σ = 0 (Lambert), 0.3, 0.6 and 1.0, lit from the side by a light that swings round to behind the camera: the
//! rougher the sphere, the flatter its disc looks — the backscatter Lambert's law lacks. Writes `out/oren_nayar/`
//! (or one animation: `--out oren_nayar.gif`).
//!
//! `cargo run --release --example oren_nayar`

#[path = "models/oren_nayar.rs"]
mod oren_nayar;

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    app.add_plugins(oren_nayar::OrenNayarPlugin);
    let model = SpecularModel::named("OrenNayar")?;
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 0.0, 8.0))?;
    app.world_mut().spawn((
        Light::point().with_colours(DVec4::splat(0.05), DVec4::ONE, DVec4::splat(0.3))?,
        Transform::from_xyz(6.0, 1.0, 0.0),
        Orbit::new(DVec3::ZERO, DVec3::new(6.0, 1.0, 0.0), DVec3::Y, -0.5)?,
    ));
    for (i, sigma) in [0.0, 0.3, 0.6, 1.0].into_iter().enumerate() {
        let clay = Material::new(
            DVec4::new(0.2, 0.12, 0.08, 1.0),
            DVec4::new(0.85, 0.55, 0.4, 1.0),
            DVec4::splat(0.2),
            20.0,
            model,
        )?
        .with_model_params(DVec4::new(sigma, 0.0, 0.0, 0.0))?;
        spawn_drawable(
            app.world_mut(),
            primitives::uv_sphere(64, 32)?,
            Transform::from_xyz(i as f64 * 2.1 - 3.15, 0.0, 0.0).with_scale(DVec3::splat(0.9)),
            clay,
            ShadingMode::Phong,
        );
    }
    // A quarter turn of the light (side → behind the camera), (π/2)/0.5 = π s, in 24 frames.
    record_example(&mut app, cam, "oren_nayar", 24, 24.0 / std::f64::consts::PI)
}

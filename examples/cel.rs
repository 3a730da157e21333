//! A reflection model of your own, as a plugin: cel (toon) shading — the diffuse term in three bands and a
//! hard-edged highlight — in `models/cel.rs` (its WGSL beside it in `models/cel.wgsl`). `CelPlugin` registers it;
//! a material then selects it with `specular_model` (`SpecularModel::named("Cel")` in code, `specular_model: Cel`
//! in a scene file) and sets its bands in `model_params`. A spinning torus and three spheres, one per shading mode,
//! under a light circling them. Writes `out/cel/` (or one animation: `--out cel.gif`).
//!
//! `cargo run --release --example cel`

#[path = "models/cel.rs"]
mod cel;

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    app.add_plugins(cel::CelPlugin);
    let cel_model = SpecularModel::named("Cel")?;
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 1.2, 7.0))?;
    app.world_mut().spawn((
        Light::point(),
        Transform::from_xyz(3.0, 2.5, 3.0),
        Orbit::new(DVec3::ZERO, DVec3::new(3.0, 2.5, 3.0), DVec3::Y, 0.8)?,
    ));
    let toon = |diffuse: DVec4| -> anyhow::Result<Material> {
        Ok(Material::new(diffuse * 0.3, diffuse, DVec4::ONE, 40.0, cel_model)?
            .with_model_params(DVec4::new(3.0, 0.02, 0.0, 0.0))?)
    };
    for (i, mode) in ShadingMode::ALL.into_iter().enumerate() {
        spawn_drawable(
            app.world_mut(),
            primitives::uv_sphere(48, 24)?,
            Transform::from_xyz(i as f64 * 2.2 - 2.2, -1.0, 0.0).with_scale(DVec3::splat(0.8)),
            toon(DVec4::new(0.9, 0.45, 0.2, 1.0))?,
            mode,
        );
    }
    let torus = spawn_drawable(
        app.world_mut(),
        primitives::torus(0.8, 0.3, 64, 32)?,
        Transform::from_xyz(0.0, 1.3, 0.0),
        toon(DVec4::new(0.3, 0.6, 0.9, 1.0))?,
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(torus)
        .insert(Spin::new(DVec3::new(1.0, 1.0, 0.0).normalize(), 0.9)?);
    // One turn of the light, 2π/0.8 ≈ 7.85 s, in 48 frames.
    record_example(&mut app, cam, "cel", 48, 48.0 / 7.85)
}

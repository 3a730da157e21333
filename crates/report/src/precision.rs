//! Precision: the same scene placed farther and farther from the world origin (10⁰ … 10⁸ units) with the camera
//! 10 units from it. glint composes V·G in f64 and casts only the eye-space result to f32; the naive pipeline
//! keeps world and view matrices in f32. Both are compared with the exact reference (the analytic sphere ray cast
//! in f64), which does not depend on where the scene is.

use std::fmt::Write as _;

use glam::{DVec3, DVec4};
use glint_reference::{ExactSurface, Mask, compare, render_exact};
use glint_render::Renderer;
use glint_scene::mesh::primitives;
use glint_scene::{Camera, Light, Material, ShadingMode, SpecularModel, Transform};

fn scene_at(origin: DVec3, size: u32) -> anyhow::Result<(bevy_app::App, bevy_ecs::entity::Entity)> {
    let mut app = crate::scene_app();
    let camera = Camera::perspective(0.5, 0.5, 50.0, size, size)?;
    let pose = Transform::looking_at(origin + DVec3::new(0.0, 2.0, 10.0), origin, DVec3::Y)?;
    let cam = app.world_mut().spawn((camera, pose)).id();
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.6, 0.4, 0.3, 1.0),
        DVec4::splat(0.7),
        50.0,
        SpecularModel::Phong,
    )?;
    let sphere = glint_scene::spawn_drawable(
        app.world_mut(),
        primitives::uv_sphere(128, 64)?,
        Transform::from_translation(origin),
        material,
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(sphere)
        .insert(ExactSurface::Sphere { radius: 1.0 });
    app.world_mut().spawn((
        Light::point(),
        Transform::from_translation(origin + DVec3::new(1.5, 3.0, 4.0)),
    ));
    app.update();
    Ok((app, cam))
}

/// Renders the scene at each distance with both pipelines and returns the Markdown section.
pub fn precision_markdown(renderer: &mut Renderer, size: u32) -> anyhow::Result<String> {
    let mut text = String::from("# Precision far from the origin\n\n");
    writeln!(
        text,
        "A Phong-shaded sphere (128×64) with its light, the camera 10 units away, placed at distance d from the world \
         origin along (1, −0.4, 0.7); {size}×{size} pixels; error against the exact reference over its interior, in \
         1/255. *glint*: V·G composed in f64, cast to f32 in eye space. *naive f32*: world and view matrices in f32, \
         composed in f32.\n"
    )?;
    writeln!(
        text,
        "| d | glint RMSE | glint max | naive f32 RMSE | naive f32 max |\n|---|---|---|---|---|"
    )?;
    let direction = DVec3::new(1.0, -0.4, 0.7).normalize();
    for exponent in 0..=8 {
        let d = 10f64.powi(exponent);
        let (app, camera) = scene_at(direction * d, size)?;
        let exact = render_exact(app.world(), camera)?;
        let mask = Mask::object_interiors(&exact, 1);
        let exact_image = exact.to_rgba8();
        let glint = compare(&renderer.render(app.world(), camera)?, &exact_image, &mask)?;
        let (naive_app, naive_camera) = crate::naive_f32::naive_f32_scene(&app, camera)?;
        let naive = compare(&renderer.render(naive_app.world(), naive_camera)?, &exact_image, &mask)?;
        writeln!(
            text,
            "| 10^{exponent} | {:.2} | {:.0} | {:.2} | {:.0} |",
            glint.rmse(),
            glint.max,
            naive.rmse(),
            naive.max
        )?;
    }
    Ok(text)
}

//! Checking a reflection model's WGSL against its f64 mirror: a test scene rendered on the GPU and by the f64
//! reference (same mesh) in every shading mode, compared pixel by pixel. Any user can call
//! [`assert_model_matches`] in a test of their own model.

use std::fmt;

use glam::{DVec3, DVec4};
use glint_reference::{DiffStats, Mask, compare};
use glint_render::Renderer;
use glint_scene::mesh::primitives;
use glint_scene::{Attenuation, Camera, Light, Material, ShadingMode, SpecularModel, Spot, Transform};

use crate::{headless_app, spawn_drawable};

/// The test scene's image size (pixels): small, so the f64 reference takes well under a second.
pub const CHECK_SIZE: (u32, u32) = (256, 160);

/// How far a model's GPU picture is from its f64 mirror's in one shading mode (1/255 units; silhouettes, and flat shading's triangle edges, left out).
#[derive(Debug, Clone)]
pub struct ModelMatch {
    /// The shading mode.
    pub mode: ShadingMode,
    /// The pixel differences.
    pub stats: DiffStats,
}

impl fmt::Display for ModelMatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.mode.name(), self.stats)
    }
}

/// Renders the model check's scene for `model` in each shading mode with `renderer` and with the f64 reference,
/// and compares them away from the silhouettes (and, in flat shading, a pixel from every triangle edge). The scene: a sphere and a torus, shiny, with the
/// model's [`showcase_params`](glint_scene::ReflectionModel::showcase_params), under a point light with
/// attenuation, a directional light and a spot — so every input the model takes varies across the picture.
pub fn check_model(renderer: &mut Renderer, model: SpecularModel) -> anyhow::Result<Vec<ModelMatch>> {
    let mut app = headless_app();
    let (width, height) = CHECK_SIZE;
    let camera = Camera::perspective(0.8, 0.5, 30.0, width, height)?;
    let pose = Transform::looking_at(DVec3::new(0.0, 1.0, 6.0), DVec3::ZERO, DVec3::Y)?;
    let camera = app.world_mut().spawn((camera, pose)).id();
    let world = app.world_mut();
    let point = Light::point()
        .with_colours(DVec4::splat(0.05), DVec4::new(0.9, 0.85, 0.8, 1.0), DVec4::ONE)?
        .with_attenuation(Attenuation::new(1.0, 0.05, 0.01)?);
    world.spawn((point, Transform::from_xyz(2.5, 3.0, 4.0)));
    let directional = Light::directional(DVec3::new(-1.0, 0.4, 0.6))?.with_colours(
        DVec4::ZERO,
        DVec4::new(0.3, 0.35, 0.5, 1.0),
        DVec4::splat(0.5),
    )?;
    world.spawn((directional, Transform::IDENTITY));
    let spot = Light::point()
        .with_colours(DVec4::ZERO, DVec4::new(0.6, 0.3, 0.2, 1.0), DVec4::splat(0.6))?
        .with_spot(Spot::new(DVec3::new(0.3, -1.0, -0.2), 0.5, 8.0)?)?;
    world.spawn((spot, Transform::from_xyz(-1.0, 3.5, 1.0)));
    let material = Material::new(
        DVec4::new(0.2, 0.15, 0.1, 1.0),
        DVec4::new(0.7, 0.45, 0.3, 1.0),
        DVec4::new(0.8, 0.8, 0.8, 1.0),
        30.0,
        model,
    )?
    .with_model_params(model.model().showcase_params())?;
    let sphere = spawn_drawable(
        world,
        primitives::uv_sphere(24, 12)?,
        Transform::from_xyz(-1.3, 0.0, 0.0),
        material,
        ShadingMode::Phong,
    );
    let torus = spawn_drawable(
        world,
        primitives::torus(0.8, 0.35, 24, 12)?,
        Transform::from_xyz(1.3, 0.0, 0.0).with_rotation(glam::DQuat::from_rotation_x(0.9)),
        material,
        ShadingMode::Phong,
    );
    let mut out = Vec::new();
    for mode in ShadingMode::ALL {
        for entity in [sphere, torus] {
            app.world_mut().entity_mut(entity).insert(mode);
        }
        app.update();
        let gpu = renderer.render(app.world(), camera)?;
        let reference = glint_reference::render(app.world(), camera)?;
        // Flat shading's edges are discontinuous, so pixels on a triangle's edge are left out; the smooth modes
        // leave out only the silhouettes.
        let mask = match mode {
            ShadingMode::Flat => Mask::triangle_interiors(&reference, 1),
            ShadingMode::Gouraud | ShadingMode::Phong => Mask::object_interiors(&reference, 1),
        };
        let stats = compare(&gpu, &reference.to_rgba8(), &mask)?;
        out.push(ModelMatch { mode, stats });
    }
    Ok(out)
}

/// Panics unless `model`'s GPU picture is within 1/255 of its f64 mirror's in every shading mode
/// ([`check_model`]), naming the mode and the differences. For a model's own tests.
#[track_caller]
pub fn assert_model_matches(renderer: &mut Renderer, model: SpecularModel) {
    let matches = check_model(renderer, model).unwrap_or_else(|e| panic!("checking reflection model {model}: {e:#}"));
    for m in &matches {
        println!("reflection model {model}, {m}");
    }
    for m in &matches {
        assert!(
            m.stats.pixels >= 500,
            "reflection model {model}, {}: only {} pixels compared",
            m.mode.name(),
            m.stats.pixels
        );
        assert!(
            m.stats.max <= 1.0,
            "reflection model {model} differs from its f64 mirror by more than 1/255 in {}",
            m
        );
    }
}

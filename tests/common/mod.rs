//! The one harness every GPU test shares: a renderer on the CPU adapter (lavapipe, for reproducible results),
//! small scenes built in code, and a GPU-against-reference comparison. Waits are bounded by the renderer's
//! documented frame timeout.

#![allow(dead_code)] // each test file uses part of it

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DVec3, DVec4};
use glint::DefaultPlugins;
use glint_reference::{DiffStats, Mask, ReferenceImage};
use glint_render::{AdapterPreference, Renderer};
use glint_scene::prelude::*;
use image::RgbaImage;

/// Test images are small and 64-pixel-aligned in width (whole 256-byte rows).
pub const WIDTH: u32 = 192;
/// Test image height.
pub const HEIGHT: u32 = 192;

/// A renderer on the CPU adapter. Where no adapter exists, fails with the sentence that says how to get one.
pub fn gpu() -> Renderer {
    Renderer::new(AdapterPreference::Cpu).unwrap_or_else(|e| {
        panic!("GPU tests need a Vulkan driver: {e}. scripts/test installs lavapipe (mesa-vulkan-drivers) itself.")
    })
}

/// An app with glint's plugins and a camera at `eye` looking at the origin.
pub fn app_with_camera(eye: DVec3) -> (App, Entity) {
    let mut app = App::new();
    app.add_plugins(DefaultPlugins);
    let camera = Camera::perspective(0.7, 0.5, 20.0, WIDTH, HEIGHT).unwrap();
    let pose = Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap();
    let cam = app.world_mut().spawn((camera, pose)).id();
    (app, cam)
}

/// Adds a mesh to the app's store and spawns one drawable of it.
pub fn spawn_object(app: &mut App, mesh: Mesh, transform: Transform, material: Material, mode: ShadingMode) -> Entity {
    let handle = app.world_mut().resource_mut::<Meshes>().add(mesh);
    app.world_mut().spawn((handle, transform, material, mode)).id()
}

/// A shiny material with the given specular model.
pub fn shiny(model: SpecularModel, shininess: f64) -> Material {
    Material::new(
        DVec4::new(0.2, 0.15, 0.1, 1.0),
        DVec4::new(0.6, 0.45, 0.3, 1.0),
        DVec4::new(0.8, 0.8, 0.8, 1.0),
        shininess,
        model,
    )
    .unwrap()
}

/// GPU image and f64 reference image of the same camera.
pub fn render_both(renderer: &mut Renderer, app: &App, camera: Entity) -> (RgbaImage, ReferenceImage) {
    let gpu = renderer.render(app.world(), camera).unwrap();
    let reference = glint_reference::render(app.world(), camera).unwrap();
    (gpu, reference)
}

/// Differences between the GPU and the reference over `mask`, printed for the log.
pub fn compare(label: &str, gpu: &RgbaImage, reference: &ReferenceImage, mask: &Mask) -> DiffStats {
    let stats = glint_reference::compare(gpu, &reference.to_rgba8(), mask).unwrap();
    println!("{label}: {stats}");
    stats
}

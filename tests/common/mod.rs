//! The one harness every GPU test shares: a renderer on the CPU adapter (lavapipe, for reproducible results),
//! small scenes built in code, and a GPU-against-reference comparison. Waits are bounded by the renderer's
//! documented frame timeout.
//!
//! GPU tests run once per backend: a test file lists its GPU tests in [`on_each_backend!`], which makes
//! `vulkan::NAME` and `gl::NAME` of each, so a failure names its backend. A backend the machine lacks is reported
//! as skipped on stderr, by test and backend — unless `GLINT_REQUIRE_BACKENDS` (a comma-separated list such as
//! `vulkan,gl`, which `scripts/test` sets) names it, and then the test fails.

#![allow(dead_code)] // each test file uses part of it

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DVec3, DVec4};
use glint::DefaultPlugins;
use glint_reference::{DiffStats, Mask, ReferenceImage};
use glint_render::{AdapterPreference, BackendChoice, ContextOptions, Renderer};
use glint_scene::prelude::*;
use image::RgbaImage;

/// Test images are small and 64-pixel-aligned in width (whole 256-byte rows).
pub const WIDTH: u32 = 192;
/// Test image height.
pub const HEIGHT: u32 = 192;

thread_local! {
    /// The backend [`gpu`] opens on this test's thread: set by [`run_on`], `Auto` outside the matrix.
    static BACKEND: std::cell::Cell<BackendChoice> = const { std::cell::Cell::new(BackendChoice::Auto) };
}

/// A renderer on the CPU adapter of this test's backend. Where no adapter exists, fails with the sentence that says
/// how to get one.
pub fn gpu() -> Renderer {
    let options = ContextOptions {
        backend: BACKEND.get(),
        preference: AdapterPreference::Cpu,
        ..ContextOptions::default()
    };
    Renderer::open(options).unwrap_or_else(|e| {
        panic!("GPU tests need a Vulkan driver: {e}. scripts/test installs lavapipe (mesa-vulkan-drivers) itself.")
    })
}

/// A renderer like [`gpu`]'s on a device whose limits `adjust` lowers from what the adapter offers: a smaller
/// GPU, for the tests of what glint does at a limit.
pub fn gpu_with_limits(adjust: impl FnOnce(&mut glint_render::wgpu::Limits)) -> Renderer {
    let mut limits = gpu().context().adapter.limits();
    adjust(&mut limits);
    let options = ContextOptions {
        backend: BACKEND.get(),
        preference: AdapterPreference::Cpu,
        limits: Some(limits),
    };
    Renderer::open(options).unwrap_or_else(|e| panic!("a device with lowered limits: {e}"))
}

/// Whether this machine has an adapter on `backend`, asked once per test binary.
fn available(backend: BackendChoice) -> bool {
    static VULKAN: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    static GL: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let cell = if backend == BackendChoice::Gl { &GL } else { &VULKAN };
    *cell.get_or_init(|| !glint_render::adapters(backend).is_empty())
}

/// Runs the GPU test `test` (named `name`) with [`gpu`] opening renderers on `backend`. Where the machine has no
/// adapter for it, the test is skipped and says so on stderr, or fails where `GLINT_REQUIRE_BACKENDS` names it.
pub fn run_on(backend: BackendChoice, name: &str, test: fn()) {
    if !available(backend) {
        let required = std::env::var("GLINT_REQUIRE_BACKENDS").unwrap_or_default();
        assert!(
            !required.split(',').any(|b| b.trim() == backend.name()),
            "{name}: no {} adapter on this machine, and GLINT_REQUIRE_BACKENDS={required} requires one",
            backend.name()
        );
        // Written to stderr directly, past the test harness's capture, so the skip shows in every run.
        use std::io::Write;
        let _ = writeln!(
            std::io::stderr(),
            "skipped: {}::{name}: no {} adapter",
            backend.name(),
            backend.name()
        );
        return;
    }
    BACKEND.set(backend);
    test();
}

/// Makes a `#[test]` of each named GPU test per backend: `vulkan::NAME` and `gl::NAME`.
macro_rules! on_each_backend {
    ($($test:ident),+ $(,)?) => {
        mod vulkan {
            $(
                #[test]
                fn $test() {
                    crate::common::run_on(glint_render::BackendChoice::Vulkan, stringify!($test), super::$test)
                }
            )+
        }
        mod gl {
            $(
                #[test]
                fn $test() {
                    crate::common::run_on(glint_render::BackendChoice::Gl, stringify!($test), super::$test)
                }
            )+
        }
    };
}
pub(crate) use on_each_backend;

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

/// The largest per-channel difference between two images of the same size, in 1/255.
pub fn max_difference(a: &RgbaImage, b: &RgbaImage) -> u8 {
    assert_eq!(a.dimensions(), b.dimensions());
    a.as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

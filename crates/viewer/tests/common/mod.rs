//! What the viewer's tests share: apps with glint's plugins (the viewer crate sits below the `glint` facade, so it
//! adds them itself), a harness that runs the viewer's panels and one viewer frame per step, and a headless
//! renderer of the viewport camera (the same draw path as the window) on the CPU adapter (lavapipe).

#![allow(dead_code)] // each test file uses part of it

use bevy_app::App;
use bevy_ecs::entity::Entity;
use egui_kittest::Harness;
use glint_render::{AdapterPreference, Renderer};
use glint_scene::SceneFile;
use glint_viewer::document::Document;
use glint_viewer::{ViewerState, frame_step, viewer_ui};
use image::RgbaImage;

/// The viewport camera's image size in tests (64-pixel-aligned width).
pub const WIDTH: u32 = 128;
/// The viewport camera's image height in tests.
pub const HEIGHT: u32 = 96;

/// An app with glint's plugins and nothing in it.
pub fn plugins_app() -> App {
    let mut app = App::new();
    app.add_plugins((
        glint_scene::ScenePlugin,
        glint_motion::MotionPlugin,
        glint_gltf::GltfPlugin,
    ));
    app
}

/// An app with the embedded default scene open as the viewer's document.
pub fn default_scene_app() -> App {
    let mut app = plugins_app();
    let scene = SceneFile::default_scene();
    let spawned = scene.spawn(app.world_mut()).expect("the default scene spawns");
    let document = Document::embedded(app.world_mut(), scene, spawned.entities);
    app.insert_resource(document);
    app.init_resource::<ViewerState>();
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    app
}

/// A harness of `width`×`height` points running the viewer's panels and then one viewer frame (no time passing,
/// the viewport camera at [`WIDTH`]×[`HEIGHT`]) per step.
pub fn harness(app: App, width: f32, height: f32) -> Harness<'static, App> {
    Harness::builder().with_size((width, height)).build_ui_state(
        |ui, app: &mut App| {
            viewer_ui(ui, app.world_mut());
            frame_step(app, 0.0, WIDTH, HEIGHT);
        },
        app,
    )
}

/// Like [`harness`], with a renderer serving the error view each step as the window's runner does.
pub fn harness_serving_the_error_view(app: App, width: f32, height: f32) -> Harness<'static, App> {
    let mut renderer = gpu();
    Harness::builder().with_size((width, height)).build_ui_state(
        move |ui, app: &mut App| {
            viewer_ui(ui, app.world_mut());
            frame_step(app, 0.0, WIDTH, HEIGHT);
            glint_viewer::error_view::serve_error_view(app.world_mut(), &mut renderer);
        },
        app,
    )
}

/// A renderer on the CPU adapter.
pub fn gpu() -> Renderer {
    Renderer::new(AdapterPreference::Cpu)
        .unwrap_or_else(|e| panic!("viewer tests need a Vulkan or GL driver (mesa-vulkan-drivers gives lavapipe): {e}"))
}

/// What the viewport shows: the viewport camera's frame.
pub fn viewport_image(renderer: &mut Renderer, app: &mut App) -> RgbaImage {
    let camera = glint_viewer::state::viewport_camera(app.world_mut()).expect("the scene has a camera");
    renderer.render(app.world(), camera).expect("the frame renders")
}

/// The entity labelled `name` (a scene file node's name).
pub fn named(app: &mut App, name: &str) -> Entity {
    let world = app.world_mut();
    let mut query = world.query::<(Entity, &glint_viewer::NodeLabel)>();
    query
        .iter(world)
        .find(|(_, l)| l.0 == name)
        .map(|(e, _)| e)
        .unwrap_or_else(|| panic!("no node is named {name:?}"))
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

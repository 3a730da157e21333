//! The headless target on the CPU adapter: image size, clear colour, and a lit object.

use bevy_app::App;
use glam::{DVec3, DVec4};
use glint_motion::MotionPlugin;
use glint_render::{AdapterPreference, Renderer};
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

fn scene(mode: ShadingMode, with_sphere: bool) -> (App, bevy_ecs::entity::Entity) {
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    let camera = Camera::perspective(0.8, 0.1, 20.0, 128, 96)
        .unwrap()
        .with_background(DVec4::new(0.0, 0.2, 0.4, 1.0))
        .unwrap();
    let cam = app
        .world_mut()
        .spawn((
            camera,
            Transform::looking_at(DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO, DVec3::Y).unwrap(),
        ))
        .id();
    if with_sphere {
        let mesh = app
            .world_mut()
            .resource_mut::<Meshes>()
            .add(primitives::uv_sphere(24, 12).unwrap());
        app.world_mut().spawn((mesh, mode, Material::default()));
    }
    app.world_mut()
        .spawn(Light::directional(DVec3::new(0.3, 0.5, 1.0)).unwrap());
    app.update();
    (app, cam)
}

fn renderer() -> Renderer {
    Renderer::new(AdapterPreference::Cpu).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn empty_scene_renders_the_background_at_the_camera_size() {
    let (app, cam) = scene(ShadingMode::Phong, false);
    let image = renderer().render(app.world(), cam).unwrap();
    assert_eq!(image.dimensions(), (128, 96));
    assert!(image.pixels().all(|p| p.0 == [0, 51, 102, 255]));
}

#[test]
fn a_lit_sphere_covers_the_centre_in_every_mode() {
    let mut renderer = renderer();
    for mode in ShadingMode::ALL {
        let (app, cam) = scene(mode, true);
        let image = renderer.render(app.world(), cam).unwrap();
        let centre = image.get_pixel(64, 48).0;
        assert_ne!(centre, [0, 51, 102, 255], "{mode:?}: the sphere covers the centre");
        assert!(centre[0] > 100, "{mode:?}: lit from the front: {centre:?}");
        image.save(format!("/tmp/glint-smoke-{}.png", mode.name())).ok();
    }
}

#[test]
fn render_plugin_fills_the_gpu_frame_of_a_camera_every_update() {
    let (mut app, cam) = scene(ShadingMode::Gouraud, true);
    app.add_plugins(glint_render::RenderPlugin::default());
    app.world_mut()
        .entity_mut(cam)
        .insert(glint_render::GpuFrame::default());
    app.update();
    let frame = app.world().get::<glint_render::GpuFrame>(cam).unwrap();
    assert_eq!(frame.error, None);
    let direct = renderer().render(app.world(), cam).unwrap();
    assert_eq!(
        frame.image.as_ref(),
        Some(&direct),
        "the plugin renders what the renderer renders"
    );
}

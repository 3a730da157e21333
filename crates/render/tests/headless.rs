//! The headless target on the CPU adapter: image size, clear colour, and a lit object.

use bevy_app::App;
use glam::{DVec3, DVec4};
use glint_motion::MotionPlugin;
use glint_render::{AdapterPreference, CullPolicy, Renderer};
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

/// Whether two images of one size differ by at most one 8-bit level in any channel: an object lit in its draw and
/// the same object read from the 16-bit lighting cache may round to neighbouring levels (`glint_render::light_cache`).
fn within_one_level(a: &image::RgbaImage, b: &image::RgbaImage) -> bool {
    a.dimensions() == b.dimensions()
        && a.pixels()
            .zip(b.pixels())
            .all(|(p, q)| p.0.iter().zip(q.0).all(|(x, y)| x.abs_diff(y) <= 1))
}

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
        let smoke = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("glint-smoke-{}.png", mode.name()));
        image.save(smoke).ok();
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

#[test]
fn uploads_follow_what_changed_and_images_match_a_fresh_renderer() {
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    let camera = Camera::perspective(0.8, 0.1, 50.0, 128, 96).unwrap();
    let cam = app
        .world_mut()
        .spawn((
            camera,
            Transform::looking_at(DVec3::new(0.0, 6.0, 12.0), DVec3::ZERO, DVec3::Y).unwrap(),
        ))
        .id();
    let mesh = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(8, 4).unwrap());
    let objects: Vec<_> = (0..100)
        .map(|i| {
            let pose = Transform::from_xyz(f64::from(i % 10) - 4.5, 0.0, f64::from(i / 10) - 4.5)
                .with_scale(DVec3::splat(0.4));
            app.world_mut()
                .spawn((mesh, pose, ShadingMode::Gouraud, Material::default()))
                .id()
        })
        .collect();
    app.world_mut()
        .spawn(Light::directional(DVec3::new(0.3, 1.0, 0.5)).unwrap());
    // Culled only when still, so that a moved Gouraud object is lit into the cache at once and a static frame
    // writes no record (under CullPolicy::EveryFrame one lit in its culled draw is cached, its record rewritten,
    // the frame after).
    let still_only = || {
        let mut r = renderer();
        r.set_triangle_culling(CullPolicy::WhenStill);
        r
    };
    let mut kept = still_only();
    let frame = |app: &mut App, kept: &mut Renderer| {
        app.update();
        let image = kept.render(app.world(), cam).unwrap();
        assert!(
            within_one_level(&image, &still_only().render(app.world(), cam).unwrap()),
            "the kept renderer draws what a fresh one does"
        );
        kept.last_stats()
    };
    assert_eq!(frame(&mut app, &mut kept).records_uploaded, 100);
    assert_eq!(
        frame(&mut app, &mut kept).records_uploaded,
        0,
        "a static frame uploads no object"
    );
    app.world_mut().get_mut::<Transform>(objects[37]).unwrap().translation.y = 1.0;
    assert_eq!(
        frame(&mut app, &mut kept).records_uploaded,
        1,
        "one object moved, one record"
    );
    let glassy = Material::new(
        DVec4::splat(0.2),
        DVec4::new(0.8, 0.8, 0.8, 0.5),
        DVec4::ZERO,
        1.0,
        SpecularModel::Phong,
    )
    .unwrap();
    app.world_mut().entity_mut(objects[5]).insert(glassy);
    let stats = frame(&mut app, &mut kept);
    assert_eq!(
        stats.records_uploaded, 100,
        "turning translucent moves the object to other draws: a new plan"
    );
    assert_eq!(stats.draws, 1 + 2, "one instanced opaque draw, two shells");
}

#[test]
fn gpu_pass_time_is_measured_where_the_adapter_has_timestamps() {
    let (app, cam) = scene(ShadingMode::Phong, true);
    let mut renderer = renderer();
    renderer.render(app.world(), cam).unwrap();
    let stats = renderer.last_stats();
    let has_timestamps = renderer
        .context()
        .adapter
        .features()
        .contains(wgpu::Features::TIMESTAMP_QUERY);
    match stats.gpu_pass {
        Some(pass) => {
            assert!(has_timestamps);
            // lavapipe may run the pass inside `submit`, so it is bounded by encoding plus waiting, not waiting alone.
            assert!(
                pass > std::time::Duration::ZERO && pass <= stats.encode + stats.gpu_and_readback,
                "{stats:?}"
            );
        }
        None => assert!(!has_timestamps, "timestamps are read wherever the adapter has them"),
    }
}

#[test]
fn msaa_smooths_silhouettes_and_leaves_interiors_as_they_were() {
    let (mut app, cam) = scene(ShadingMode::Phong, true);
    let mut renderer = renderer();
    let plain = renderer.render(app.world(), cam).unwrap();
    let camera = app.world().get::<Camera>(cam).unwrap().with_msaa(4).unwrap();
    app.world_mut().entity_mut(cam).insert(camera);
    app.update();
    let smooth = renderer.render(app.world(), cam).unwrap();
    let background = [0, 51, 102, 255];
    let (mut edge_changed, mut interior_changed) = (0, 0);
    for (x, y, p) in plain.enumerate_pixels() {
        let near_edge = (-1i32..=1).any(|dx| {
            (-1i32..=1).any(|dy| {
                let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                nx >= 0
                    && ny >= 0
                    && nx < 128
                    && ny < 96
                    && (plain.get_pixel(nx as u32, ny as u32).0 == background) != (p.0 == background)
            })
        });
        let q = smooth.get_pixel(x, y);
        let change = (0..3).map(|k| q.0[k].abs_diff(p.0[k])).max().unwrap_or(0);
        if near_edge && change > 0 {
            edge_changed += 1;
        } else if change > 2 {
            interior_changed += 1;
        }
    }
    println!("4× MSAA changed {edge_changed} silhouette pixels, and {interior_changed} others by more than 2/255");
    assert!(edge_changed > 20, "the silhouette is antialiased");
    // Inside, a pixel on an edge between two triangles is shaded once by each (at its centre, extrapolated for one
    // of them) and resolved: neighbouring triangles' smooth shading agrees there to within 2/255 (seen at the limb).
    assert_eq!(
        interior_changed, 0,
        "interiors are shaded once per pixel, as without MSAA"
    );
    assert!(Camera::perspective(1.0, 0.1, 10.0, 8, 8).unwrap().with_msaa(2).is_err());
}

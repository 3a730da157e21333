//! Per-object light lists (`glint_render::light_lists`): a light that cannot change an object's colour by more
//! than its share of 1/512 is left out of that object's list. Skipping changes no pixel by more than 1/255 against
//! the f64 reference (which lights with every light), in every mode on each backend; and exactly the lists that
//! depend on a change are rebuilt (counts from `FrameStats`).

mod common;

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint_reference::{Mask, compare};

/// Six spheres in a row under 24 point lights with short ranges, each near one sphere, and a dim directional light:
/// most lights reach one or two spheres only.
fn scene(mode: ShadingMode) -> (App, Entity, Vec<Entity>, Vec<Entity>) {
    let mut app = headless_app();
    let camera = Camera::perspective(0.6, 0.5, 40.0, 512, 192).unwrap();
    let pose = Transform::looking_at(DVec3::new(0.0, 1.0, 12.0), DVec3::ZERO, DVec3::Y).unwrap();
    let camera = app.world_mut().spawn((camera, pose)).id();
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::splat(0.6),
        25.0,
        SpecularModel::Phong,
    )
    .unwrap();
    let spheres: Vec<Entity> = (0..6)
        .map(|i| {
            let at = Transform::from_xyz(i as f64 * 2.0 - 5.0, 0.0, 0.0).with_scale(DVec3::splat(0.8));
            spawn_drawable(
                app.world_mut(),
                primitives::uv_sphere(16, 8).unwrap(),
                at,
                material,
                mode,
            )
        })
        .collect();
    let lights: Vec<Entity> = (0..24)
        .map(|k| {
            let x = (k % 6) as f64 * 2.0 - 5.0 + 0.4 * ((k / 6) as f64 - 1.5);
            let light = Light::point()
                .with_colours(DVec4::ZERO, DVec4::splat(0.3), DVec4::splat(0.3))
                .unwrap()
                .with_attenuation(Attenuation::new(1.0, 0.2, 0.3).unwrap())
                .with_range(Some(2.5))
                .unwrap();
            app.world_mut().spawn((light, Transform::from_xyz(x, 1.2, 1.0))).id()
        })
        .collect();
    app.world_mut().spawn((
        Light::directional(DVec3::new(0.0, 1.0, 1.0))
            .unwrap()
            .with_colours(DVec4::ZERO, DVec4::splat(0.15), DVec4::ZERO)
            .unwrap(),
        Transform::IDENTITY,
    ));
    (app, camera, spheres, lights)
}

fn skipping_lights_changes_no_pixel_by_more_than_1_255_in_any_mode() {
    let mut renderer = common::gpu();
    for mode in ShadingMode::ALL {
        let (mut app, camera, _, _) = scene(mode);
        app.update();
        let gpu = renderer.render(app.world(), camera).unwrap();
        let stats = renderer.last_stats();
        // 6 spheres × 25 lights: each sphere is reached by the 4 lights above it, a few of its neighbours', and
        // the directional one.
        assert_eq!(stats.light_lists_rebuilt, 6);
        assert!(stats.lights_skipped >= 6 * 12, "most lights are left out: {stats:?}");
        let reference = glint_reference::render(app.world(), camera).unwrap();
        let mask = match mode {
            ShadingMode::Flat => Mask::triangle_interiors(&reference, 1),
            _ => Mask::object_interiors(&reference, 1),
        };
        let diff = compare(&gpu, &reference.to_rgba8(), &mask).unwrap();
        println!("{}: {} lights skipped; {diff}", mode.name(), stats.lights_skipped);
        assert!(diff.pixels > 500 && diff.max <= 1.0, "{}: {diff}", mode.name());
    }
}

fn exactly_the_lists_a_change_touches_are_rebuilt() {
    let mut renderer = common::gpu();
    let (mut app, camera, spheres, lights) = scene(ShadingMode::Phong);
    let frame = |renderer: &mut glint_render::Renderer, app: &mut App| {
        app.update();
        renderer.render(app.world(), camera).unwrap();
        renderer.last_stats()
    };
    assert_eq!(
        frame(&mut renderer, &mut app).light_lists_rebuilt,
        6,
        "the first frame builds every list"
    );
    assert_eq!(
        frame(&mut renderer, &mut app).light_lists_rebuilt,
        0,
        "nothing changed: nothing rebuilt"
    );
    // The end sphere moves into the reach of its neighbour's neighbour's lights: its list alone is rebuilt and
    // uploaded, and the picture is a fresh renderer's, which uploads every list.
    app.world_mut().get_mut::<Transform>(spheres[0]).unwrap().translation.x += 1.0;
    let moved = frame(&mut renderer, &mut app);
    assert_eq!(
        (moved.records_uploaded, moved.light_lists_rebuilt),
        (1, 1),
        "one object moved"
    );
    let kept = renderer.render(app.world(), camera).unwrap();
    let fresh = common::gpu().render(app.world(), camera).unwrap();
    assert!(kept == fresh, "the lists uploaded in part are the fresh renderer's");
    app.world_mut().get_mut::<Transform>(lights[0]).unwrap().translation.x += 0.1;
    assert_eq!(
        frame(&mut renderer, &mut app).light_lists_rebuilt,
        6,
        "a light moved: every list depends on it"
    );
    let m = app.world().get::<Material>(spheres[4]).copied().unwrap();
    let dimmer = Material::new(
        m.ambient(),
        (m.diffuse().truncate() * 0.5).extend(m.diffuse().w),
        m.specular(),
        m.shininess(),
        m.specular_model(),
    )
    .unwrap();
    app.world_mut().entity_mut(spheres[4]).insert(dimmer);
    assert_eq!(
        frame(&mut renderer, &mut app).light_lists_rebuilt,
        1,
        "one material changed"
    );
    // Two-sided lighting is a shader variant (glint_render::variant): the object moves to another draw, and the
    // new plan builds every list again.
    app.world_mut()
        .entity_mut(spheres[4])
        .insert(dimmer.with_faces(true, true));
    assert_eq!(
        frame(&mut renderer, &mut app).light_lists_rebuilt,
        6,
        "one object changed draws"
    );
    app.world_mut().get_mut::<Transform>(camera).unwrap().translation.x += 0.3;
    assert_eq!(
        frame(&mut renderer, &mut app).light_lists_rebuilt,
        6,
        "the camera moved: every eye-space sphere moved"
    );
    assert_eq!(frame(&mut renderer, &mut app).light_lists_rebuilt, 0);
}

common::on_each_backend!(
    skipping_lights_changes_no_pixel_by_more_than_1_255_in_any_mode,
    exactly_the_lists_a_change_touches_are_rebuilt,
);

//! The shaders are composed for the frame's kinds of light (`glint_render::light_kinds`): a frame of point lights
//! runs no spot cone, range window or directional branch. As lights of each kind come and go, every frame keeps
//! matching the f64 reference in each shading mode, on each backend: Gouraud and flat lit in their draws the frame
//! the lights change and by the cache pass the next, and Phong. `FrameStats::light_kinds` names the kinds the frame
//! was composed for.

mod common;

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint_reference::Mask;
use glint_render::CullPolicy;
use glint_render::light_kinds::LightKinds;

/// A Gouraud sphere, a flat torus and a Phong sphere above a Phong floor, under one attenuated point light.
fn scene() -> (App, Entity, Entity) {
    let (mut app, camera) = common::app_with_camera(DVec3::new(0.0, 2.5, 5.0));
    let material = common::shiny(SpecularModel::BlinnPhong, 24.0);
    let objects = [
        (primitives::uv_sphere(24, 12).unwrap(), -1.2, ShadingMode::Gouraud),
        (primitives::torus(0.6, 0.25, 24, 12).unwrap(), 0.0, ShadingMode::Flat),
        (primitives::uv_sphere(24, 12).unwrap(), 1.2, ShadingMode::Phong),
    ];
    for (mesh, x, mode) in objects {
        let at = Transform::from_xyz(x, 0.0, 0.0)
            .with_rotation(glam::DQuat::from_rotation_x(0.8))
            .with_scale(DVec3::splat(0.55));
        common::spawn_object(&mut app, mesh, at, material, mode);
    }
    let floor = Transform::from_xyz(0.0, -0.6, 0.0);
    common::spawn_object(
        &mut app,
        primitives::plane(6.0, 4).unwrap(),
        floor,
        material,
        ShadingMode::Phong,
    );
    let point = app
        .world_mut()
        .spawn((
            Light::point().with_attenuation(Attenuation::new(1.0, 0.05, 0.02).unwrap()),
            Transform::from_xyz(1.0, 3.0, 3.0),
        ))
        .id();
    (app, camera, point)
}

/// Renders the scene twice, checks both frames against the reference (silhouettes left out) and returns the kinds
/// they were composed for. The first frame, where the lights changed, lights the Gouraud and flat objects in their
/// draws; the second lights them with the cache pass and draws them from the cache.
fn frames(renderer: &mut Renderer, app: &mut App, camera: Entity, label: &str) -> LightKinds {
    let mut kinds = Vec::new();
    for (frame, lit) in [("in the draws", 0), ("from the cache", 2)] {
        app.update();
        let (gpu, reference) = common::render_both(renderer, app, camera);
        let label = format!("{label}, {frame}");
        let diff = common::compare(&label, &gpu, &reference, &Mask::object_interiors(&reference, 1));
        assert!(diff.pixels > 3000 && diff.max <= 1.0, "{label}: {diff}");
        let stats = renderer.last_stats();
        assert_eq!(stats.objects_lit, lit, "{label}: objects lit by the cache pass");
        kinds.push(stats.light_kinds);
    }
    assert_eq!(kinds[0], kinds[1], "{label}: the same lights");
    kinds[0]
}

fn kinds(directional: bool, point: bool, ranged: bool, spot: bool) -> LightKinds {
    LightKinds {
        directional,
        point,
        ranged,
        spot,
    }
}

fn each_frame_is_composed_for_its_kinds_of_light_and_matches_the_reference() {
    let mut renderer = common::gpu();
    // Every draw is culled (it holds still), so a frame whose lights changed lights the Gouraud and flat objects
    // in their draws, and the next one with the cache pass.
    renderer.set_triangle_culling(CullPolicy::EveryFrame);
    let (mut app, camera, point) = scene();
    let mut frame = |app: &mut App, label: &str| frames(&mut renderer, app, camera, label);
    assert_eq!(frame(&mut app, "one point light"), kinds(false, true, false, false));

    // A narrow spot on the floor, between the objects: lit only inside its cone.
    let spot = Spot::new(DVec3::new(0.0, -1.0, -0.2), 0.3, 8.0).unwrap();
    let spot = app
        .world_mut()
        .spawn((
            Light::point().with_spot(spot).unwrap(),
            Transform::from_xyz(0.8, 2.5, 1.0),
        ))
        .id();
    assert_eq!(frame(&mut app, "and a spot"), kinds(false, true, false, true));

    // The point light's range ends before the far side of the floor.
    let ranged = Light::point()
        .with_attenuation(Attenuation::new(1.0, 0.05, 0.02).unwrap())
        .with_range(Some(4.5))
        .unwrap();
    app.world_mut().entity_mut(point).insert(ranged);
    assert_eq!(
        frame(&mut app, "the point light ranged"),
        kinds(false, true, true, true)
    );

    let sun = app
        .world_mut()
        .spawn((
            Light::directional(DVec3::new(-1.0, 1.0, 0.5))
                .unwrap()
                .with_colours(DVec4::ZERO, DVec4::splat(0.4), DVec4::splat(0.4))
                .unwrap(),
            Transform::IDENTITY,
        ))
        .id();
    assert_eq!(frame(&mut app, "and a directional light"), LightKinds::ALL);

    app.world_mut().despawn(spot);
    app.world_mut().despawn(point);
    assert_eq!(
        frame(&mut app, "the directional light alone"),
        kinds(true, false, false, false)
    );

    app.world_mut().despawn(sun);
    // Without lights only the ambient and emission terms remain; the reference still decides every pixel.
    app.world_mut()
        .insert_resource(GlobalAmbient(DVec4::new(0.5, 0.5, 0.5, 1.0)));
    assert_eq!(frame(&mut app, "no lights"), LightKinds::default());
}

common::on_each_backend!(each_frame_is_composed_for_its_kinds_of_light_and_matches_the_reference);

//! Deferred lighting (`glint_render::deferred`): the opaque Phong draws, and the flat draws lit per fragment, of one
//! reflection model write their surfaces to a G-buffer, and the resolve lights each covered pixel once. Among
//! forward draws of every other kind — Gouraud objects in front of and behind them, a Phong object of another model, a textured Phong floor, a translucent
//! sphere blended over them — the picture matches the f64 reference and the same frame drawn forward, on each
//! backend, as the camera moves, the image changes size, and lights come that not every object is lit by or that are
//! more than the resolve unrolls. `FrameStats` counts the deferred draws and says which resolve ran.

mod common;

use glam::{DQuat, DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint_reference::{Mask, ReferenceImage};
use glint_render::CullPolicy;
use glint_scene::{BaseColourTexture, Sampler};

/// Phong objects of the Phong model (a sphere, a mirrored sphere, a two-sided plane seen from behind) with a Gouraud
/// cube in front of the sphere, a Gouraud sphere behind it, a Blinn-Phong torus, a textured Phong floor and a
/// translucent Phong sphere in front (left out without `glass`); two point lights.
fn scene(glass: bool) -> (App, Entity) {
    let (mut app, camera) = common::app_with_camera(DVec3::new(0.3, 1.6, 6.0));
    let phong = common::shiny(SpecularModel::Phong, 30.0);
    let sphere = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(24, 12).unwrap());
    let at = |x, y, z| Transform::from_xyz(x, y, z).with_scale(DVec3::splat(0.6));
    let world = app.world_mut();
    world.spawn((sphere, at(-0.9, 0.2, 0.0), phong, ShadingMode::Phong));
    let mirrored = at(0.3, 1.1, -1.0)
        .with_rotation(DQuat::from_rotation_y(0.7))
        .with_scale(DVec3::new(-0.5, 0.5, 0.5));
    world.spawn((sphere, mirrored, phong, ShadingMode::Phong));
    world.spawn((sphere, at(-1.6, 0.6, -1.6), phong, ShadingMode::Gouraud));
    let torus = common::spawn_object(
        &mut app,
        primitives::torus(0.6, 0.25, 24, 12).unwrap(),
        Transform::from_xyz(1.3, 0.1, 0.0).with_rotation(DQuat::from_rotation_x(1.0)),
        common::shiny(SpecularModel::BlinnPhong, 40.0),
        ShadingMode::Phong,
    );
    assert!(app.world().get::<Material>(torus).is_some());
    // Seen from behind: lit with the flipped normal.
    let back = Transform::from_xyz(1.6, 1.2, -1.5).with_rotation(DQuat::from_rotation_x(-2.0));
    common::spawn_object(
        &mut app,
        primitives::plane(1.4, 4).unwrap(),
        back,
        phong.with_faces(false, true),
        ShadingMode::Phong,
    );
    // Two flat tori in one draw, turned every frame, so lit in their draw (per fragment) and deferred.
    let ring = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::torus(0.5, 0.2, 20, 10).unwrap());
    for x in [-2.2, 2.4] {
        let spun = Transform::from_xyz(x, -0.2, 0.3).with_rotation(DQuat::from_rotation_x(1.1));
        app.world_mut().spawn((ring, spun, phong, ShadingMode::Flat, Turned));
    }
    let cube = Transform::from_xyz(-0.6, 0.0, 1.0)
        .with_rotation(DQuat::from_rotation_y(0.5))
        .with_scale(DVec3::splat(0.35));
    common::spawn_object(&mut app, primitives::cube(), cube, phong, ShadingMode::Gouraud);
    let texture = app
        .world_mut()
        .resource_mut::<Textures>()
        .add(Texture::checkerboard(64, 8, [230, 200, 150, 255], [60, 90, 160, 255]).unwrap());
    let floor = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::plane(6.0, 4).unwrap());
    app.world_mut().spawn((
        floor,
        Transform::from_xyz(0.0, -0.7, 0.0),
        phong,
        ShadingMode::Phong,
        BaseColourTexture {
            texture,
            sampler: Sampler::default(),
        },
    ));
    let clear = Material::new(
        DVec4::new(0.1, 0.1, 0.2, 0.4),
        DVec4::new(0.3, 0.5, 0.9, 0.4),
        DVec4::new(0.9, 0.9, 0.9, 1.0),
        50.0,
        SpecularModel::Phong,
    )
    .unwrap();
    let world = app.world_mut();
    if glass {
        world.spawn((
            sphere,
            at(0.4, 0.3, 1.2).with_scale(DVec3::splat(0.35)),
            clear,
            ShadingMode::Phong,
        ));
    }
    world.spawn((
        Light::point().with_attenuation(Attenuation::new(1.0, 0.05, 0.01).unwrap()),
        Transform::from_xyz(2.0, 3.0, 4.0),
    ));
    world.spawn((
        Light::point()
            .with_colours(DVec4::ZERO, DVec4::splat(0.4), DVec4::splat(0.5))
            .unwrap(),
        Transform::from_xyz(-3.0, 1.0, 2.0),
    ));
    (app, camera)
}

/// The flat tori, turned a little before every frame.
#[derive(bevy_ecs::component::Component)]
struct Turned;

fn turn(app: &mut App) {
    let mut query = app
        .world_mut()
        .query_filtered::<&mut Transform, bevy_ecs::query::With<Turned>>();
    for mut t in query.iter_mut(app.world_mut()) {
        t.rotation = DQuat::from_rotation_y(0.15) * t.rotation;
    }
}

/// The pixels of `reference` inside an object (inside a triangle of a flat one: GPU and reference may give a pixel on
/// a shared edge to different triangles) and not on the glass sphere's outline: those whose 3×3 neighbourhood is
/// covered by one object and is all inside or all outside the glass (where the image `without` it differs).
fn interiors_off_the_glass(app: &App, camera: Entity, reference: &ReferenceImage, without: &ReferenceImage) -> Mask {
    let views = app.world().get::<glint_motion::ModelViews>(camera).unwrap().views();
    let flat = |object: Option<u32>| {
        object.is_some_and(|o| app.world().get::<ShadingMode>(views[o as usize].entity) == Some(&ShadingMode::Flat))
    };
    let triangles = Mask::triangle_interiors(reference, 1);
    let (w, h) = (reference.width as usize, reference.height as usize);
    let glass: Vec<bool> = reference
        .colour
        .iter()
        .zip(&without.colour)
        .map(|(a, b)| a != b)
        .collect();
    let interiors = Mask::object_interiors(reference, 1);
    let bits = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            let around = || {
                let xs = x.saturating_sub(1)..(x + 2).min(w);
                xs.flat_map(move |x| (y.saturating_sub(1)..(y + 2).min(h)).map(move |y| y * w + x))
            };
            let inside = interiors.bits()[i] && (!flat(reference.object[i]) || triangles.bits()[i]);
            inside && (around().all(|j| glass[j]) || around().all(|j| !glass[j]))
        })
        .collect();
    Mask::new(reference.width, reference.height, bits).unwrap()
}

/// Renders the frame deferred, checks it against the reference (silhouettes and the glass sphere's outline left
/// out; `without` is the scene without the glass, seen the same way) and against the same frame drawn forward
/// (every pixel). Returns the deferred draws counted and whether the resolve read the lights at constant indices.
fn check_frame(renderer: &mut Renderer, app: &App, without: &App, camera: Entity, label: &str) -> (usize, bool) {
    renderer.set_deferred_lighting(true);
    let (gpu, reference) = common::render_both(renderer, app, camera);
    let deferred = (
        renderer.last_stats().deferred_draws,
        renderer.last_stats().resolve_unrolled,
    );
    let plain = glint_reference::render(without.world(), camera).unwrap();
    let mask = interiors_off_the_glass(app, camera, &reference, &plain);
    let diff = common::compare(label, &gpu, &reference, &mask);
    assert!(diff.pixels > 4000 && diff.max <= 1.0, "{label}: {diff}");
    renderer.set_deferred_lighting(false);
    let forward = renderer.render(app.world(), camera).unwrap();
    assert_eq!(renderer.last_stats().deferred_draws, 0, "{label}: forward");
    let largest = common::max_difference(&gpu, &forward);
    println!("{label}: deferred against forward, largest difference {largest}/255");
    assert!(largest <= 1, "{label}: deferred against forward, {largest}/255");
    deferred
}

fn deferred_lighting_matches_the_reference_and_the_forward_frame() {
    let mut renderer = common::gpu();
    // Drawn whole: in a culled draw the cache pass lights the moving flat tori at the triangles their list keeps
    // (tests/cached_lighting.rs), and they are not deferred.
    renderer.set_triangle_culling(CullPolicy::Off);
    let (mut app, camera) = scene(true);
    let (mut without, same_camera) = scene(false);
    assert_eq!(camera, same_camera);
    // The Phong sphere, mirrored sphere and two-sided plane (three draws: their windings and culling differ) and the
    // flat tori; the Blinn-Phong torus, the textured floor and the translucent sphere are drawn forward.
    let mut frame = |app: &mut App, change: &dyn Fn(&mut App), label: &str| {
        for app in [&mut *app, &mut without] {
            change(app);
            turn(app);
            app.update();
        }
        check_frame(&mut renderer, app, &without, camera, label)
    };
    // Every deferred object is lit by both lights: the resolve reads them at constant indices.
    assert_eq!(frame(&mut app, &|_| {}, "first frame"), (4, true));

    let pose = Transform::looking_at(DVec3::new(-2.5, 2.5, 5.0), DVec3::ZERO, DVec3::Y).unwrap();
    let moved = |app: &mut App| {
        app.world_mut().entity_mut(camera).insert(pose);
    };
    assert_eq!(frame(&mut app, &moved, "camera moved"), (4, true));

    // Another image size: a G-buffer of that size.
    let resized = |app: &mut App| {
        let lens = Camera::perspective(0.7, 0.5, 20.0, 128, 96).unwrap();
        app.world_mut().entity_mut(camera).insert(lens);
    };
    assert_eq!(frame(&mut app, &resized, "128x96"), (4, true));

    // A ranged light by the sphere that the others are out of reach of: their light lists leave it out, and the
    // resolve reads each pixel's object's list.
    let ranged = |app: &mut App| {
        let light = Light::point().with_range(Some(1.2)).unwrap();
        app.world_mut().spawn((light, Transform::from_xyz(-1.3, 0.9, 0.6)));
    };
    assert_eq!(frame(&mut app, &ranged, "a ranged light"), (4, false));

    // More lights than the resolve unrolls: the lists again.
    let many = |app: &mut App| {
        for k in 0..glint_render::unrolled_lights::UNROLLED_LIGHTS_MAX {
            let angle = k as f64 * 0.1;
            let dim = Light::point()
                .with_colours(DVec4::ZERO, DVec4::splat(0.004), DVec4::splat(0.004))
                .unwrap();
            app.world_mut()
                .spawn((dim, Transform::from_xyz(4.0 * angle.cos(), 2.0, 4.0 * angle.sin())));
        }
    };
    assert_eq!(frame(&mut app, &many, "67 lights"), (4, false));

    // Multisampled targets are drawn forward (their edges are smoothed, so the reference is not compared).
    let lens = Camera::perspective(0.7, 0.5, 20.0, 128, 96)
        .unwrap()
        .with_msaa(4)
        .unwrap();
    app.world_mut().entity_mut(camera).insert(lens);
    app.update();
    renderer.set_deferred_lighting(true);
    renderer.render(app.world(), camera).unwrap();
    assert_eq!(renderer.last_stats().deferred_draws, 0, "4x MSAA");
}

fn the_g_buffer_is_held_only_while_lighting_is_deferred() {
    let mut renderer = common::gpu();
    let (mut app, camera) = scene(true);
    app.update();
    renderer.render(app.world(), camera).unwrap();
    let with = renderer.gpu_memory().target;
    renderer.set_deferred_lighting(false);
    renderer.render(app.world(), camera).unwrap();
    let without = renderer.gpu_memory().target;
    let pixels = u64::from(common::WIDTH * common::HEIGHT);
    assert_eq!(with - without, pixels * glint_render::deferred::BYTES_PER_PIXEL);
}

/// Moving flat objects in a draw drawn whole are lit per fragment, deferred (in a culled one, the cache pass lights
/// them at the triangles its list keeps where those are fewer than the pixels: tests/cached_lighting.rs).
fn moving_flat_objects_alone_are_deferred() {
    let mut renderer = common::gpu();
    renderer.set_triangle_culling(CullPolicy::Off);
    let (mut app, camera) = common::app_with_camera(DVec3::new(0.0, 1.0, 5.0));
    let ring = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::torus(0.6, 0.25, 20, 10).unwrap());
    let material = common::shiny(SpecularModel::BlinnPhong, 30.0);
    for x in [-0.9, 0.9] {
        let at = Transform::from_xyz(x, 0.0, 0.0).with_rotation(DQuat::from_rotation_x(1.0));
        app.world_mut().spawn((ring, at, material, ShadingMode::Flat, Turned));
    }
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(1.0, 3.0, 3.0)));
    for frame in 0..2 {
        turn(&mut app);
        app.update();
        renderer.set_deferred_lighting(true);
        let (gpu, reference) = common::render_both(&mut renderer, &app, camera);
        assert_eq!(renderer.last_stats().deferred_draws, 1, "frame {frame}");
        let diff = common::compare("flat alone", &gpu, &reference, &Mask::triangle_interiors(&reference, 1));
        assert!(diff.pixels > 1000 && diff.max <= 1.0, "frame {frame}: {diff}");
        renderer.set_deferred_lighting(false);
        let forward = renderer.render(app.world(), camera).unwrap();
        assert!(common::max_difference(&gpu, &forward) <= 1, "frame {frame}");
    }
}

common::on_each_backend!(
    moving_flat_objects_alone_are_deferred,
    deferred_lighting_matches_the_reference_and_the_forward_frame,
    the_g_buffer_is_held_only_while_lighting_is_deferred
);

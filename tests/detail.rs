//! Error-bounded detail (`glint_motion::detail`): under `Detail::MaxError(e)` each analytic primitive's
//! tessellation is chosen from its projected size, material and shading mode so that its error against the exact
//! reference (`render_exact`, by `glint report`'s metric) stays within `e`. The bound is checked on the GPU, per
//! backend, on a sphere and a torus from a few pixels across to most of the image in each mode; the choices
//! themselves (coarser when farther, nothing under `Fixed`, unmet bounds counted) without a GPU.

mod common;

use glam::DVec3;
use glint::detail_probe::{Probe, ProbeScene, probe_material};
use glint::model_error::model_error;
use glint::prelude::*;
use glint_motion::detail::{ChosenDetail, DetailStats};
use glint_scene::detail::DETAIL_LEVELS;
use glint_scene::{AnalyticPrimitive, Detail, Tessellation};

/// The test images' side, pixels.
const SIZE: u32 = 64;

fn sphere() -> AnalyticPrimitive {
    AnalyticPrimitive::sphere(32, 16).unwrap()
}

fn torus() -> AnalyticPrimitive {
    AnalyticPrimitive::torus(1.0, 0.4, 32, 32).unwrap()
}

/// Camera distances giving a projected radius of about 3, 10 and 28 pixels (of 32) on a 64-pixel image for the
/// sphere; 7, 14 and 28 for the torus (at 3 pixels its 0.4 tube would have no pixel away from its silhouette).
fn distances(primitive: &AnalyticPrimitive) -> [f64; 3] {
    match primitive.shape() {
        glint_scene::PrimitiveShape::Torus { .. } => [15.2, 7.7, 4.1],
        _ => [25.0, 7.6, 2.9],
    }
}

fn probe(primitive: AnalyticPrimitive, material: Material, mode: ShadingMode, distance: f64, detail: Detail) -> Probe {
    Probe {
        primitive,
        material,
        mode,
        distance,
        size: SIZE,
        detail,
    }
}

/// Moves the probe's camera to `distance` and runs the systems.
fn move_camera(scene: &mut ProbeScene, distance: f64) {
    let eye = DVec3::new(0.0, 0.6, 3.6).normalize() * distance;
    let pose = Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap();
    scene.app.world_mut().entity_mut(scene.camera).insert(pose);
    scene.app.update();
}

fn chosen(scene: &ProbeScene) -> ChosenDetail {
    *scene
        .app
        .world()
        .get::<ChosenDetail>(scene.object)
        .expect("a level was chosen")
}

fn triangles(scene: &ProbeScene) -> usize {
    let world = scene.app.world();
    let handle = world.get::<MeshHandle>(scene.object).unwrap();
    world.resource::<Meshes>().get(*handle).unwrap().triangle_count()
}

/// (mode, specular, shininess, bound in 1/255 steps): for each mode a bound the finest level reaches at every
/// distance tested (flat shading's first-order error keeps it from tight bounds: the law says 8.8/255 at best for
/// the shiny material at shininess 60, 1.25/255 matte).
const CASES: [(ShadingMode, f64, f64, f64); 5] = [
    (ShadingMode::Phong, 0.7, 60.0, 1.0),
    (ShadingMode::Phong, 0.7, 200.0, 2.0),
    (ShadingMode::Gouraud, 0.7, 20.0, 6.0),
    (ShadingMode::Gouraud, 0.0, 1.0, 1.0),
    (ShadingMode::Flat, 0.7, 20.0, 16.0),
];

/// In each mode, on a sphere and a torus at three distances (one app each, the camera moving, so the renderer
/// draws each newly chosen mesh), the GPU image's largest error against the exact reference is within the bound
/// wherever the choice says it is met; where it is not, the level is the per-pixel cap
/// (`laws::MAX_TRIANGLES_PER_PIXEL`): the shiny torus a few pixels across in Phong shading would need more.
fn error_stays_within_the_bound_in_every_mode_and_at_every_distance() {
    let mut renderer = common::gpu();
    let (mut met, mut capped) = (0, 0);
    for (mode, specular, shininess, steps) in CASES {
        let material = probe_material(specular, shininess).unwrap();
        let detail = Detail::max_error(steps / 255.0).unwrap();
        for primitive in [sphere(), torus()] {
            let [first, ..] = distances(&primitive);
            let mut scene = probe(primitive, material, mode, first, detail).build(None).unwrap();
            for distance in distances(&primitive) {
                move_camera(&mut scene, distance);
                let choice = chosen(&scene);
                let gpu = renderer.render(scene.app.world(), scene.camera).unwrap();
                let exact = glint_reference::render_exact(scene.app.world(), scene.camera).unwrap();
                let error = model_error(&gpu, &exact, [0, 0, 0]).unwrap();
                println!(
                    "{} {:?} {specular}/{shininess} at {distance}: level {} ({}×{}){}, max {} (bound {steps}), {} px, {} missed",
                    mode.name(),
                    primitive.shape(),
                    choice.level,
                    choice.tessellation.0,
                    choice.tessellation.1,
                    if choice.met { "" } else { " capped" },
                    error.stats.max,
                    error.stats.pixels,
                    error.missed
                );
                assert!(error.stats.pixels > 0, "something was compared");
                if choice.exact_surface {
                    assert_eq!(
                        error.missed, 0,
                        "{mode:?} at {distance}: the silhouette within the band"
                    );
                }
                if !choice.met {
                    let radius = glint_motion::detail::projected_radius_px(
                        scene.app.world().get::<Camera>(scene.camera).unwrap(),
                        DVec3::new(0.0, 0.0, -distance),
                        primitive.shape().bounding_radius(),
                    );
                    assert_eq!(
                        choice.level,
                        glint_motion::detail::laws::capped_level(primitive.shape(), radius),
                        "{mode:?} {primitive:?} at {distance}: unmet only at the cap"
                    );
                    capped += 1;
                    continue;
                }
                met += 1;
                assert!(
                    error.stats.max <= steps,
                    "{mode:?} {primitive:?} at {distance}, level {}: max error {}/255 over the bound {steps}/255",
                    choice.level,
                    error.stats.max
                );
            }
        }
    }
    assert!(met >= 18 && capped <= 12, "{met} met, {capped} at the cap");
}

/// With `Detail::Fixed` the GPU image is the authored mesh's, pixel for pixel: the same as a scene without the
/// primitive marker.
fn fixed_detail_draws_the_authored_mesh() {
    let mut renderer = common::gpu();
    let material = probe_material(0.7, 60.0).unwrap();
    let marked = probe(sphere(), material, ShadingMode::Gouraud, 7.6, Detail::Fixed)
        .build(None)
        .unwrap();
    let mut plain = probe(sphere(), material, ShadingMode::Gouraud, 7.6, Detail::Fixed)
        .build(None)
        .unwrap();
    plain
        .app
        .world_mut()
        .entity_mut(plain.object)
        .remove::<AnalyticPrimitive>();
    plain.app.update();
    // A renderer each, so that both frames are each renderer's first, drawn the same way.
    let a = renderer.render(marked.app.world(), marked.camera).unwrap();
    let b = common::gpu().render(plain.app.world(), plain.camera).unwrap();
    assert_eq!(a, b);
    assert_eq!(triangles(&marked), 2 * 32 * 16);
}

/// Several primitives off the view axis, near and far, in one image (128×128): each gets its own level, the far
/// ones coarser, and the whole image's error is within the bound.
fn off_axis_primitives_in_one_image_stay_within_the_bound() {
    let mut renderer = common::gpu();
    let placements = [
        (-0.15, -0.15, 4.0),
        (0.2, 0.17, 7.0),
        (0.25, -0.25, 14.0),
        (-0.3, 0.28, 28.0),
    ];
    for (mode, specular, shininess, steps) in [
        (ShadingMode::Phong, 0.7, 60.0, 1.0),
        (ShadingMode::Gouraud, 0.0, 1.0, 2.0),
    ] {
        let mut app = headless_app();
        let camera = Camera::perspective(0.8, 0.1, 100.0, 128, 128)
            .unwrap()
            .with_detail(Detail::max_error(steps / 255.0).unwrap())
            .unwrap();
        let camera = app.world_mut().spawn((camera, Transform::IDENTITY)).id();
        let material = probe_material(specular, shininess).unwrap();
        let objects: Vec<Entity> = placements
            .iter()
            .enumerate()
            .map(|(i, &(x, y, depth))| {
                let primitive = if i % 2 == 0 { sphere() } else { torus() };
                let mut at = Transform::from_xyz(x * depth, y * depth, -depth);
                if i % 2 == 1 {
                    at = at.with_rotation(glam::DQuat::from_rotation_x(1.0));
                }
                let mesh = primitive.authored_mesh().unwrap();
                let entity = spawn_drawable(app.world_mut(), mesh, at, material, mode);
                let exact = glint::detail_probe::exact_surface(&primitive);
                app.world_mut().entity_mut(entity).insert((primitive, exact));
                entity
            })
            .collect();
        let light = Light::point()
            .with_colours(
                glam::DVec4::ZERO,
                glam::DVec4::new(1.2, 1.2, 1.2, 1.0),
                glam::DVec4::ONE,
            )
            .unwrap();
        app.world_mut().spawn((light, Transform::from_xyz(2.0, 2.4, 2.5)));
        app.update();
        let levels: Vec<u8> = objects
            .iter()
            .map(|e| app.world().get::<ChosenDetail>(*e).unwrap().level)
            .collect();
        assert!(levels[0] > levels[2], "{mode:?}: the far sphere is coarser: {levels:?}");
        let gpu = renderer.render(app.world(), camera).unwrap();
        let exact = glint_reference::render_exact(app.world(), camera).unwrap();
        let error = model_error(&gpu, &exact, [0, 0, 0]).unwrap();
        println!(
            "{mode:?}: levels {levels:?}, max {} over {} px",
            error.stats.max, error.stats.pixels
        );
        assert!(error.stats.pixels > 1000);
        assert!(
            error.stats.max <= steps,
            "{mode:?}: max {} over {steps}",
            error.stats.max
        );
    }
}

/// A renderer that drew the old tessellation draws the new one after a level change: the same image as a fresh
/// renderer gives, and not the old image.
fn a_renderer_draws_the_newly_chosen_mesh() {
    let material = probe_material(0.0, 1.0).unwrap();
    let detail = Detail::max_error(1.0 / 255.0).unwrap();
    let mut scene = probe(torus(), material, ShadingMode::Gouraud, 4.1, detail)
        .build(None)
        .unwrap();
    let mut renderer = common::gpu();
    let before = renderer.render(scene.app.world(), scene.camera).unwrap();
    let fine = chosen(&scene).level;
    let camera = *scene.app.world().get::<Camera>(scene.camera).unwrap();
    let coarse = camera.with_detail(Detail::max_error(16.0 / 255.0).unwrap()).unwrap();
    scene.app.world_mut().entity_mut(scene.camera).insert(coarse);
    scene.app.update();
    assert!(chosen(&scene).level < fine);
    let after = renderer.render(scene.app.world(), scene.camera).unwrap();
    let fresh = common::gpu().render(scene.app.world(), scene.camera).unwrap();
    assert_eq!(after, fresh);
    assert_ne!(after, before);
}

common::on_each_backend!(
    a_renderer_draws_the_newly_chosen_mesh,
    error_stays_within_the_bound_in_every_mode_and_at_every_distance,
    fixed_detail_draws_the_authored_mesh,
    off_axis_primitives_in_one_image_stay_within_the_bound,
);

#[test]
fn farther_objects_get_coarser_levels_and_fewer_triangles() {
    for (specular, shininess) in [(0.0, 1.0), (0.7, 60.0)] {
        let material = probe_material(specular, shininess).unwrap();
        for primitive in [sphere(), torus()] {
            for mode in ShadingMode::ALL {
                let detail = Detail::max_error(2.0 / 255.0).unwrap();
                let [far, middle, near] = distances(&primitive);
                let mut scene = probe(primitive, material, mode, near, detail).build(None).unwrap();
                let mut levels = Vec::new();
                let mut counts = Vec::new();
                for distance in [near, middle, far, 80.0] {
                    move_camera(&mut scene, distance);
                    levels.push(chosen(&scene).level);
                    counts.push(triangles(&scene));
                }
                assert!(
                    levels.windows(2).all(|w| w[0] >= w[1]),
                    "{mode:?} {primitive:?}: {levels:?}"
                );
                // The silhouette part of the error shrinks with projected size, the shading part does not: where
                // it leads (flat shading, Gouraud's interpolation, Phong's highlights) the level may stay. A matte
                // Phong primitive's error is mostly silhouette.
                if specular == 0.0 && mode == ShadingMode::Phong {
                    assert!(counts[0] > counts[3], "{mode:?} {primitive:?}: {counts:?}");
                }
            }
        }
    }
}

#[test]
fn fixed_changes_nothing_and_switching_back_restores_the_authored_mesh() {
    let material = probe_material(0.7, 60.0).unwrap();
    let scene = probe(sphere(), material, ShadingMode::Phong, 7.6, Detail::Fixed)
        .build(None)
        .unwrap();
    let mut scene = scene;
    let authored = *scene.app.world().get::<MeshHandle>(scene.object).unwrap();
    scene.app.update();
    assert_eq!(*scene.app.world().get::<MeshHandle>(scene.object).unwrap(), authored);
    assert!(scene.app.world().get::<ChosenDetail>(scene.object).is_none());
    assert_eq!(*scene.app.world().resource::<DetailStats>(), DetailStats::default());

    let camera = *scene.app.world().get::<Camera>(scene.camera).unwrap();
    let bounded = camera.with_detail(Detail::max_error(1.0 / 255.0).unwrap()).unwrap();
    scene.app.world_mut().entity_mut(scene.camera).insert(bounded);
    scene.app.update();
    let level = chosen(&scene);
    assert_ne!(
        level.tessellation,
        Tessellation(32, 16),
        "1/255 at 10 px needs another level"
    );
    assert_eq!(
        triangles(&scene) as u64,
        2 * u64::from(level.tessellation.0) * u64::from(level.tessellation.1)
    );
    let stats = scene.app.world().resource::<DetailStats>().clone();
    assert_eq!((stats.primitives, stats.unmet), (1, 0));

    scene.app.world_mut().entity_mut(scene.camera).insert(camera);
    scene.app.update();
    assert!(scene.app.world().get::<ChosenDetail>(scene.object).is_none());
    assert_eq!(triangles(&scene), 2 * 32 * 16, "the authored 32×16 again");
}

#[test]
fn an_unreachable_bound_is_counted_and_capped_by_projected_size() {
    // Flat shading cannot reach 1/255 at any level: the level follows the projected size (at most 256 triangles
    // per pixel), nearer never coarser, not the finest million triangles.
    let material = probe_material(0.7, 60.0).unwrap();
    let detail = Detail::max_error(1.0 / 255.0).unwrap();
    let mut scene = probe(sphere(), material, ShadingMode::Flat, 2.9, detail)
        .build(None)
        .unwrap();
    let near = chosen(&scene);
    assert!(!near.met);
    assert!(near.level < DETAIL_LEVELS - 1, "{near:?}");
    let stats = scene.app.world().resource::<DetailStats>();
    assert_eq!((stats.primitives, stats.unmet), (1, 1));
    move_camera(&mut scene, 18.0);
    let far = chosen(&scene);
    assert!(!far.met && far.level < near.level, "{near:?} {far:?}");
    assert!(
        triangles(&scene) <= 2 * 64 * 32,
        "55 pixels: at most 256 triangles a pixel"
    );
    // Below one 8-bit step nothing can be met, whatever the mode.
    let detail = Detail::max_error(0.5 / 255.0).unwrap();
    let scene = probe(sphere(), material, ShadingMode::Phong, 25.0, detail)
        .build(None)
        .unwrap();
    assert!(!chosen(&scene).met);
}

#[test]
fn bad_detail_bounds_are_refused() {
    let camera = Camera::perspective(0.8, 0.1, 10.0, 64, 64).unwrap();
    for bad in [0.0, -0.01, f64::NAN, f64::INFINITY] {
        let error = camera.with_detail(Detail::MaxError(bad)).unwrap_err();
        assert!(error.to_string().contains("finite and > 0"), "{bad}: {error}");
        assert!(Detail::max_error(bad).is_err());
    }
}

#[test]
fn identical_primitives_share_one_cached_mesh_and_other_meshes_keep_theirs() {
    let mut app = headless_app();
    let camera = Camera::perspective(0.8, 0.1, 100.0, 64, 64)
        .unwrap()
        .with_detail(Detail::max_error(2.0 / 255.0).unwrap())
        .unwrap();
    let pose = Transform::looking_at(DVec3::new(0.0, 0.0, 8.0), DVec3::ZERO, DVec3::Y).unwrap();
    app.world_mut().spawn((camera, pose));
    let material = probe_material(0.7, 60.0).unwrap();
    let primitive = sphere();
    let spheres: Vec<Entity> = [-1.5, 1.5]
        .into_iter()
        .map(|x| {
            let mesh = primitive.authored_mesh().unwrap();
            let at = Transform::from_xyz(x, 0.0, 0.0);
            let entity = spawn_drawable(app.world_mut(), mesh, at, material, ShadingMode::Phong);
            app.world_mut().entity_mut(entity).insert(primitive);
            entity
        })
        .collect();
    let cube = glint::scene::mesh::primitives::cube();
    let cube = spawn_drawable(
        app.world_mut(),
        cube,
        Transform::from_xyz(0.0, 2.0, 0.0),
        material,
        ShadingMode::Phong,
    );
    let cube_mesh = *app.world().get::<MeshHandle>(cube).unwrap();
    app.update();
    let handles: Vec<MeshHandle> = spheres
        .iter()
        .map(|e| *app.world().get::<MeshHandle>(*e).unwrap())
        .collect();
    assert_eq!(handles[0], handles[1], "one mesh per (primitive, parameters, level)");
    assert_eq!(
        *app.world().get::<MeshHandle>(cube).unwrap(),
        cube_mesh,
        "not a primitive: untouched"
    );
    assert!(app.world().get::<ChosenDetail>(cube).is_none());
    app.update();
    // The authored meshes lost their users and were freed; the store holds the variant and the cube.
    assert_eq!(app.world().resource::<Meshes>().len(), 2);
    assert_eq!(app.world().resource::<Meshes>().users(handles[0]), 2);
}

#[test]
fn a_primitive_no_bounded_camera_sees_gets_the_coarsest_level() {
    let material = probe_material(0.7, 60.0).unwrap();
    let detail = Detail::max_error(1.0 / 255.0).unwrap();
    let mut scene = probe(sphere(), material, ShadingMode::Phong, 2.9, detail)
        .build(None)
        .unwrap();
    assert!(chosen(&scene).level > 0);
    let eye = DVec3::new(0.0, 0.0, 2.9);
    let away = Transform::looking_at(eye, eye * 2.0, DVec3::Y).unwrap();
    scene.app.world_mut().entity_mut(scene.camera).insert(away);
    scene.app.update();
    let choice = chosen(&scene);
    assert_eq!((choice.level, choice.met), (0, true), "behind the camera: {choice:?}");
    assert_eq!(triangles(&scene), 2 * 4 * 2, "the coarsest hull, the octahedron");
}

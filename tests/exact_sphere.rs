//! Phong shading on a sphere's exact surface (`glint_motion::detail::exact_surface`): under `Detail::MaxError` an
//! analytic sphere in Phong shading is drawn with a hull that contains it, and each fragment is lit where the
//! pixel's ray meets the sphere, given that point's depth, or discarded where the ray misses, so a coarse hull
//! gives the exact sphere's colours, silhouette and depth. Checked on each backend against the f64 same-mesh
//! reference (which does the same), against the exact reference (inside the silhouettes, where surfaces cut each
//! other, and outside them), and against the coarse mesh's own interpolated shading, which it must beat; for a
//! rotated ellipsoid, a mirrored sphere, a two-sided one and two spheres cut by a floor, through a perspective and
//! an orthographic camera.

mod common;

use glam::{DQuat, DVec3, DVec4};
use glint::model_error::model_error;
use glint::prelude::*;
use glint_motion::ChosenDetail;
use glint_reference::{ExactSurface, Mask};
use glint_scene::{AnalyticPrimitive, Detail, Tessellation};

const SIZE: u32 = 96;

/// Four spheres (a rotated ellipsoid, a mirrored sphere, a two-sided one and one cutting into it) on a floor
/// that cuts the last two, under two lights, seen by a perspective and an orthographic camera with `detail`; the
/// spheres authored at `authored`.
fn scene(detail: Detail, authored: Tessellation) -> (App, [Entity; 2], Vec<Entity>) {
    let mut app = glint::headless_app();
    let eye = Transform::looking_at(DVec3::new(0.5, 1.0, 6.0), DVec3::ZERO, DVec3::Y).unwrap();
    let perspective = Camera::perspective(0.9, 0.5, 30.0, SIZE, SIZE).unwrap();
    let orthographic = Camera::orthographic(5.0, 5.0, 0.5, 30.0, SIZE, SIZE).unwrap();
    let cameras = [perspective, orthographic].map(|c| {
        let camera = c.with_detail(detail).unwrap();
        app.world_mut().spawn((camera, eye)).id()
    });
    let shiny = glint::detail_probe::probe_material(0.7, 60.0).unwrap();
    let green = Material::new(
        DVec4::new(0.05, 0.15, 0.05, 1.0),
        DVec4::new(0.2, 0.7, 0.25, 1.0),
        DVec4::new(0.5, 0.5, 0.5, 1.0),
        20.0,
        SpecularModel::BlinnPhong,
    )
    .unwrap();
    let poses = [
        Transform::from_xyz(-1.3, 0.2, 0.0)
            .with_rotation(DQuat::from_euler(glam::EulerRot::XYZ, 0.4, 0.7, 0.2))
            .with_scale(DVec3::new(1.0, 0.6, 0.75)),
        Transform::from_xyz(1.2, 0.3, -0.5).with_scale(DVec3::new(-0.9, 0.9, 0.9)),
        Transform::from_xyz(0.0, -1.2, 1.0).with_scale(DVec3::splat(0.7)),
        // Cutting into the one before: where they meet is the exact spheres' depth, not their hulls'.
        Transform::from_xyz(0.8, -1.2, 1.0).with_scale(DVec3::splat(0.5)),
    ];
    let primitive = AnalyticPrimitive::sphere(authored.0, authored.1).unwrap();
    let objects = poses
        .into_iter()
        .enumerate()
        .map(|(i, pose)| {
            let material = match i {
                2 => shiny.with_faces(false, true),
                3 => green,
                _ => shiny,
            };
            let mesh = primitive.authored_mesh().unwrap();
            let entity = glint::spawn_drawable(app.world_mut(), mesh, pose, material, ShadingMode::Phong);
            let exact = ExactSurface::Sphere { radius: 1.0 };
            app.world_mut().entity_mut(entity).insert((primitive, exact));
            entity
        })
        .collect();
    // A floor cutting through the last two: where a sphere dips under it is the exact sphere's depth too.
    let floor = glint::scene::mesh::primitives::plane(6.0, 1).unwrap();
    let floor = glint::spawn_drawable(
        app.world_mut(),
        floor,
        Transform::from_xyz(0.0, -1.5, 0.0),
        Material::default(),
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(floor)
        .insert(ExactSurface::Plane { size: 6.0 });
    let point = Light::point()
        .with_colours(DVec4::ZERO, DVec4::new(1.0, 1.0, 1.0, 1.0), DVec4::ONE)
        .unwrap();
    app.world_mut().spawn((point, Transform::from_xyz(2.0, 3.0, 4.0)));
    let sun = Light::directional(DVec3::new(-1.0, 0.5, 0.8))
        .unwrap()
        .with_colours(DVec4::ZERO, DVec4::splat(0.3), DVec4::splat(0.5))
        .unwrap();
    app.world_mut().spawn((sun, Transform::IDENTITY));
    app.update();
    (app, cameras, objects)
}

fn exact_sphere_shading_matches_both_references_and_beats_the_mesh() {
    let mut renderer = common::gpu();
    let (app, cameras, objects) = scene(Detail::max_error(1.0 / 255.0).unwrap(), Tessellation(32, 16));
    let chosen: Vec<ChosenDetail> = objects
        .iter()
        .map(|&e| *app.world().get::<ChosenDetail>(e).unwrap())
        .collect();
    println!("chosen: {chosen:?}");
    assert!(chosen.iter().all(|c| c.exact_surface && c.met), "{chosen:?}");
    let coarsest = chosen.iter().map(|c| c.tessellation).min().unwrap();
    assert!(coarsest.0 <= 32, "a coarse mesh is enough: {chosen:?}");
    for camera in cameras {
        let (gpu, reference) = common::render_both(&mut renderer, &app, camera);
        let stats = common::compare(
            "exact sphere, GPU against f64",
            &gpu,
            &reference,
            &Mask::object_interiors(&reference, 1),
        );
        assert!(stats.pixels > 300, "{stats}");
        assert!(stats.max <= 1.0, "GPU = f64 reference within 1/255: {stats}");
    }
    // Against the exact spheres (perspective only: the exact reference casts rays from an eye point).
    let [perspective, _] = cameras;
    let gpu = renderer.render(app.world(), perspective).unwrap();
    let background = app.world().get::<Camera>(perspective).unwrap().background();
    let background = glint_reference::ReferenceImage::cleared(1, 1, OutputEncoding::Classic, background)
        .to_rgba8()
        .get_pixel(0, 0)
        .0;
    let exact = glint_reference::render_exact(app.world(), perspective).unwrap();
    let error = model_error(&gpu, &exact, [0, 0, 0]).unwrap();
    println!(
        "exact sphere against the exact reference: {} ({} missed)",
        error.stats, error.missed
    );
    assert!(error.stats.pixels > 1000);
    assert!(error.stats.max <= 1.0, "{}", error.stats);
    assert_eq!(error.missed, 0, "every pixel inside the exact silhouette is drawn");
    // Where two surfaces meet (the floor cutting the spheres, two spheres cutting each other) the exact depth
    // decides: compared over every pixel whose neighbours are all covered, object boundaries included.
    let inside = Mask::covered(&exact).eroded(1);
    let meeting = common::compare(
        "exact sphere against the exact reference, where surfaces meet too",
        &gpu,
        &exact,
        &inside,
    );
    assert!(meeting.max <= 1.0, "{meeting}");
    // And none outside it: the hull's fragments whose ray misses the sphere are discarded. Pixels next to the
    // exact silhouette are left out (f32 against f64 at the edge).
    let outside = (0..SIZE * SIZE)
        .filter(|&i| {
            let (x, y) = (i % SIZE, i / SIZE);
            let near_edge = (x.saturating_sub(1)..=(x + 1).min(SIZE - 1)).any(|nx| {
                (y.saturating_sub(1)..=(y + 1).min(SIZE - 1))
                    .any(|ny| exact.object[(ny * SIZE + nx) as usize].is_some())
            });
            !near_edge && gpu.get_pixel(x, y).0 != background
        })
        .count();
    assert_eq!(outside, 0, "pixels drawn outside the exact silhouettes");

    // The same meshes shaded by interpolation (Fixed at the chosen levels) are far off: the exact path is what
    // makes the coarse meshes right.
    let (plain, cameras, _) = scene(Detail::Fixed, coarsest);
    let gpu = renderer.render(plain.world(), cameras[0]).unwrap();
    let exact = glint_reference::render_exact(plain.world(), cameras[0]).unwrap();
    let interpolated = model_error(&gpu, &exact, [0, 0, 0]).unwrap();
    println!(
        "interpolated {coarsest:?} against the exact reference: {}",
        interpolated.stats
    );
    assert!(interpolated.stats.max >= 4.0, "{}", interpolated.stats);
}

/// A camera close to a small image's sphere (half a radius from its surface, a few pixels across its radius) is
/// inside the octahedron the cost alone would choose: the hull is made fine enough to keep the camera outside it,
/// and the sphere is drawn whole and exact, not lost to the hull's back faces.
fn a_close_camera_stays_outside_the_hull() {
    let mut app = glint::headless_app();
    let camera = Camera::perspective(1.6, 0.1, 10.0, 32, 32)
        .unwrap()
        .with_detail(Detail::max_error(1.0 / 255.0).unwrap())
        .unwrap();
    let eye = Transform::looking_at(DVec3::new(0.0, 0.0, 1.5), DVec3::ZERO, DVec3::Y).unwrap();
    let camera = app.world_mut().spawn((camera, eye)).id();
    let primitive = AnalyticPrimitive::sphere(32, 16).unwrap();
    let mesh = primitive.authored_mesh().unwrap();
    let material = Material::default();
    let sphere = glint::spawn_drawable(app.world_mut(), mesh, Transform::IDENTITY, material, ShadingMode::Phong);
    app.world_mut()
        .entity_mut(sphere)
        .insert((primitive, ExactSurface::Sphere { radius: 1.0 }));
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(0.5, 1.0, 3.0)));
    app.update();
    let chosen = *app.world().get::<ChosenDetail>(sphere).unwrap();
    assert!(chosen.exact_surface && chosen.level > 0, "{chosen:?}");
    let gpu = common::gpu().render(app.world(), camera).unwrap();
    let exact = glint_reference::render_exact(app.world(), camera).unwrap();
    let error = model_error(&gpu, &exact, [0, 0, 0]).unwrap();
    println!("close camera, {chosen:?}: {} ({} missed)", error.stats, error.missed);
    assert!(error.stats.pixels > 200, "{}", error.stats);
    assert!(
        error.stats.max <= 1.0 && error.missed == 0,
        "{} ({} missed)",
        error.stats,
        error.missed
    );
}

common::on_each_backend!(
    exact_sphere_shading_matches_both_references_and_beats_the_mesh,
    a_close_camera_stays_outside_the_hull,
);

//! Phong shading on a sphere's exact surface (`glint_motion::detail::exact_surface`): under `Detail::MaxError` an
//! analytic sphere in Phong shading is lit, per fragment, where the pixel's ray meets the sphere, so a coarse mesh
//! gives the exact sphere's colours. Checked on each backend against the f64 same-mesh reference (which does the
//! same), against the exact reference, and against the coarse mesh's own interpolated shading, which it must beat;
//! for a rotated ellipsoid, a mirrored sphere, a two-sided one, and through a perspective and an orthographic camera.

mod common;

use glam::{DQuat, DVec3, DVec4};
use glint::model_error::model_error;
use glint::prelude::*;
use glint_motion::ChosenDetail;
use glint_reference::{ExactSurface, Mask};
use glint_scene::{AnalyticPrimitive, Detail, Tessellation};

const SIZE: u32 = 96;

/// Three spheres (a rotated ellipsoid, a mirrored sphere, a two-sided one) under two lights, seen by a
/// perspective and an orthographic camera with `detail`; the spheres authored at `authored`.
fn scene(detail: Detail, authored: Tessellation) -> (App, [Entity; 2], Vec<Entity>) {
    let mut app = glint::headless_app();
    let eye = Transform::looking_at(DVec3::new(0.5, 1.0, 6.0), DVec3::ZERO, DVec3::Y).unwrap();
    let perspective = Camera::perspective(0.9, 0.5, 30.0, SIZE, SIZE).unwrap();
    let orthographic = Camera::orthographic(5.0, 5.0, 0.5, 30.0, SIZE, SIZE).unwrap();
    let cameras = [perspective, orthographic].map(|c| {
        let camera = c.with_detail(detail).unwrap();
        app.world_mut().spawn((camera, eye)).id()
    });
    let shiny = Material::new(
        DVec4::new(0.15, 0.12, 0.1, 1.0),
        DVec4::new(0.6, 0.35, 0.25, 1.0),
        DVec4::new(0.7, 0.7, 0.7, 1.0),
        60.0,
        SpecularModel::Phong,
    )
    .unwrap();
    let poses = [
        Transform::from_xyz(-1.3, 0.2, 0.0)
            .with_rotation(DQuat::from_euler(glam::EulerRot::XYZ, 0.4, 0.7, 0.2))
            .with_scale(DVec3::new(1.0, 0.6, 0.75)),
        Transform::from_xyz(1.2, 0.3, -0.5).with_scale(DVec3::new(-0.9, 0.9, 0.9)),
        Transform::from_xyz(0.0, -1.2, 1.0).with_scale(DVec3::splat(0.7)),
    ];
    let primitive = AnalyticPrimitive::sphere(authored.0, authored.1).unwrap();
    let objects = poses
        .into_iter()
        .enumerate()
        .map(|(i, pose)| {
            let material = if i == 2 { shiny.with_faces(false, true) } else { shiny };
            let mesh = primitive.authored_mesh().unwrap();
            let entity = glint::spawn_drawable(app.world_mut(), mesh, pose, material, ShadingMode::Phong);
            let exact = ExactSurface::Sphere { radius: 1.0 };
            app.world_mut().entity_mut(entity).insert((primitive, exact));
            entity
        })
        .collect();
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
    let exact = glint_reference::render_exact(app.world(), perspective).unwrap();
    let error = model_error(&gpu, &exact, [0, 0, 0]).unwrap();
    println!(
        "exact sphere against the exact reference: {} ({} missed)",
        error.stats, error.missed
    );
    assert!(error.stats.pixels > 1000);
    assert!(error.stats.max <= 1.0, "{}", error.stats);
    assert_eq!(error.missed, 0, "the mesh's silhouette stays within the one-pixel band");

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

common::on_each_backend!(exact_sphere_shading_matches_both_references_and_beats_the_mesh);

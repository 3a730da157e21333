//! Exact references against analytic answers and against fine tessellations.

use bevy_ecs::entity::Entity;
use glam::{DQuat, DVec3, DVec4};
use glint_motion::ViewMatrices;
use glint_scene::mesh::primitives::{plane, torus, uv_sphere};
use glint_scene::{Camera, Light, Material, Mesh, ShadingMode, Transform};

use super::{ExactSurface, exact_hits, render_exact};
use crate::fixture::{TestScene, shiny_material};
use crate::{DiffStats, Mask, ReferenceError, ReferenceImage, compare};

const SIZE: u32 = 128;

/// A scene of one drawable with `mesh` and `surface` at `pose`, seen from `eye`, under a point and a
/// directional light.
fn scene(mesh: Mesh, surface: ExactSurface, pose: Transform, eye: DVec3, mode: ShadingMode) -> (TestScene, Entity) {
    let mut scene = TestScene::looking_at_origin(eye, 0.8, SIZE, SIZE);
    let handle = scene.add_mesh(mesh);
    let object = scene.spawn_object(handle, pose, shiny_material(30.0), mode);
    scene.app.world_mut().entity_mut(object).insert(surface);
    scene.spawn_light(Light::point(), Transform::from_xyz(2.0, 3.0, 4.0));
    let directional = Light::directional(DVec3::new(-1.0, 0.2, 0.5))
        .unwrap()
        .with_colours(DVec4::ZERO, DVec4::splat(0.3), DVec4::splat(0.5))
        .unwrap();
    scene.spawn_light(directional, Transform::IDENTITY);
    (scene, object)
}

/// Rasterised image of `mesh` (Phong mode) and the exact image of `surface`, and their differences over the
/// exact image's object interiors eroded by a pixel.
fn mesh_against_exact(
    mesh: Mesh,
    surface: ExactSurface,
    pose: Transform,
) -> (DiffStats, ReferenceImage, ReferenceImage) {
    let (mut scene, _) = scene(mesh, surface, pose, DVec3::new(0.0, 1.0, 4.0), ShadingMode::Phong);
    let raster = scene.render();
    let exact = render_exact(scene.app.world(), scene.camera).unwrap();
    let stats = compare(
        &raster.to_rgba8(),
        &exact.to_rgba8(),
        &Mask::object_interiors(&exact, 1),
    )
    .unwrap();
    (stats, raster, exact)
}

#[test]
fn fine_phong_sphere_converges_to_the_exact_sphere() {
    let sphere = ExactSurface::Sphere { radius: 1.0 };
    let mut previous = f64::INFINITY;
    let mut results = Vec::new();
    for (sectors, stacks) in [(12, 6), (48, 24), (256, 128)] {
        let (stats, raster, exact) =
            mesh_against_exact(uv_sphere(sectors, stacks).unwrap(), sphere, Transform::IDENTITY);
        println!("{sectors}×{stacks}: {stats}, rmse {:.3}", stats.rmse());
        assert!(stats.pixels > 2000, "{stats}");
        assert!(
            stats.rmse() < previous,
            "error falls as the tessellation rises: {stats}"
        );
        previous = stats.rmse();
        results.push((stats, raster.covered_count(), exact.covered_count()));
    }
    let (coarse, fine) = (&results[0].0, &results[2].0);
    assert!(coarse.max >= 8.0, "a 12×6 sphere is visibly wrong: {coarse}");
    assert!(
        fine.max <= 2.0 && fine.share_within(1.0) >= 0.99,
        "256×128 is within rounding: {fine}"
    );
    let (raster_px, exact_px) = (results[2].1 as f64, results[2].2 as f64);
    assert!(
        (raster_px / exact_px - 1.0).abs() < 0.01,
        "silhouettes agree: {raster_px} against {exact_px}"
    );
}

#[test]
fn fine_phong_torus_converges_to_the_exact_torus() {
    let pose = Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(1.0));
    let surface = ExactSurface::Torus { major: 1.0, minor: 0.4 };
    let (coarse, _, _) = mesh_against_exact(torus(1.0, 0.4, 12, 6).unwrap(), surface, pose);
    let (fine, _, exact) = mesh_against_exact(torus(1.0, 0.4, 384, 192).unwrap(), surface, pose);
    println!("coarse {coarse}; fine {fine}");
    assert!(exact.covered_count() > 3000);
    assert!(coarse.max >= 8.0, "{coarse}");
    assert!(fine.max <= 2.0 && fine.share_within(1.0) >= 0.99, "{fine}");
}

#[test]
fn ellipsoid_exact_normals_equal_the_analytic_ellipsoid_normals() {
    let semi_axes = DVec3::new(1.5, 0.6, 0.9);
    let rotation = DQuat::from_euler(glam::EulerRot::YXZ, 0.4, -0.3, 0.8);
    let centre = DVec3::new(0.3, -0.2, 0.1);
    // A mirrored scale describes the same ellipsoid: normals must still point out.
    for scale in [semi_axes, semi_axes * DVec3::new(-1.0, 1.0, 1.0)] {
        let pose = Transform::from_translation(centre)
            .with_rotation(rotation)
            .with_scale(scale);
        let surface = ExactSurface::Sphere { radius: 1.0 };
        let eye = DVec3::new(0.5, 1.0, 5.0);
        let (mut scene, _) = scene(uv_sphere(8, 4).unwrap(), surface, pose, eye, ShadingMode::Phong);
        scene.app.update();
        let world = scene.app.world();
        let view = world.get::<ViewMatrices>(scene.camera).unwrap().view;
        let eye_to_world = view.inverse();
        let hits = exact_hits(world, scene.camera).unwrap();
        let (mut count, mut worst_angle, mut worst_equation) = (0, 0.0f64, 0.0f64);
        for hit in hits.hits.iter().flatten() {
            let q = rotation.inverse() * (eye_to_world.transform_point3(hit.position) - centre);
            let on_surface = (q / semi_axes).length_squared() - 1.0;
            let world_normal = rotation * (q / (semi_axes * semi_axes));
            let expected = view.transform_vector3(world_normal).normalize();
            worst_angle = worst_angle.max((hit.normal - expected).length());
            worst_equation = worst_equation.max(on_surface.abs());
            assert!((hit.normal.length() - 1.0).abs() < 1e-12);
            count += 1;
        }
        println!("scale {scale}: {count} hits, worst normal error {worst_angle:e}, worst |f| {worst_equation:e}");
        assert!(count > 2000, "{count} pixels see the ellipsoid");
        assert!(worst_angle < 1e-9, "{worst_angle}");
        assert!(worst_equation < 1e-12, "{worst_equation}");
    }
}

#[test]
fn torus_hits_lie_on_the_torus_with_its_gradient_as_normal() {
    let (major, minor) = (1.0, 0.4);
    let pose = Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(0.9));
    let surface = ExactSurface::Torus { major, minor };
    let (mut scene, _) = scene(
        torus(major, minor, 8, 4).unwrap(),
        surface,
        pose,
        DVec3::new(0.0, 0.5, 4.0),
        ShadingMode::Phong,
    );
    scene.app.update();
    let world = scene.app.world();
    let view = world.get::<ViewMatrices>(scene.camera).unwrap().view;
    let eye_to_object = (view * pose.to_affine()).inverse();
    let hits = exact_hits(world, scene.camera).unwrap();
    let mut count = 0;
    for hit in hits.hits.iter().flatten() {
        let p = eye_to_object.transform_point3(hit.position);
        let g = p.length_squared() + major * major - minor * minor;
        let f = g * g - 4.0 * major * major * (p.x * p.x + p.z * p.z);
        assert!(f.abs() < 1e-12, "|f| = {f} at {p}");
        let gradient = 4.0 * g * p - 8.0 * major * major * DVec3::new(p.x, 0.0, p.z);
        let expected = eye_to_object.matrix3.transpose() * gradient;
        assert!((hit.normal - expected.normalize()).length() < 1e-9, "{p}");
        assert!(hit.normal.dot(-hit.position) > 0.0, "front-facing");
        count += 1;
    }
    assert!(count > 2000, "{count}");
}

#[test]
fn exact_plane_equals_the_rasterised_plane_and_its_back_is_culled() {
    let surface = ExactSurface::Plane { size: 2.0 };
    let (stats, raster, exact) = mesh_against_exact(plane(2.0, 3).unwrap(), surface, Transform::IDENTITY);
    assert!(stats.pixels > 1000 && stats.max <= 1.0, "{stats}");
    assert!((raster.covered_count() as i64 - exact.covered_count() as i64).abs() < 2 * SIZE as i64);
    let (mut below, _) = scene(
        plane(2.0, 3).unwrap(),
        surface,
        Transform::IDENTITY,
        DVec3::new(0.0, -3.0, 1.0),
        ShadingMode::Phong,
    );
    below.app.update();
    let image = render_exact(below.app.world(), below.camera).unwrap();
    assert_eq!(
        image.covered_count(),
        0,
        "seen from below the one-sided plane is culled"
    );
}

#[test]
fn near_plane_cutting_the_sphere_shows_nothing_through_the_cut() {
    // The rasteriser clips the front and culls the back faces behind it: the cut shows the background.
    let camera = Camera::perspective(0.8, 3.5, 100.0, SIZE, SIZE).unwrap();
    let mut scene = TestScene::new(
        camera,
        Transform::looking_at(DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO, DVec3::Y).unwrap(),
    );
    let handle = scene.add_mesh(uv_sphere(64, 32).unwrap());
    let object = scene.spawn_object(handle, Transform::IDENTITY, Material::default(), ShadingMode::Phong);
    scene
        .app
        .world_mut()
        .entity_mut(object)
        .insert(ExactSurface::Sphere { radius: 1.0 });
    let raster = scene.render();
    let exact = render_exact(scene.app.world(), scene.camera).unwrap();
    let centre = exact.index(SIZE / 2, SIZE / 2).unwrap();
    assert_eq!((exact.object[centre], raster.object[centre]), (None, None));
    assert!(exact.covered_count() > 100, "the ring outside the cut is drawn");
    let difference = exact.covered_count().abs_diff(raster.covered_count());
    assert!(
        difference < 4 * SIZE as usize,
        "{} against {}",
        exact.covered_count(),
        raster.covered_count()
    );
}

#[test]
fn drawable_without_an_exact_surface_or_with_a_bad_one_is_an_error() {
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 4.0), 0.8, 64, 64);
    let handle = scene.add_mesh(uv_sphere(8, 4).unwrap());
    let object = scene.spawn_object(handle, Transform::IDENTITY, Material::default(), ShadingMode::Phong);
    scene.app.update();
    assert!(matches!(
        render_exact(scene.app.world(), scene.camera),
        Err(ReferenceError::MissingComponent { entity, .. }) if entity == object
    ));
    scene
        .app
        .world_mut()
        .entity_mut(object)
        .insert(ExactSurface::Torus { major: 0.1, minor: 0.2 });
    assert!(matches!(
        render_exact(scene.app.world(), scene.camera),
        Err(ReferenceError::InvalidSurface { entity, .. }) if entity == object
    ));
}

#[test]
fn an_orthographic_camera_is_refused_rather_than_drawn_wrong() {
    let mut scene = crate::fixture::TestScene::new(
        glint_scene::Camera::orthographic(2.0, 2.0, 0.1, 20.0, 32, 32).unwrap(),
        glint_scene::Transform::from_xyz(0.0, 0.0, 5.0),
    );
    let mesh = scene.add_mesh(glint_scene::mesh::primitives::uv_sphere(8, 4).unwrap());
    let sphere = scene.spawn_object(
        mesh,
        glint_scene::Transform::IDENTITY,
        glint_scene::Material::default(),
        glint_scene::ShadingMode::Phong,
    );
    scene
        .app
        .world_mut()
        .entity_mut(sphere)
        .insert(ExactSurface::Sphere { radius: 1.0 });
    scene.app.update();
    let result = render_exact(scene.app.world(), scene.camera);
    assert!(
        matches!(result, Err(ReferenceError::UnsupportedCamera { .. })),
        "{result:?}"
    );
}

#[test]
fn tiles_give_every_pixel_the_hit_casting_at_every_object_gives() {
    // Spheres, tori and a plane all over the view: some off screen, some overlapping (ties go to the first), one
    // scaled unevenly and one cut by the near plane.
    let camera = Camera::perspective(0.9, 0.5, 40.0, 96, 64).unwrap();
    let mut scene = TestScene::new(
        camera,
        Transform::looking_at(DVec3::new(0.0, 1.0, 6.0), DVec3::ZERO, DVec3::Y).unwrap(),
    );
    let sphere = scene.add_mesh(uv_sphere(8, 4).unwrap());
    let mut place = |pose: Transform, surface: ExactSurface| {
        let object = scene.spawn_object(sphere, pose, Material::default(), ShadingMode::Phong);
        scene.app.world_mut().entity_mut(object).insert(surface);
    };
    for i in 0..40 {
        let (x, z) = (f64::from(i % 8) - 3.5, -f64::from(i / 8) * 1.5);
        let mut pose = Transform::from_xyz(1.7 * x, 0.3 * f64::from(i % 3), z);
        pose.scale = DVec3::new(0.3 + 0.05 * f64::from(i % 4), 0.4, 0.3);
        let surface = match i % 3 {
            0 => ExactSurface::Sphere { radius: 1.0 },
            1 => ExactSurface::Torus { major: 1.0, minor: 0.3 },
            _ => ExactSurface::Sphere { radius: 1.2 },
        };
        place(pose, surface);
    }
    place(Transform::from_xyz(0.0, 1.0, 5.8), ExactSurface::Sphere { radius: 1.0 });
    place(
        Transform::from_xyz(-1.5, 0.5, 3.0),
        ExactSurface::Sphere { radius: 1.0 },
    );
    place(Transform::from_xyz(0.0, -1.0, 0.0), ExactSurface::Plane { size: 30.0 });
    scene.spawn_light(Light::point(), Transform::from_xyz(2.0, 3.0, 4.0));
    scene.app.update();
    let world = scene.app.world();
    let tiled = super::exact_hits_cast(world, scene.camera, true).unwrap();
    let everywhere = super::exact_hits_cast(world, scene.camera, false).unwrap();
    let covered = everywhere.hits.iter().filter(|h| h.is_some()).count();
    assert!(covered > 96 * 64 / 4, "the test sees something: {covered} pixels");
    assert_eq!(tiled, everywhere);
}

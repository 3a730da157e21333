//! Geometry of the reference renderer: coverage, culling, clipping, depth order and errors, against exact
//! answers.

use std::collections::BTreeSet;

use bevy_ecs::world::World;
use glam::{DQuat, DVec3};
use glint_scene::mesh::primitives::{cube, uv_sphere};
use glint_scene::{Camera, Material, Mesh, Meshes, ShadingMode, Transform};

use crate::fixture::{TestScene, pixel_ray, ray_plane, shiny_material};
use crate::{Mask, ReferenceError, compare, render};

#[test]
fn unit_sphere_silhouette_covers_pi_r_squared_pixels() {
    let distance = 4.0;
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, distance), 0.8, 256, 256);
    let sphere = scene.add_mesh(uv_sphere(64, 32).unwrap());
    scene.spawn_object(sphere, Transform::IDENTITY, Material::default(), ShadingMode::Phong);
    let image = scene.render();
    // The silhouette is the cone tangent to the sphere, half-angle asin(1/d), through the projection's y scale.
    let half_angle = (1.0 / distance).asin();
    let radius = half_angle.tan() * scene.projection().y_axis.y * f64::from(image.height) / 2.0;
    let expected = std::f64::consts::PI * radius * radius;
    let covered = image.covered_count() as f64;
    assert!(
        (covered / expected - 1.0).abs() < 0.02,
        "{covered} pixels covered, π r² = {expected} for r = {radius}"
    );
    let (mut sx, mut sy) = (0.0, 0.0);
    for y in 0..image.height {
        for x in 0..image.width {
            if image.covered(x, y) {
                sx += f64::from(x) + 0.5;
                sy += f64::from(y) + 0.5;
            }
        }
    }
    let centroid = (sx / covered, sy / covered);
    assert!(
        (centroid.0 - 128.0).abs() < 0.25 && (centroid.1 - 128.0).abs() < 0.25,
        "centroid {centroid:?}"
    );
}

#[test]
fn cube_seen_from_inside_draws_nothing() {
    for target in [DVec3::NEG_Z, DVec3::new(1.0, 0.3, 0.2), DVec3::new(-0.4, -1.0, 0.7)] {
        let camera = Camera::perspective(1.2, 0.1, 100.0, 64, 64).unwrap();
        let pose = Transform::looking_at(DVec3::new(0.1, 0.2, 0.0), target, DVec3::Y).unwrap();
        let mut scene = TestScene::new(camera, pose);
        let mesh = scene.add_mesh(cube());
        scene.spawn_object(mesh, Transform::IDENTITY, Material::default(), ShadingMode::Flat);
        assert_eq!(scene.render().covered_count(), 0, "looking at {target}");
    }
}

/// The triangles that won some pixel, and the image, for a cube with `scale` seen from (1.5, 2, 5), lit by a point
/// light, Phong-shaded.
fn cube_from_outside(scale: DVec3) -> (BTreeSet<u32>, crate::ReferenceImage) {
    let mut scene = TestScene::looking_at_origin(DVec3::new(1.5, 2.0, 5.0), 0.8, 128, 128);
    let mesh = scene.add_mesh(cube());
    scene.spawn_object(
        mesh,
        Transform::IDENTITY.with_scale(scale),
        shiny_material(10.0),
        ShadingMode::Phong,
    );
    scene.spawn_light(glint_scene::Light::point(), Transform::from_xyz(3.0, 4.0, 6.0));
    let image = scene.render();
    let drawn = image
        .object
        .iter()
        .zip(&image.triangle)
        .filter(|(o, _)| o.is_some())
        .map(|(_, &t)| t)
        .collect();
    (drawn, image)
}

#[test]
fn mirrored_cube_still_draws_its_outside_faces_lit_from_outside() {
    // Mesh order: faces +X, −X, +Y, −Y, +Z, −Z, two triangles each. From (1.5, 2, 5) the faces towards +X, +Y, +Z
    // are the visible ones; mirroring X swaps which mesh face lies towards +X.
    let (plain, plain_image) = cube_from_outside(DVec3::ONE);
    assert_eq!(plain, BTreeSet::from([0, 1, 4, 5, 8, 9]));
    let (mirrored, mirrored_image) = cube_from_outside(DVec3::new(-1.0, 1.0, 1.0));
    assert_eq!(mirrored, BTreeSet::from([2, 3, 4, 5, 8, 9]));
    // The same solid with outward normals: the same picture.
    let (a, b) = (
        plain_image.covered_count() as i64,
        mirrored_image.covered_count() as i64,
    );
    assert!((a - b).abs() <= 2, "{a} against {b} pixels covered");
    let stats = compare(
        &plain_image.to_rgba8(),
        &mirrored_image.to_rgba8(),
        &Mask::object_interiors(&plain_image, 1),
    )
    .unwrap();
    assert!(stats.max <= 1.0, "{stats}");
}

/// Every pixel's coverage against the exact answer for a triangle `corners` given in eye space (camera at the
/// origin with the identity pose), between eye depths `near` and `far`. Pixel centres within rounding of an edge
/// or clip plane are skipped. Returns (pixels covered, pixels whose ray meets the triangle nearer than `near`,
/// pixels whose ray meets it beyond `far`).
fn assert_exact_coverage(corners: [DVec3; 3], near: f64, far: f64) -> (usize, usize, usize) {
    let (width, height) = (96, 64);
    let camera = Camera::perspective(1.0, near, far, width, height).unwrap();
    let mut scene = TestScene::new(camera, Transform::IDENTITY);
    let [a, b, c] = corners;
    let normal = (b - a).cross(c - a).normalize();
    let mesh = Mesh::new(
        corners.map(|p| p.as_vec3()).to_vec(),
        vec![normal.as_vec3(); 3],
        vec![0, 1, 2],
    )
    .unwrap();
    let mesh = scene.add_mesh(mesh);
    scene.spawn_object(mesh, Transform::IDENTITY, Material::default(), ShadingMode::Gouraud);
    let image = scene.render();
    let projection = scene.projection();
    let (mut covered, mut too_near, mut too_far) = (0, 0, 0);
    for y in 0..height {
        for x in 0..width {
            let ray = pixel_ray(&projection, width, height, x, y);
            let ray = ray / -ray.z; // t is then the eye depth
            let hit = ray_plane(ray, a, normal).map(|t| (t, ray * t));
            let inside = hit.map(|(_, p)| {
                [(a, b), (b, c), (c, a)]
                    .map(|(from, to)| (to - from).cross(p - from).dot(normal) / (b - a).cross(c - a).length())
            });
            let Some(((t, _), edges)) = hit.zip(inside) else {
                assert!(!image.covered(x, y), "pixel ({x}, {y}) sees no triangle but is covered");
                continue;
            };
            let borderline =
                edges.iter().any(|e| e.abs() < 1e-9) || (t - near).abs() < 1e-9 * near || (t - far).abs() < 1e-9 * far;
            if borderline {
                continue;
            }
            let in_triangle = edges.iter().all(|&e| e > 0.0);
            let expected = in_triangle && t > near && t < far;
            assert_eq!(
                image.covered(x, y),
                expected,
                "pixel ({x}, {y}): ray meets the plane at depth {t}"
            );
            if expected {
                let i = image.index(x, y).unwrap();
                assert!((0.0..1.0).contains(&image.depth[i]), "depth {}", image.depth[i]);
                covered += 1;
            }
            too_near += usize::from(in_triangle && t < near);
            too_far += usize::from(in_triangle && t > far);
        }
    }
    (covered, too_near, too_far)
}

#[test]
fn triangle_crossing_the_near_plane_draws_only_its_part_beyond_it() {
    // The plane z = −(0.05 + 2y), from behind the camera (w < 0) to far in front: rays with y/−z = s meet it at
    // depth 0.05 / (1 − 2s), nearer than 0.1 below s = 0.25, i.e. across most of the image.
    let corners = [
        DVec3::new(-5.0, -1.0, 1.95),
        DVec3::new(5.0, -1.0, 1.95),
        DVec3::new(0.0, 5.0, -10.05),
    ];
    let (covered, too_near, _) = assert_exact_coverage(corners, 0.1, 100.0);
    assert!(covered > 300, "{covered} pixels covered");
    assert!(too_near > 1000, "{too_near} pixels clipped by the near plane");
}

#[test]
fn floor_reaching_past_the_far_plane_stops_at_it() {
    // A floor one unit below the eye, from behind the camera to 200 units ahead: depth 1/(−s) below the horizon.
    let corners = [
        DVec3::new(-50.0, -1.0, 1.0),
        DVec3::new(50.0, -1.0, 1.0),
        DVec3::new(0.0, -1.0, -200.0),
    ];
    let (covered, _, too_far) = assert_exact_coverage(corners, 0.1, 5.0);
    assert!(covered > 500, "{covered} pixels covered");
    assert!(too_far > 500, "{too_far} pixels beyond the far plane");
}

#[test]
fn nearer_object_hides_the_farther_one_whatever_the_draw_order() {
    for near_first in [true, false] {
        let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 5.0), 0.8, 64, 64);
        let sphere = scene.add_mesh(uv_sphere(24, 12).unwrap());
        let near_pose = Transform::IDENTITY;
        let far_pose = Transform::from_xyz(0.0, 0.0, -3.0).with_scale(DVec3::splat(2.5));
        let spawn =
            |scene: &mut TestScene, pose| scene.spawn_object(sphere, pose, Material::default(), ShadingMode::Flat);
        let (near, far) = if near_first {
            let near = spawn(&mut scene, near_pose);
            (near, spawn(&mut scene, far_pose))
        } else {
            let far = spawn(&mut scene, far_pose);
            (spawn(&mut scene, near_pose), far)
        };
        let image = scene.render();
        let entity_at = |x, y| image.object[image.index(x, y).unwrap()].map(|o| scene.object_view(o as usize).entity);
        assert_eq!(entity_at(32, 32), Some(near), "centre, near first: {near_first}");
        // Row 12 is 19.5 px above the centre: outside the near sphere (radius 15.5 px), inside the far one (24.9).
        assert_eq!(
            entity_at(32, 12),
            Some(far),
            "above the near sphere, near first: {near_first}"
        );
    }
}

#[test]
fn rotated_and_translated_object_lands_where_its_model_view_puts_it() {
    // A cube rotated 45° about Y puts a vertical edge at x = √2, z = 0; moved by 1 − √2 that edge is at x = 1.
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 10.0), 0.5, 128, 128);
    let mesh = scene.add_mesh(cube());
    let pose = Transform::from_xyz(1.0 - std::f64::consts::SQRT_2, 0.0, 0.0)
        .with_rotation(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_4));
    scene.spawn_object(mesh, pose, Material::default(), ShadingMode::Flat);
    let image = scene.render();
    // That edge is the right-hand silhouette, seen at depth 10.
    let p = scene.projection();
    let clip = p * glam::DVec4::new(1.0, 0.0, -10.0, 1.0);
    let edge_x = (clip.x / clip.w + 1.0) / 2.0 * 128.0;
    let right_most = (0..128).filter(|&x| image.covered(x, 64)).max().unwrap();
    assert!(
        (f64::from(right_most) + 0.5 - edge_x).abs() < 1.0,
        "right-most column {right_most}, edge at {edge_x}"
    );
}

#[test]
fn missing_mesh_is_an_error_not_a_panic() {
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 5.0), 0.8, 32, 32);
    let foreign = Meshes::default().add(cube());
    let entity = scene.spawn_object(foreign, Transform::IDENTITY, Material::default(), ShadingMode::Flat);
    scene.app.update();
    assert_eq!(
        render(scene.app.world(), scene.camera),
        Err(ReferenceError::MissingMesh { entity, mesh: 0 })
    );
}

#[test]
fn camera_without_derived_state_or_unknown_entity_is_an_error() {
    let mut world = World::new();
    let camera = world.spawn(Camera::perspective(1.0, 0.1, 10.0, 8, 8).unwrap()).id();
    assert!(matches!(
        render(&world, camera),
        Err(ReferenceError::MissingComponent { component, .. }) if component.ends_with("ViewMatrices")
    ));
    let gone = world.spawn_empty().id();
    world.despawn(gone);
    assert_eq!(render(&world, gone), Err(ReferenceError::NoSuchEntity(gone)));
    let plain = world.spawn_empty().id();
    assert!(matches!(
        render(&world, plain),
        Err(ReferenceError::MissingComponent { component, .. }) if component.ends_with("Camera")
    ));
}

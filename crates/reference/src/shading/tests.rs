//! The three shading modes against the light model evaluated on the exact surfaces.

use std::collections::{BTreeMap, BTreeSet};

use bevy_ecs::hierarchy::ChildOf;
use glam::{DQuat, DVec3, DVec4};
use glint_scene::mesh::primitives::{plane, uv_sphere};
use glint_scene::{Light, Mesh, ShadingMode, SurfacePoint, Transform, shade};

use crate::Mask;
use crate::fixture::{TestScene, pixel_ray, ray_plane, shiny_material};

/// A light up and to the right of the camera, with a faint ambient term.
fn key_light() -> Light {
    Light::point()
        .with_colours(DVec4::new(0.1, 0.1, 0.1, 1.0), DVec4::ONE, DVec4::ONE)
        .unwrap()
}

/// Largest |a − b| over RGB, in 1/255 units.
fn rgb_difference(a: DVec4, b: DVec4) -> f64 {
    (a - b).truncate().abs().max_element() * 255.0
}

fn clamped(c: DVec4) -> DVec4 {
    c.clamp(DVec4::ZERO, DVec4::ONE)
}

#[test]
fn flat_shading_gives_one_colour_per_triangle_lit_at_its_centroid() {
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 4.0), 0.8, 128, 128);
    let mesh = uv_sphere(12, 6).unwrap();
    let handle = scene.add_mesh(mesh.clone());
    let material = shiny_material(8.0);
    scene.spawn_object(handle, Transform::IDENTITY, material, ShadingMode::Flat);
    scene.spawn_light(key_light(), Transform::from_xyz(2.0, 3.0, 4.0));
    let image = scene.render();
    let (view, lights) = (scene.object_view(0), scene.eye_lights());
    let triangles: Vec<[u32; 3]> = mesh.triangles().collect();
    let mut colours: BTreeMap<u32, DVec4> = BTreeMap::new();
    for (i, &t) in image.triangle.iter().enumerate() {
        if image.object[i].is_none() {
            continue;
        }
        let colour = *colours.entry(t).or_insert(image.colour[i]);
        assert_eq!(image.colour[i], colour, "triangle {t} has more than one colour");
    }
    assert!(colours.len() > 30, "{} triangles visible", colours.len());
    for (&t, &colour) in &colours {
        let p = triangles[t as usize].map(|v| mesh.positions()[v as usize].as_dvec3());
        let centroid = view.model_view.transform_point3((p[0] + p[1] + p[2]) / 3.0);
        let normal = view.normal_matrix * (p[1] - p[0]).cross(p[2] - p[0]);
        let expected = clamped(shade(
            &SurfacePoint::local_viewer(centroid, normal),
            &material,
            &lights,
            scene.global_ambient(),
        ));
        assert!(
            rgb_difference(colour, expected) < 1e-9,
            "triangle {t}: {colour} against {expected}"
        );
    }
    let distinct: BTreeSet<[u64; 4]> = colours.values().map(|c| c.to_array().map(f64::to_bits)).collect();
    assert!(
        distinct.len() > colours.len() / 2,
        "neighbouring triangles are lit differently"
    );
}

#[test]
fn phong_on_a_fine_sphere_matches_the_light_model_on_the_exact_sphere() {
    let (width, height) = (256, 256);
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 0.0, 4.0), 0.8, width, height);
    let sphere = scene.add_mesh(uv_sphere(256, 128).unwrap());
    let material = shiny_material(20.0);
    scene.spawn_object(sphere, Transform::IDENTITY, material, ShadingMode::Phong);
    scene.spawn_light(key_light(), Transform::from_xyz(2.0, 3.0, 4.0));
    let image = scene.render();
    let (projection, view, lights) = (scene.projection(), scene.object_view(0), scene.eye_lights());
    let centre = view.model_view.translation;
    let mask = Mask::covered(&image).eroded(2);
    assert!(mask.count() > 15_000, "{} interior pixels", mask.count());
    let mut worst: f64 = 0.0;
    for y in 0..height {
        for x in 0..width {
            if !mask.contains(x, y) {
                continue;
            }
            // The nearer root of |t·d − c|² = 1: the ray's first hit on the exact unit sphere.
            let d = pixel_ray(&projection, width, height, x, y);
            let (a, b, c) = (d.dot(d), -2.0 * d.dot(centre), centre.dot(centre) - 1.0);
            let t = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
            let p = t * d;
            let exact = clamped(shade(
                &SurfacePoint::local_viewer(p, p - centre),
                &material,
                &lights,
                scene.global_ambient(),
            ));
            worst = worst.max(rgb_difference(image.colour[image.index(x, y).unwrap()], exact));
        }
    }
    // Measured: under 0.1/255 (the mesh's chords and f32 vertices are the only differences).
    assert!(worst <= 0.5, "largest difference from the exact sphere: {worst}/255");
}

/// A 4×4 square (two triangles) tilted towards a camera at (0, 1, 5), a bright point light close to one corner, in
/// `mode`.
/// Returns the scene, the mesh and the rendered image.
fn lit_tilted_square(mode: ShadingMode) -> (TestScene, Mesh, crate::ReferenceImage) {
    let mut scene = TestScene::looking_at_origin(DVec3::new(0.0, 1.0, 5.0), 0.9, 128, 96);
    let mesh = plane(4.0, 1).unwrap();
    let handle = scene.add_mesh(mesh.clone());
    let pose =
        Transform::from_xyz(0.3, -0.2, 0.0).with_rotation(DQuat::from_rotation_x(0.9) * DQuat::from_rotation_y(0.4));
    let square = scene.spawn_object(handle, pose, shiny_material(5.0), mode);
    let light = Light::point()
        .with_colours(DVec4::ZERO, DVec4::splat(3.0), DVec4::splat(1.5))
        .unwrap();
    // Close above one corner, moving with the square: that corner saturates, the opposite one is dim.
    let light = scene.spawn_light(light, Transform::from_xyz(1.6, 0.5, 1.6));
    scene.app.world_mut().entity_mut(light).insert(ChildOf(square));
    let image = scene.render();
    (scene, mesh, image)
}

/// Calls `check(pixel colour, triangle, exact eye-space point, its object-space point)` for every covered pixel,
/// the exact point being where the pixel's centre ray meets the square's plane.
fn for_each_exact_hit(
    scene: &TestScene,
    mesh: &Mesh,
    image: &crate::ReferenceImage,
    mut check: impl FnMut(DVec4, u32, DVec3, DVec3),
) {
    let (projection, view) = (scene.projection(), scene.object_view(0));
    let on_plane = view.model_view.transform_point3(mesh.positions()[0].as_dvec3());
    let normal = view.normal_matrix * DVec3::Y;
    let to_object = view.model_view.inverse();
    let mut count = 0;
    for y in 0..image.height {
        for x in 0..image.width {
            let i = image.index(x, y).unwrap();
            if image.object[i].is_none() {
                continue;
            }
            let d = pixel_ray(&projection, image.width, image.height, x, y);
            let p = d * ray_plane(d, on_plane, normal).unwrap();
            check(image.colour[i], image.triangle[i], p, to_object.transform_point3(p));
            count += 1;
        }
    }
    assert!(count > 2000, "{count} pixels covered");
}

#[test]
fn gouraud_interpolates_clamped_vertex_colours_perspective_correctly() {
    let (scene, mesh, image) = lit_tilted_square(ShadingMode::Gouraud);
    let (view, lights, material) = (scene.object_view(0), scene.eye_lights(), shiny_material(5.0));
    let lit: Vec<DVec4> = mesh
        .positions()
        .iter()
        .zip(mesh.normals())
        .map(|(p, n)| {
            let point = SurfacePoint::local_viewer(
                view.model_view.transform_point3(p.as_dvec3()),
                view.normal_matrix * n.as_dvec3(),
            );
            shade(&point, &material, &lights, scene.global_ambient())
        })
        .collect();
    assert!(
        lit.iter().any(|c| c.x > 1.0) && lit.iter().any(|c| c.x < 0.9),
        "some vertices saturate: {lit:?}"
    );
    let triangles: Vec<[u32; 3]> = mesh.triangles().collect();
    let mut worst: f64 = 0.0;
    for_each_exact_hit(&scene, &mesh, &image, |colour, t, _, q| {
        // Barycentric coordinates of the exact point within its object-space triangle (in the XZ plane).
        let [a, b, c] = triangles[t as usize].map(|v| mesh.positions()[v as usize].as_dvec3());
        let area = |u: DVec3, v: DVec3, w: DVec3| (v - u).cross(w - u).y;
        let total = area(a, b, c);
        let l = [area(q, b, c) / total, area(a, q, c) / total, area(a, b, q) / total];
        let v = triangles[t as usize].map(|v| clamped(lit[v as usize]));
        let expected = v[0] * l[0] + v[1] * l[1] + v[2] * l[2];
        worst = worst.max(rgb_difference(colour, expected));
    });
    assert!(worst < 1e-9, "largest difference {worst}/255");
}

#[test]
fn phong_on_a_tilted_square_matches_the_light_model_at_the_exact_ray_plane_hit() {
    let (scene, mesh, image) = lit_tilted_square(ShadingMode::Phong);
    let (view, lights, material) = (scene.object_view(0), scene.eye_lights(), shiny_material(5.0));
    let normal = view.normal_matrix * DVec3::Y;
    let mut worst: f64 = 0.0;
    let mut saturated = 0;
    for_each_exact_hit(&scene, &mesh, &image, |colour, _, p, _| {
        let exact = shade(
            &SurfacePoint::local_viewer(p, normal),
            &material,
            &lights,
            scene.global_ambient(),
        );
        saturated += usize::from(exact.x > 1.0);
        worst = worst.max(rgb_difference(colour, clamped(exact)));
    });
    assert!(saturated > 0, "the highlight saturates somewhere");
    assert!(worst < 1e-9, "largest difference {worst}/255");
}

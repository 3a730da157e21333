//! Transparency: translucent objects drawn after opaque ones, back to front, each back side before its front side,
//! blended — checked against the f64 reference and against compositing computed exactly along each pixel's ray.

mod common;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use common::*;
use glam::{DVec3, DVec4};
use glint_motion::{EyeLights, ViewMatrices};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;
use glint_scene::{SurfacePoint, shade};

fn translucent(colour: DVec3, alpha: f64) -> Material {
    Material::new(
        (colour * 0.3).extend(1.0),
        colour.extend(alpha),
        DVec4::new(0.6, 0.6, 0.6, 1.0),
        30.0,
        SpecularModel::Phong,
    )
    .unwrap()
}

fn opaque(colour: DVec3) -> Material {
    Material::new(
        (colour * 0.3).extend(1.0),
        colour.extend(1.0),
        DVec4::ZERO,
        1.0,
        SpecularModel::Phong,
    )
    .unwrap()
}

/// An 8 × 8 checkerboard of two opaque materials under the origin.
fn spawn_checkerboard(app: &mut App) {
    let tile = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::plane(0.5, 1).unwrap());
    for i in 0..8 {
        for j in 0..8 {
            let colour = if (i + j) % 2 == 0 {
                DVec3::new(0.9, 0.9, 0.85)
            } else {
                DVec3::new(0.15, 0.2, 0.6)
            };
            let pose = Transform::from_xyz(-1.75 + 0.5 * f64::from(i), -1.2, -1.75 + 0.5 * f64::from(j));
            app.world_mut().spawn((tile, pose, opaque(colour), ShadingMode::Flat));
        }
    }
}

/// The ray through the centre of pixel (x, y), in eye space (from the eye at the origin).
fn pixel_ray(app: &App, camera: Entity, x: u32, y: u32) -> DVec3 {
    let m = app.world().get::<ViewMatrices>(camera).unwrap();
    let ndc = DVec3::new(
        (f64::from(x) + 0.5) / f64::from(WIDTH) * 2.0 - 1.0,
        1.0 - (f64::from(y) + 0.5) / f64::from(HEIGHT) * 2.0,
        0.5,
    );
    let eye = m.projection.inverse().project_point3(ndc);
    eye.normalize()
}

/// Entry and exit distances of a ray from the origin through the sphere (centre, radius), eye space.
fn sphere_hits(dir: DVec3, centre: DVec3, radius: f64) -> Option<(f64, f64)> {
    let b = dir.dot(centre);
    let disc = b * b - (centre.length_squared() - radius * radius);
    (disc > 0.0).then(|| (b - disc.sqrt(), b + disc.sqrt()))
}

fn lit(app: &App, camera: Entity, p: DVec3, n: DVec3, material: &Material) -> DVec4 {
    let lights = &app.world().get::<EyeLights>(camera).unwrap().0;
    let ambient = app.world().resource::<GlobalAmbient>().0;
    shade(&SurfacePoint::local_viewer(p, n), material, lights, ambient).clamp(DVec4::ZERO, DVec4::ONE)
}

fn over(src: DVec4, dst: DVec3) -> DVec3 {
    src.truncate() * src.w + dst * (1.0 - src.w)
}

fn translucent_sphere_over_a_checkerboard_blends_to_the_expected_colours() {
    let eye = DVec3::new(0.0, 2.0, 4.5);
    let sphere_material = translucent(DVec3::new(0.9, 0.3, 0.2), 0.45);
    let build = |with_sphere: bool| {
        let (mut app, camera) = app_with_camera(eye);
        spawn_checkerboard(&mut app);
        if with_sphere {
            spawn_object(
                &mut app,
                primitives::uv_sphere(96, 48).unwrap(),
                Transform::IDENTITY,
                sphere_material,
                ShadingMode::Phong,
            );
        }
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(2.0, 3.0, 2.0)));
        app.update();
        (app, camera)
    };
    let (app, camera) = build(true);
    let (gpu_image, reference) = render_both(&mut gpu(), &app, camera);
    let stats = compare(
        "translucent sphere over checkerboard",
        &gpu_image,
        &reference,
        &Mask::triangle_interiors(&reference, 1),
    );
    assert!(stats.max <= 3.0 && stats.share_within(1.0) >= 0.995, "{stats}");

    // At pixels inside the sphere: colour = over(front, over(back, board)), every term exact.
    let (board_app, board_camera) = build(false);
    let board = gpu().render(board_app.world(), board_camera).unwrap();
    let centre = app
        .world()
        .get::<ViewMatrices>(camera)
        .unwrap()
        .view
        .transform_point3(DVec3::ZERO);
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for (x, y) in [(96, 96), (80, 100), (110, 90), (96, 120), (70, 80), (120, 110)] {
        let dir = pixel_ray(&app, camera, x, y);
        let Some((near, far)) = sphere_hits(dir, centre, 1.0) else {
            continue;
        };
        let (front, back) = (dir * near, dir * far);
        let behind = board.get_pixel(x, y).0.map(|c| f64::from(c) / 255.0);
        let board_colour = DVec3::new(behind[0], behind[1], behind[2]);
        let expected = over(
            lit(&app, camera, front, front - centre, &sphere_material),
            over(lit(&app, camera, back, back - centre, &sphere_material), board_colour),
        );
        let got = gpu_image.get_pixel(x, y).0;
        let diff = (0..3)
            .map(|k| (f64::from(got[k]) - 255.0 * expected[k]).abs())
            .fold(0.0, f64::max);
        worst = worst.max(diff);
        checked += 1;
    }
    println!("{checked} pixels against exact compositing: worst {worst:.2}/255");
    assert!(checked >= 5 && worst <= 3.0, "{worst}");
}

fn three_nested_translucent_spheres_sort_correctly_from_every_viewpoint() {
    let spheres = [
        (DVec3::ZERO, 1.0, translucent(DVec3::new(0.2, 0.4, 0.9), 0.35)),
        (
            DVec3::new(0.1, 0.05, 0.0),
            0.65,
            translucent(DVec3::new(0.2, 0.9, 0.3), 0.4),
        ),
        (
            DVec3::new(0.15, 0.0, 0.1),
            0.3,
            translucent(DVec3::new(0.95, 0.8, 0.1), 0.5),
        ),
    ];
    let mut renderer = gpu();
    for eye in [
        DVec3::new(0.0, 0.0, 4.0),
        DVec3::new(3.0, 1.0, -2.5),
        DVec3::new(-2.0, -2.5, 2.0),
        DVec3::new(0.5, 3.8, 0.3),
    ] {
        let (mut app, camera) = app_with_camera(eye);
        // Spawned outermost last, so the draw order cannot come from spawn order.
        for (centre, radius, material) in spheres.iter().rev() {
            let pose = Transform::from_translation(*centre).with_scale(DVec3::splat(*radius));
            spawn_object(
                &mut app,
                primitives::uv_sphere(128, 64).unwrap(),
                pose,
                *material,
                ShadingMode::Phong,
            );
        }
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(2.0, 3.0, 3.0)));
        app.update();
        let (image, reference) = render_both(&mut renderer, &app, camera);
        let mask = Mask::object_interiors(&reference, 1);
        let stats = compare(&format!("nested spheres from {eye}"), &image, &reference, &mask);
        assert!(stats.max <= 3.0 && stats.share_within(1.0) >= 0.995, "{stats}");

        // Exact compositing along the ray: every surface crossing, farthest first.
        let view = app.world().get::<ViewMatrices>(camera).unwrap().view;
        let background = DVec3::ZERO;
        let (mut worst, mut judged): (f64, usize) = (0.0, 0);
        for y in (8..HEIGHT).step_by(12) {
            for x in (8..WIDTH).step_by(12) {
                if !mask.contains(x, y) {
                    continue;
                }
                let dir = pixel_ray(&app, camera, x, y);
                let mut crossings = Vec::new();
                for (centre, radius, material) in &spheres {
                    let c = view.transform_point3(*centre);
                    // Skip rays that graze a sphere: there the tessellation, not the order, decides.
                    match sphere_hits(dir, c, *radius) {
                        Some((near, far)) if far - near > 0.2 * radius => {
                            crossings.push((far, dir * far - c, dir * far, material));
                            crossings.push((near, dir * near - c, dir * near, material));
                        }
                        Some(_) => crossings.clear(),
                        None => {}
                    }
                }
                if crossings.is_empty() {
                    continue;
                }
                crossings.sort_by(|a, b| b.0.total_cmp(&a.0));
                let expected = crossings
                    .iter()
                    .fold(background, |dst, (_, n, p, m)| over(lit(&app, camera, *p, *n, m), dst));
                let got = image.get_pixel(x, y).0;
                let diff = (0..3)
                    .map(|k| (f64::from(got[k]) - 255.0 * expected[k]).abs())
                    .fold(0.0, f64::max);
                worst = worst.max(diff);
                judged += 1;
            }
        }
        println!("from {eye}: {judged} pixels against exact compositing, worst {worst:.2}/255");
        assert!(judged > 20 && worst <= 4.0, "from {eye}: {worst}");
    }
}

on_each_backend!(
    translucent_sphere_over_a_checkerboard_blends_to_the_expected_colours,
    three_nested_translucent_spheres_sort_correctly_from_every_viewpoint,
);

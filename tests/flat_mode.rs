//! Flat shading gives every pixel of a triangle one colour, in the frame an object is lit in its draw and in the
//! frames it is read from the lighting cache; cached and culled draws of many instances match the reference.

mod common;

use std::collections::HashMap;

use common::*;
use glam::DVec3;
use glint_reference::Mask;
use glint_render::CullPolicy;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

fn every_pixel_of_a_flat_shaded_triangle_has_one_colour() {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.5, 3.5));
    spawn_object(
        &mut app,
        primitives::uv_sphere(10, 6).unwrap(),
        Transform::IDENTITY,
        shiny(SpecularModel::Phong, 8.0),
        ShadingMode::Flat,
    );
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(1.0, 1.0, 2.0)));
    // The first frame lights the sphere in its draw, the second reads it from the cache.
    for frame in ["lit in the draw", "cached"] {
        app.update();
        let (image, reference) = render_both(&mut renderer, &app, camera);
        println!("{frame}:");
        one_colour_per_triangle(&image, &reference);
    }
}

/// Every triangle's interior pixels have one colour, and neighbouring triangles mostly differ.
fn one_colour_per_triangle(image: &image::RgbaImage, reference: &glint_reference::ReferenceImage) {
    // Pixels on an edge may belong to either neighbour: judge each triangle by its interior.
    let mask = Mask::triangle_interiors(reference, 1);
    let mut colours: HashMap<u32, Vec<[u8; 4]>> = HashMap::new();
    for (x, y, pixel) in image.enumerate_pixels() {
        if mask.contains(x, y) {
            colours
                .entry(reference.triangle[(y * WIDTH + x) as usize])
                .or_default()
                .push(pixel.0);
        }
    }
    assert!(colours.len() >= 20, "enough triangles are visible ({})", colours.len());
    let mut pixels = 0;
    for (triangle, list) in &colours {
        pixels += list.len();
        assert!(
            list.iter().all(|c| c == &list[0]),
            "triangle {triangle} has several colours: {:?}",
            &list[..4.min(list.len())]
        );
    }
    println!("{} triangles, {pixels} interior pixels, one colour each", colours.len());
    // And neighbouring triangles differ: the shading really is per polygon.
    let mut distinct: Vec<[u8; 4]> = colours.values().map(|l| l[0]).collect();
    distinct.sort();
    distinct.dedup();
    assert!(
        distinct.len() >= colours.len() / 2,
        "{} distinct colours for {} triangles",
        distinct.len(),
        colours.len()
    );
}

/// Six flat tori of one mesh, in two draws (four one-sided, two two-sided: back faces kept and lit with the
/// flipped normal), rendered until they are cached and culled, under each triangle-culling policy: every frame
/// matches the f64 reference over the triangles' interiors, whatever the draw reads its colours from (lit in the
/// draw, the cache, a culled list), so an instance reading another's entries would show.
fn cached_flat_instances_match_the_reference() {
    for culling in [CullPolicy::EveryFrame, CullPolicy::WhenStill, CullPolicy::Off] {
        let mut renderer = gpu();
        renderer.set_triangle_culling(culling);
        let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.3, 4.5));
        let mesh = app
            .world_mut()
            .resource_mut::<Meshes>()
            .add(primitives::torus(0.5, 0.2, 10, 6).unwrap());
        let one_sided = shiny(SpecularModel::BlinnPhong, 20.0);
        let two_sided = one_sided.with_faces(false, true);
        for i in 0..6 {
            let (x, y) = ((i % 3) as f64 - 1.0, 0.5 - (i / 3) as f64);
            let at = Transform::from_xyz(x * 1.1, y, 0.0)
                .with_rotation(glam::DQuat::from_rotation_x(0.5 + 0.3 * i as f64))
                .with_scale(DVec3::splat(0.8));
            let material = if i % 3 == 1 { two_sided } else { one_sided };
            app.world_mut().spawn((mesh, at, material, ShadingMode::Flat));
        }
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(1.0, 2.0, 4.0)));
        for frame in ["lit in the draw", "cached", "static"] {
            app.update();
            let (image, reference) = render_both(&mut renderer, &app, camera);
            let mask = Mask::triangle_interiors(&reference, 1);
            let label = format!("culling {culling:?}, {frame}");
            let diff = compare(&label, &image, &reference, &mask);
            assert!(diff.pixels > 2000 && diff.max <= 1.0, "{label}: {diff}");
        }
    }
}

on_each_backend!(
    every_pixel_of_a_flat_shaded_triangle_has_one_colour,
    cached_flat_instances_match_the_reference,
);

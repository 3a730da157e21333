//! Flat shading gives every pixel of a triangle one colour.

mod common;

use std::collections::HashMap;

use common::*;
use glam::DVec3;
use glint_reference::Mask;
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
    app.update();
    let (image, reference) = render_both(&mut renderer, &app, camera);
    // Pixels on an edge may belong to either neighbour: judge each triangle by its interior.
    let mask = Mask::triangle_interiors(&reference, 1);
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

on_each_backend!(every_pixel_of_a_flat_shaded_triangle_has_one_colour,);

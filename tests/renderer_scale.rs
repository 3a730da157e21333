//! The renderer at scale and at its edges: 256 lights, a spot light's cut-off, a million triangles — each against
//! the f64 reference or the geometry that decides it.

mod common;

use common::*;
use glam::{DVec3, DVec4};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

fn two_hundred_and_fifty_six_lights_render_like_the_reference() {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 1.0, 4.5));
    spawn_object(
        &mut app,
        primitives::uv_sphere(32, 16).unwrap(),
        Transform::IDENTITY,
        shiny(SpecularModel::Phong, 20.0),
        ShadingMode::Phong,
    );
    for k in 0..256 {
        let t = f64::from(k) / 256.0;
        let (angle, height) = (t * std::f64::consts::TAU * 7.0, 2.0 * t - 1.0);
        let colour = DVec4::new(0.5 + 0.5 * angle.cos(), 0.5 + 0.5 * angle.sin(), 0.6, 1.0) / 64.0;
        let light = Light::point()
            .with_colours(DVec4::ZERO, colour, colour)
            .unwrap()
            .with_attenuation(Attenuation::new(1.0, 0.1, 0.0).unwrap());
        app.world_mut().spawn((
            light,
            Transform::from_xyz(3.0 * angle.cos(), 2.0 * height, 3.0 * angle.sin()),
        ));
    }
    app.update();
    let mut renderer = gpu();
    let (image, reference) = render_both(&mut renderer, &app, camera);
    assert_eq!(renderer.last_stats().lights, 256);
    let stats = compare("256 lights", &image, &reference, &Mask::object_interiors(&reference, 1));
    assert!(stats.max <= 3.0 && stats.share_within(1.0) >= 0.995, "{stats}");
}

fn spot_light_cut_off_edge_falls_where_the_angle_says() {
    // A spot 2 units above a floor, pointing straight down, cut-off 30°: the lit disc has radius 2·tan 30°.
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 6.0, 0.01));
    let floor = Material::new(DVec4::ZERO, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
    spawn_object(
        &mut app,
        primitives::plane(6.0, 64).unwrap(),
        Transform::IDENTITY,
        floor,
        ShadingMode::Phong,
    );
    let cutoff = 30f64.to_radians();
    let spot = Light::point()
        .with_spot(Spot::new(DVec3::NEG_Y, cutoff, 0.0).unwrap())
        .unwrap();
    app.world_mut().spawn((spot, Transform::from_xyz(0.0, 2.0, 0.0)));
    app.world_mut().resource_mut::<GlobalAmbient>().0 = DVec4::ZERO;
    app.update();
    let image = gpu().render(app.world(), camera).unwrap();
    let radius = 2.0 * cutoff.tan();
    let matrices = app.world().get::<glint_motion::ViewMatrices>(camera).unwrap();
    let to_pixel = |p: DVec3| {
        let clip = matrices.projection * matrices.view.transform_point3(p).extend(1.0);
        (
            (clip.x / clip.w + 1.0) / 2.0 * f64::from(WIDTH),
            (1.0 - clip.y / clip.w) / 2.0 * f64::from(HEIGHT),
        )
    };
    for degrees in (0..360).step_by(15) {
        let dir = DVec3::new(
            f64::from(degrees).to_radians().cos(),
            0.0,
            f64::from(degrees).to_radians().sin(),
        );
        let (ix, iy) = to_pixel(dir * radius * 0.97);
        let (ox, oy) = to_pixel(dir * radius * 1.03);
        let inside = image.get_pixel(ix as u32, iy as u32).0[0];
        let outside = image.get_pixel(ox as u32, oy as u32).0[0];
        assert!(
            inside > 100 && outside == 0,
            "at {degrees}°: just inside {inside}, just outside {outside}"
        );
    }
}

fn a_million_triangles_render_like_the_reference() {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.5, 3.5));
    let mesh = primitives::uv_sphere(1024, 512).unwrap();
    assert!(mesh.triangle_count() >= 1_000_000);
    spawn_object(
        &mut app,
        mesh,
        Transform::IDENTITY,
        shiny(SpecularModel::BlinnPhong, 30.0),
        ShadingMode::Gouraud,
    );
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(2.0, 2.0, 3.0)));
    app.update();
    let (image, reference) = render_both(&mut gpu(), &app, camera);
    let stats = compare(
        "1M triangles",
        &image,
        &reference,
        &Mask::object_interiors(&reference, 1),
    );
    assert!(
        stats.pixels > 10_000 && stats.max <= 3.0 && stats.share_within(1.0) >= 0.995,
        "{stats}"
    );
}

/// A square in the XY plane facing the camera, with zero-area triangles mixed in (repeated and collinear indices).
fn square_with_degenerate_triangles() -> Mesh {
    let positions = vec![
        glam::Vec3::new(-1.0, -1.0, 0.0),
        glam::Vec3::new(1.0, -1.0, 0.0),
        glam::Vec3::new(1.0, 1.0, 0.0),
        glam::Vec3::new(-1.0, 1.0, 0.0),
        glam::Vec3::new(0.0, -1.0, 0.0),
    ];
    // Two real triangles; (0, 4, 1) is collinear, (2, 2, 3) repeats a vertex.
    let indices = vec![0, 1, 2, 0, 4, 1, 0, 2, 3, 2, 2, 3];
    Mesh::with_generated_normals(positions, indices, glint_scene::VertexNormalWeighting::Angle).unwrap()
}

fn zero_area_triangles_and_a_light_exactly_on_the_surface_render_like_the_reference() {
    let mut renderer = gpu();
    for attenuation in [
        Attenuation::new(1.0, 0.0, 0.0).unwrap(),
        Attenuation::new(0.0, 0.0, 1.0).unwrap(),
    ] {
        for mode in ShadingMode::ALL {
            let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 4.0));
            spawn_object(
                &mut app,
                square_with_degenerate_triangles(),
                Transform::IDENTITY,
                shiny(SpecularModel::Phong, 10.0),
                mode,
            );
            // Exactly on the surface: d = 0 at that point, finite everywhere.
            app.world_mut().spawn((
                Light::point().with_attenuation(attenuation),
                Transform::from_xyz(0.2, 0.1, 0.0),
            ));
            app.update();
            let (image, reference) = render_both(&mut renderer, &app, camera);
            let stats = compare(
                &format!("{mode:?}, light on the surface, {attenuation:?}"),
                &image,
                &reference,
                &Mask::triangle_interiors(&reference, 1),
            );
            assert!(
                stats.pixels > 1000 && stats.max <= 3.0 && stats.share_within(1.0) >= 0.995,
                "{stats}"
            );
        }
    }
}

on_each_backend!(
    two_hundred_and_fifty_six_lights_render_like_the_reference,
    spot_light_cut_off_edge_falls_where_the_angle_says,
    a_million_triangles_render_like_the_reference,
    zero_area_triangles_and_a_light_exactly_on_the_surface_render_like_the_reference,
);

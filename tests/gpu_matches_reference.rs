//! The GPU renderer against the f64 reference rasteriser on the same mesh, camera and lights, in each shading
//! mode with the classic encoding: over covered pixels with a 1-pixel edge erosion, at least 99.5% within 1/255
//! and none over 3/255.

mod common;

use common::*;
use glam::{DQuat, DVec3, DVec4};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

/// Lights of the comparison: a coloured point light with all three attenuation terms, and a directional light.
fn spawn_lights(app: &mut bevy_app::App) {
    let point = Light::point()
        .with_colours(
            DVec4::new(0.1, 0.1, 0.1, 1.0),
            DVec4::new(1.0, 0.9, 0.7, 1.0),
            DVec4::ONE,
        )
        .unwrap()
        .with_attenuation(Attenuation::new(0.8, 0.05, 0.02).unwrap());
    app.world_mut().spawn((point, Transform::from_xyz(1.5, 2.0, 3.0)));
    let directional = Light::directional(DVec3::new(-1.0, 0.5, 0.8))
        .unwrap()
        .with_colours(
            DVec4::ZERO,
            DVec4::new(0.3, 0.35, 0.5, 1.0),
            DVec4::new(0.5, 0.5, 0.5, 1.0),
        )
        .unwrap();
    app.world_mut().spawn(directional);
}

/// `faceted`: the mesh's normals jump at some edges (a cube's), so triangle edges are eroded in every mode.
fn check(mode: ShadingMode, model: SpecularModel, mesh: Mesh, transform: Transform, faceted: bool) {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.8, 4.5));
    spawn_object(&mut app, mesh, transform, shiny(model, 24.0), mode);
    spawn_lights(&mut app);
    app.update();
    let (gpu_image, reference) = render_both(&mut renderer, &app, camera);
    // Flat shading changes colour at every triangle edge: there, GPU and reference may assign a pixel whose
    // centre lies on the edge to different triangles, so triangle edges are eroded too.
    let mask = if faceted || mode == ShadingMode::Flat {
        Mask::triangle_interiors(&reference, 1)
    } else {
        Mask::object_interiors(&reference, 1)
    };
    let stats = compare(&format!("{mode:?} {model:?}"), &gpu_image, &reference, &mask);
    assert!(
        stats.pixels > 2000,
        "the object covers enough pixels to judge ({})",
        stats.pixels
    );
    assert!(stats.share_within(1.0) >= 0.995, "{mode:?} {model:?}: {stats}");
    assert!(stats.max <= 3.0, "{mode:?} {model:?}: {stats}");
}

fn sphere() -> Mesh {
    primitives::uv_sphere(24, 12).unwrap()
}

fn torus_transform() -> Transform {
    Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(1.0))
}

fn flat_phong_specular_sphere_matches_reference() {
    check(
        ShadingMode::Flat,
        SpecularModel::Phong,
        sphere(),
        Transform::IDENTITY,
        false,
    );
}

fn flat_blinn_phong_torus_matches_reference() {
    let torus = primitives::torus(1.0, 0.4, 32, 16).unwrap();
    check(
        ShadingMode::Flat,
        SpecularModel::BlinnPhong,
        torus,
        torus_transform(),
        false,
    );
}

fn gouraud_phong_specular_sphere_matches_reference() {
    check(
        ShadingMode::Gouraud,
        SpecularModel::Phong,
        sphere(),
        Transform::IDENTITY,
        false,
    );
}

fn gouraud_blinn_phong_torus_matches_reference() {
    let torus = primitives::torus(1.0, 0.4, 32, 16).unwrap();
    check(
        ShadingMode::Gouraud,
        SpecularModel::BlinnPhong,
        torus,
        torus_transform(),
        false,
    );
}

fn phong_phong_specular_sphere_matches_reference() {
    check(
        ShadingMode::Phong,
        SpecularModel::Phong,
        sphere(),
        Transform::IDENTITY,
        false,
    );
}

fn phong_blinn_phong_torus_matches_reference() {
    let torus = primitives::torus(1.0, 0.4, 32, 16).unwrap();
    check(
        ShadingMode::Phong,
        SpecularModel::BlinnPhong,
        torus,
        torus_transform(),
        false,
    );
}

fn non_uniformly_scaled_and_mirrored_cube_matches_reference_in_every_mode() {
    for mode in ShadingMode::ALL {
        let t = Transform::IDENTITY
            .with_rotation(DQuat::from_euler(glam::EulerRot::XYZ, 0.5, 0.7, 0.1))
            .with_scale(DVec3::new(-0.9, 0.6, 0.8));
        check(mode, SpecularModel::Phong, primitives::cube(), t, true);
    }
}

fn srgb_encoded_phong_sphere_matches_reference() {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.8, 4.5));
    let srgb = app
        .world()
        .get::<Camera>(camera)
        .unwrap()
        .with_encoding(OutputEncoding::Srgb);
    app.world_mut().entity_mut(camera).insert(srgb);
    spawn_object(
        &mut app,
        sphere(),
        Transform::IDENTITY,
        shiny(SpecularModel::Phong, 24.0),
        ShadingMode::Phong,
    );
    spawn_lights(&mut app);
    app.update();
    let (gpu_image, reference) = render_both(&mut renderer, &app, camera);
    let stats = compare(
        "Phong sRGB",
        &gpu_image,
        &reference,
        &Mask::object_interiors(&reference, 1),
    );
    // Had the GPU stored linear values, the mid-tones would differ by dozens of levels from the sRGB reference.
    assert!(stats.share_within(1.0) >= 0.995 && stats.max <= 3.0, "{stats}");
}

fn phong_matched_blinn_phong_sphere_matches_reference() {
    check(
        ShadingMode::Phong,
        SpecularModel::BlinnPhongMatched,
        sphere(),
        Transform::IDENTITY,
        false,
    );
}

fn gouraud_matched_blinn_phong_torus_matches_reference() {
    let torus = primitives::torus(1.0, 0.4, 32, 16).unwrap();
    check(
        ShadingMode::Gouraud,
        SpecularModel::BlinnPhongMatched,
        torus,
        torus_transform(),
        false,
    );
}

/// A point light with a range over a large plane: the lit disc ends where the range says, and the GPU matches the
/// reference inside it, across the smooth window and outside it.
fn a_light_with_a_range_matches_the_reference_and_lights_nothing_beyond_it() {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 4.0, 3.0));
    let matte = Material::new(DVec4::ZERO, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
    spawn_object(
        &mut app,
        primitives::plane(8.0, 8).unwrap(),
        Transform::IDENTITY,
        matte,
        ShadingMode::Phong,
    );
    let light = Light::point().with_range(Some(1.5)).unwrap();
    app.world_mut().spawn((light, Transform::from_xyz(0.0, 0.5, 0.0)));
    app.update();
    let (gpu_image, reference) = render_both(&mut renderer, &app, camera);
    let stats = compare(
        "ranged light",
        &gpu_image,
        &reference,
        &Mask::object_interiors(&reference, 1),
    );
    assert!(stats.share_within(1.0) >= 0.995 && stats.max <= 3.0, "{stats}");
    // Beyond the range (1.5 from the light, so √(1.5² − 0.5²) ≈ 1.41 on the plane) nothing is lit.
    let lit = reference.colour.iter().filter(|c| c.x > 0.0).count();
    assert!(lit > 1000, "{lit} lit pixels");
    let view = app.world().get::<glint_motion::ViewMatrices>(camera).unwrap();
    for (i, c) in reference.colour.iter().enumerate() {
        if reference.object[i].is_none() || c.x == 0.0 {
            continue;
        }
        // A lit pixel lies within the range: unproject its depth to the plane point.
        let (x, y) = ((i as u32 % WIDTH) as f64, (i as u32 / WIDTH) as f64);
        let ndc = DVec3::new(
            (x + 0.5) / f64::from(WIDTH) * 2.0 - 1.0,
            1.0 - (y + 0.5) / f64::from(HEIGHT) * 2.0,
            reference.depth[i],
        );
        let eye = view.projection.inverse().project_point3(ndc);
        let world = view.view.inverse().transform_point3(eye);
        assert!(
            world.distance(DVec3::new(0.0, 0.5, 0.0)) <= 1.5 + 1e-6,
            "{world} is lit"
        );
    }
}

on_each_backend!(
    flat_phong_specular_sphere_matches_reference,
    flat_blinn_phong_torus_matches_reference,
    gouraud_phong_specular_sphere_matches_reference,
    gouraud_blinn_phong_torus_matches_reference,
    phong_phong_specular_sphere_matches_reference,
    phong_blinn_phong_torus_matches_reference,
    non_uniformly_scaled_and_mirrored_cube_matches_reference_in_every_mode,
    srgb_encoded_phong_sphere_matches_reference,
    phong_matched_blinn_phong_sphere_matches_reference,
    gouraud_matched_blinn_phong_torus_matches_reference,
    a_light_with_a_range_matches_the_reference_and_lights_nothing_beyond_it,
);

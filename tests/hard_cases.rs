//! The hard cases of the light model and the pipeline, one test each: the GPU (f32, lavapipe) renders them with no
//! NaN artefacts and matches the f64 reference rasteriser on the same mesh where the reference is finite, and
//! degenerate input is rejected with an error at the boundary. Tolerances in 1/255 units: over covered pixels away
//! from silhouettes (and triangle edges for flat shading), at most 3 and at least 99% within 1.

mod common;

use std::path::Path;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use common::*;
use glam::{DQuat, DVec3, DVec4};
use glint_motion::ViewMatrices;
use glint_reference::{DiffStats, Mask, ReferenceImage, encode_rgba8};
use glint_render::Renderer;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;
use glint_scene::{EyeLight, SceneFile, SurfacePoint, VertexNormalWeighting, shade};
use image::RgbaImage;

/// The camera of every case: at (0, 0, 4) looking down −Z, so eye space is world space shifted by −4 in z.
const EYE: DVec3 = DVec3::new(0.0, 0.0, 4.0);

/// The pixel whose exact geometry the reflection cases use (near, not at, the image centre).
const PROBE: (u32, u32) = (96, 96);

/// A 2×2 square in the plane z = 0 facing the camera (+Z), in 4×4 cells.
fn facing_square() -> (Mesh, Transform) {
    let mesh = primitives::plane(2.0, 4).unwrap();
    (
        mesh,
        Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2)),
    )
}

/// A material whose terms stay below 1 when summed, so nothing is hidden by the clamp.
fn dim_material(model: SpecularModel, shininess: f64) -> Material {
    Material::new(
        DVec4::new(0.05, 0.05, 0.05, 1.0),
        DVec4::new(0.3, 0.25, 0.2, 1.0),
        DVec4::new(0.5, 0.5, 0.5, 1.0),
        shininess,
        model,
    )
    .unwrap()
}

/// The mask over which GPU and reference are compared: object interiors, and triangle interiors for flat shading.
fn interior(reference: &ReferenceImage, mode: ShadingMode) -> Mask {
    match mode {
        ShadingMode::Flat => Mask::triangle_interiors(reference, 1),
        ShadingMode::Gouraud | ShadingMode::Phong => Mask::object_interiors(reference, 1),
    }
}

/// Renders on the GPU and with the reference, asserts every reference colour is finite and the GPU matches it,
/// and returns both images.
fn assert_gpu_matches(
    renderer: &mut Renderer,
    app: &App,
    camera: Entity,
    mode: ShadingMode,
    label: &str,
) -> (RgbaImage, ReferenceImage) {
    let (gpu_image, reference) = render_both(renderer, app, camera);
    assert!(
        reference.colour.iter().all(|c| c.is_finite()),
        "{label}: reference is finite"
    );
    let stats = compare(label, &gpu_image, &reference, &interior(&reference, mode));
    assert_close(&stats, label);
    (gpu_image, reference)
}

fn assert_close(stats: &DiffStats, label: &str) {
    assert!(stats.pixels > 500, "{label}: enough pixels to judge ({stats})");
    assert!(stats.max <= 3.0 && stats.share_within(1.0) >= 0.99, "{label}: {stats}");
}

/// The eye-space point of the square under the centre of pixel (x, y).
fn square_point(app: &App, camera: Entity, (x, y): (u32, u32)) -> DVec3 {
    let projection = app.world().get::<ViewMatrices>(camera).unwrap().projection;
    let ndc_x = (f64::from(x) + 0.5) / f64::from(WIDTH) * 2.0 - 1.0;
    let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(HEIGHT) * 2.0;
    let p = projection.inverse() * DVec4::new(ndc_x, ndc_y, 0.0, 1.0);
    let direction = p.truncate() / p.w;
    direction * (-EYE.z / direction.z)
}

/// An app whose camera sits at [`EYE`], with its systems run once.
fn app_at_eye() -> (App, Entity) {
    app_with_camera(EYE)
}

/// The error's message; a panic naming the case if the render succeeded.
fn error_text<T, E: std::fmt::Display>(result: Result<T, E>) -> String {
    match result {
        Ok(_) => panic!("rendered where an error was expected"),
        Err(e) => e.to_string(),
    }
}

/// The GPU's pixel at the probe is within 1/255 of the reference's.
fn assert_probe_matches(reference: &ReferenceImage, gpu_image: &RgbaImage, label: &str) {
    let i = reference.index(PROBE.0, PROBE.1).unwrap();
    let expected = encode_rgba8(OutputEncoding::Classic, reference.colour[i]).0;
    let found = pixel(gpu_image, PROBE);
    assert!(
        (0..3).all(|c| found[c].abs_diff(expected[c]) <= 1),
        "{label}: GPU {found:?}, reference {expected:?}"
    );
}

fn pixel(image: &RgbaImage, (x, y): (u32, u32)) -> [u8; 4] {
    image.get_pixel(x, y).0
}

fn grazing_light_on_the_terminator_and_at_n_dot_l_one_millionth_matches_the_reference() {
    let mut renderer = gpu();
    // A sphere lit from the side: n·l runs through 0⁺ along the terminator down the middle of the disc.
    for mode in ShadingMode::ALL {
        let (mut app, camera) = app_at_eye();
        spawn_object(
            &mut app,
            primitives::uv_sphere(48, 24).unwrap(),
            Transform::IDENTITY,
            shiny(SpecularModel::Phong, 40.0),
            mode,
        );
        app.world_mut().spawn(Light::directional(DVec3::X).unwrap());
        app.update();
        assert_gpu_matches(&mut renderer, &app, camera, mode, &format!("terminator {mode:?}"));
    }
    // A square lit at n·l = 10⁻⁶: diffuse is a millionth, the specular lobe points away from the viewer.
    let (mesh, pose) = facing_square();
    for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
        let (mut app, camera) = app_at_eye();
        spawn_object(
            &mut app,
            mesh.clone(),
            pose,
            dim_material(model, 1.0),
            ShadingMode::Phong,
        );
        app.world_mut()
            .spawn(Light::directional(DVec3::new(1.0, 0.0, 1e-6)).unwrap());
        app.update();
        let (gpu_image, _) = assert_gpu_matches(
            &mut renderer,
            &app,
            camera,
            ShadingMode::Phong,
            &format!("grazing {model:?}"),
        );
        // Phong: left of centre the mirror direction points away from the viewer, leaving the global ambient term and
        // a millionth of the diffuse one. (Right of centre its lobe shows, and Blinn-Phong's everywhere: the specular
        // term does not fade with n·l, it is only switched off at n·l ≤ 0, as in the classic model.)
        if model == SpecularModel::Phong {
            let ambient_only = encode_rgba8(OutputEncoding::Classic, DVec4::new(0.01, 0.01, 0.01, 1.0)).0;
            assert_eq!(pixel(&gpu_image, (40, 96)), ambient_only, "{model:?}");
        }
    }
}

fn viewer_exactly_along_the_reflection_vector_gets_the_whole_highlight_for_shininess_0_1_and_10000() {
    let mut renderer = gpu();
    let (mesh, pose) = facing_square();
    for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
        for shininess in [0.0, 1.0, 1e4] {
            let (mut app, camera) = app_at_eye();
            app.update();
            // At the probe pixel's point the light's mirror direction about n = +Z is exactly the view direction.
            let p = square_point(&app, camera, PROBE);
            let v = -p.normalize();
            let towards_light = 2.0 * v.z * DVec3::Z - v;
            let material = dim_material(model, shininess);
            spawn_object(&mut app, mesh.clone(), pose, material, ShadingMode::Phong);
            app.world_mut().spawn(Light::directional(towards_light).unwrap());
            app.update();
            let label = format!("mirror {model:?} shininess {shininess}");
            let (gpu_image, reference) = assert_gpu_matches(&mut renderer, &app, camera, ShadingMode::Phong, &label);
            let light = EyeLight::new(&Light::directional(towards_light).unwrap(), &glam::DAffine3::IDENTITY);
            let matte = Material::new(material.ambient(), material.diffuse(), DVec4::ZERO, shininess, model).unwrap();
            let point = SurfacePoint::local_viewer(p, DVec3::Z);
            let ambient = DVec4::new(0.2, 0.2, 0.2, 1.0);
            let highlight = shade(&point, &material, &[light], ambient) - shade(&point, &matte, &[light], ambient);
            assert!(
                (highlight.x - 0.5).abs() < 1e-9,
                "{label}: the full specular term, {highlight}"
            );
            assert_probe_matches(&reference, &gpu_image, &label);
        }
    }
}

fn light_exactly_opposite_the_viewer_leaves_the_visible_side_with_ambient_only() {
    // l = −v at the probe: the light is straight behind the square on the probe's ray. n·l < 0 on the side the
    // viewer sees, so every shininess and both models give the ambient terms alone, with no NaN from h = 0.
    let mut renderer = gpu();
    let (mesh, pose) = facing_square();
    for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
        for shininess in [0.0, 1.0, 1e4] {
            let (mut app, camera) = app_at_eye();
            app.update();
            let v = -square_point(&app, camera, PROBE).normalize();
            spawn_object(
                &mut app,
                mesh.clone(),
                pose,
                dim_material(model, shininess),
                ShadingMode::Phong,
            );
            app.world_mut().spawn(Light::directional(-v).unwrap());
            app.update();
            let label = format!("l = −v {model:?} shininess {shininess}");
            let (gpu_image, _) = assert_gpu_matches(&mut renderer, &app, camera, ShadingMode::Phong, &label);
            let ambient_only = encode_rgba8(OutputEncoding::Classic, DVec4::new(0.01, 0.01, 0.01, 1.0)).0;
            assert_eq!(pixel(&gpu_image, PROBE), ambient_only, "{label}");
        }
    }
}

fn halfway_vector_of_a_light_straight_behind_the_point_is_defined_as_zero() {
    // A square whose vertex normals point away from the viewer (as a mesh with flipped normals has), lit by a point
    // light exactly on the probe pixel's ray behind it: there n·l ≈ 1 while l + v is zero up to rounding, so the
    // Blinn-Phong halfway vector is defined as zero (no specular for shininess > 0), not a random direction.
    let mut renderer = gpu();
    let (square, pose) = facing_square();
    let flipped = Mesh::new(
        square.positions().to_vec(),
        square.normals().iter().map(|n| -*n).collect(),
        square.indices().to_vec(),
    )
    .unwrap();
    for mode in [ShadingMode::Gouraud, ShadingMode::Phong] {
        for shininess in [0.0, 1.0, 30.0] {
            let (mut app, camera) = app_at_eye();
            app.update();
            let behind = 2.0 * square_point(&app, camera, PROBE);
            let material = dim_material(SpecularModel::BlinnPhong, shininess);
            spawn_object(&mut app, flipped.clone(), pose, material, mode);
            app.world_mut()
                .spawn((Light::point(), Transform::from_translation(EYE + behind)));
            app.update();
            let label = format!("l ≈ −v {mode:?} shininess {shininess}");
            let (gpu_image, reference) = assert_gpu_matches(&mut renderer, &app, camera, mode, &label);
            if mode == ShadingMode::Phong {
                let p = square_point(&app, camera, PROBE);
                let light = EyeLight::new(&Light::point(), &glam::DAffine3::from_translation(behind));
                let point = SurfacePoint::local_viewer(p, DVec3::NEG_Z);
                let colour = shade(&point, &material, &[light], DVec4::new(0.2, 0.2, 0.2, 1.0));
                let matte = Material::new(
                    material.ambient(),
                    material.diffuse(),
                    DVec4::ZERO,
                    shininess,
                    SpecularModel::BlinnPhong,
                )
                .unwrap();
                let diffuse_only = shade(&point, &matte, &[light], DVec4::new(0.2, 0.2, 0.2, 1.0));
                let expected_specular = if shininess == 0.0 { 0.5 } else { 0.0 };
                assert!(
                    (colour.x - diffuse_only.x - expected_specular).abs() < 1e-12,
                    "{label}: {colour} against {diffuse_only}"
                );
                assert_probe_matches(&reference, &gpu_image, &label);
            }
        }
    }
}

fn shininess_0_1_and_10000_on_a_sphere_match_the_reference_in_every_mode() {
    let mut renderer = gpu();
    for mode in ShadingMode::ALL {
        for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
            for shininess in [0.0, 1.0, 1e4] {
                let (mut app, camera) = app_at_eye();
                spawn_object(
                    &mut app,
                    primitives::uv_sphere(48, 24).unwrap(),
                    Transform::IDENTITY,
                    dim_material(model, shininess),
                    mode,
                );
                app.world_mut()
                    .spawn((Light::point(), Transform::from_xyz(0.5, 0.8, 3.0)));
                app.update();
                assert_gpu_matches(
                    &mut renderer,
                    &app,
                    camera,
                    mode,
                    &format!("{mode:?} {model:?} shininess {shininess}"),
                );
            }
        }
    }
}

fn light_inside_a_closed_sphere_lights_only_its_ambient_term() {
    let mut renderer = gpu();
    let light = Light::point()
        .with_colours(DVec4::new(0.4, 0.4, 0.4, 1.0), DVec4::ONE, DVec4::ONE)
        .unwrap()
        .with_attenuation(Attenuation::new(1.0, 0.0, 0.0).unwrap());
    for mode in ShadingMode::ALL {
        let (mut app, camera) = app_at_eye();
        spawn_object(
            &mut app,
            primitives::uv_sphere(32, 16).unwrap(),
            Transform::IDENTITY,
            dim_material(SpecularModel::Phong, 10.0),
            mode,
        );
        app.world_mut().spawn((light, Transform::from_xyz(0.1, -0.2, 0.3)));
        app.update();
        let (gpu_image, _) = assert_gpu_matches(&mut renderer, &app, camera, mode, &format!("inside {mode:?}"));
        // 0.2 · 0.05 global + 0.4 · 0.05 from the light's ambient term: n·l < 0 on every outer face.
        let ambient_only = encode_rgba8(OutputEncoding::Classic, DVec4::new(0.03, 0.03, 0.03, 1.0)).0;
        assert_eq!(pixel(&gpu_image, (96, 96)), ambient_only, "{mode:?}");
    }
}

fn quadratic_attenuation_as_the_light_approaches_the_surface_saturates_without_nan() {
    let mut renderer = gpu();
    let (mesh, pose) = facing_square();
    let light = Light::point()
        .with_colours(DVec4::new(1e-3, 1e-3, 1e-3, 1.0), DVec4::ONE, DVec4::ONE)
        .unwrap()
        .with_attenuation(Attenuation::new(0.0, 0.0, 1.0).unwrap());
    for height in [0.5, 1e-3, 1e-6, 0.0] {
        for mode in ShadingMode::ALL {
            let (mut app, camera) = app_at_eye();
            spawn_object(
                &mut app,
                mesh.clone(),
                pose,
                dim_material(SpecularModel::Phong, 10.0),
                mode,
            );
            app.world_mut().spawn((light, Transform::from_xyz(0.13, 0.07, height)));
            app.update();
            assert_gpu_matches(
                &mut renderer,
                &app,
                camera,
                mode,
                &format!("attenuation (0, 0, 1) at d = {height}, {mode:?}"),
            );
        }
    }
}

fn triangles_of_aspect_one_million_render_like_the_square_they_tile() {
    // The square's diagonal carries a sliver: a triangle 2√2 long and 2√2·10⁻⁶ high.
    let corners = [
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(-1.0, 1.0, 0.0),
    ];
    let [a, b, c, d] = corners;
    let offset = (c - a).length() * 1e-6;
    let e = (a + c) / 2.0 + offset * DVec3::new(-1.0, 1.0, 0.0).normalize();
    let positions = [a, b, c, d, e].map(|p| p.as_vec3()).to_vec();
    let sliver = Mesh::with_generated_normals(
        positions.clone(),
        vec![0, 1, 2, 0, 2, 4, 0, 4, 3, 4, 2, 3],
        VertexNormalWeighting::Angle,
    )
    .unwrap();
    let (la, lc) = ((e - a).length(), (c - e).length());
    let height = offset;
    assert!((la + lc) / height > 1e6, "aspect {}", (la + lc) / height);
    let plain = Mesh::with_generated_normals(positions, vec![0, 1, 2, 0, 2, 3], VertexNormalWeighting::Angle).unwrap();
    let mut renderer = gpu();
    for mode in ShadingMode::ALL {
        let mut images = Vec::new();
        for mesh in [&sliver, &plain] {
            let (mut app, camera) = app_at_eye();
            spawn_object(
                &mut app,
                mesh.clone(),
                Transform::IDENTITY,
                shiny(SpecularModel::BlinnPhong, 20.0),
                mode,
            );
            app.world_mut()
                .spawn((Light::point(), Transform::from_xyz(0.6, 0.4, 1.5)));
            app.update();
            images.push(assert_gpu_matches(
                &mut renderer,
                &app,
                camera,
                mode,
                &format!("sliver {mode:?}"),
            ));
        }
        // Phong interpolates positions and normals, which are linear on the square whatever its triangles; flat
        // (per triangle) and Gouraud (per vertex: the sliver adds a vertex lit at the centre) depend on the split.
        if mode == ShadingMode::Phong {
            let stats = compare(
                &format!("sliver against plain {mode:?}"),
                &images[0].0,
                &images[1].1,
                &Mask::object_interiors(&images[1].1, 1),
            );
            assert_close(&stats, "the sliver is invisible");
        }
    }
}

fn vertices_shared_by_faces_of_opposite_orientation_get_zero_normals_and_stay_finite() {
    // A square and its reverse on the same four vertices: every averaged vertex normal cancels to zero.
    let p = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .map(|(x, y)| glam::Vec3::new(x, y, 0.0))
        .to_vec();
    let two_sided = Mesh::with_generated_normals(
        p,
        vec![0, 1, 2, 0, 2, 3, 0, 2, 1, 0, 3, 2],
        VertexNormalWeighting::Angle,
    )
    .unwrap();
    assert!(two_sided.normals().iter().all(|n| *n == glam::Vec3::ZERO));
    let mut renderer = gpu();
    for mode in ShadingMode::ALL {
        let (mut app, camera) = app_at_eye();
        spawn_object(
            &mut app,
            two_sided.clone(),
            Transform::IDENTITY,
            dim_material(SpecularModel::BlinnPhong, 0.0),
            mode,
        );
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(0.3, 0.2, 2.0)));
        app.update();
        let (gpu_image, _) = assert_gpu_matches(&mut renderer, &app, camera, mode, &format!("opposite faces {mode:?}"));
        let centre = pixel(&gpu_image, (96, 96));
        if mode == ShadingMode::Flat {
            assert!(
                centre[0] > 30,
                "flat shading uses the face normal and is lit: {centre:?}"
            );
        } else {
            // A zero normal: n·l = 0, so only the global ambient term.
            assert_eq!(
                centre,
                encode_rgba8(OutputEncoding::Classic, DVec4::new(0.01, 0.01, 0.01, 1.0)).0,
                "{mode:?}"
            );
        }
    }
}

fn degenerate_cameras_are_rejected_with_an_error() {
    assert!(matches!(
        Camera::perspective(0.7, 2.0, 2.0, WIDTH, HEIGHT),
        Err(glint_scene::CameraError::ClipPlanes { .. })
    ));
    assert!(Transform::looking_at(EYE, EYE, DVec3::Y).is_err(), "eye = target");
    let parse = |text: &str| {
        SceneFile::parse(text, Path::new("degenerate.ron"))
            .map(|_| ())
            .unwrap_err()
            .to_string()
    };
    let near_far = parse("Scene(nodes: [(camera: (fov_y_degrees: 40.0, near: 2.0, far: 2.0))])");
    assert!(near_far.contains("near"), "{near_far}");
    let eye_on_target = parse(
        "Scene(nodes: [(camera: (fov_y_degrees: 40.0, near: 0.1, far: 9.0), transform: (translation: (0.0, 0.0, 4.0), look_at: (target: (0.0, 0.0, 4.0))))])",
    );
    assert!(eye_on_target.contains("look_at"), "{eye_on_target}");
    // A camera flattened by a zero scale has no view matrix: both renderers refuse it instead of drawing NaN.
    let (mut app, camera) = app_at_eye();
    spawn_object(
        &mut app,
        primitives::cube(),
        Transform::IDENTITY,
        Material::default(),
        ShadingMode::Phong,
    );
    app.world_mut()
        .entity_mut(camera)
        .insert(Transform::from_translation(EYE).with_scale(DVec3::new(1.0, 0.0, 1.0)));
    app.update();
    let gpu_error = error_text(gpu().render(app.world(), camera));
    assert!(gpu_error.contains("not finite"), "{gpu_error}");
    let reference_error = error_text(glint_reference::render(app.world(), camera));
    assert!(reference_error.contains("not finite"), "{reference_error}");
}

fn denormal_and_huge_colour_values_render_finite_and_match_the_reference() {
    // Above 10¹⁸ a product of two colours would overflow f32 and 0 · ∞ would make NaN: such colours are refused.
    assert!(Material::new(DVec4::splat(1e19), DVec4::ONE, DVec4::ONE, 1.0, SpecularModel::Phong).is_err());
    assert!(
        Light::point()
            .with_colours(DVec4::ZERO, DVec4::splat(1e19), DVec4::ZERO)
            .is_err()
    );
    let mut renderer = gpu();
    let spot = Spot::new(DVec3::NEG_Z, 0.3, 2.0).unwrap();
    let cases = [
        ("f64 denormal", 1e-310, 1.0),
        ("f32 denormal", 1e-40, 1.0),
        ("huge light", 1.0, 1e18),
        ("huge both", 1e18, 1e18),
    ];
    for (label, material_scale, light_scale) in cases {
        for mode in ShadingMode::ALL {
            let (mut app, camera) = app_at_eye();
            let m = DVec4::new(material_scale, material_scale, material_scale, 1.0);
            let material = Material::new(m * 0.2, m * 0.6, m * 0.8, 20.0, SpecularModel::BlinnPhong).unwrap();
            spawn_object(
                &mut app,
                primitives::uv_sphere(32, 16).unwrap(),
                Transform::IDENTITY,
                material,
                mode,
            );
            let l = DVec4::new(light_scale, light_scale, light_scale, 1.0);
            let light = Light::point().with_colours(l * 0.1, l, l).unwrap();
            // A spot cone that leaves part of the sphere outside: 0 · (huge) must stay 0, not NaN.
            let spot_light = light.with_spot(spot).unwrap();
            app.world_mut().spawn((light, Transform::from_xyz(1.0, 1.0, 3.0)));
            app.world_mut().spawn((spot_light, Transform::from_xyz(0.0, 0.5, 3.0)));
            app.update();
            assert_gpu_matches(&mut renderer, &app, camera, mode, &format!("{label} {mode:?}"));
        }
    }
}

fn nan_in_a_transform_is_rejected_at_the_boundary() {
    let parse = SceneFile::parse(
        "Scene(nodes: [(camera: (fov_y_degrees: 40.0, near: 0.1, far: 9.0)), (mesh: Cube, transform: (scale: (1.0, NaN, 1.0)))])",
        Path::new("nan.ron"),
    );
    assert!(
        parse.is_err_and(|e| e.to_string().contains("scale")),
        "the scene file boundary"
    );
    // Written straight into the ECS, a NaN reaches the renderers, which refuse it and name the entity.
    let mut renderer = gpu();
    for (what, bad) in [
        ("object translation", Transform::from_xyz(f64::NAN, 0.0, 0.0)),
        (
            "object rotation",
            Transform::IDENTITY.with_rotation(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)),
        ),
        (
            "object scale",
            Transform::IDENTITY.with_scale(DVec3::new(1.0, f64::INFINITY, 1.0)),
        ),
    ] {
        let (mut app, camera) = app_at_eye();
        let object = spawn_object(
            &mut app,
            primitives::cube(),
            bad,
            Material::default(),
            ShadingMode::Phong,
        );
        app.update();
        let gpu_error = renderer.render(app.world(), camera).unwrap_err().to_string();
        assert!(
            gpu_error.contains(&format!("{object}")) && gpu_error.contains("not finite"),
            "{what}: {gpu_error}"
        );
        let reference_error = glint_reference::render(app.world(), camera).unwrap_err().to_string();
        assert!(
            reference_error.contains(&format!("{object}")),
            "{what}: {reference_error}"
        );
    }
    let (mut app, camera) = app_at_eye();
    spawn_object(
        &mut app,
        primitives::cube(),
        Transform::IDENTITY,
        Material::default(),
        ShadingMode::Phong,
    );
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(0.0, f64::NAN, 2.0)));
    app.update();
    let gpu_error = renderer.render(app.world(), camera).unwrap_err().to_string();
    assert!(
        gpu_error.contains("light") && gpu_error.contains("not finite"),
        "{gpu_error}"
    );
    assert!(glint_reference::render(app.world(), camera).is_err());
}

on_each_backend!(
    grazing_light_on_the_terminator_and_at_n_dot_l_one_millionth_matches_the_reference,
    viewer_exactly_along_the_reflection_vector_gets_the_whole_highlight_for_shininess_0_1_and_10000,
    light_exactly_opposite_the_viewer_leaves_the_visible_side_with_ambient_only,
    halfway_vector_of_a_light_straight_behind_the_point_is_defined_as_zero,
    shininess_0_1_and_10000_on_a_sphere_match_the_reference_in_every_mode,
    light_inside_a_closed_sphere_lights_only_its_ambient_term,
    quadratic_attenuation_as_the_light_approaches_the_surface_saturates_without_nan,
    triangles_of_aspect_one_million_render_like_the_square_they_tile,
    vertices_shared_by_faces_of_opposite_orientation_get_zero_normals_and_stay_finite,
    degenerate_cameras_are_rejected_with_an_error,
    denormal_and_huge_colour_values_render_finite_and_match_the_reference,
    nan_in_a_transform_is_rejected_at_the_boundary,
);

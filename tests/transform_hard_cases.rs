//! Hard cases of the transform pipeline: non-uniform and negative scale, a flattened axis, and a scene 10⁷ units
//! from the origin, where composing `V·G` in f64 keeps what a naive f32 world-matrix pipeline loses.

mod common;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use common::*;
use glam::{DMat3, DQuat, DVec3};
use glint_motion::ModelViews;
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

fn view_of(app: &App, camera: Entity, object: Entity) -> glint_motion::ObjectView {
    *app.world().get::<ModelViews>(camera).unwrap().get(object).unwrap()
}

#[test]
fn non_uniformly_scaled_sphere_has_the_analytic_ellipsoid_normals() {
    let (mut app, camera) = app_with_camera(DVec3::new(1.0, 2.0, 6.0));
    let (a, b, c) = (2.0, 0.5, 1.3);
    let rotation = DQuat::from_euler(glam::EulerRot::YXZ, 0.4, -0.3, 0.9);
    let mesh = primitives::uv_sphere(32, 16).unwrap();
    let pose = Transform::from_xyz(0.3, -0.2, 0.1)
        .with_rotation(rotation)
        .with_scale(DVec3::new(a, b, c));
    let object = spawn_object(&mut app, mesh.clone(), pose, Material::default(), ShadingMode::Phong);
    app.update();
    let view = view_of(&app, camera, object);
    let to_eye = view.model_view.matrix3 * DMat3::from_diagonal(DVec3::new(1.0 / a, 1.0 / b, 1.0 / c));
    let mut worst: f64 = 0.0;
    for (p, n) in mesh.positions().iter().zip(mesh.normals()) {
        let p = p.as_dvec3();
        // x²/a² + y²/b² + z²/c² = 1 at s = (a·px, b·py, c·pz); its gradient ∝ (px/a, py/b, pz/c), turned into eye
        // space by the model-view's rotation alone (`to_eye` = the 3×3 part with the scale divided out).
        let analytic = (to_eye * (p / DVec3::new(a, b, c))).normalize();
        let engine = (view.normal_matrix * n.as_dvec3()).normalize();
        worst = worst.max((engine - analytic).length());
    }
    println!("largest deviation from the analytic ellipsoid normal: {worst:.2e}");
    assert!(worst < 1e-6, "{worst}");
}

fn mirrored_sphere_stays_front_facing_with_outward_normals() {
    let mirror = Transform::IDENTITY.with_scale(DVec3::new(-1.0, 1.0, 1.0));
    let mut renderer = gpu();
    let mut images = Vec::new();
    for pose in [Transform::IDENTITY, mirror] {
        let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 5.0));
        let mesh = primitives::uv_sphere(256, 128).unwrap();
        let object = spawn_object(
            &mut app,
            mesh.clone(),
            pose,
            shiny(SpecularModel::Phong, 20.0),
            ShadingMode::Phong,
        );
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(2.0, 1.0, 3.0)));
        app.update();
        let view = view_of(&app, camera, object);
        let centre = view.model_view.translation;
        for (p, n) in mesh.positions().iter().zip(mesh.normals()) {
            let outward = view.model_view.transform_point3(p.as_dvec3()) - centre;
            assert!(
                (view.normal_matrix * n.as_dvec3()).dot(outward) > 0.0,
                "normal at {p} points inward"
            );
        }
        let image = renderer.render(app.world(), camera).unwrap();
        let reference = glint_reference::render(app.world(), camera).unwrap();
        images.push((image, reference));
    }
    let (plain, mirrored) = (&images[0], &images[1]);
    assert_eq!(
        plain.1.covered_count(),
        mirrored.1.covered_count(),
        "the mirrored sphere draws its outside, not its inside"
    );
    let stats = glint_reference::compare(&plain.0, &mirrored.0, &Mask::object_interiors(&plain.1, 1)).unwrap();
    println!("mirrored against plain sphere: {stats}");
    assert!(stats.max <= 1.0, "{stats}");
}

fn zero_scale_on_one_axis_gives_finite_matrices_and_a_clean_image() {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 4.0, 3.0));
    let pose = Transform::IDENTITY.with_scale(DVec3::new(1.0, 0.0, 1.0));
    let object = spawn_object(
        &mut app,
        primitives::uv_sphere(24, 12).unwrap(),
        pose,
        shiny(SpecularModel::BlinnPhong, 10.0),
        ShadingMode::Phong,
    );
    app.world_mut().spawn((
        Light::directional(DVec3::new(0.2, 1.0, 0.3)).unwrap(),
        Transform::IDENTITY,
    ));
    app.update();
    let view = view_of(&app, camera, object);
    assert!(view.normal_matrix.is_finite() && view.model_view.is_finite());
    let (image, reference) = render_both(&mut gpu(), &app, camera);
    assert!(
        reference.covered_count() > 1000,
        "the flattened sphere is a visible disc"
    );
    let stats = compare(
        "flattened sphere",
        &image,
        &reference,
        &Mask::object_interiors(&reference, 1),
    );
    assert!(stats.max <= 3.0 && stats.share_within(1.0) >= 0.995, "{stats}");
}

/// A small scene around `origin`: a sphere, a cube, a point light; the camera 10 units away.
fn scene_at(origin: DVec3) -> (App, Entity) {
    let mut app = App::new();
    app.add_plugins(glint::DefaultPlugins);
    let camera = Camera::perspective(0.7, 0.5, 50.0, WIDTH, HEIGHT).unwrap();
    let pose = Transform::looking_at(origin + DVec3::new(0.0, 2.0, 10.0), origin, DVec3::Y).unwrap();
    let cam = app.world_mut().spawn((camera, pose)).id();
    let sphere = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(64, 32).unwrap());
    let cube = app.world_mut().resource_mut::<Meshes>().add(primitives::cube());
    app.world_mut().spawn((
        sphere,
        Transform::from_translation(origin + DVec3::new(-1.2, 0.0, 0.0)),
        shiny(SpecularModel::Phong, 30.0),
    ));
    let cube_pose = Transform::from_translation(origin + DVec3::new(1.3, 0.0, 0.3))
        .with_rotation(DQuat::from_rotation_y(0.6))
        .with_scale(DVec3::splat(0.7));
    app.world_mut()
        .spawn((cube, cube_pose, shiny(SpecularModel::BlinnPhong, 30.0)));
    app.world_mut().spawn((
        Light::point(),
        Transform::from_translation(origin + DVec3::new(1.0, 3.0, 4.0)),
    ));
    app.update();
    (app, cam)
}

fn naive_f32_scene(app: &App, camera: Entity) -> (App, Entity) {
    glint::naive_f32::naive_f32_scene(app, camera).unwrap()
}

fn scene_far_from_the_origin_renders_like_at_the_origin_where_naive_f32_fails() {
    let mut renderer = gpu();
    let (near_app, near_cam) = scene_at(DVec3::ZERO);
    let at_origin = renderer.render(near_app.world(), near_cam).unwrap();
    let far = DVec3::new(1e7, -0.4e7, 0.7e7);
    let (far_app, far_cam) = scene_at(far);
    let far_image = renderer.render(far_app.world(), far_cam).unwrap();
    let everywhere = Mask::new(WIDTH, HEIGHT, vec![true; (WIDTH * HEIGHT) as usize]).unwrap();
    let glint_error = glint_reference::compare(&at_origin, &far_image, &everywhere).unwrap();
    let (naive_app, naive_cam) = naive_f32_scene(&far_app, far_cam);
    let naive_image = renderer.render(naive_app.world(), naive_cam).unwrap();
    let naive_error = glint_reference::compare(&at_origin, &naive_image, &everywhere).unwrap();
    println!("10⁷ units out, glint (f64 V·G): {glint_error}");
    println!("10⁷ units out, naive f32 world matrices: {naive_error}");
    assert!(glint_error.max <= 1.0, "{glint_error}");
    assert!(
        naive_error.max > 50.0 && naive_error.share_over(2.0) > 0.01,
        "the naive pipeline visibly fails: {naive_error}"
    );
    // The naive emulation is faithful: at the origin it matches glint exactly.
    let (naive_origin, cam) = naive_f32_scene(&near_app, near_cam);
    let same = glint_reference::compare(
        &at_origin,
        &renderer.render(naive_origin.world(), cam).unwrap(),
        &everywhere,
    )
    .unwrap();
    assert!(same.max <= 1.0, "{same}");
}

on_each_backend!(
    mirrored_sphere_stays_front_facing_with_outward_normals,
    zero_scale_on_one_axis_gives_finite_matrices_and_a_clean_image,
    scene_far_from_the_origin_renders_like_at_the_origin_where_naive_f32_fails,
);

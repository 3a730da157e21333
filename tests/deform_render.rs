//! Skinned and morphed models rendered: SimpleSkin, SimpleMorph (../shared/gltf-samples, skipped with a printed
//! reason where absent) and the project's assets/gltf/skinned_cylinder.gltf and morph_sphere.gltf, at several
//! times of their animations, in every shading mode, on the GPU against the f64 reference rasteriser on the same
//! deformed meshes (over triangle interiors eroded by one pixel: at least 99.5% within 1/255 — measured: all of
//! them — and none over 1/255); and the skinned cylinder 10⁷ units from the
//! origin, with the camera and light beside it, renders like the one at the origin.

mod common;

use std::path::{Path, PathBuf};

use bevy_app::App;
use bevy_ecs::entity::Entity;
use bevy_ecs::hierarchy::ChildOf;
use common::on_each_backend;
use glam::DVec3;
use glint::{GltfViewOptions, gltf_app};
use glint_gltf::{GltfScene, SpawnOptions};
use glint_motion::{Repeat, SceneTime, TimeStep};
use glint_reference::Mask;
use glint_scene::prelude::*;

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/gltf")
}

/// The models and the times (seconds) they are rendered at: key times and times between keys.
fn models() -> Vec<(PathBuf, Vec<f64>)> {
    let mut out = vec![
        (assets().join("skinned_cylinder.gltf"), vec![0.0, 0.6, 1.0, 1.7, 2.4]),
        (assets().join("morph_sphere.gltf"), vec![0.0, 0.4, 1.0, 1.6]),
    ];
    let samples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/gltf-samples");
    if samples.is_dir() {
        out.push((samples.join("SimpleSkin/SimpleSkin.gltf"), vec![0.0, 1.0, 2.5, 4.0]));
        out.push((samples.join("SimpleMorph/SimpleMorph.gltf"), vec![0.0, 1.0, 1.5, 3.0]));
    } else {
        println!("skipped SimpleSkin and SimpleMorph: {} is absent", samples.display());
    }
    out
}

fn deformed_models_render_on_the_gpu_as_the_f64_reference_does_at_every_time_and_mode() {
    let mut renderer = common::gpu();
    for (file, times) in models() {
        let scene = GltfScene::load(&file).unwrap();
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        for mode in [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong] {
            let options = GltfViewOptions {
                image_size: Some((common::WIDTH, common::HEIGHT)),
                shading: mode,
                ..GltfViewOptions::default()
            };
            let (mut app, view) = gltf_app(&scene, &options).unwrap();
            assert!(!view.spawned.deformed.is_empty(), "{name}: deformable primitives");
            let mut previous = None;
            for &t in &times {
                app.world_mut().resource_mut::<SceneTime>().set_elapsed(t);
                app.update();
                let (gpu, reference) = common::render_both(&mut renderer, &app, view.camera);
                let mask = Mask::triangle_interiors(&reference, 1);
                let stats = common::compare(&format!("{name} {mode:?} t = {t}"), &gpu, &reference, &mask);
                let covered = Mask::covered(&reference).count();
                assert!(
                    covered > 1000 && stats.pixels > 100,
                    "{name} {mode:?} t = {t}: in view ({covered} px)"
                );
                assert!(stats.share_within(1.0) >= 0.995, "{name} {mode:?} t = {t}: {stats}");
                assert!(stats.max <= 1.0, "{name} {mode:?} t = {t}: {stats}");
                if let Some(previous) = previous.replace(gpu.clone()) {
                    assert!(
                        previous != gpu,
                        "{name} {mode:?}: the frame at t = {t} differs from the one before"
                    );
                }
            }
        }
    }
}

/// The skinned cylinder posed at t = 0.8 s under `offset`, with a camera and a point light placed relative to
/// it, rendered on the GPU.
fn cylinder_at(renderer: &mut glint_render::Renderer, offset: DVec3) -> (image::RgbaImage, App, Entity) {
    let scene = GltfScene::load(assets().join("skinned_cylinder.gltf")).unwrap();
    let mut app = glint::headless_app();
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let options = SpawnOptions {
        image_size: (128, 128),
        shading: ShadingMode::Phong,
        repeat: Repeat::Loop,
        ..SpawnOptions::default()
    };
    let spawned = scene.spawn_with(app.world_mut(), &options).unwrap();
    let anchor = app.world_mut().spawn(Transform::from_translation(offset)).id();
    for &root in &spawned.roots {
        app.world_mut().entity_mut(root).insert(ChildOf(anchor));
    }
    let camera = Camera::perspective(0.8, 0.5, 20.0, 128, 128).unwrap();
    let eye = offset + DVec3::new(1.5, 1.4, 3.2);
    let pose = Transform::looking_at(eye, offset + DVec3::new(0.0, 1.0, 0.0), DVec3::Y).unwrap();
    let camera = app.world_mut().spawn((camera, pose)).id();
    let light = Light::point();
    app.world_mut()
        .spawn((light, Transform::from_translation(offset + DVec3::new(2.0, 3.0, 2.5))));
    app.world_mut().resource_mut::<SceneTime>().set_elapsed(0.8);
    app.update();
    let image = renderer.render(app.world(), camera).unwrap();
    (image, app, camera)
}

fn skinned_cylinder_ten_million_units_out_renders_like_at_the_origin() {
    let mut renderer = common::gpu();
    let (near, near_app, near_cam) = cylinder_at(&mut renderer, DVec3::ZERO);
    let (far, _, _) = cylinder_at(&mut renderer, DVec3::new(1e7, -0.4e7, 0.7e7));
    let reference = glint_reference::render(near_app.world(), near_cam).unwrap();
    let covered = Mask::covered(&reference);
    assert!(covered.count() > 500, "the cylinder is in view");
    let everywhere = Mask::new(128, 128, vec![true; 128 * 128]).unwrap();
    let stats = glint_reference::compare(&near, &far, &everywhere).unwrap();
    println!("skinned cylinder 10⁷ units out against at the origin: {stats}");
    assert!(stats.max <= 1.0, "{stats}");
}

#[test]
fn the_cli_animates_a_skinned_model_frame_by_frame_and_inspects_its_skin() {
    let out = tempfile::Builder::new().prefix("glint-skin-frames-").tempdir().unwrap();
    let model = assets().join("skinned_cylinder.gltf");
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "render",
            "--frames",
            "0..3",
            "--fps",
            "2",
            "--size",
            "64x64",
            "--backend",
            "cpu",
            "--out",
        ])
        .arg(out.path())
        .arg(&model)
        .output()
        .unwrap();
    assert!(result.status.success(), "{}", String::from_utf8_lossy(&result.stderr));
    let frames: Vec<_> = String::from_utf8_lossy(&result.stdout)
        .lines()
        .map(|p| image::open(p).unwrap().to_rgba8())
        .collect();
    assert_eq!(frames.len(), 3);
    assert!(
        frames[0] != frames[1] && frames[1] != frames[2],
        "the cylinder bends from frame to frame"
    );
    let inspect = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .arg("inspect")
        .arg(&model)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&inspect.stdout);
    assert!(text.contains("skins: 1") && text.contains("2 joints [1, 2]"), "{text}");
    assert!(text.contains("not supported or repaired: nothing"), "{text}");
}

on_each_backend!(
    deformed_models_render_on_the_gpu_as_the_f64_reference_does_at_every_time_and_mode,
    skinned_cylinder_ten_million_units_out_renders_like_at_the_origin,
);

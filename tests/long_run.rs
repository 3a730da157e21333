//! A long run holds still: after a warm-up, frames of the churning scene (the soak benchmark's, `benches/churn`)
//! with a light of every kind added, neither grow the process's resident memory nor make the driver compile shader
//! code again.
//!
//! Both measures are the process's, so this file holds one test, which runs each backend in turn. lavapipe
//! (Mesa 22.3) recompiled a shader at every bind of its pipeline, and kept every copy, where the shader branched on
//! a value of a uniform buffer: the unrolled lights did (`glint_render::unrolled_lights`), and this scene grew by
//! 0.6 MB a frame (report/soak.md). Linux only: it reads `/proc/self`.

#[path = "../benches/churn/mod.rs"]
mod churn;
#[allow(unused_macros, unused_imports)] // one test, which runs each backend itself
mod common;

use churn::Churn;
use glam::{DVec3, DVec4};
use glint_render::BackendChoice;
use glint_scene::{Light, Spot, Transform};

/// Frames before the first measure: every light on/off state, many meshes' and textures' turns, and the first glTF
/// model (frame 100) have been drawn, so every pipeline the scene needs exists.
const WARM_UP: usize = 150;
/// Frames between the two measures: two more glTF models, forty meshes and textures.
const MEASURED: usize = 200;
/// Resident growth allowed over [`MEASURED`] frames: allocator slack. The leak grew 120 MB over as many.
const RESIDENT_SLACK: u64 = 24 << 20;

/// The process's anonymous executable mappings: code a JIT (the driver's shader compiler) made.
fn jit_mappings() -> usize {
    let maps = std::fs::read_to_string("/proc/self/maps").expect("/proc/self/maps");
    maps.lines()
        .filter(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            fields.len() == 5 && fields[1].contains('x') && fields[4] == "0"
        })
        .count()
}

/// Adds to the churn's point lights one of every other kind, each reaching every object: directional, spot and
/// ranged, so that every part of the light model is drawn in the shaders that read the lights at constant indices.
/// The light model's old branch between directional and point lights fails the test here (Vulkan: 365 -> 756 JIT
/// mappings, 558 -> 963 MiB); its old spot-cone branch alone does not (lavapipe did not inline that condition).
fn add_every_kind_of_light(scene: &mut Churn) {
    let dim = |light: Light| {
        light
            .with_colours(DVec4::splat(0.01), DVec4::splat(0.2), DVec4::splat(0.2))
            .unwrap()
    };
    let directional = dim(Light::directional(DVec3::new(-1.0, 2.0, 1.0)).unwrap());
    let spot = dim(Light::point())
        .with_spot(Spot::new(DVec3::NEG_Y, 1.4, 8.0).unwrap())
        .unwrap();
    let ranged = dim(Light::point()).with_range(Some(40.0)).unwrap();
    let world = scene.app.world_mut();
    world.spawn(directional);
    world.spawn((spot, Transform::from_xyz(0.0, 10.0, 0.0)));
    world.spawn((ranged, Transform::from_xyz(2.0, 1.0, 2.0)));
}

fn churn_holds_still() {
    let mut renderer = common::gpu();
    let mut scene = Churn::new(64, 64);
    add_every_kind_of_light(&mut scene);
    for _ in 0..WARM_UP {
        scene.step();
        renderer.render(scene.app.world(), scene.camera).unwrap();
    }
    let (code, resident) = (jit_mappings(), churn::resident_bytes());
    for _ in 0..MEASURED {
        scene.step();
        renderer.render(scene.app.world(), scene.camera).unwrap();
    }
    let (code_after, resident_after) = (jit_mappings(), churn::resident_bytes());
    let grown = resident_after.saturating_sub(resident);
    println!(
        "{}: JIT mappings {code} -> {code_after}, resident {:.1} -> {:.1} MiB",
        renderer.context().describe(),
        resident as f64 / f64::from(1 << 20),
        resident_after as f64 / f64::from(1 << 20)
    );
    assert_eq!(
        code_after, code,
        "the driver compiled shader code again after the warm-up"
    );
    assert!(
        grown <= RESIDENT_SLACK,
        "resident memory grew by {:.1} MiB over {MEASURED} frames",
        grown as f64 / f64::from(1 << 20)
    );
}

#[test]
#[cfg(target_os = "linux")]
fn a_long_run_compiles_nothing_more_and_does_not_grow() {
    common::run_on(BackendChoice::Vulkan, "churn_holds_still", churn_holds_still);
    common::run_on(BackendChoice::Gl, "churn_holds_still", churn_holds_still);
}

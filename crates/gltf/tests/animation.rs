//! Animations: BoxAnimated and AnimatedTriangle sampled at several times give the transforms that glTF's
//! interpolation formulas (glTF 2.0 Appendix C) give for the keyframes in the files, read here independently of
//! the importer.

mod support;

use std::path::Path;

use base64::Engine;
use bevy_app::App;
use glam::{DQuat, DVec3};
use glint_gltf::{GltfScene, SpawnOptions};
use glint_motion::{MotionPlugin, Repeat, SceneTime, TimeStep};
use glint_scene::{ScenePlugin, Transform};
use gltf::json::Value;

/// The floats of accessor `index` in a file with one embedded base64 buffer, read straight from the JSON.
fn floats(json: &Value, index: usize) -> Vec<f64> {
    let accessor = &json["accessors"][index];
    let view = &json["bufferViews"][accessor["bufferView"].as_u64().unwrap() as usize];
    let buffer = &json["buffers"][view["buffer"].as_u64().unwrap() as usize];
    let uri = buffer["uri"].as_str().unwrap();
    let data = base64::engine::general_purpose::STANDARD
        .decode(&uri[uri.find(",").unwrap() + 1..])
        .unwrap();
    let start = view["byteOffset"].as_u64().unwrap_or(0) + accessor["byteOffset"].as_u64().unwrap_or(0);
    let n = match accessor["type"].as_str().unwrap() {
        "SCALAR" => 1,
        "VEC3" => 3,
        "VEC4" => 4,
        other => panic!("{other}"),
    };
    let count = accessor["count"].as_u64().unwrap() as usize * n;
    (0..count)
        .map(|i| {
            let at = start as usize + 4 * i;
            f64::from(f32::from_le_bytes(data[at..at + 4].try_into().unwrap()))
        })
        .collect()
}

/// glTF's LINEAR interpolation of keyframes at time t: lerp for vectors, the Appendix C slerp for rotations.
fn linear(times: &[f64], values: &[f64], n: usize, t: f64) -> Vec<f64> {
    let key = |k: usize| values[n * k..n * k + n].to_vec();
    if t <= times[0] {
        return key(0);
    }
    if t >= times[times.len() - 1] {
        return key(times.len() - 1);
    }
    let k = times.iter().rposition(|&x| x <= t).unwrap();
    let s = (t - times[k]) / (times[k + 1] - times[k]);
    let (a, b) = (key(k), key(k + 1));
    if n == 3 {
        return (0..3).map(|i| (1.0 - s) * a[i] + s * b[i]).collect();
    }
    // The formula is for unit quaternions; the files store them rounded to a few digits.
    let unit = |q: Vec<f64>| {
        let len = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.into_iter().map(|x| x / len).collect::<Vec<_>>()
    };
    let (a, b) = (unit(a), unit(b));
    let dot: f64 = (0..4).map(|i| a[i] * b[i]).sum();
    let sign = dot.signum();
    let angle = dot.abs().min(1.0).acos();
    if angle.sin().abs() < 1e-12 {
        return a;
    }
    let (wa, wb) = (
        (angle * (1.0 - s)).sin() / angle.sin(),
        sign * (angle * s).sin() / angle.sin(),
    );
    (0..4).map(|i| wa * a[i] + wb * b[i]).collect()
}

fn same_rotation(a: DQuat, b: &[f64]) -> bool {
    let b = DQuat::from_xyzw(b[0], b[1], b[2], b[3]).normalize();
    a.abs_diff_eq(b, 1e-6) || a.abs_diff_eq(-b, 1e-6)
}

/// Spawns `file` with clamped animations and returns the app and each node's entity lookup.
fn app(file: &Path) -> (App, glint_gltf::SpawnedGltf) {
    let scene = GltfScene::load(file).unwrap();
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let options = SpawnOptions {
        repeat: Repeat::Clamp,
        ..SpawnOptions::default()
    };
    let spawned = scene.spawn_with(app.world_mut(), &options).unwrap();
    (app, spawned)
}

fn at(app: &mut App, t: f64) {
    app.world_mut().resource_mut::<SceneTime>().set_elapsed(t);
    app.update();
}

#[test]
fn animated_triangle_rotation_follows_the_gltf_slerp_at_every_sampled_time() {
    let Some(file) = support::sample("AnimatedTriangle") else {
        return;
    };
    let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let (times, keys) = (floats(&json, 2), floats(&json, 3));
    let (mut app, spawned) = app(&file);
    let node = spawned.node(0).unwrap();
    for t in [0.0, 0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 1.0, 1.5] {
        at(&mut app, t);
        let rotation = app.world().get::<Transform>(node).unwrap().rotation;
        assert!(
            same_rotation(rotation, &linear(&times, &keys, 4, t)),
            "t = {t}: {rotation}"
        );
    }
}

#[test]
fn box_animated_translation_and_rotation_of_different_lengths_follow_the_gltf_formulas() {
    let Some(file) = support::sample("BoxAnimated") else {
        return;
    };
    let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let (rotation_times, rotation_keys) = (floats(&json, 6), floats(&json, 7));
    let (translation_times, translation_keys) = (floats(&json, 8), floats(&json, 9));
    let (mut app, spawned) = app(&file);
    let (rotated, moved) = (spawned.node(2).unwrap(), spawned.node(0).unwrap());
    for t in [0.0, 0.7, 1.25, 1.6, 2.0, 2.5, 3.0, 3.5, 3.70833, 5.0] {
        at(&mut app, t);
        let r = app.world().get::<Transform>(rotated).unwrap().rotation;
        assert!(
            same_rotation(r, &linear(&rotation_times, &rotation_keys, 4, t)),
            "t = {t}: rotation {r}"
        );
        let p = app.world().get::<Transform>(moved).unwrap().translation;
        let want = linear(&translation_times, &translation_keys, 3, t);
        assert!(
            (p - DVec3::new(want[0], want[1], want[2])).length() < 1e-9,
            "t = {t}: translation {p}"
        );
    }
}

#[test]
fn looping_animations_restart_together_after_the_longest_channel() {
    let Some(file) = support::sample("AnimatedTriangle") else {
        return;
    };
    let scene = GltfScene::load(&file).unwrap();
    let duration = scene.animations()[0].duration;
    assert_eq!(duration, 1.0);
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let spawned = scene.spawn(app.world_mut(), None).unwrap();
    let node = spawned.node(0).unwrap();
    let mut rotation_at = |t: f64| {
        at(&mut app, t);
        app.world().get::<Transform>(node).unwrap().rotation
    };
    let (first, again) = (rotation_at(0.3), rotation_at(2.3));
    assert!(first.abs_diff_eq(again, 1e-12), "{first} vs {again}");
}

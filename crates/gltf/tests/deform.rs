//! Skins and morph targets: SimpleSkin and SimpleMorph sampled at their key times (and between) give the vertex
//! positions computed here by hand, in f64, from the files' own keyframes, joints, weights and inverse bind
//! matrices (read straight from the JSON, independently of the importer); bad skin and morph data is refused
//! with an error naming the place, or repaired with a warning, and nothing is spawned half-way.

mod support;

use std::path::Path;

use base64::Engine;
use bevy_app::App;
use glam::{DAffine3, DMat4, DQuat, DVec3};
use glint_gltf::{GltfScene, SpawnOptions, WarningKind};
use glint_motion::{MotionPlugin, Repeat, SceneTime, TimeStep};
use glint_scene::{MeshHandle, Meshes, ScenePlugin};
use gltf::json::Value;

/// The components of accessor `index` as f64 (FLOAT, UNSIGNED_SHORT, UNSIGNED_BYTE; byteStride honoured), read
/// straight from the JSON and its base64 buffers.
fn read(json: &Value, index: usize) -> Vec<f64> {
    let accessor = &json["accessors"][index];
    let view = &json["bufferViews"][accessor["bufferView"].as_u64().unwrap() as usize];
    let buffer = &json["buffers"][view["buffer"].as_u64().unwrap() as usize];
    let uri = buffer["uri"].as_str().unwrap();
    let data = base64::engine::general_purpose::STANDARD
        .decode(&uri[uri.find(",").unwrap() + 1..])
        .unwrap();
    let start = (view["byteOffset"].as_u64().unwrap_or(0) + accessor["byteOffset"].as_u64().unwrap_or(0)) as usize;
    let n = match accessor["type"].as_str().unwrap() {
        "SCALAR" => 1,
        "VEC3" => 3,
        "VEC4" => 4,
        "MAT4" => 16,
        other => panic!("{other}"),
    };
    let size = match accessor["componentType"].as_u64().unwrap() {
        5126 => 4,
        5123 => 2,
        5121 => 1,
        other => panic!("{other}"),
    };
    let stride = view["byteStride"].as_u64().map_or(n * size, |s| s as usize);
    let mut out = Vec::new();
    for e in 0..accessor["count"].as_u64().unwrap() as usize {
        for c in 0..n {
            let at = start + e * stride + c * size;
            out.push(match size {
                4 => f64::from(f32::from_le_bytes(data[at..at + 4].try_into().unwrap())),
                2 => f64::from(u16::from_le_bytes(data[at..at + 2].try_into().unwrap())),
                _ => f64::from(data[at]),
            });
        }
    }
    out
}

/// glTF LINEAR interpolation of `n` values per key at time t (slerp when `rotation`).
fn linear(times: &[f64], values: &[f64], n: usize, t: f64, rotation: bool) -> Vec<f64> {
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
    if !rotation {
        return (0..n).map(|i| (1.0 - s) * a[i] + s * b[i]).collect();
    }
    let qa = DQuat::from_slice(&a).normalize();
    let qb = DQuat::from_slice(&b).normalize();
    let dot = qa.dot(qb);
    let angle = dot.abs().min(1.0).acos();
    if angle.sin().abs() < 1e-12 {
        return qa.to_array().to_vec();
    }
    let (wa, wb) = (
        (angle * (1.0 - s)).sin() / angle.sin(),
        dot.signum() * (angle * s).sin() / angle.sin(),
    );
    (qa * wa + qb * wb).normalize().to_array().to_vec()
}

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

/// The drawn positions of `entity` at time t.
fn drawn_at(app: &mut App, entity: bevy_ecs::entity::Entity, t: f64) -> Vec<DVec3> {
    app.world_mut().resource_mut::<SceneTime>().set_elapsed(t);
    app.update();
    let handle = *app.world().get::<MeshHandle>(entity).unwrap();
    let mesh = app.world().resource::<Meshes>().get(handle).unwrap();
    mesh.positions().iter().map(|p| p.as_dvec3()).collect()
}

#[test]
fn simple_skin_vertices_follow_the_hand_computed_skin_at_the_key_times() {
    let Some(file) = support::sample("SimpleSkin") else {
        return;
    };
    let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let indices = read(&json, 0);
    let positions = read(&json, 1);
    let (joints, weights) = (read(&json, 2), read(&json, 3));
    let ibm: Vec<DAffine3> = read(&json, 4)
        .chunks_exact(16)
        .map(|m| DAffine3::from_mat4(DMat4::from_cols_slice(m)))
        .collect();
    let (times, keys) = (read(&json, 5), read(&json, 6));
    let (mut app, spawned) = app(&file);
    assert_eq!(spawned.deformed.len(), 1, "the skinned primitive is deformable");
    let entity = spawned.deformed[0];
    let mut key_times = times.clone();
    key_times.extend([0.3, 1.25, 2.6, 4.9]);
    let mut largest_move = 0.0f64;
    for t in key_times {
        // Joint 0 = node 1 at (0, 1, 0); joint 1 = node 2, its child, rotated by the clip; the mesh node at the
        // origin. Vertex = Σ w_i · G_joint_i · IBM_i · p.
        let q = linear(&times, &keys, 4, t, true);
        let g0 = DAffine3::from_translation(DVec3::Y);
        let g1 = g0 * DAffine3::from_quat(DQuat::from_slice(&q));
        let g = [g0, g1];
        let drawn = drawn_at(&mut app, entity, t);
        // No NORMAL: the primitive is unwelded into corners, in index order.
        assert_eq!(drawn.len(), indices.len());
        for (corner, &v) in indices.iter().enumerate() {
            let v = v as usize;
            let p = DVec3::from_slice(&positions[3 * v..3 * v + 3]);
            let mut expected = DVec3::ZERO;
            let sum: f64 = weights[4 * v..4 * v + 4].iter().sum();
            for c in 0..4 {
                let (j, w) = (joints[4 * v + c] as usize, weights[4 * v + c] / sum);
                expected += w * (g[j] * ibm[j]).transform_point3(p);
            }
            largest_move = largest_move.max((expected - p).length());
            assert!(
                (drawn[corner] - expected).length() < 1e-6,
                "t = {t}, vertex {v}: drawn {} expected {expected}",
                drawn[corner]
            );
        }
    }
    assert!(largest_move > 0.5, "the skin bends visibly ({largest_move})");
    // No NORMAL in the file: each triangle's corners carry the face normal of the skinned triangle.
    let handle = *app.world().get::<MeshHandle>(entity).unwrap();
    let mesh = app.world().resource::<Meshes>().get(handle).unwrap();
    for tri in mesh.triangles() {
        let [a, b, c] = tri.map(|v| mesh.positions()[v as usize].as_dvec3());
        let face = (b - a).cross(c - a).normalize();
        for v in tri {
            assert!(
                (mesh.normals()[v as usize].as_dvec3() - face).length() < 1e-5,
                "corner {v}"
            );
        }
    }
}

#[test]
fn simple_morph_vertices_follow_the_hand_computed_weights_at_the_key_times() {
    let Some(file) = support::sample("SimpleMorph") else {
        return;
    };
    let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let indices = read(&json, 0);
    let base = read(&json, 1);
    let targets = [read(&json, 2), read(&json, 3)];
    let (times, keys) = (read(&json, 4), read(&json, 5));
    let (mut app, spawned) = app(&file);
    let entity = spawned.deformed[0];
    let mut sample_times = times.clone();
    sample_times.extend([0.5, 1.7, 3.3]);
    for t in sample_times {
        let w = linear(&times, &keys, 2, t, false);
        let drawn = drawn_at(&mut app, entity, t);
        for (corner, &v) in indices.iter().enumerate() {
            let v = v as usize;
            let vec = |a: &[f64]| DVec3::from_slice(&a[3 * v..3 * v + 3]);
            let expected = vec(&base) + w[0] * vec(&targets[0]) + w[1] * vec(&targets[1]);
            assert!(
                (drawn[corner] - expected).length() < 1e-6,
                "t = {t}, vertex {v}: drawn {} expected {expected}",
                drawn[corner]
            );
        }
    }
}

#[test]
fn simple_morph_starts_from_the_mesh_default_weights_without_its_animation() {
    let Some(file) = support::sample("SimpleMorph") else {
        return;
    };
    let scene = GltfScene::load(&file).unwrap();
    assert_eq!(scene.mesh_weights(0), [0.5, 0.5]);
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let options = SpawnOptions {
        animations: glint_gltf::AnimationChoice::None,
        ..SpawnOptions::default()
    };
    let spawned = scene.spawn_with(app.world_mut(), &options).unwrap();
    let drawn = drawn_at(&mut app, spawned.deformed[0], 0.0);
    // Vertex 2: (0.5, 0.5, 0) + 0.5 (−1, 0.5, 0)… read from the file: base + ½Δ₀ + ½Δ₁.
    let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let (base, d0, d1) = (read(&json, 1), read(&json, 2), read(&json, 3));
    let v = 2;
    let expected =
        DVec3::from_slice(&base[6..9]) + 0.5 * DVec3::from_slice(&d0[6..9]) + 0.5 * DVec3::from_slice(&d1[6..9]);
    assert!((drawn[v] - expected).length() < 1e-6, "{} vs {expected}", drawn[v]);
}

#[test]
fn inspect_lists_skins_and_morph_targets_without_the_old_warnings() {
    let Some(skin) = support::sample("SimpleSkin") else {
        return;
    };
    let skin = GltfScene::load(skin).unwrap();
    let text = skin.inspect();
    assert!(text.contains("skins: 1"), "{text}");
    assert!(text.contains("2 joints [1, 2], inverse bind matrices given"), "{text}");
    assert!(text.contains("skinned: 4 influences per vertex"), "{text}");
    assert!(skin.warnings().is_empty(), "{:?}", skin.warnings());
    let morph = GltfScene::load(support::sample("SimpleMorph").unwrap()).unwrap();
    let text = morph.inspect();
    assert!(text.contains("2 morph targets (POSITION)"), "{text}");
    assert!(text.contains("morph weights [0.5, 0.5]"), "{text}");
    assert!(text.contains("animations: 1") && !text.contains("skipped"), "{text}");
    assert!(morph.warnings().is_empty(), "{:?}", morph.warnings());
}

// ---- bad input, in files written here ----

/// A .gltf of one triangle skinned to `joints` joints, its vertex data as given.
fn skinned_triangle(
    dir: &Path,
    name: &str,
    joints_u8: [u8; 12],
    weights: [f32; 12],
    ibm_count: usize,
    extra: &str,
) -> std::path::PathBuf {
    let mut bin = Vec::new();
    for f in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bin.extend(f.to_le_bytes());
    }
    bin.extend(joints_u8);
    for w in weights {
        bin.extend(w.to_le_bytes());
    }
    for _ in 0..ibm_count {
        for f in DMat4::IDENTITY.to_cols_array() {
            bin.extend((f as f32).to_le_bytes());
        }
    }
    let uri = base64::engine::general_purpose::STANDARD.encode(&bin);
    let ibm = if ibm_count > 0 {
        r#","inverseBindMatrices":3"#.to_string()
    } else {
        String::new()
    };
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scenes":[{{"nodes":[0,1{extra}]}}],
        "nodes":[{{"mesh":0,"skin":0}},{{"children":[2]}},{{}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}}}]}}],
        "skins":[{{"joints":[1,2]{ibm}}}],
        "accessors":[
          {{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
          {{"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"}},
          {{"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"}},
          {{"bufferView":3,"componentType":5126,"count":{ibm_count},"type":"MAT4"}}],
        "bufferViews":[{{"buffer":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":12}},
          {{"buffer":0,"byteOffset":48,"byteLength":48}},{{"buffer":0,"byteOffset":96,"byteLength":{}}}],
        "buffers":[{{"byteLength":{},"uri":"data:application/octet-stream;base64,{uri}"}}]}}"#,
        (64 * ibm_count).max(1),
        bin.len()
    );
    let json = if ibm_count == 0 {
        json.replace(
            r#",
          {"bufferView":3,"componentType":5126,"count":0,"type":"MAT4"}"#,
            "",
        )
        .replace(r#",{"buffer":0,"byteOffset":96,"byteLength":1}"#, "")
    } else {
        json
    };
    let path = dir.join(format!("{name}.gltf"));
    std::fs::write(&path, json).unwrap();
    path
}

const JOINTS: [u8; 12] = [0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0];
const WEIGHTS: [f32; 12] = [0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];

#[test]
fn a_valid_generated_skin_loads_and_spawns_its_joints() {
    let dir = support::temp_dir("skin-ok");
    let file = skinned_triangle(&dir, "ok", JOINTS, WEIGHTS, 2, "");
    let scene = GltfScene::load(&file).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let (_, spawned) = app(&file);
    assert_eq!(spawned.deformed.len(), 1);
    // Without inverse bind matrices: identity.
    let file = skinned_triangle(&dir, "no-ibm", JOINTS, WEIGHTS, 0, "");
    let scene = GltfScene::load(&file).unwrap();
    assert!(!scene.skins()[0].has_inverse_bind_matrices);
}

#[test]
fn normalized_byte_weights_and_short_joints_deform_like_float_weights() {
    let dir = support::temp_dir("skin-types");
    let bytes: [u8; 12] = [128, 127, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0];
    let file = skinned_triangle(&dir, "float", JOINTS, bytes.map(|b| f32::from(b) / 255.0), 2, "");
    let text = std::fs::read_to_string(&file).unwrap();
    // The same influences as UNSIGNED_SHORT joints (8 bytes a vertex) and normalized UNSIGNED_BYTE weights
    // (4 bytes a vertex), appended to the buffer.
    let mut bin = Vec::new();
    for j in JOINTS {
        bin.extend(u16::from(j).to_le_bytes());
    }
    bin.extend(bytes);
    let original = {
        let uri = &text[text.find("base64,").unwrap() + 7..];
        base64::engine::general_purpose::STANDARD
            .decode(&uri[..uri.find('"').unwrap()])
            .unwrap()
    };
    let start = original.len();
    let mut all = original.clone();
    all.extend(&bin);
    let text = text
        .replace(
            &base64::engine::general_purpose::STANDARD.encode(&original),
            &base64::engine::general_purpose::STANDARD.encode(&all),
        )
        .replace(
            &format!(r#""byteLength":{start},"#),
            &format!(r#""byteLength":{},"#, all.len()),
        )
        .replace(
            r#"{"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"}"#,
            r#"{"bufferView":4,"componentType":5123,"count":3,"type":"VEC4"}"#,
        )
        .replace(
            r#"{"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"}"#,
            r#"{"bufferView":5,"componentType":5121,"normalized":true,"count":3,"type":"VEC4"}"#,
        );
    let text = text.replacen(
        r#"{"buffer":0,"byteOffset":96,"byteLength":128}]"#,
        &format!(
            r#"{{"buffer":0,"byteOffset":96,"byteLength":128}},{{"buffer":0,"byteOffset":{start},"byteLength":24}},{{"buffer":0,"byteOffset":{},"byteLength":12}}]"#,
            start + 24
        ),
        1,
    );
    let packed = dir.join("packed.gltf");
    std::fs::write(&packed, text).unwrap();
    let (mut a, sa) = app(&file);
    let (mut b, sb) = app(&packed);
    let scene = GltfScene::load(&packed).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    for (app, spawned) in [(&mut a, &sa), (&mut b, &sb)] {
        let joint = spawned.node(2).unwrap();
        app.world_mut()
            .get_mut::<glint_scene::Transform>(joint)
            .unwrap()
            .rotation = DQuat::from_rotation_z(0.7);
    }
    let (pa, pb) = (
        drawn_at(&mut a, sa.deformed[0], 0.0),
        drawn_at(&mut b, sb.deformed[0], 0.0),
    );
    for (x, y) in pa.iter().zip(&pb) {
        assert!((*x - *y).length() < 1e-6, "{x} vs {y}");
    }
    // Vertex 2 hangs on joint 1 (node 2) alone: turned 0.7 rad about z.
    assert!(
        (pa[2] - DQuat::from_rotation_z(0.7) * DVec3::Y).length() < 1e-6,
        "{}",
        pa[2]
    );
}

#[test]
fn joints_out_of_range_are_an_error_naming_the_accessor() {
    let dir = support::temp_dir("skin-oob");
    let mut joints = JOINTS;
    joints[4] = 7;
    let error = GltfScene::load(skinned_triangle(&dir, "oob", joints, WEIGHTS, 2, ""))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("JOINTS_0") && error.contains("accessors[1]") && error.contains("joint 7"),
        "{error}"
    );
}

#[test]
fn weights_not_summing_to_one_are_renormalised_with_a_warning_and_all_zero_refused() {
    let dir = support::temp_dir("skin-weights");
    let mut weights = WEIGHTS;
    weights[4] = 0.5;
    let scene = GltfScene::load(skinned_triangle(&dir, "half", JOINTS, weights, 2, "")).unwrap();
    let w = scene.warnings();
    assert!(
        w.iter().any(|w| w.kind == WarningKind::Repaired
            && w.message.contains("accessors[2]")
            && w.message.contains("renormalised")),
        "{w:?}"
    );
    weights[4] = 0.0;
    let error = GltfScene::load(skinned_triangle(&dir, "zero", JOINTS, weights, 2, ""))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("accessors[2]") && error.contains("vertex 1") && error.contains("every weight is 0"),
        "{error}"
    );
}

#[test]
fn an_inverse_bind_matrix_count_mismatch_is_an_error() {
    let dir = support::temp_dir("skin-ibm");
    let error = GltfScene::load(skinned_triangle(&dir, "ibm", JOINTS, WEIGHTS, 1, ""))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("skins[0].inverseBindMatrices (accessors[3])") && error.contains("1 matrices for 2 joints"),
        "{error}"
    );
}

#[test]
fn a_skin_whose_joints_are_not_in_the_scene_spawns_nothing() {
    let dir = support::temp_dir("skin-scene");
    // Node 1 (the joints' root) is left out of the scene.
    let file = skinned_triangle(&dir, "scene", JOINTS, WEIGHTS, 2, "");
    let text = std::fs::read_to_string(&file)
        .unwrap()
        .replace(r#""nodes":[0,1]"#, r#""nodes":[0]"#);
    std::fs::write(&file, text).unwrap();
    let scene = GltfScene::load(&file).unwrap();
    let mut world = bevy_ecs::world::World::new();
    let before = world.entities().len();
    let error = scene.spawn(&mut world, None).unwrap_err().to_string();
    assert!(
        error.contains("skins[0]") && error.contains("not in the scene"),
        "{error}"
    );
    assert_eq!(world.entities().len(), before, "nothing spawned");
    assert!(world.get_resource::<Meshes>().is_none(), "no mesh stored");
}

/// A .gltf of one triangle with `targets` morph targets, target 0's POSITION accessor holding `first_count`
/// elements.
fn morphed_triangle(dir: &Path, name: &str, targets: usize, first_count: usize) -> std::path::PathBuf {
    let mut bin = Vec::new();
    for f in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bin.extend(f.to_le_bytes());
    }
    for _ in 0..4 {
        for f in [0.0f32, 0.0, 1.0] {
            bin.extend(f.to_le_bytes());
        }
    }
    let uri = base64::engine::general_purpose::STANDARD.encode(&bin);
    let list: Vec<String> = (0..targets)
        .map(|k| format!(r#"{{"POSITION":{}}}"#, if k == 0 { 1 } else { 2 }))
        .collect();
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"targets":[{}]}}]}}],
        "accessors":[
          {{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
          {{"bufferView":1,"componentType":5126,"count":{first_count},"type":"VEC3"}},
          {{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}}],
        "bufferViews":[{{"buffer":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":48}}],
        "buffers":[{{"byteLength":{},"uri":"data:application/octet-stream;base64,{uri}"}}]}}"#,
        list.join(","),
        bin.len()
    );
    let path = dir.join(format!("{name}.gltf"));
    std::fs::write(&path, json).unwrap();
    path
}

#[test]
fn morph_target_caps_and_count_mismatches_are_errors_naming_the_accessor() {
    let dir = support::temp_dir("morph-bad");
    assert!(GltfScene::load(morphed_triangle(&dir, "ok", 2, 3)).is_ok());
    let error = GltfScene::load(morphed_triangle(&dir, "count", 2, 4))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("meshes[0].primitives[0].targets[0]")
            && error.contains("accessors[1]")
            && error.contains("4 elements"),
        "{error}"
    );
    let cap = glint_motion::deform::MAX_MORPH_TARGETS;
    let error = GltfScene::load(morphed_triangle(&dir, "cap", cap + 1, 3))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains(&format!("{} morph targets", cap + 1)) && error.contains(&cap.to_string()),
        "{error}"
    );
    assert!(GltfScene::load(morphed_triangle(&dir, "at-cap", cap, 3)).is_ok());
}

/// The point of the cube [−0.8, 0.8]³ on the ray through `p` and the cube's normal there (as
/// scripts/make_deform_assets.py makes morph_sphere.gltf's target 0).
fn cube_point(p: DVec3) -> (DVec3, DVec3) {
    let m = p.abs().max_element();
    let axis = (0..3).max_by(|&a, &b| p[a].abs().total_cmp(&p[b].abs())).unwrap();
    let mut n = DVec3::ZERO;
    n[axis] = p[axis].signum();
    (0.8 * p / m, n)
}

#[test]
fn morph_sphere_blends_by_its_cubic_weights_and_sparse_target_as_computed_by_hand() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/gltf/morph_sphere.gltf");
    let (mut app, spawned) = app(&file);
    let entity = spawned.deformed[0];
    // CUBICSPLINE keys at 0, 1, 2 s: (in, value, out) = ((0, 0), (0, 0), (1.5, 0)), ((0, 0), (1, 1), (0, 0)),
    // ((−1.5, 0), (0, 0), (0, 0)); between keys k and k+1, dt = 1 and glTF's Hermite basis.
    let weights = |t: f64| -> (f64, f64) {
        let (k, s) = if t < 1.0 { (0, t) } else { (1, t - 1.0) };
        let (s2, s3) = (s * s, s * s * s);
        let (h00, h10, h01, h11) = (
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            -2.0 * s3 + 3.0 * s2,
            s3 - s2,
        );
        let (v, a, b) = (
            [(0.0, 0.0), (1.0, 1.0), (0.0, 0.0)],
            [(0.0, 0.0), (0.0, 0.0), (-1.5, 0.0)],
            [(1.5, 0.0), (0.0, 0.0), (0.0, 0.0)],
        );
        let lane = |f: fn((f64, f64)) -> f64| h00 * f(v[k]) + h10 * f(b[k]) + h01 * f(v[k + 1]) + h11 * f(a[k + 1]);
        (lane(|x| x.0), lane(|x| x.1))
    };
    for t in [0.0, 0.5, 1.0, 1.25] {
        let (w0, w1) = weights(t);
        let handle = {
            app.world_mut().resource_mut::<SceneTime>().set_elapsed(t);
            app.update();
            *app.world().get::<MeshHandle>(entity).unwrap()
        };
        let meshes = app.world().resource::<Meshes>();
        let mesh = meshes.get(handle).unwrap();
        let (sectors, stacks) = (24, 12);
        for i in 0..=stacks {
            let phi = std::f64::consts::PI * i as f64 / stacks as f64;
            for j in 0..=sectors {
                let theta = std::f64::consts::TAU * j as f64 / sectors as f64;
                let p = DVec3::new(phi.sin() * theta.cos(), phi.cos(), -phi.sin() * theta.sin());
                let (q, m) = cube_point(p);
                let lift = if p.y > 0.8 {
                    DVec3::new(0.0, 0.3, 0.0)
                } else {
                    DVec3::ZERO
                };
                let expected = p + w0 * (q - p) + w1 * lift;
                let normal = (p + w0 * (m - p)).normalize();
                let v = i * (sectors + 1) + j;
                let (got, got_n) = (mesh.positions()[v].as_dvec3(), mesh.normals()[v].as_dvec3());
                assert!(
                    (got - expected).length() < 1e-5,
                    "t = {t}, vertex {v}: {got} vs {expected}"
                );
                assert!(
                    (got_n - normal).length() < 1e-5,
                    "t = {t}, vertex {v}: normal {got_n} vs {normal}"
                );
            }
        }
    }
}

#[test]
fn node_weights_override_the_mesh_weights() {
    let Some(file) = support::sample("SimpleMorph") else {
        return;
    };
    let dir = support::temp_dir("node-weights");
    let text = std::fs::read_to_string(&file).unwrap();
    let patched = dir.join("SimpleMorph.gltf");
    std::fs::write(
        &patched,
        text.replacen(r#""mesh":0"#, r#""mesh":0, "weights":[1.0, 0.25]"#, 1),
    )
    .unwrap();
    let scene = GltfScene::load(&patched).unwrap();
    assert_eq!(
        scene.nodes()[0].weights.as_deref(),
        Some(&[1.0, 0.25][..]),
        "the JSON was patched"
    );
    assert!(scene.inspect().contains("weights [1.0, 0.25]"));
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let options = SpawnOptions {
        animations: glint_gltf::AnimationChoice::None,
        ..SpawnOptions::default()
    };
    let spawned = scene.spawn_with(app.world_mut(), &options).unwrap();
    let node = spawned.node(0).unwrap();
    assert_eq!(
        app.world().get::<glint_motion::MorphWeights>(node).unwrap().0,
        [1.0, 0.25]
    );
    let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let (base, d0, d1) = (read(&json, 1), read(&json, 2), read(&json, 3));
    let drawn = drawn_at(&mut app, spawned.deformed[0], 0.0);
    for v in 0..3 {
        let at = |a: &[f64]| DVec3::from_slice(&a[3 * v..3 * v + 3]);
        let expected = at(&base) + at(&d0) + 0.25 * at(&d1);
        assert!(
            (drawn[v] - expected).length() < 1e-6,
            "vertex {v}: {} vs {expected}",
            drawn[v]
        );
    }
}

//! Malformed files, each an error that names the file and what is wrong: never a panic, never a hang, never a
//! huge allocation, and nothing already spawned is lost.

mod support;

use std::path::Path;

use bevy_ecs::world::World;
use glint_gltf::{GltfError, GltfScene, LoadOptions, Problem};
use support::build::{Json, f32_bytes, triangle};
use support::{temp_dir, write};

fn load_error(path: &Path) -> GltfError {
    match GltfScene::load(path) {
        Err(e) => {
            assert_eq!(e.path, path);
            assert!(e.to_string().contains(&path.display().to_string()), "{e}");
            e
        }
        Ok(_) => panic!("{} loaded", path.display()),
    }
}

#[test]
fn the_handmade_triangle_loads_as_text_and_as_glb() {
    let dir = temp_dir("good");
    for (name, bytes) in [
        ("t.gltf", Json::triangle().text().into_bytes()),
        ("t.glb", Json::triangle().glb()),
    ] {
        let scene = GltfScene::load(write(&dir, name, &bytes)).unwrap();
        let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
        assert_eq!(mesh.triangle_count(), 1, "{name}");
        assert!(scene.warnings().is_empty(), "{name}: {:?}", scene.warnings());
    }
}

#[test]
fn a_truncated_glb_is_an_error_at_every_cut() {
    let dir = temp_dir("truncated");
    let glb = Json::triangle().glb();
    for cut in [3, 8, 11, 12, 19, 20, glb.len() / 2, glb.len() - 1] {
        let e = load_error(&write(&dir, "cut.glb", &glb[..cut]));
        println!("cut at {cut}: {e}");
    }
}

#[test]
fn invalid_json_is_an_error_naming_the_position() {
    let dir = temp_dir("json");
    let e = load_error(&write(
        &dir,
        "bad.gltf",
        b"{\"asset\": {\"version\": \"2.0\"}, nodes: []}",
    ));
    assert!(matches!(e.problem, Problem::Json(_)), "{e}");
    assert!(e.to_string().contains("line 1"), "{e}");
}

#[test]
fn an_accessor_past_its_view_and_a_view_past_its_buffer_are_errors() {
    let dir = temp_dir("ranges");
    let mut j = Json::triangle();
    j.accessors[0] = j.accessors[0].replace(r#""count":3"#, r#""count":4"#);
    let e = load_error(&write(&dir, "accessor.gltf", j.text().as_bytes()));
    assert!(
        e.to_string().contains("accessors[0]") && e.to_string().contains("4 elements"),
        "{e}"
    );
    let mut j = Json::triangle();
    j.views[0] = r#"{"buffer":0,"byteOffset":4,"byteLength":36}"#.into();
    let e = load_error(&write(&dir, "view.gltf", j.text().as_bytes()));
    assert!(
        e.to_string().contains("bufferViews[0]") && e.to_string().contains("past the end"),
        "{e}"
    );
}

#[test]
fn an_index_beyond_the_vertex_count_is_an_error() {
    let dir = temp_dir("index");
    let mut j = Json::triangle();
    j.data.extend([0u16, 1, 9].iter().flat_map(|i| i.to_le_bytes()));
    j.views = vec![
        r#"{"buffer":0,"byteLength":36}"#.into(),
        r#"{"buffer":0,"byteOffset":36,"byteLength":6}"#.into(),
    ];
    j.accessors
        .push(r#"{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}"#.into());
    j.primitive = r#"{"attributes":{"POSITION":0},"indices":1}"#.into();
    let e = load_error(&write(&dir, "index.gltf", j.text().as_bytes()));
    assert!(
        e.to_string().contains("index 9") && e.to_string().contains("3 vertices"),
        "{e}"
    );
}

#[test]
fn nan_and_infinite_positions_are_errors() {
    let dir = temp_dir("nan");
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let mut p = triangle();
        p[4] = bad;
        let mut j = Json::triangle();
        j.data = f32_bytes(&p);
        let e = load_error(&write(&dir, "nan.gltf", j.text().as_bytes()));
        assert!(
            e.to_string().contains("POSITION") && e.to_string().contains("not finite"),
            "{bad}: {e}"
        );
    }
}

/// A sparse accessor without a buffer view is all zeros plus its substitutions: its count alone decides what
/// it allocates. Claiming 2·10⁹ elements must fail on the budget, not allocate 48 GB.
#[test]
fn an_absurd_element_count_fails_on_the_budget_without_allocating() {
    let dir = temp_dir("absurd");
    let mut j = Json::triangle();
    j.data.extend(0u32.to_le_bytes());
    j.data.extend(f32_bytes(&[1.0, 2.0, 3.0]));
    j.views.push(r#"{"buffer":0,"byteOffset":36,"byteLength":4}"#.into());
    j.views.push(r#"{"buffer":0,"byteOffset":40,"byteLength":12}"#.into());
    j.views[0] = r#"{"buffer":0,"byteLength":36}"#.into();
    j.accessors.push(
        r#"{"componentType":5126,"count":2000000000,"type":"VEC3","sparse":{"count":1,
        "indices":{"bufferView":1,"componentType":5125},"values":{"bufferView":2}}}"#
            .into(),
    );
    let e = load_error(&write(&dir, "absurd.gltf", j.text().as_bytes()));
    assert!(matches!(e.problem, Problem::Budget(_)), "{e}");
    // And a small budget is honoured for ordinary data too.
    let small = GltfScene::load_with(
        write(&dir, "ok.gltf", Json::triangle().text().as_bytes()),
        LoadOptions { memory_budget: 200 },
    );
    assert!(matches!(small.map_err(|e| e.problem), Err(Problem::Budget(_))));
}

#[test]
fn a_missing_external_buffer_is_an_error_naming_it() {
    let dir = temp_dir("missing");
    let mut j = Json::triangle();
    j.uri = Some("triangle.bin".into());
    let e = load_error(&write(&dir, "missing.gltf", j.text().as_bytes()));
    assert!(
        matches!(e.problem, Problem::Io { .. }) && e.to_string().contains("triangle.bin"),
        "{e}"
    );
    std::fs::write(dir.join("triangle.bin"), &j.data).unwrap();
    assert!(
        GltfScene::load(dir.join("missing.gltf")).is_ok(),
        "with the file beside it, it loads"
    );
}

#[test]
fn uris_escaping_the_folder_are_refused() {
    let dir = temp_dir("escape");
    std::fs::write(dir.join("secret.bin"), f32_bytes(&triangle())).unwrap();
    let inner = dir.join("model");
    std::fs::create_dir_all(&inner).unwrap();
    for uri in [
        "../secret.bin",
        "%2E%2E/secret.bin",
        "/etc/passwd",
        "file:///etc/passwd",
        "http://example.com/a.bin",
    ] {
        let mut j = Json::triangle();
        j.uri = Some(uri.into());
        let e = load_error(&write(&inner, "escape.gltf", j.text().as_bytes()));
        assert!(matches!(e.problem, Problem::Uri { buffer: 0, .. }), "{uri}: {e}");
    }
}

#[test]
fn an_unsupported_required_extension_is_an_error_naming_it() {
    let dir = temp_dir("extension");
    let mut j = Json::triangle();
    j.extra =
        r#""extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"]"#.into();
    let e = load_error(&write(&dir, "draco.gltf", j.text().as_bytes()));
    assert_eq!(
        e.problem,
        Problem::UnsupportedExtension("KHR_draco_mesh_compression".into())
    );
    let mut j = Json::triangle();
    j.extra = r#""extensionsUsed":["KHR_lights_punctual"],"extensionsRequired":["KHR_lights_punctual"]"#.into();
    assert!(GltfScene::load(write(&dir, "lights.gltf", j.text().as_bytes())).is_ok());
}

#[test]
fn a_failed_load_or_spawn_leaves_what_was_spawned_before() {
    let dir = temp_dir("keep");
    let good = GltfScene::load(write(&dir, "good.gltf", Json::triangle().text().as_bytes())).unwrap();
    let mut world = World::new();
    let spawned = good.spawn(&mut world, None).unwrap();
    let before = world.entities().len();
    assert_eq!(spawned.drawables.len(), 1);
    assert!(GltfScene::load(write(&dir, "bad.gltf", b"{")).is_err());
    let e = good.spawn(&mut world, Some(3)).unwrap_err();
    assert_eq!(e.problem, Problem::NoSuchScene { index: 3, count: 1 });
    assert_eq!(world.entities().len(), before, "nothing spawned, nothing lost");
    for entity in spawned.drawables {
        assert!(world.get_entity(entity).is_ok());
    }
}

#[test]
fn bytes_in_memory_load_like_the_file_they_came_from() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/gltf-samples/Box/Box.gltf");
    let Ok(bytes) = std::fs::read(&dir) else {
        println!("skipped: {} is absent", dir.display());
        return;
    };
    let from_file = glint_gltf::GltfScene::load(&dir).unwrap();
    let from_bytes = glint_gltf::GltfScene::from_bytes(bytes, &dir, Default::default()).unwrap();
    assert_eq!(from_file.counts(), from_bytes.counts());
    let error =
        glint_gltf::GltfScene::from_bytes(b"glTF\x02\x00\x00\x00\xff\xff".to_vec(), "mem.glb", Default::default());
    assert!(error.unwrap_err().to_string().contains("mem.glb"));
}

//! Reading the first mesh of a glTF file (scene files' `Gltf(path: …)` meshes): the public samples in
//! ../shared/gltf-samples (skipped with a printed reason where that folder is absent) and malformed files made here.

use std::path::{Path, PathBuf};

use glam::Vec3;
use glint_gltf::read_first_mesh;
use glint_scene::MeshError;

mod support;

use support::samples;

#[test]
fn box_sample_has_24_vertices_12_triangles_and_unit_normals() {
    let Some(dir) = samples() else { return };
    let mesh = read_first_mesh(&dir.join("Box/Box.gltf")).unwrap();
    assert_eq!(mesh.positions().len(), 24);
    assert_eq!(mesh.triangle_count(), 12);
    assert!(mesh.normals().iter().all(|n| (n.length() - 1.0).abs() < 1e-6));
}

#[test]
fn samples_without_normals_get_flat_normals_with_or_without_indices() {
    let Some(dir) = samples() else { return };
    for file in [
        "Triangle/Triangle.gltf",
        "TriangleWithoutIndices/TriangleWithoutIndices.gltf",
    ] {
        let mesh = read_first_mesh(&dir.join(file)).unwrap();
        assert_eq!(mesh.triangle_count(), 1, "{file}");
        assert!(
            mesh.normals().iter().all(|n| *n == Vec3::Z),
            "{file}: {:?}",
            mesh.normals()
        );
    }
}

#[test]
fn every_sample_loads_or_gives_an_error_naming_the_file() {
    let Some(dir) = samples() else { return };
    let mut tally = (0, 0);
    for entry in std::fs::read_dir(&dir).unwrap().flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        let file = entry.path().join(format!("{name}.gltf"));
        if !file.exists() {
            continue;
        }
        match read_first_mesh(&file) {
            Ok(mesh) => {
                tally.0 += 1;
                assert!(mesh.triangle_count() > 0, "{name}");
            }
            Err(e) => {
                tally.1 += 1;
                assert!(e.to_string().contains(&format!("{name}.gltf")), "{e}");
                println!("{name}: {e}");
            }
        }
    }
    println!("{} samples read, {} refused with an error", tally.0, tally.1);
    assert!(tally.0 >= 8);
}

/// A file made by [`write`], in a temporary folder of its own that is removed, with the file, when this drops; it
/// derefs to the file's path.
struct Written {
    _dir: tempfile::TempDir,
    path: PathBuf,
}

impl std::ops::Deref for Written {
    type Target = Path;

    fn deref(&self) -> &Path {
        &self.path
    }
}

/// Writes `bytes` to `name` in a fresh temporary folder `glint-gltf-first-mesh-…`, removed when the returned
/// file drops.
fn write(name: &str, bytes: &[u8]) -> Written {
    let dir = tempfile::Builder::new()
        .prefix("glint-gltf-first-mesh-")
        .tempdir()
        .unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    Written { _dir: dir, path }
}

fn reason(path: &Path) -> String {
    match read_first_mesh(path) {
        Err(MeshError::File { path: p, reason }) => {
            assert_eq!(p, path);
            reason
        }
        other => panic!("expected a file error, got {other:?}"),
    }
}

/// A one-triangle glTF whose buffer is `data` (base64 in a data URI) and whose accessors are given.
fn gltf_json(data: &[u8], byte_length: usize, accessors: &str, indices: bool) -> String {
    use base64::Engine;
    let b64 = base64::engine::general_purpose::STANDARD.encode(data);
    let idx = if indices { r#","indices":1"# } else { "" };
    format!(
        r#"{{"asset":{{"version":"2.0"}},"buffers":[{{"byteLength":{byte_length},"uri":"data:application/octet-stream;base64,{b64}"}}],
        "bufferViews":[{{"buffer":0,"byteLength":{byte_length}}}],"accessors":[{accessors}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}}{idx}}}]}}]}}"#
    )
}

fn triangle_bytes() -> Vec<u8> {
    [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|f| f.to_le_bytes())
        .collect()
}

const POSITIONS: &str = r#"{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]}"#;

#[test]
fn a_well_formed_handmade_file_loads() {
    let path = write("ok.gltf", gltf_json(&triangle_bytes(), 36, POSITIONS, false).as_bytes());
    assert_eq!(read_first_mesh(&path).unwrap().triangle_count(), 1);
}

#[test]
fn an_accessor_past_its_view_is_an_error() {
    let accessor = POSITIONS.replace(r#""count":3"#, r#""count":4000000000"#);
    let path = write(
        "overrun.gltf",
        gltf_json(&triangle_bytes(), 36, &accessor, false).as_bytes(),
    );
    let r = reason(&path);
    assert!(r.contains("accessors[0]") && r.contains("4000000000 elements"), "{r}");
}

#[test]
fn an_index_beyond_the_vertices_is_an_error() {
    let mut data = triangle_bytes();
    data.extend([0u16, 1, 7].iter().flat_map(|i| i.to_le_bytes()));
    let mut json = gltf_json(
        &data,
        42,
        &format!("{POSITIONS},{{\"bufferView\":1,\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}}"),
        true,
    );
    json = json.replace(
        r#""bufferViews":[{"buffer":0,"byteLength":42}]"#,
        r#""bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}]"#,
    );
    let r = reason(&write("index.gltf", json.as_bytes()));
    assert!(r.contains("index 7"), "{r}");
}

#[test]
fn nan_positions_are_an_error() {
    let mut data = triangle_bytes();
    data[4..8].copy_from_slice(&f32::NAN.to_le_bytes());
    let r = reason(&write("nan.gltf", gltf_json(&data, 36, POSITIONS, false).as_bytes()));
    assert!(r.contains("not finite"), "{r}");
}

#[test]
fn invalid_json_truncated_glb_and_lying_glb_header_are_errors() {
    assert!(reason(&write("bad.gltf", b"{ not json")).contains("JSON"));
    let mut glb = b"glTF".to_vec();
    glb.extend(2u32.to_le_bytes());
    assert!(reason(&write("short.glb", &glb)).contains("truncated"));
    glb.extend(u32::MAX.to_le_bytes()); // claims 4 GiB
    assert!(reason(&write("liar.glb", &glb)).contains("claims"));
}

#[test]
fn buffer_uris_outside_the_asset_folder_are_refused() {
    for uri in ["../secret.bin", "/etc/passwd", "file:///etc/passwd"] {
        let json = gltf_json(&triangle_bytes(), 36, POSITIONS, false);
        let start = json.find("data:").unwrap();
        let end = json[start..].find('"').unwrap() + start;
        let json = format!("{}{uri}{}", &json[..start], &json[end..]);
        let r = reason(&write("escape.gltf", json.as_bytes()));
        assert!(r.contains("buffer 0"), "{uri}: {r}");
    }
}

//! TEXCOORD_0 and COLOR_0: every allowed component type read (float, normalized u8 and u16), VEC3 colours given
//! alpha 1, float colours outside [0, 1] clamped with a warning, and bad counts, types and values refused with an
//! error naming the accessor. The handmade triangle has no NORMAL, so all of it goes through the flat-normal path.

mod support;

use glam::{Vec2, Vec4};
use glint_gltf::{GltfScene, WarningKind};
use support::build::{Json, f32_bytes};
use support::{temp_dir, write};

/// The triangle with `attributes` (name, accessor JSON without `bufferView`, bytes) added.
fn triangle_with(attributes: &[(&str, &str, Vec<u8>)]) -> Json {
    let mut json = Json::triangle();
    let mut names = vec![r#""POSITION":0"#.to_string()];
    for (name, accessor, bytes) in attributes {
        let view = json.add_view(bytes);
        json.accessors.push(format!(r#"{{"bufferView":{view},{accessor}}}"#));
        names.push(format!(r#""{name}":{}"#, json.accessors.len() - 1));
    }
    json.primitive = format!(r#"{{"attributes":{{{}}}}}"#, names.join(","));
    json
}

fn load(name: &str, json: &Json) -> Result<GltfScene, glint_gltf::GltfError> {
    GltfScene::load(write(&temp_dir(name), "t.gltf", json.text().as_bytes()))
}

fn u16_bytes(values: &[u16]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

#[test]
fn normalized_u16_texture_coordinates_and_u8_colours_are_read_into_the_unit_range() {
    let json = triangle_with(&[
        (
            "TEXCOORD_0",
            r#""componentType":5123,"normalized":true,"count":3,"type":"VEC2""#,
            u16_bytes(&[0, 65535, 65535, 0, 32768, 16384]),
        ),
        (
            "COLOR_0",
            r#""componentType":5121,"normalized":true,"count":3,"type":"VEC4""#,
            vec![255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0],
        ),
    ]);
    for (name, scene) in [
        ("gltf", load("uv-u16", &json).unwrap()),
        (
            "glb",
            GltfScene::load(write(&temp_dir("uv-u16-glb"), "t.glb", &json.glb())).unwrap(),
        ),
    ] {
        assert!(scene.warnings().is_empty(), "{name}: {:?}", scene.warnings());
        let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
        let uvs = mesh.texture_coordinates().unwrap();
        assert_eq!(uvs[0], Vec2::new(0.0, 1.0), "{name}");
        assert_eq!(uvs[1], Vec2::new(1.0, 0.0), "{name}");
        assert_eq!(uvs[2], Vec2::new(32768.0 / 65535.0, 16384.0 / 65535.0), "{name}");
        let colours = mesh.colours().unwrap();
        assert_eq!(colours[0], Vec4::new(1.0, 0.0, 0.0, 1.0), "{name}");
        assert_eq!(colours[1], Vec4::new(0.0, 1.0, 0.0, 128.0 / 255.0), "{name}");
        assert_eq!(colours[2], Vec4::new(0.0, 0.0, 1.0, 0.0), "{name}");
        assert!(scene.inspect().contains("TEXCOORD_0, COLOR_0"), "{}", scene.inspect());
    }
}

#[test]
fn normalized_u8_texture_coordinates_and_u16_and_float_colours_are_read() {
    let json = triangle_with(&[
        (
            "TEXCOORD_0",
            r#""componentType":5121,"normalized":true,"count":3,"type":"VEC2""#,
            vec![0, 255, 51, 102, 255, 0],
        ),
        (
            "COLOR_0",
            r#""componentType":5123,"normalized":true,"count":3,"type":"VEC3""#,
            u16_bytes(&[65535, 0, 0, 0, 65535, 0, 0, 0, 65535]),
        ),
    ]);
    let scene = load("uv-u8", &json).unwrap();
    let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
    assert_eq!(mesh.texture_coordinates().unwrap()[1], Vec2::new(0.2, 0.4));
    assert_eq!(
        mesh.colours().unwrap()[1],
        Vec4::new(0.0, 1.0, 0.0, 1.0),
        "VEC3 gets alpha 1"
    );
    let float = triangle_with(&[
        (
            "TEXCOORD_0",
            r#""componentType":5126,"count":3,"type":"VEC2""#,
            f32_bytes(&[-1.0, 0.0, 2.5, 0.0, 0.0, 3.0]),
        ),
        (
            "COLOR_0",
            r#""componentType":5126,"count":3,"type":"VEC4""#,
            f32_bytes(&[0.25, 0.5, 0.75, 0.5, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]),
        ),
    ]);
    let scene = load("uv-float", &float).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
    assert_eq!(
        mesh.texture_coordinates().unwrap()[1],
        Vec2::new(2.5, 0.0),
        "UVs outside [0, 1] are kept: the sampler wraps them"
    );
    assert_eq!(mesh.colours().unwrap()[0], Vec4::new(0.25, 0.5, 0.75, 0.5));
}

#[test]
fn float_colours_outside_the_unit_range_are_clamped_with_a_warning() {
    let json = triangle_with(&[(
        "COLOR_0",
        r#""componentType":5126,"count":3,"type":"VEC3""#,
        f32_bytes(&[1.5, 0.5, -0.25, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0]),
    )]);
    let scene = load("clamp", &json).unwrap();
    let repaired: Vec<_> = scene
        .warnings()
        .iter()
        .filter(|w| w.kind == WarningKind::Repaired)
        .collect();
    assert_eq!(repaired.len(), 1, "{:?}", scene.warnings());
    assert_eq!(repaired[0].at, "meshes[0].primitives[0]");
    assert!(
        repaired[0].message.contains("accessors[1]") && repaired[0].message.contains("2 components"),
        "{}",
        repaired[0]
    );
    let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
    assert_eq!(mesh.colours().unwrap()[0], Vec4::new(1.0, 0.5, 0.0, 1.0));
}

#[test]
fn bad_counts_types_and_values_are_errors_naming_the_accessor() {
    let cases = [
        (
            "count",
            r#""componentType":5126,"count":2,"type":"VEC2""#,
            f32_bytes(&[0.0; 4]),
            "TEXCOORD_0",
            "has 2 elements but POSITION has 3",
        ),
        (
            "nan",
            r#""componentType":5126,"count":3,"type":"VEC2""#,
            f32_bytes(&[0.0, 0.0, f32::NAN, 0.0, 0.0, 0.0]),
            "TEXCOORD_0",
            "element 1 is not finite",
        ),
        (
            "unnormalized",
            r#""componentType":5121,"count":3,"type":"VEC2""#,
            vec![0; 6],
            "TEXCOORD_0",
            "must be VEC2 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT",
        ),
        (
            "vec3-uv",
            r#""componentType":5126,"count":3,"type":"VEC3""#,
            f32_bytes(&[0.0; 9]),
            "TEXCOORD_0",
            "must be VEC2",
        ),
        (
            "vec2-colour",
            r#""componentType":5126,"count":3,"type":"VEC2""#,
            f32_bytes(&[0.0; 6]),
            "COLOR_0",
            "must be VEC3 or VEC4",
        ),
        (
            "inf-colour",
            r#""componentType":5126,"count":3,"type":"VEC3""#,
            f32_bytes(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, f32::INFINITY, 0.0, 0.0]),
            "COLOR_0",
            "element 2 is not finite",
        ),
    ];
    for (name, accessor, bytes, attribute, reason) in cases {
        let e = load(name, &triangle_with(&[(attribute, accessor, bytes)]))
            .err()
            .unwrap_or_else(|| panic!("{name} loaded"));
        let text = e.to_string();
        assert!(text.contains("accessors[1]") && text.contains(reason), "{name}: {text}");
    }
}

#[test]
fn texcoord_1_and_color_1_are_not_read() {
    let json = triangle_with(&[
        (
            "TEXCOORD_1",
            r#""componentType":5126,"count":3,"type":"VEC2""#,
            f32_bytes(&[0.0; 6]),
        ),
        (
            "COLOR_1",
            r#""componentType":5126,"count":3,"type":"VEC4""#,
            f32_bytes(&[0.0; 12]),
        ),
    ]);
    let scene = load("texcoord1", &json).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
    assert!(mesh.texture_coordinates().is_none() && mesh.colours().is_none());
}

#[test]
fn box_vertex_colors_keeps_its_colours() {
    let Some(file) = support::sample("BoxVertexColors") else {
        return;
    };
    let scene = GltfScene::load(file).unwrap();
    let (mesh, _) = scene.mesh_primitives(0).next().unwrap();
    let colours = mesh.colours().expect("COLOR_0 is read");
    assert_eq!(colours.len(), mesh.positions().len());
    assert!(colours.iter().all(|c| c.w == 1.0));
    assert!(colours.iter().any(|c| c.truncate() != colours[0].truncate()));
}

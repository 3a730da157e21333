//! Base-colour textures: the project's textured quad decoded to the right texels and spawned with its sampler;
//! images embedded in a GLB; an image shared by two textures decoded once; and every way an image or texture
//! reference can fail — a missing file, undecodable bytes, a header claiming 100000×100000 texels, an unknown
//! media type, texCoord 1, an index out of range — a warning naming it, the material drawn untextured, the file
//! used.

mod support;

use std::io::Cursor;
use std::path::{Path, PathBuf};
use std::time::Instant;

use base64::Engine;
use bevy_ecs::world::World;
use glam::DVec4;
use glint_gltf::{GltfScene, LoadOptions, WarningKind};
use glint_scene::{AlphaMode, BaseColourTexture, Filter, Material, MeshHandle, Meshes, Sampler, Textures, Wrap};
use support::build::{Json, f32_bytes};
use support::{temp_dir, write};

fn asset() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/gltf/textured_quad.gltf")
}

/// A PNG of `width`×`height` RGBA8 texels.
fn png(width: u32, height: u32, rgba: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    image::RgbaImage::from_raw(width, height, rgba.to_vec())
        .unwrap()
        .write_to(&mut Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

fn data_uri(mime: &str, bytes: &[u8]) -> String {
    format!(
        "data:{mime};base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    )
}

/// The handmade triangle with TEXCOORD_0 (unless `uvs` is false), material 0 and the given top-level
/// `materials`, `textures`, `samplers` and `images` JSON (and anything else).
fn textured_triangle(uvs: bool, extra: &str) -> Json {
    let mut json = Json::triangle();
    let mut attributes = r#""POSITION":0"#.to_string();
    if uvs {
        let offset = json.data.len();
        json.data.extend(f32_bytes(&[0.0, 1.0, 1.0, 1.0, 0.0, 0.0]));
        json.views
            .push(format!(r#"{{"buffer":0,"byteOffset":{offset},"byteLength":24}}"#));
        json.accessors
            .push(r#"{"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}"#.into());
        attributes.push_str(r#","TEXCOORD_0":1"#);
    }
    json.primitive = format!(r#"{{"attributes":{{{attributes}}},"material":0}}"#);
    json.extra = extra.to_string();
    json
}

/// One material whose base colour uses texture 0 (with `info` inside its `baseColorTexture`), texture 0 over
/// image 0 given by `image`.
fn one_texture(info: &str, image: &str) -> String {
    format!(
        r#""materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0{info}}}}}}}],
        "textures":[{{"source":0}}],"images":[{image}]"#
    )
}

fn load(name: &str, json: &Json) -> GltfScene {
    GltfScene::load(write(&temp_dir(name), "t.gltf", json.text().as_bytes())).unwrap_or_else(|e| panic!("{e}"))
}

/// Asserts that `scene` has exactly one warning at `at` containing `words`, and that its material is untextured
/// and spawns without a `BaseColourTexture`.
fn assert_untextured(scene: &GltfScene, at: &str, words: &str) {
    let hits: Vec<_> = scene.warnings().iter().filter(|w| w.at == at).collect();
    assert_eq!(hits.len(), 1, "{at}: {:?}", scene.warnings());
    assert!(hits[0].message.contains(words), "{}", hits[0]);
    assert_eq!(scene.materials()[0].base_colour_texture, None);
    let mut world = World::new();
    let spawned = scene.spawn(&mut world, None).unwrap();
    assert_eq!(spawned.drawables.len(), 1, "the primitive is still drawn");
    assert!(spawned.textured.is_empty());
    assert_eq!(world.query::<&BaseColourTexture>().iter(&world).count(), 0);
}

#[test]
fn the_textured_quad_decodes_its_checkerboard_and_spawns_it_with_its_sampler() {
    let scene = GltfScene::load(asset()).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let (texels, sampler) = scene.texture(0).expect("texture 0 is decoded");
    assert_eq!((texels.width(), texels.height()), (4, 4));
    let red = DVec4::new(1.0, 0.0, 0.0, 1.0);
    for (x, y, expected) in [
        (0, 0, red),
        (1, 0, DVec4::ONE),
        (0, 1, DVec4::ONE),
        (3, 3, red),
        (2, 1, DVec4::ONE),
    ] {
        assert_eq!(texels.texel(x, y), expected, "texel ({x}, {y})");
    }
    assert_eq!(&texels.rgba8()[..8], &[255, 0, 0, 255, 255, 255, 255, 255]);
    assert_eq!(
        sampler,
        Sampler::single_level(Wrap::ClampToEdge, Wrap::ClampToEdge, Filter::Nearest)
    );
    assert_eq!(scene.counts().images_decoded, 1);
    assert_eq!(scene.materials()[0].base_colour_texture, Some(0));
    assert_eq!(scene.materials()[1].base_colour_texture, None);

    let mut world = World::new();
    let spawned = scene.spawn(&mut world, None).unwrap();
    assert_eq!((spawned.drawables.len(), spawned.textured.len()), (2, 1));
    assert_eq!(spawned.textures_added, 1);
    assert_eq!(world.resource::<Textures>().len(), 1);
    let quad = spawned.textured[0];
    let component = *world.get::<BaseColourTexture>(quad).unwrap();
    assert_eq!(component.sampler, sampler);
    assert_eq!(world.resource::<Textures>().get(component.texture), Some(texels));
    let handle = *world.get::<MeshHandle>(quad).unwrap();
    let meshes = world.resource::<Meshes>();
    let mesh = meshes.get(handle).unwrap();
    assert!(mesh.texture_coordinates().is_some() && mesh.colours().is_some());
    // The triangle: vertex colours only, no NORMAL: flat normals, colours kept, no texture.
    let triangle = spawned.drawables.iter().find(|&&e| e != quad).unwrap();
    assert!(world.get::<BaseColourTexture>(*triangle).is_none());
    let mesh = meshes.get(*world.get::<MeshHandle>(*triangle).unwrap()).unwrap();
    assert_eq!(mesh.colours().unwrap()[0], glam::Vec4::new(1.0, 0.0, 0.0, 1.0));
    assert!(mesh.texture_coordinates().is_none());
    assert_eq!(world.get::<Material>(quad).unwrap().alpha_mode(), AlphaMode::Auto);
    // Spawning again into the same world adds the texture again, once.
    let again = scene.spawn(&mut world, None).unwrap();
    assert_eq!(again.textures_added, 1);
    assert_eq!(world.resource::<Textures>().len(), 2);

    let text = scene.inspect();
    for line in [
        "4×4 texels",
        "base-colour texture 0",
        "TEXCOORD_0, COLOR_0",
        "wrap ClampToEdge/ClampToEdge, filters Nearest/Nearest, no mipmaps",
    ] {
        assert!(text.contains(line), "{line}: {text}");
    }
}

#[test]
fn an_image_shared_by_two_textures_is_decoded_and_stored_once() {
    let image = data_uri("image/png", &png(1, 1, &[0, 128, 255, 255]));
    let mut json = textured_triangle(true, "");
    json.primitive = format!(
        "{},{}",
        json.primitive,
        json.primitive.replace(r#""material":0"#, r#""material":1"#)
    );
    json.extra = format!(
        r#""materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}},
        {{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":1}}}}}}],
        "textures":[{{"source":0}},{{"source":0,"sampler":0}}],
        "samplers":[{{"magFilter":9728,"wrapS":33648}}],"images":[{{"uri":"{image}"}}]"#
    );
    let scene = load("shared", &json);
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let mut world = World::new();
    let spawned = scene.spawn(&mut world, None).unwrap();
    assert_eq!((spawned.textured.len(), spawned.textures_added), (2, 1));
    let components: Vec<BaseColourTexture> = spawned
        .textured
        .iter()
        .map(|&e| *world.get::<BaseColourTexture>(e).unwrap())
        .collect();
    assert_eq!(components[0].texture, components[1].texture);
    assert_eq!(components[0].sampler, Sampler::default(), "no sampler: glTF's default");
    assert_eq!(
        components[1].sampler,
        Sampler {
            wrap_u: Wrap::MirroredRepeat,
            wrap_v: Wrap::Repeat,
            mag_filter: Filter::Nearest,
            ..Sampler::default()
        }
    );
}

#[test]
fn a_glb_embedded_image_is_read_from_its_buffer_view() {
    let mut json = textured_triangle(true, "");
    let bytes = png(2, 1, &[10, 20, 30, 255, 40, 50, 60, 70]);
    assert_eq!(json.add_view(&bytes), 2);
    json.extra = one_texture("", r#"{"bufferView":2,"mimeType":"image/png"}"#);
    let scene = GltfScene::load(write(&temp_dir("glb-image"), "t.glb", &json.glb())).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let (texels, _) = scene.texture(0).unwrap();
    assert_eq!(texels.rgba8(), [10, 20, 30, 255, 40, 50, 60, 70]);
    assert_eq!(
        scene.images()[0].source,
        glint_gltf::ImageSource::BufferView { view: 2 }
    );
}

#[test]
fn a_missing_image_file_is_a_warning_and_the_material_is_untextured() {
    let scene = load(
        "missing",
        &textured_triangle(true, &one_texture("", r#"{"uri":"nowhere.png"}"#)),
    );
    assert_untextured(&scene, "images[0]", "nowhere.png");
    assert!(scene.inspect().contains("not usable"), "{}", scene.inspect());
    // An image outside the folder is refused the same way, as a warning.
    let scene = load(
        "outside",
        &textured_triangle(true, &one_texture("", r#"{"uri":"../x.png"}"#)),
    );
    assert_untextured(&scene, "images[0]", "leaves the asset's folder");
}

#[test]
fn an_image_file_beside_the_model_is_read() {
    let dir = temp_dir("beside");
    write(&dir, "red dot.png", &png(1, 1, &[255, 0, 0, 255]));
    let json = textured_triangle(true, &one_texture("", r#"{"uri":"red%20dot.png"}"#));
    let scene = GltfScene::load(write(&dir, "t.gltf", json.text().as_bytes())).unwrap();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    assert_eq!(scene.texture(0).unwrap().0.rgba8(), [255, 0, 0, 255]);
}

#[test]
fn undecodable_and_unknown_images_are_warnings() {
    let mut broken = png(2, 2, &[7; 16]);
    broken.truncate(broken.len() - 20);
    for (name, image, words) in [
        ("truncated", data_uri("image/png", &broken), "cannot decode"),
        (
            "garbage",
            data_uri("image/png", b"not an image at all"),
            "neither PNG nor JPEG",
        ),
        (
            "gif",
            data_uri("image/gif", b"GIF89a...."),
            "\"image/gif\" is not image/png or image/jpeg",
        ),
        ("bad-base64", "data:image/png;base64,`".to_string(), "base64"),
    ] {
        let scene = load(
            name,
            &textured_triangle(true, &one_texture("", &format!(r#"{{"uri":"{image}"}}"#))),
        );
        assert_untextured(&scene, "images[0]", words);
    }
}

#[test]
fn a_png_header_claiming_100000_by_100000_texels_is_a_warning_without_allocating() {
    // A signature, an IHDR claiming 100000×100000 RGBA8 (40 GB decoded), an empty IDAT and IEND.
    let mut header = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = 100_000u32.to_be_bytes().to_vec();
    ihdr.extend(100_000u32.to_be_bytes());
    ihdr.extend([8, 6, 0, 0, 0]);
    for (kind, data) in [(&b"IHDR"[..], ihdr), (b"IDAT", vec![]), (b"IEND", vec![])] {
        header.extend((data.len() as u32).to_be_bytes());
        let chunk = [kind, &data].concat();
        header.extend(&chunk);
        header.extend(crc32(&chunk).to_be_bytes());
    }
    let json = textured_triangle(
        true,
        &one_texture("", &format!(r#"{{"uri":"{}"}}"#, data_uri("image/png", &header))),
    );
    let start = Instant::now();
    // A budget of 64 MiB: the decoded image would need 40 GB.
    let dir = temp_dir("huge");
    let path = write(&dir, "t.gltf", json.text().as_bytes());
    let scene = GltfScene::load_with(
        &path,
        LoadOptions {
            memory_budget: 64 << 20,
        },
    )
    .unwrap();
    assert!(start.elapsed().as_secs_f64() < 2.0, "{:?}", start.elapsed());
    assert_untextured(&scene, "images[0]", "8192");
    let w = scene.warnings().iter().find(|w| w.at == "images[0]").unwrap();
    assert_eq!(w.kind, WarningKind::Unsupported);
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

#[test]
fn an_image_over_the_memory_budget_is_a_warning_not_an_error() {
    let image = data_uri("image/png", &png(64, 64, &[200; 64 * 64 * 4]));
    let json = textured_triangle(true, &one_texture("", &format!(r#"{{"uri":"{image}"}}"#)));
    let dir = temp_dir("budget");
    let path = write(&dir, "t.gltf", json.text().as_bytes());
    // Enough for the file and its triangle, not for 64×64×4 decoded bytes.
    let budget = 3 * json.text().len() as u64 + 8192;
    let scene = GltfScene::load_with(&path, LoadOptions { memory_budget: budget }).unwrap();
    assert_untextured(&scene, "images[0]", "budget");
}

#[test]
fn texcoord_1_and_bad_texture_indices_are_warnings() {
    let image = format!(r#"{{"uri":"{}"}}"#, data_uri("image/png", &png(1, 1, &[1, 2, 3, 4])));
    let scene = load(
        "texcoord1",
        &textured_triangle(true, &one_texture(r#","texCoord":1"#, &image)),
    );
    assert_untextured(
        &scene,
        "materials[0].pbrMetallicRoughness.baseColorTexture",
        "texCoord 1",
    );
    assert!(!scene.images()[0].used, "an image only texCoord 1 uses is not decoded");

    let bad_index = r#""materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":5}}}]"#;
    let scene = load("bad-index", &textured_triangle(true, bad_index));
    assert_untextured(
        &scene,
        "materials[0].pbrMetallicRoughness.baseColorTexture",
        "texture 5 does not exist",
    );

    let bad_source = r#""materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
        "textures":[{"source":3}]"#;
    let scene = load("bad-source", &textured_triangle(true, bad_source));
    assert_untextured(&scene, "textures[0]", "source 3 does not exist");

    let bad_sampler = one_texture("", &image).replace(r#"{"source":0}"#, r#"{"source":0,"sampler":2}"#);
    let scene = load("bad-sampler", &textured_triangle(true, &bad_sampler));
    assert!(
        scene.warnings().iter().any(|w| w.at == "textures[0].sampler"),
        "{:?}",
        scene.warnings()
    );
    assert_eq!(scene.texture(0).unwrap().1, Sampler::default());
}

#[test]
fn a_textured_material_on_a_primitive_without_texcoord_0_is_drawn_untextured_with_a_warning() {
    let image = format!(r#"{{"uri":"{}"}}"#, data_uri("image/png", &png(1, 1, &[1, 2, 3, 4])));
    let scene = load("no-uvs", &textured_triangle(false, &one_texture("", &image)));
    let w: Vec<_> = scene.warnings().iter().map(ToString::to_string).collect();
    assert_eq!(
        w,
        [
            "meshes[0].primitives[0]: material 0 has a base-colour texture but the primitive has no TEXCOORD_0: drawn without the texture"
        ]
    );
    let mut world = World::new();
    let spawned = scene.spawn(&mut world, None).unwrap();
    assert!(spawned.textured.is_empty() && spawned.drawables.len() == 1);
}

#[test]
fn texture_transform_and_unused_images_are_reported() {
    let image = format!(r#"{{"uri":"{}"}}"#, data_uri("image/png", &png(1, 1, &[1, 2, 3, 4])));
    let extra = format!(
        r#"{},"extensionsUsed":["KHR_texture_transform"]"#,
        one_texture("", &format!("{image},{image}"))
    );
    let scene = load("transform", &textured_triangle(true, &extra));
    let w: Vec<_> = scene.warnings().iter().map(ToString::to_string).collect();
    assert!(
        w.iter()
            .any(|w| w.contains("KHR_texture_transform") && w.contains("without their offset")),
        "{w:?}"
    );
    assert!(w.iter().any(|w| w.starts_with("images: images [1]")), "{w:?}");
    assert!(scene.images()[0].texture.is_some() && scene.images()[1].texture.is_none());
}

#[test]
fn alpha_modes_and_unlit_map_to_the_material() {
    let extra = r#""extensionsUsed":["KHR_materials_unlit"],"materials":[
        {"alphaMode":"MASK","alphaCutoff":0.3,"pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.6]}},
        {"alphaMode":"MASK","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.4]}},
        {"alphaMode":"BLEND","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,1]}},
        {"pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.2]},"extensions":{"KHR_materials_unlit":{}}}]"#;
    let scene = load("alpha", &textured_triangle(true, extra));
    let m: Vec<_> = scene.materials().iter().map(|m| (m.material, m.visible)).collect();
    assert_eq!(
        m[0].0.alpha_mode(),
        AlphaMode::Mask {
            cutoff: f64::from(0.3f32)
        }
    );
    assert!(
        m[0].1 && (m[0].0.alpha() - 0.6).abs() < 1e-6,
        "MASK keeps the base alpha"
    );
    assert!(
        !m[1].1,
        "base alpha 0.4 below the default cut-off 0.5: nothing can raise it"
    );
    assert_eq!(m[2].0.alpha_mode(), AlphaMode::Blend);
    assert!(m[2].0.is_translucent());
    assert_eq!((m[3].0.alpha_mode(), m[3].0.alpha()), (AlphaMode::Auto, 1.0));
    assert!(m[3].0.tinted_emission());
}

#[test]
fn every_image_of_the_validator_corpus_decodes_or_warns() {
    let Some(samples) = support::samples() else { return };
    let dir = samples.join("validator-tests/test/base/data/image");
    let out = temp_dir("corpus-images");
    let mut tried = 0;
    for entry in std::fs::read_dir(&dir).unwrap().flatten() {
        let path = entry.path();
        let Some(ext) = path.extension().and_then(|e| e.to_str()) else {
            continue;
        };
        if !matches!(ext, "png" | "jpg") {
            continue;
        }
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        std::fs::copy(&path, out.join(&name)).unwrap();
        let json = textured_triangle(true, &one_texture("", &format!(r#"{{"uri":"{name}"}}"#)));
        let scene = GltfScene::load(write(&out, "t.gltf", json.text().as_bytes())).unwrap();
        let warned = scene.warnings().iter().find(|w| w.at == "images[0]");
        match (scene.texture(0), warned) {
            (Some((t, _)), None) => println!("{name}: {}×{}", t.width(), t.height()),
            (None, Some(w)) => println!("{name}: {w}"),
            other => panic!("{name}: {other:?}"),
        }
        tried += 1;
    }
    assert!(tried >= 6, "{tried} images");
    // The valid ones decode: a 1×1 magenta PNG and cyan JPEG.
    for (name, rgb) in [("magenta.png", [255, 0, 255]), ("cyan.jpg", [0, 255, 255])] {
        let json = textured_triangle(true, &one_texture("", &format!(r#"{{"uri":"{name}"}}"#)));
        let scene = GltfScene::load(write(&out, "t.gltf", json.text().as_bytes())).unwrap();
        let (t, _) = scene
            .texture(0)
            .unwrap_or_else(|| panic!("{name}: {:?}", scene.warnings()));
        let texel = &t.rgba8()[..3];
        assert!(
            texel.iter().zip(rgb).all(|(&a, b)| a.abs_diff(b) <= 2),
            "{name}: {texel:?}"
        );
    }
}

#[test]
fn scene_files_read_image_files_through_the_same_decoder() {
    let dir = temp_dir("texture file");
    let good = write(&dir, "green.png", &png(2, 1, &[0, 255, 0, 255, 0, 128, 0, 255]));
    let texture = glint_gltf::image::read_texture_file(&good).unwrap();
    assert_eq!((texture.width(), texture.height()), (2, 1));
    assert_eq!(texture.rgba8(), [0, 255, 0, 255, 0, 128, 0, 255]);
    let text = write(&dir, "notes.png", b"not an image");
    let error = glint_gltf::image::read_texture_file(&text).unwrap_err();
    assert!(
        error.contains("notes.png") && error.contains("neither a PNG nor a JPEG"),
        "{error}"
    );
    let error = glint_gltf::image::read_texture_file(&dir.join("absent.png")).unwrap_err();
    assert!(error.contains("absent.png"), "{error}");
}

#[test]
fn the_first_mesh_of_the_textured_quad_keeps_its_texture_coordinates_and_colours() {
    let mesh = glint_gltf::read_first_mesh(&asset()).unwrap();
    let uvs = mesh
        .texture_coordinates()
        .expect("every primitive of mesh 0 has TEXCOORD_0");
    assert_eq!(uvs.len(), mesh.positions().len());
    assert!(mesh.colours().is_some());
}

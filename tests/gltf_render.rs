//! glTF models rendered: every sample model in ../shared/gltf-samples (skipped with a printed reason where absent)
//! and the project's assets/gltf/lit_room.gltf render on the GPU without error and match the f64 reference
//! rasteriser on the same meshes (over triangle interiors eroded by one pixel: at least 99.5% within 1/255, none
//! over 3/255); textured and vertex-coloured models show their colours; the CLI renders a frame range and inspects
//! a file.

mod common;

use common::on_each_backend;

use std::path::{Path, PathBuf};
use std::process::Command;

use glint::{GltfViewOptions, gltf_app};
use glint_gltf::GltfScene;
use glint_reference::Mask;

fn samples() -> Option<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/gltf-samples");
    if dir.is_dir() {
        Some(dir)
    } else {
        println!(
            "skipped: {} is absent (the glTF samples live beside the repository)",
            dir.display()
        );
        None
    }
}

fn models() -> Vec<PathBuf> {
    let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/gltf");
    let mut files = vec![assets.join("lit_room.gltf"), assets.join("textured_quad.gltf")];
    if let Some(dir) = samples() {
        let mut names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        names.sort();
        for name in names {
            let name = name.to_string_lossy().to_string();
            let file = dir.join(&name).join(format!("{name}.gltf"));
            if file.exists() {
                files.push(file);
            }
        }
    }
    files
}

fn every_model_renders_on_the_gpu_as_the_f64_reference_does() {
    let mut renderer = common::gpu();
    for file in models() {
        let scene = GltfScene::load(&file).unwrap();
        let options = GltfViewOptions {
            image_size: Some((128, 128)),
            ..GltfViewOptions::default()
        };
        let (app, view) = gltf_app(&scene, &options).unwrap();
        let (gpu, reference) = common::render_both(&mut renderer, &app, view.camera);
        let mask = Mask::triangle_interiors(&reference, 1);
        let name = file.file_name().unwrap().to_string_lossy();
        let stats = common::compare(&name, &gpu, &reference, &mask);
        assert!(Mask::covered(&reference).count() > 0, "{name}: the model is in view");
        if stats.pixels > 0 {
            assert!(stats.share_within(1.0) >= 0.995, "{name}: {stats}");
            assert!(stats.max <= 3.0, "{name}: {stats}");
        }
    }
}

fn orthographic_cameras_render_on_the_gpu_as_the_f64_reference_does() {
    let Some(dir) = samples() else { return };
    let mut renderer = common::gpu();
    let scene = GltfScene::load(dir.join("Cameras/Cameras.gltf")).unwrap();
    let options = GltfViewOptions {
        camera: Some(1),
        image_size: Some((128, 128)),
        ..GltfViewOptions::default()
    };
    let (app, view) = gltf_app(&scene, &options).unwrap();
    assert!(
        app.world()
            .get::<glint_scene::Camera>(view.camera)
            .unwrap()
            .fov_y()
            .is_none(),
        "orthographic"
    );
    let (gpu, reference) = common::render_both(&mut renderer, &app, view.camera);
    let mask = Mask::triangle_interiors(&reference, 1);
    let stats = common::compare("orthographic", &gpu, &reference, &mask);
    assert!(stats.pixels > 500, "{stats}");
    assert!(stats.share_within(1.0) >= 0.995 && stats.max <= 3.0, "{stats}");
}

fn glint() -> Command {
    Command::new(env!("CARGO_BIN_EXE_glint"))
}

/// A fresh, empty temporary folder `glint-gltf-{name}-…`, removed with everything in it when dropped (when the
/// test ends, passed or failed).
fn temp_dir(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("glint-gltf-{name}-"))
        .tempdir()
        .unwrap()
}

#[test]
fn the_cli_renders_a_frame_range_of_an_animated_model_and_inspects_it() {
    let Some(dir) = samples() else { return };
    let model = dir.join("BoxAnimated/BoxAnimated.gltf");
    let tmp = temp_dir("frames");
    let out = tmp.path().join("frames"); // not there yet: the CLI makes it
    let result = glint()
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
        .arg(&out)
        .arg(&model)
        .output()
        .unwrap();
    assert!(result.status.success(), "{}", String::from_utf8_lossy(&result.stderr));
    let written: Vec<_> = String::from_utf8_lossy(&result.stdout)
        .lines()
        .map(PathBuf::from)
        .collect();
    assert_eq!(
        written,
        (0..3)
            .map(|f| out.join(format!("frame_{f:04}.png")))
            .collect::<Vec<_>>()
    );
    let frames: Vec<_> = written.iter().map(|p| image::open(p).unwrap().to_rgba8()).collect();
    assert_eq!(frames[0].dimensions(), (64, 64));
    assert!(frames[0] != frames[2], "the box moves up between t = 0 and t = 1 s");
    let inspect = glint().arg("inspect").arg(&model).output().unwrap();
    let text = String::from_utf8_lossy(&inspect.stdout);
    assert!(inspect.status.success());
    for expected in [
        "nodes: 4",
        "meshes: 2",
        "animations: 2",
        "bounds",
        "not supported or repaired: nothing",
    ] {
        assert!(text.contains(expected), "inspect says {expected:?}: {text}");
    }
    let skin = glint()
        .arg("inspect")
        .arg(dir.join("SimpleSkin/SimpleSkin.gltf"))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&skin.stdout);
    assert!(
        text.contains("skins: 1") && text.contains("skinned: 4 influences per vertex"),
        "{text}"
    );
    assert!(text.contains("not supported or repaired: nothing"), "{text}");
}

#[test]
fn a_bad_model_fails_with_its_name_and_writes_nothing() {
    let tmp = temp_dir("bad");
    let dir = tmp.path();
    let model = dir.join("broken.glb");
    std::fs::write(&model, b"glTF\x02\0\0\0\xff\xff\xff\xff").unwrap();
    let out = dir.join("broken.png");
    let result = glint()
        .arg("render")
        .arg(&model)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(!result.status.success());
    assert!(stderr.contains("broken.glb") && stderr.contains("GLB"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists());
}

/// A KHR_materials_unlit triangle shows its base colour, whatever the headlight, on the GPU and the reference.
fn unlit_materials_show_their_base_colour_in_every_shading_mode() {
    let positions: Vec<u8> = [-1.0f32, -1.0, 0.0, 1.0, -1.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|f| f.to_le_bytes())
        .collect();
    let json = r#"{"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_unlit"],"scenes":[{"nodes":[0]}],
        "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
        "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.2,0.6,0.8,1.0]},
        "extensions":{"KHR_materials_unlit":{}}}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "buffers":[{"byteLength":36,"uri":"unlit.bin"}]}"#;
    let tmp = temp_dir("unlit");
    let dir = tmp.path();
    std::fs::write(dir.join("unlit.bin"), &positions).unwrap();
    let file = dir.join("unlit.gltf");
    std::fs::write(&file, json).unwrap();
    let scene = GltfScene::load(&file).unwrap();
    assert!(scene.materials()[0].unlit);
    let mut renderer = common::gpu();
    for shading in glint_scene::ShadingMode::ALL {
        let options = GltfViewOptions {
            image_size: Some((64, 64)),
            shading,
            ..GltfViewOptions::default()
        };
        let (app, view) = gltf_app(&scene, &options).unwrap();
        assert!(view.headlight.is_some(), "lit by a headlight that must not matter");
        let (gpu, reference) = common::render_both(&mut renderer, &app, view.camera);
        let expected = [51u8, 153, 204, 255];
        assert_eq!(gpu.get_pixel(32, 32).0, expected, "{shading:?} GPU");
        assert_eq!(
            reference.to_rgba8().get_pixel(32, 32).0,
            expected,
            "{shading:?} reference"
        );
    }
}

/// The project's textured quad in every shading mode: each of the 16 checkerboard squares shows red or white as the
/// texture says (red top left), tinted by the vertex colours (white at the bottom edge, yellowish at the top), and
/// the vertex-coloured triangle beside it is red, green and blue towards its corners.
fn the_textured_quad_shows_its_checkerboard_and_vertex_colours_in_every_mode() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/gltf/textured_quad.gltf");
    let scene = GltfScene::load(&file).unwrap();
    let mut renderer = common::gpu();
    for shading in glint_scene::ShadingMode::ALL {
        let options = GltfViewOptions {
            image_size: Some((192, 128)),
            shading,
            ..GltfViewOptions::default()
        };
        let (app, view) = gltf_app(&scene, &options).unwrap();
        let (gpu, reference) = common::render_both(&mut renderer, &app, view.camera);
        let stats = common::compare(
            &format!("textured quad {shading:?}"),
            &gpu,
            &reference,
            &Mask::triangle_interiors(&reference, 1),
        );
        assert!(
            stats.share_within(1.0) >= 0.995 && stats.max <= 3.0,
            "{shading:?}: {stats}"
        );
        // The quad spans x in [-1.2, -0.2] and y in [-0.5, 0.5] at distance 3 (field of view 34.38°): project the
        // centre of square (i, j), column i from the left, row j from the top.
        let project = |x: f64, y: f64| {
            let scale = 64.0 / (3.0 * (34.38f64.to_radians() / 2.0).tan());
            ((96.0 + x * scale) as u32, (64.0 - y * scale) as u32)
        };
        let mut white_blue = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
        for j in 0..4 {
            for i in 0..4 {
                let (x, y) = (-1.2 + 0.25 * (f64::from(i) + 0.5), 0.5 - 0.25 * (f64::from(j) + 0.5));
                let (px, py) = project(x, y);
                let [r, g, b, _] = gpu.get_pixel(px, py).0;
                if (i + j) % 2 == 0 {
                    assert!(
                        r > 200 && g < 60 && b < 60,
                        "{shading:?}: square ({i}, {j}) is {r} {g} {b}, not red"
                    );
                } else {
                    assert!(
                        r > 200 && g > 180,
                        "{shading:?}: square ({i}, {j}) is {r} {g} {b}, not white"
                    );
                    white_blue[j as usize].push(f64::from(b));
                }
            }
        }
        // Yellowish at the top: the top row's white squares have less blue than the bottom row's (flat shading
        // gives each of the quad's two triangles the mean of its corners, the same at the top and the bottom).
        let mean = |v: &Vec<f64>| v.iter().sum::<f64>() / v.len() as f64;
        if shading != glint_scene::ShadingMode::Flat {
            assert!(
                mean(&white_blue[0]) + 20.0 < mean(&white_blue[3]),
                "{shading:?}: blue of the white squares by row {white_blue:?}"
            );
        }
        if shading != glint_scene::ShadingMode::Flat {
            // The triangle's corners at (0.2, -0.5) red, (1.2, -0.5) green, (0.7, 0.5) blue: near each, its colour wins.
            for (x, y, channel) in [(0.3, -0.45, 0), (1.1, -0.45, 1), (0.7, 0.35, 2)] {
                let (px, py) = project(x, y);
                let p = gpu.get_pixel(px, py).0;
                let strongest = (0..3).max_by_key(|&k| p[k]).unwrap();
                assert_eq!(
                    strongest, channel,
                    "{shading:?}: near corner {channel} the colour is {p:?}"
                );
            }
        }
    }
}

/// BoxVertexColors: its material is white, so every hue on screen comes from COLOR_0.
fn box_vertex_colors_shows_its_vertex_colours() {
    let Some(dir) = samples() else { return };
    let scene = GltfScene::load(dir.join("BoxVertexColors/BoxVertexColors.gltf")).unwrap();
    let mut renderer = common::gpu();
    for shading in glint_scene::ShadingMode::ALL {
        let options = GltfViewOptions {
            image_size: Some((128, 128)),
            shading,
            ..GltfViewOptions::default()
        };
        let (app, view) = gltf_app(&scene, &options).unwrap();
        let image = renderer.render(app.world(), view.camera).unwrap();
        let mut dominant = [0usize; 3];
        let mut saturated = 0;
        for p in image.pixels() {
            let (max, min) = (p[0].max(p[1]).max(p[2]), p[0].min(p[1]).min(p[2]));
            if max > 100 && max - min > 100 {
                saturated += 1;
                dominant[(0..3).max_by_key(|&k| p[k]).unwrap()] += 1;
            }
        }
        println!("BoxVertexColors {shading:?}: {saturated} saturated pixels, dominant channels {dominant:?}");
        assert!(saturated > 2000, "{shading:?}: {saturated} saturated pixels");
        assert!(
            dominant.iter().filter(|&&n| n > 100).count() >= 2,
            "{shading:?}: {dominant:?}"
        );
    }
}

on_each_backend!(
    every_model_renders_on_the_gpu_as_the_f64_reference_does,
    orthographic_cameras_render_on_the_gpu_as_the_f64_reference_does,
    unlit_materials_show_their_base_colour_in_every_shading_mode,
    the_textured_quad_shows_its_checkerboard_and_vertex_colours_in_every_mode,
    box_vertex_colors_shows_its_vertex_colours,
);

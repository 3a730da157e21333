//! Reflection models as plugins: the built-in three and the two example models (cel, Oren–Nayar) match their f64
//! mirrors within 1/255 in every shading mode on each backend, through the public `assert_model_matches`; a model
//! registered after the renderer opened is composed in before the next frame; scene files and the CLI name
//! models, and an unregistered name is refused naming the registered ones.

mod common;

use std::path::Path;
use std::process::Command;

use glint::model_check::{assert_model_matches, check_model};
use glint::models::{Cel, OrenNayar};
use glint::scene::reflection::{self, ReflectionModel};
use glint_scene::{SceneFile, SpecularModel};

fn built_in_models_match_their_f64_mirrors() {
    let mut renderer = common::gpu();
    for model in SpecularModel::BUILT_IN {
        assert_model_matches(&mut renderer, model);
    }
}

fn the_cel_model_matches_its_f64_mirror() {
    let cel = reflection::register(Cel).unwrap();
    assert_model_matches(&mut common::gpu(), cel);
}

fn the_oren_nayar_model_matches_its_f64_mirror() {
    let oren_nayar = reflection::register(OrenNayar).unwrap();
    assert_model_matches(&mut common::gpu(), oren_nayar);
}

/// A model registered only after the renderer compiled its shaders is drawn right on the next frame.
fn a_model_registered_after_the_renderer_opened_is_composed_in() {
    /// Half-Lambert ("wrapped") diffuse, no specular: `((n·l + 1)/2)²`.
    struct HalfLambert;
    impl ReflectionModel for HalfLambert {
        fn name(&self) -> &'static str {
            "TestHalfLambert"
        }
        fn wgsl_function(&self) -> &'static str {
            "reflect_test_half_lambert"
        }
        fn wgsl(&self) -> &'static str {
            "fn reflect_test_half_lambert(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, \
             material: ReflectionMaterial) -> Reflected {
    let w = 0.5 * dot(n, l) + 0.5;
    return Reflected(light.ambient * material.ambient + w * w * light.diffuse * material.diffuse, vec3<f32>(0.0));
}"
        }
        fn reflect(&self, input: &reflection::ReflectionInput) -> reflection::Reflected {
            let w = 0.5 * input.normal.dot(input.to_light) + 0.5;
            reflection::Reflected {
                primary: input.light.ambient * input.material.ambient
                    + w * w * input.light.diffuse * input.material.diffuse,
                secondary: glam::DVec3::ZERO,
            }
        }
    }
    let mut renderer = common::gpu();
    let before = check_model(&mut renderer, SpecularModel::Phong).unwrap();
    assert!(before.iter().all(|m| m.stats.max <= 1.0));
    let model = reflection::register(HalfLambert).unwrap();
    assert_model_matches(&mut renderer, model);
}

common::on_each_backend!(
    built_in_models_match_their_f64_mirrors,
    the_cel_model_matches_its_f64_mirror,
    the_oren_nayar_model_matches_its_f64_mirror,
    a_model_registered_after_the_renderer_opened_is_composed_in,
);

const SCENE_WITH_MODEL: &str = r#"Scene(
    image: (width: 64, height: 64),
    nodes: [
        (name: "camera", transform: (translation: (0.0, 0.0, 4.0)), camera: (fov_y_degrees: 50.0, near: 0.1, far: 50.0)),
        (name: "light", transform: (translation: (1.0, 2.0, 3.0)), light: (position: (0.0, 0.0, 0.0, 1.0))),
        (
            name: "ball",
            mesh: Sphere(sectors: 16, stacks: 8),
            material: (ambient: (0.1, 0.1, 0.1, 1.0), diffuse: (0.8, 0.5, 0.3, 1.0), specular: (1.0, 1.0, 1.0, 1.0),
                shininess: 20.0, specular_model: MODEL, model_params: (0.4, 0.0, 0.0, 0.0)),
        ),
    ],
)"#;

#[test]
fn a_scene_file_names_a_registered_model_and_an_unregistered_one_is_refused() {
    reflection::register(OrenNayar).unwrap();
    let path = Path::new("models.ron");
    let scene =
        SceneFile::parse(&SCENE_WITH_MODEL.replace("MODEL", "OrenNayar"), path).unwrap_or_else(|e| panic!("{e}"));
    let saved = scene.to_ron().unwrap();
    assert!(saved.contains("specular_model: OrenNayar"), "{saved}");
    assert!(saved.contains("model_params: (0.4, 0.0, 0.0, 0.0)"), "{saved}");
    let e = SceneFile::parse(&SCENE_WITH_MODEL.replace("MODEL", "Toon"), path)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("models.ron:10:"), "file and line: {e}");
    assert!(
        e.contains("unknown reflection model \"Toon\"") && e.contains("Phong, BlinnPhong, BlinnPhongMatched"),
        "{e}"
    );
}

#[test]
fn the_cli_renders_a_scene_naming_an_example_model_and_refuses_an_unknown_one() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("cel.ron");
    std::fs::write(&scene, SCENE_WITH_MODEL.replace("MODEL", "Cel")).unwrap();
    let out = dir.path().join("cel.png");
    let run = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["render", "--backend", "cpu"])
        .arg(&scene)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    assert_eq!(image::open(&out).unwrap().to_rgba8().dimensions(), (64, 64));

    std::fs::write(&scene, SCENE_WITH_MODEL.replace("MODEL", "Toon")).unwrap();
    let run = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["render", "--backend", "cpu"])
        .arg(&scene)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(
        stderr.contains("cel.ron:10:") && stderr.contains("\"Toon\"") && stderr.contains("Cel, OrenNayar"),
        "{stderr}"
    );

    let run = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["report", "--quick", "--model", "Toon"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        !run.status.success() && stderr.contains("--model") && stderr.contains("\"Toon\""),
        "{stderr}"
    );
}

#[test]
fn the_report_measures_one_model_on_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let run = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["report", "--quick", "--model", "Cel", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    for file in [
        "speed_vs_error_Cel.md",
        "speed_vs_error_Cel.csv",
        "speed_vs_error_Cel.png",
    ] {
        assert!(dir.path().join(file).exists(), "{file}");
    }
    let md = std::fs::read_to_string(dir.path().join("speed_vs_error_Cel.md")).unwrap();
    assert!(
        md.contains("sphere, 1 point light, Cel reflection") && md.contains("(speed_vs_error_Cel.png)"),
        "{md}"
    );
    let csv = std::fs::read_to_string(dir.path().join("speed_vs_error_Cel.csv")).unwrap();
    // 2 shapes × 3 modes × 3 tessellations, every one with the model.
    assert_eq!(csv.lines().count(), 1 + 18, "{csv}");
    assert!(csv.lines().skip(1).all(|l| l.contains("Cel")), "{csv}");
}

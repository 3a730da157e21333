//! The command line: renders the default scene at the asked size; a malformed scene gives a clear error, a
//! non-zero exit, and writes nothing.

use std::path::Path;
use std::process::Command;

fn glint() -> Command {
    Command::new(env!("CARGO_BIN_EXE_glint"))
}

/// `glint render SCENE ARGS… --out OUT`, run to completion.
fn render(scene: &Path, args: &[&str], out: &Path) -> std::process::Output {
    glint()
        .arg("render")
        .arg(scene)
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// Panics with the command's stderr unless it succeeded.
fn assert_success(result: &std::process::Output, what: &str) {
    assert!(
        result.status.success(),
        "{what}: {}",
        String::from_utf8_lossy(&result.stderr)
    );
}

/// A temporary folder that is removed, with everything in it, when dropped (when the test ends, passed or
/// failed); it derefs to its path.
struct TempDir(tempfile::TempDir);

impl std::ops::Deref for TempDir {
    type Target = Path;

    fn deref(&self) -> &Path {
        self.0.path()
    }
}

impl AsRef<Path> for TempDir {
    fn as_ref(&self) -> &Path {
        self.0.path()
    }
}

/// A fresh, empty temporary folder `glint-cli-{name}-…` for one test, removed when the returned value drops.
fn temp_dir(name: &str) -> TempDir {
    TempDir(
        tempfile::Builder::new()
            .prefix(&format!("glint-cli-{name}-"))
            .tempdir()
            .unwrap(),
    )
}

#[test]
fn render_writes_the_default_scene_at_the_asked_size_on_both_backends() {
    let dir = temp_dir("size");
    for backend in ["gpu", "cpu"] {
        let out = dir.join(format!("default-{backend}.png"));
        let result = glint()
            .args(["render", "--size", "128x64", "--backend", backend, "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert_success(&result, backend);
        assert_eq!(
            String::from_utf8_lossy(&result.stdout).trim(),
            out.display().to_string()
        );
        let image = image::open(&out).unwrap();
        assert_eq!((image.width(), image.height()), (128, 64));
    }
}

#[test]
fn no_arguments_render_the_default_scene_into_out() {
    let dir = temp_dir("default");
    let result = glint().current_dir(&dir).output().unwrap();
    assert!(result.status.success(), "{}", String::from_utf8_lossy(&result.stderr));
    let image = image::open(dir.join("out/default.png")).unwrap();
    assert_eq!((image.width(), image.height()), (768, 320));
}

fn assert_fails_cleanly(scene_text: &str, expect: &[&str]) {
    let dir = temp_dir(&format!("bad{}", scene_text.len()));
    let scene = dir.join("bad.ron");
    std::fs::write(&scene, scene_text).unwrap();
    let out = dir.join("bad.png");
    std::fs::write(&out, b"an earlier file").unwrap();
    let result = render(&scene, &[], &out);
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(!result.status.success(), "a bad scene fails");
    for e in expect {
        assert!(stderr.contains(e), "stderr names {e:?}: {stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(
        std::fs::read(&out).unwrap(),
        b"an earlier file",
        "the earlier file is untouched"
    );
    assert!(!Path::new(&out.with_extension("png.partial")).exists());
}

#[test]
fn malformed_scene_gives_file_line_and_field_and_writes_nothing() {
    assert_fails_cleanly(
        "Scene(\n  nodes: [\n    (camera: (fov_y_degrees: 40.0, near: 0.1, far: 10.0)),\n    (mesh: Cube, shadding: Flat),\n  ],\n)",
        &["bad.ron:4:", "shadding"],
    );
    assert_fails_cleanly(
        "Scene(nodes: [(camera: (fov_y_degrees: 40.0, near: 0.1, far: 10.0)),\n (mesh: Sphere(sectors: 1, stacks: 4))])",
        &["bad.ron", "sectors"],
    );
    assert_fails_cleanly("Scene(nodes: [", &["bad.ron:1:"]);
}

#[test]
fn a_bad_size_is_rejected_before_anything_runs() {
    let result = glint().args(["render", "--size", "0x10"]).output().unwrap();
    assert!(!result.status.success());
    assert!(String::from_utf8_lossy(&result.stderr).contains("1..=16384"));
}

/// With no usable adapter (here: only a backend this build lacks), `--backend gpu` fails with the install hint
/// and `auto` says so once and renders on the CPU.
#[test]
fn without_a_gpu_adapter_the_cli_explains_and_falls_back_to_the_cpu() {
    let dir = temp_dir("noadapter");
    let out = dir.join("x.png");
    let gpu = glint()
        .env("WGPU_BACKEND", "metal")
        .args(["render", "--size", "64x32", "--backend", "gpu", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&gpu.stderr);
    assert!(!gpu.status.success());
    assert!(stderr.contains("apt-get install mesa-vulkan-drivers"), "{stderr}");
    assert!(!out.exists());
    let auto = glint()
        .env("WGPU_BACKEND", "metal")
        .args(["render", "--size", "64x32", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&auto.stderr);
    assert!(auto.status.success(), "{stderr}");
    assert_eq!(stderr.matches("no GPU adapter found").count(), 1, "said once: {stderr}");
    assert_eq!(image::open(&out).unwrap().width(), 64);
}

/// A scene file whose plane shows a PNG beside it: both backends draw the image's colours where the file puts them
/// (left half red, right half blue, seen from above), and a missing image is an error naming the node and file.
#[test]
fn a_scene_file_texture_from_a_png_renders_on_both_backends_and_a_missing_one_fails_cleanly() {
    let dir = temp_dir("texture");
    image::RgbaImage::from_fn(2, 1, |x, _| {
        image::Rgba(if x == 0 { [255, 0, 0, 255] } else { [0, 0, 255, 255] })
    })
    .save(dir.join("halves.png"))
    .unwrap();
    let scene = |image: &str| {
        format!(
            r#"Scene(image: (width: 64, height: 64), global_ambient: (1.0, 1.0, 1.0, 1.0), nodes: [
                (transform: (translation: (0.0, 3.0, 0.0), look_at: (target: (0.0, 0.0, 0.0), up: (0.0, 0.0, -1.0))),
                 camera: (fov_y_degrees: 30.0, near: 0.1, far: 10.0)),
                (mesh: Plane(size: 2.0, subdivisions: 1), shading: Flat,
                 material: (ambient: (1.0, 1.0, 1.0, 1.0), diffuse: (0.0, 0.0, 0.0, 1.0)),
                 texture: (image: File(path: "{image}"), mag_filter: Nearest, wrap_u: ClampToEdge)),
            ])"#
        )
    };
    std::fs::write(dir.join("textured.ron"), scene("halves.png")).unwrap();
    for backend in ["gpu", "cpu"] {
        let out = dir.join(format!("textured-{backend}.png"));
        let result = render(&dir.join("textured.ron"), &["--backend", backend], &out);
        assert_success(&result, backend);
        let image = image::open(&out).unwrap().to_rgba8();
        assert_eq!(image.get_pixel(24, 32).0, [255, 0, 0, 255], "{backend}: left of centre");
        assert_eq!(
            image.get_pixel(40, 32).0,
            [0, 0, 255, 255],
            "{backend}: right of centre"
        );
    }
    std::fs::write(dir.join("missing.ron"), scene("absent.png")).unwrap();
    let result = render(&dir.join("missing.ron"), &[], &dir.join("missing.png"));
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(!result.status.success());
    assert!(stderr.contains("nodes[1]") && stderr.contains("absent.png"), "{stderr}");
    assert!(!dir.join("missing.png").exists());
}

/// Every scene shipped in assets/scenes renders (on the GPU, small).
#[test]
fn every_shipped_scene_renders() {
    let dir = temp_dir("assets");
    let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut rendered = 0;
    for entry in std::fs::read_dir(&scenes).unwrap().flatten() {
        let scene = entry.path();
        if scene.extension().is_none_or(|e| e != "ron") {
            continue;
        }
        let out = dir.join(scene.with_extension("png").file_name().unwrap());
        let result = render(&scene, &["--size", "96x64", "--backend", "gpu"], &out);
        assert_success(&result, &scene.display().to_string());
        assert_eq!(image::open(&out).unwrap().width(), 96);
        rendered += 1;
    }
    assert!(rendered >= 2, "{rendered} scenes");
}

/// Whether `GLINT_REQUIRE_BACKENDS` (set by scripts/test) requires `backend`.
fn required(backend: &str) -> bool {
    std::env::var("GLINT_REQUIRE_BACKENDS").is_ok_and(|list| list.split(',').any(|b| b.trim() == backend))
}

#[test]
fn vulkan_and_gl_render_the_default_scene_alike_printing_only_the_path() {
    let dir = temp_dir("backends");
    let mut images = Vec::new();
    for backend in ["vulkan", "gl"] {
        let out = dir.join(format!("default-{backend}.png"));
        let result = glint()
            .args(["render", "--size", "192x128", "--backend", backend, "--out"])
            .arg(&out)
            .env_remove("NODEVICE_SELECT")
            .env_remove("RUST_LOG")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&result.stderr).into_owned();
        if stderr.contains(&format!("no {backend} adapter found")) && !required(backend) {
            eprintln!("skipped: the default scene on {backend}: no {backend} adapter");
            continue;
        }
        assert_success(&result, backend);
        assert_eq!(
            String::from_utf8_lossy(&result.stdout).trim(),
            out.display().to_string()
        );
        assert_eq!(stderr, "", "{backend}: a successful render prints nothing on stderr");
        images.push(image::open(&out).unwrap().to_rgba8());
    }
    if let [vulkan, gl] = images.as_slice() {
        let everywhere = glint_reference::Mask::all(vulkan.width(), vulkan.height());
        let stats = glint_reference::compare(gl, vulkan, &everywhere).unwrap();
        println!("gl against vulkan: {stats}");
        assert!(
            stats.max <= 1.0,
            "the default scene differs between the backends: {stats}"
        );
    }
}

#[test]
fn info_lists_the_adapters_of_each_backend_and_which_one_auto_picks() {
    let result = glint().arg("info").env_remove("NODEVICE_SELECT").output().unwrap();
    assert_success(&result, "info");
    let stdout = String::from_utf8_lossy(&result.stdout);
    println!("{stdout}");
    for backend in ["vulkan", "gl"] {
        let listed = stdout
            .lines()
            .any(|l| l.starts_with(&format!("  {backend}: ")) && !l.ends_with(": none"));
        assert!(listed || !required(backend), "no {backend} adapter listed:\n{stdout}");
    }
    assert!(stdout.contains("largest storage binding") && stdout.contains("timestamp queries"));
    assert!(stdout.lines().any(|l| l.starts_with("auto picks: ")), "{stdout}");
    assert_eq!(
        String::from_utf8_lossy(&result.stderr),
        "",
        "info prints nothing on stderr"
    );
}

#[test]
fn inspect_of_a_scene_file_shows_what_error_bounded_detail_chose() {
    let dir = TempDir(tempfile::tempdir().unwrap());
    let scene = dir.join("detail.ron");
    std::fs::write(
        &scene,
        r#"Scene(image: (width: 64, height: 64), nodes: [
            (camera: (fov_y_degrees: 45.0, near: 0.1, far: 50.0, detail: MaxError(0.0039)), transform: (translation: (0.0, 0.0, 6.0))),
            (mesh: Sphere(sectors: 16, stacks: 8), shading: Phong),
            (mesh: Sphere(sectors: 16, stacks: 8), shading: Flat, transform: (translation: (2.0, 0.0, 0.0))),
            (light: (position: (0.0, 4.0, 4.0, 1.0))),
        ])"#,
    )
    .unwrap();
    let output = glint().arg("inspect").arg(&scene).output().unwrap();
    assert_success(&output, "glint inspect");
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("camera: detail MaxError(0.0039): 1/255"), "{text}");
    assert!(text.contains("bound NOT met"), "flat at 1/255 cannot be met: {text}");
    assert!(text.contains("2 primitives") && text.contains("1 unmet"), "{text}");
}

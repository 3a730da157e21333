//! `glint view` in a real X11 window: the default scene's objects and the viewer's panels show, and a synthetic
//! click on an object (xdotool) selects it, so the inspector fills. Needs an X display (run under `xvfb-run`),
//! xdotool and ImageMagick's `import`; without them it is skipped with a printed reason.

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The window's size.
const SIZE: (u32, u32) = (800, 500);
/// How long the window may take to appear and draw (a debug build on lavapipe is slow).
const LIMIT: Duration = Duration::from_secs(60);

/// Kills the viewer when the test ends, however it ends.
struct Viewer(Child);

impl Viewer {
    /// Whether it has exited, and what it wrote to `stderr` (its last 40 lines), for a failure's message.
    fn state(&mut self, stderr: &Path) -> String {
        let status = match self.0.try_wait() {
            Ok(Some(status)) => format!("it exited ({status})"),
            Ok(None) => "it is still running".to_string(),
            Err(e) => format!("its state is unknown ({e})"),
        };
        let text = std::fs::read_to_string(stderr).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        let tail = lines[lines.len().saturating_sub(40)..].join("\n");
        format!("{status}; its stderr ended:\n{tail}")
    }
}

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn tool(name: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {name}")])
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

fn run(program: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(program).args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The window's image, through ImageMagick's `import`.
fn capture(window: &str, path: &Path) -> image::RgbaImage {
    let status = Command::new("import")
        .args(["-window", window, &path.display().to_string()])
        .status()
        .expect("import runs");
    assert!(status.success(), "import captured the window");
    image::open(path).expect("the capture reads back").to_rgba8()
}

/// Pixels in `region` (x0, y0, x1, y1) whose colour `is` says.
fn count(image: &image::RgbaImage, (x0, y0, x1, y1): (u32, u32, u32, u32), is: impl Fn([u8; 3]) -> bool) -> usize {
    let mut n = 0;
    for y in y0..y1.min(image.height()) {
        for x in x0..x1.min(image.width()) {
            let p = image.get_pixel(x, y).0;
            n += usize::from(is([p[0], p[1], p[2]]));
        }
    }
    n
}

fn hue(c: [u8; 3], i: usize) -> bool {
    let (a, b) = ((i + 1) % 3, (i + 2) % 3);
    c[i] > 60 && c[i] > c[a].saturating_add(30) && c[i] > c[b].saturating_add(30)
}

/// Opens `glint view` with `extra` arguments, waits for its window and its first drawn frame (the green torus),
/// and checks that the three objects show. Returns the viewer (killed on drop), its window id, the first frame,
/// the folder of the screenshots and when it started.
fn open_viewer(extra: &[&str]) -> (Viewer, String, image::RgbaImage, tempfile::TempDir, Instant) {
    let size = format!("{}x{}", SIZE.0, SIZE.1);
    let dir = tempfile::tempdir().expect("a temporary folder");
    let stderr = dir.path().join("stderr.txt");
    let child = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["view", "--size", &size])
        .args(extra)
        .env("NODEVICE_SELECT", "1")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&stderr).expect("a file for the viewer's stderr"))
        .spawn()
        .expect("glint view starts");
    let pid = child.id().to_string();
    let mut viewer = Viewer(child);
    let started = Instant::now();
    let window = loop {
        if let Some(id) = run(
            "xdotool",
            &["search", "--all", "--pid", &pid, "--name", "the default scene"],
        ) && let Some(first) = id.lines().next()
        {
            break first.to_string();
        }
        if started.elapsed() >= LIMIT {
            panic!(
                "the viewer's window did not appear within {LIMIT:?}: {}",
                viewer.state(&stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    // Wait for the first frames: the torus is green.
    let shot = loop {
        let shot = capture(&window, &dir.path().join("first.png"));
        if count(&shot, (0, 0, SIZE.0, SIZE.1), |c| hue(c, 1)) > 500 {
            break shot;
        }
        if started.elapsed() >= LIMIT {
            panic!("the scene was not drawn within {LIMIT:?}: {}", viewer.state(&stderr));
        }
        std::thread::sleep(Duration::from_millis(300));
    };
    let all = (0, 0, SIZE.0, SIZE.1);
    let (red, green, blue) = (
        count(&shot, all, |c| hue(c, 0)),
        count(&shot, all, |c| hue(c, 1)),
        count(&shot, all, |c| hue(c, 2)),
    );
    println!("object pixels: red sphere {red}, green torus {green}, blue cube {blue}");
    assert!(green > 2000 && red + blue > 200, "the objects show");
    (viewer, window, shot, dir, started)
}

/// One viewer window at a time: the screenshots are of the screen, where another test's window would cover it.
static ONE_WINDOW: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Whether the window test can run here, saying why not.
fn can_open_windows() -> bool {
    if std::env::var_os("DISPLAY").is_none() {
        println!("skipped: no X display; run under xvfb-run to open the viewer's window");
        return false;
    }
    for needed in ["xdotool", "import"] {
        if !tool(needed) {
            println!("skipped: {needed} is not installed (apt-get install xdotool imagemagick)");
            return false;
        }
    }
    true
}

#[test]
fn glint_view_shows_the_default_scene_and_its_panels_and_a_click_selects() {
    if !can_open_windows() {
        return;
    }
    let _one = ONE_WINDOW.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    let (_viewer, window, shot, dir, started) = open_viewer(&[]);
    // egui's dark panels: the left strip (the tree) is mostly panel grey, with lighter text on it.
    let tree = (0, 40, 100, SIZE.1 - 40);
    let panel = count(&shot, tree, |c| c.iter().all(|&v| (20..=40).contains(&v)));
    let text = count(&shot, tree, |c| c.iter().all(|&v| v > 120));
    println!("tree panel: {panel} panel pixels, {text} text pixels");
    assert!(panel > 5000 && text > 100, "the tree panel shows its labels");

    // A click on the torus selects it: the inspector (the right side) fills with its sections.
    let inspector = (SIZE.0 - 250, 40, SIZE.0, SIZE.1);
    let before = count(&shot, inspector, |c| c.iter().all(|&v| v > 120));
    // On the torus's ring: the green pixel nearest the centroid of the green ones (the centroid is its hole).
    let greens: Vec<(u32, u32)> = (0..SIZE.1)
        .flat_map(|y| (0..SIZE.0).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let p = shot.get_pixel(x, y).0;
            hue([p[0], p[1], p[2]], 1)
        })
        .collect();
    let n = greens.len() as u64;
    let (cx, cy) = greens
        .iter()
        .fold((0u64, 0u64), |(a, b), &(x, y)| (a + u64::from(x), b + u64::from(y)));
    let (cx, cy) = ((cx / n) as i64, (cy / n) as i64);
    let (x, y) = greens
        .iter()
        .copied()
        .min_by_key(|&(x, y)| {
            (i64::from(x) - cx).pow(2) + (i64::from(y) - cy).pow(2) + if i64::from(y) < cy { 0 } else { 1 << 40 }
        })
        .expect("green pixels");
    let moved = run(
        "xdotool",
        &["mousemove", "--window", &window, &x.to_string(), &y.to_string()],
    );
    assert!(moved.is_some(), "xdotool moved the pointer");
    let clicked = run("xdotool", &["click", "1"]);
    assert!(clicked.is_some(), "xdotool clicked");
    let selected = loop {
        let after = capture(&window, &dir.path().join("selected.png"));
        let now = count(&after, inspector, |c| c.iter().all(|&v| v > 120));
        if now > before + 200 {
            break now;
        }
        assert!(
            started.elapsed() < LIMIT,
            "the click selected an object within {LIMIT:?} (inspector text pixels {before} → {now})"
        );
        std::thread::sleep(Duration::from_millis(300));
    };
    println!("inspector text pixels: {before} before the click, {selected} after");
}

/// The same window on wgpu's OpenGL backend, which presents only from an instance connected to the window's
/// display (`GpuContext::open_for_display`): without it the viewer stopped at start ("the adapter cannot draw to
/// it").
#[test]
fn glint_view_draws_its_window_on_the_opengl_backend_too() {
    if !can_open_windows() {
        return;
    }
    let _one = ONE_WINDOW.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    let required = std::env::var("GLINT_REQUIRE_BACKENDS").unwrap_or_default();
    if glint::render::adapters(glint::render::BackendChoice::Gl).is_empty() {
        assert!(
            !required.contains("gl"),
            "GLINT_REQUIRE_BACKENDS names gl but there is no OpenGL adapter"
        );
        println!("skipped: no OpenGL adapter");
        return;
    }
    let _drawn = open_viewer(&["--backend", "gl"]);
}

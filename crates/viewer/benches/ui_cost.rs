//! What the viewer's panels cost per frame at 1280×720, side by side in one run: the same frame of the default
//! scene with every panel open (tree, inspector with the cube selected, timeline, stats) and without UI.
//!
//! - `frame/without_ui`: the app's update and the scene rendered (headless, read back);
//! - `frame/with_ui`: the same, plus the panels built, tessellated and drawn by egui-wgpu on the renderer's device
//!   into a 1280×720 texture (submitted and waited for);
//! - `ui/cpu`: the panels' CPU part alone: building them (which reads and writes the world) and tessellating.
//!
//! `cargo bench -p glint_viewer --bench ui_cost`. After criterion's cases a table of mean times is printed, with
//! the UI's part split into its CPU work and the wait for the GPU (on lavapipe, a CPU rasteriser, that wait is CPU
//! time of the driver's threads too).

use std::time::{Duration, Instant};

use bevy_app::App;
use bevy_ecs::entity::Entity;
use criterion::{Criterion, criterion_group, criterion_main};
use glint_render::{AdapterPreference, Overlay, Renderer};
use glint_scene::SceneFile;
use glint_viewer::document::Document;
use glint_viewer::stats::{FrameSample, HISTORY};
use glint_viewer::{EguiPass, UiFrame, ViewerState, frame_step, viewer_ui};

const WIDTH: u32 = 1280;
const HEIGHT: u32 = 720;
/// Frames timed for the printed table.
const TABLE_FRAMES: u32 = 30;

struct Setup {
    app: App,
    camera: Entity,
    renderer: Renderer,
    egui: egui::Context,
    pass: EguiPass,
    target: wgpu::TextureView,
}

fn setup() -> Setup {
    let mut app = App::new();
    app.add_plugins((
        glint_scene::ScenePlugin,
        glint_motion::MotionPlugin,
        glint_gltf::GltfPlugin,
    ));
    let scene = SceneFile::default_scene();
    let spawned = scene.spawn(app.world_mut()).expect("the default scene spawns");
    let document = Document::embedded(app.world_mut(), scene, spawned.entities.clone());
    app.insert_resource(document);
    app.init_resource::<ViewerState>();
    frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    let camera = glint_viewer::state::viewport_camera(app.world_mut()).expect("a camera");
    let renderer = Renderer::new(AdapterPreference::Cpu).expect("a GPU adapter (lavapipe will do)");
    let cube = spawned.entities.iter().copied().find(|&e| {
        app.world()
            .get::<glint_viewer::NodeLabel>(e)
            .is_some_and(|l| l.0 == "phong cube")
    });
    let mut state = app.world_mut().resource_mut::<ViewerState>();
    state.selection = cube;
    for _ in 0..HISTORY {
        state.stats.push(FrameSample::default());
    }
    let texture = renderer.context().device.create_texture(&wgpu::TextureDescriptor {
        label: Some("ui bench target"),
        size: wgpu::Extent3d {
            width: WIDTH,
            height: HEIGHT,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    Setup {
        app,
        camera,
        renderer,
        egui: egui::Context::default(),
        pass: EguiPass::default(),
        target: texture.create_view(&Default::default()),
    }
}

fn raw_input() -> egui::RawInput {
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(WIDTH as f32, HEIGHT as f32),
        )),
        ..egui::RawInput::default()
    }
}

impl Setup {
    /// The panels' CPU part: built against the world and tessellated.
    fn ui_cpu(&mut self) -> UiFrame {
        let world = self.app.world_mut();
        let mut output = self.egui.run_ui(raw_input(), |ui| viewer_ui(ui, world));
        UiFrame::tessellate(&self.egui, &mut output)
    }

    fn frame_without_ui(&mut self) {
        frame_step(&mut self.app, 0.0, WIDTH, HEIGHT);
        let image = self
            .renderer
            .render(self.app.world(), self.camera)
            .expect("the frame renders");
        std::hint::black_box(image);
    }

    /// A frame with the panels; returns how long recording and submitting the UI's pass took on the CPU and how
    /// long the GPU then took to finish it.
    fn frame_with_ui(&mut self) -> (Duration, Duration) {
        let mut frame = self.ui_cpu();
        self.frame_without_ui();
        let recording = Instant::now();
        let context = self.renderer.context();
        let (device, queue) = (&context.device, &context.queue);
        let mut encoder = device.create_command_encoder(&Default::default());
        self.pass.paint(
            Overlay {
                device,
                queue,
                encoder: &mut encoder,
                view: &self.target,
                format: wgpu::TextureFormat::Rgba8Unorm,
                size: (WIDTH, HEIGHT),
            },
            &mut frame,
        );
        queue.submit([encoder.finish()]);
        let recorded = recording.elapsed();
        let waiting = Instant::now();
        let _ = device.poll(wgpu::PollType::wait_indefinitely());
        (recorded, waiting.elapsed())
    }
}

fn mean(frames: u32, mut f: impl FnMut()) -> Duration {
    f();
    let start = Instant::now();
    for _ in 0..frames {
        f();
    }
    start.elapsed() / frames
}

fn ui_cost(c: &mut Criterion) {
    let mut s = setup();
    let mut group = c.benchmark_group("viewer 1280x720");
    group.sample_size(20);
    group.bench_function("frame/without_ui", |b| b.iter(|| s.frame_without_ui()));
    group.bench_function("frame/with_ui", |b| b.iter(|| s.frame_with_ui()));
    group.bench_function("ui/cpu", |b| {
        b.iter(|| {
            let mut frame = s.ui_cpu();
            // Nothing draws them here.
            frame.textures.clear();
        })
    });
    group.finish();
    let without = mean(TABLE_FRAMES, || s.frame_without_ui());
    let (mut recorded, mut waited) = (Duration::ZERO, Duration::ZERO);
    let with = mean(TABLE_FRAMES, || {
        let (r, w) = s.frame_with_ui();
        recorded += r;
        waited += w;
    });
    let ui = mean(TABLE_FRAMES, || s.ui_cpu().textures.clear());
    // `mean` runs one frame more than it divides by (the warm-up).
    let (recorded, waited) = (recorded / (TABLE_FRAMES + 1), waited / (TABLE_FRAMES + 1));
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!("\n| 1280×720, default scene, all panels | mean per frame |");
    println!("|---|---|");
    println!(
        "| frame without UI (update + render + read-back) | {:.2} ms |",
        ms(without)
    );
    println!(
        "| frame with UI (+ panels, tessellation, egui pass) | {:.2} ms |",
        ms(with)
    );
    println!("| UI on the CPU: panels + tessellation | {:.3} ms |", ms(ui));
    println!(
        "| UI on the CPU: egui pass recorded and submitted | {:.3} ms |",
        ms(recorded)
    );
    println!("| UI on the GPU: waiting for the egui pass | {:.2} ms |", ms(waited));
}

criterion_group!(benches, ui_cost);
criterion_main!(benches);

//! The window target on a real X11 window: it presents frames through the same draw path as the headless target,
//! follows a resize, reconfigures an outdated surface, and goes on presenting after its device is lost. Needs an X
//! display (run under `xvfb-run`); without one it is skipped with a printed reason.

use std::sync::Arc;
use std::time::{Duration, Instant};

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glint_render::{AdapterPreference, Presented, Renderer, WindowTarget};
use glint_scene::{Camera, SceneFile};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::platform::x11::EventLoopBuilderExtX11;
use winit::window::{Window, WindowId};

/// The whole run is bounded: a window that shows nothing within this time fails the test instead of hanging it.
const LIMIT: Duration = Duration::from_secs(60);

struct Run {
    app: App,
    camera: Entity,
    renderer: Renderer,
    window: Option<Arc<Window>>,
    target: Option<WindowTarget>,
    shown: u32,
    resized_to: Option<(u32, u32)>,
    sizes_shown: Vec<(u32, u32)>,
    error: Option<String>,
    started: Instant,
}

impl Run {
    fn fail(&mut self, event_loop: &ActiveEventLoop, error: String) {
        self.error = Some(error);
        event_loop.exit();
    }
}

impl ApplicationHandler for Run {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        let attributes = Window::default_attributes()
            .with_title("glint")
            .with_inner_size(PhysicalSize::new(256, 192));
        let window = match event_loop.create_window(attributes) {
            Ok(w) => Arc::new(w),
            Err(e) => return self.fail(event_loop, format!("window: {e}")),
        };
        let surface = match self.renderer.context().instance.create_surface(window.clone()) {
            Ok(s) => s,
            Err(e) => return self.fail(event_loop, format!("surface: {e}")),
        };
        let size = window.inner_size();
        match WindowTarget::new(self.renderer.context(), surface, size.width, size.height) {
            Ok(t) => self.target = Some(t),
            Err(e) => return self.fail(event_loop, format!("window target: {e}")),
        }
        window.request_redraw();
        self.window = Some(window);
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let (Some(window), Some(target)) = (self.window.clone(), self.target.as_mut()) else {
            return;
        };
        match event {
            WindowEvent::Resized(size) => {
                target.resize(self.renderer.context(), size.width, size.height);
                let (w, h) = target.size();
                let camera = self
                    .app
                    .world()
                    .get::<Camera>(self.camera)
                    .and_then(|c| c.with_size(w, h).ok());
                if let Some(camera) = camera {
                    self.app.world_mut().entity_mut(self.camera).insert(camera);
                }
                window.request_redraw();
            }
            WindowEvent::RedrawRequested => {
                self.app.update();
                match target.present(&mut self.renderer, self.app.world(), self.camera) {
                    Ok(Presented::Shown) => {
                        self.shown += 1;
                        self.sizes_shown.push(target.size());
                    }
                    Ok(Presented::Skipped) => {}
                    Err(e) => return self.fail(event_loop, format!("present: {e}")),
                }
                if self.shown == 2 && self.resized_to.is_none() {
                    self.resized_to = Some((320, 200));
                    let _ = window.request_inner_size(PhysicalSize::new(320, 200));
                }
                let resized = self.sizes_shown.last() == Some(&(320, 200));
                // Once resized, the device is lost: the next frames must come from a new device on the same surface.
                if self.shown == 4 && resized && self.renderer.device_losses() == 0 {
                    self.renderer.context().device.destroy();
                }
                let recovered = self.renderer.device_losses() == 1;
                if (self.shown >= 6 && resized && recovered) || self.started.elapsed() > LIMIT {
                    event_loop.exit();
                } else {
                    window.request_redraw();
                }
            }
            WindowEvent::CloseRequested => event_loop.exit(),
            _ => {}
        }
    }
}

#[test]
fn window_target_presents_frames_follows_a_resize_and_survives_a_lost_device() {
    if std::env::var_os("DISPLAY").is_none() {
        println!("skipped: no X display; run under xvfb-run to exercise the window surface");
        return;
    }
    let event_loop = match EventLoop::builder().with_any_thread(true).build() {
        Ok(l) => l,
        Err(e) => {
            println!("skipped: no event loop on this display ({e})");
            return;
        }
    };
    let mut scene = SceneFile::default_scene();
    scene.desc_mut().image = glint_scene::scene_file::desc::ImageSize {
        width: 256,
        height: 192,
    };
    let (app, spawned) = glint::scene_app(&scene).unwrap();
    let renderer = Renderer::new(AdapterPreference::Cpu).unwrap();
    let mut run = Run {
        app,
        camera: spawned.cameras[0],
        renderer,
        window: None,
        target: None,
        shown: 0,
        resized_to: None,
        sizes_shown: Vec::new(),
        error: None,
        started: Instant::now(),
    };
    event_loop.run_app(&mut run).unwrap();
    assert_eq!(run.error, None);
    println!("presented {} frames at sizes {:?}", run.shown, run.sizes_shown);
    assert!(run.shown >= 6, "frames were presented within {LIMIT:?}");
    assert_eq!(
        run.renderer.device_losses(),
        1,
        "the lost device was replaced and frames presented after it"
    );
    assert_eq!(run.sizes_shown.first(), Some(&(256, 192)));
    assert_eq!(
        run.sizes_shown.last(),
        Some(&(320, 200)),
        "the surface followed the resize"
    );
    assert!(
        run.renderer.last_stats().draws >= 3,
        "the default scene's objects were drawn"
    );
}

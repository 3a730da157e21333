//! The viewer's runner: owns the winit event loop and the app. Each redraw runs the panels (which write their edits
//! into the world), `app.update()`, and one window frame: the scene, then the panels over it on the same encoder.
//! It draws only when something asks — input, a playing timeline, an edit in progress — and otherwise sleeps.

use std::sync::Arc;
use std::time::{Duration, Instant};

use bevy_app::{App, AppExit, PluginsState};
use bevy_ecs::resource::Resource;
use glint_render::{ContextOptions, GpuContext, Presented, Renderer, WindowTarget};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

use crate::egui_pass::{EguiPass, UiFrame};
use crate::file_watch::WakeViewer;
use crate::state::{ViewerState, viewport_camera};
use crate::stats::FrameSample;
use crate::{ViewerPlugin, frame_step};

/// What wakes the event loop from another thread: the opened file changed.
#[derive(Debug, Clone, Copy)]
struct WakeUp;

/// The plugin's settings, as a resource the runner reads.
#[derive(Resource, Debug, Clone)]
pub struct ViewerOptions(pub ViewerPlugin);

/// Runs `app` in a window until it is closed (or the app sends `AppExit`): the runner [`ViewerPlugin`] sets.
/// Fails with `AppExit::error()` when no window or GPU can be had, saying why on stderr.
pub fn run_viewer(mut app: App) -> AppExit {
    if app.plugins_state() != PluginsState::Cleaned {
        while app.plugins_state() == PluginsState::Adding {
            std::thread::yield_now();
        }
        app.finish();
        app.cleanup();
    }
    // World transforms current before the first panels read them (the orbit's focus, picking).
    app.update();
    let options = app
        .world()
        .get_resource::<ViewerOptions>()
        .map_or_else(ViewerPlugin::default, |o| o.0.clone());
    let event_loop = match EventLoop::<WakeUp>::with_user_event().build() {
        Ok(l) => l,
        Err(e) => {
            eprintln!("error: the viewer cannot open a window: {e}");
            return AppExit::error();
        }
    };
    event_loop.set_control_flow(ControlFlow::Wait);
    let proxy = event_loop.create_proxy();
    app.insert_resource(WakeViewer(Arc::new(move || {
        // Fails only once the loop is gone, when nothing is left to wake.
        let _ = proxy.send_event(WakeUp);
    })));
    let mut run = ViewerLoop {
        app,
        options,
        renderer: None,
        window: None,
        target: None,
        input: None,
        egui: egui::Context::default(),
        pass: EguiPass::default(),
        last_frame: Instant::now(),
        egui_deadline: None,
        occluded: false,
        pending_textures: egui::TexturesDelta::default(),
        exit: None,
    };
    if let Err(e) = event_loop.run_app(&mut run) {
        eprintln!("error: the viewer's event loop failed: {e}");
        return AppExit::error();
    }
    run.exit.take().unwrap_or(AppExit::Success)
}

struct ViewerLoop {
    app: App,
    options: ViewerPlugin,
    renderer: Option<Renderer>,
    window: Option<Arc<Window>>,
    target: Option<WindowTarget>,
    input: Option<egui_winit::State>,
    egui: egui::Context,
    pass: EguiPass,
    last_frame: Instant,
    /// Texture changes egui made that no frame has drawn yet (a skipped frame's), applied with the next one.
    pending_textures: egui::TexturesDelta,
    /// When egui asked to be run again (an animation of its own, a tooltip's delay).
    egui_deadline: Option<Instant>,
    /// The window is hidden (winit's `Occluded`): continuous redraws stop until it shows again.
    occluded: bool,
    exit: Option<AppExit>,
}

impl ViewerLoop {
    fn fail(&mut self, event_loop: &ActiveEventLoop, error: String) {
        eprintln!("error: {error}");
        self.exit = Some(AppExit::error());
        event_loop.exit();
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let (w, h) = self.options.size;
        let attributes = Window::default_attributes()
            .with_title(self.options.title.clone())
            .with_inner_size(PhysicalSize::new(w.max(1), h.max(1)));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| format!("window: {e}"))?,
        );
        // The instance is connected to the event loop's display: wgpu's OpenGL backend presents only from such an
        // instance (without it the GL adapter "cannot draw to" the window).
        let context = GpuContext::open_for_display(
            &ContextOptions {
                backend: self.options.backend,
                preference: self.options.adapter,
                ..ContextOptions::default()
            },
            event_loop.owned_display_handle(),
        )
        .map_err(|e| e.to_string())?;
        let renderer = Renderer::with_context(context).map_err(|e| e.to_string())?;
        let surface = renderer
            .context()
            .instance
            .create_surface(window.clone())
            .map_err(|e| format!("window surface: {e}"))?;
        let size = window.inner_size();
        let target =
            WindowTarget::new(renderer.context(), surface, size.width, size.height).map_err(|e| e.to_string())?;
        let max_side = renderer.context().device.limits().max_texture_dimension_2d as usize;
        self.input = Some(egui_winit::State::new(
            self.egui.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            window.theme(),
            Some(max_side),
        ));
        self.renderer = Some(renderer);
        self.target = Some(target);
        window.request_redraw();
        self.window = Some(window);
        Ok(())
    }

    /// One frame: panels, update, draw. Returns how soon egui wants the next one (`None`: not until input).
    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> Option<Duration> {
        let (Some(window), Some(target), Some(input), Some(renderer)) = (
            self.window.clone(),
            self.target.as_mut(),
            self.input.as_mut(),
            self.renderer.as_mut(),
        ) else {
            return None;
        };
        let size = window.inner_size();
        if size.width == 0 || size.height == 0 {
            // Minimised: nothing to draw until the window has an area again.
            return None;
        }
        if target.size() != (size.width, size.height) {
            target.resize(renderer.context(), size.width, size.height);
        }
        if std::mem::take(&mut self.pass.textures_lost) {
            // egui sends its font atlas once per context: a new context sends it to the new renderer.
            let fresh = egui::Context::default();
            fresh.memory_mut(|m| *m = self.egui.memory(Clone::clone));
            self.egui = fresh;
            self.pending_textures.clear();
            *input = egui_winit::State::new(
                self.egui.clone(),
                egui::ViewportId::ROOT,
                &window,
                Some(window.scale_factor() as f32),
                window.theme(),
                None,
            );
        }
        let now = Instant::now();
        let wall = now.duration_since(self.last_frame).as_secs_f64().min(0.25);
        self.last_frame = now;

        crate::document::watch_document(self.app.world_mut());
        let raw = input.take_egui_input(&window);
        let started_ui = Instant::now();
        let world = self.app.world_mut();
        let mut output = self.egui.run_ui(raw, |ui| crate::ui::viewer_ui(ui, world));
        let mut ui_time = started_ui.elapsed();
        input.handle_platform_output(&window, std::mem::take(&mut output.platform_output));
        let repaint = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map(|v| v.repaint_delay);

        // The scene fills the part of the window no panel covers.
        let viewport = self.app.world().resource::<ViewerState>().viewport;
        let rect = viewport_pixels(viewport, (size.width, size.height));
        target.set_viewport(Some(rect));
        let update = frame_step(&mut self.app, wall, rect[2], rect[3]);
        self.pending_textures.append(std::mem::take(&mut output.textures_delta));
        let Some(camera) = viewport_camera(self.app.world_mut()) else {
            self.app.world_mut().resource_mut::<ViewerState>().message =
                Some("the scene has no camera to view it through".into());
            return repaint;
        };
        let started_tessellate = Instant::now();
        let mut frame = UiFrame::tessellate(&self.egui, &mut output);
        frame.textures = std::mem::take(&mut self.pending_textures);
        ui_time += started_tessellate.elapsed();
        let pass = &mut self.pass;
        let mut paint_time = Duration::ZERO;
        let presented = target.present_with(renderer, self.app.world(), camera, |overlay| {
            let started = Instant::now();
            pass.paint(overlay, &mut frame);
            paint_time = started.elapsed();
        });
        // A frame not drawn keeps its texture changes for the next.
        self.pending_textures.append(std::mem::take(&mut frame.textures));
        let mut state = self.app.world_mut().resource_mut::<ViewerState>();
        match presented {
            Ok(Presented::Shown) => {}
            Ok(Presented::Skipped) => state.redraw = true,
            Err(e) => state.message = Some(format!("drawing the frame: {e}")),
        }
        // The UI's pass is recorded inside the renderer's encoding time: count it once, as the UI's.
        let mut render = renderer.last_stats();
        render.encode = render.encode.saturating_sub(paint_time);
        state.stats.push(FrameSample {
            update,
            ui: ui_time + paint_time,
            render,
        });
        if crate::error_view::serve_error_view(self.app.world_mut(), renderer) {
            self.app.world_mut().resource_mut::<ViewerState>().redraw = true;
        }
        let mut state = self.app.world_mut().resource_mut::<ViewerState>();
        let screenshot = std::mem::take(&mut state.screenshot_asked);
        if screenshot {
            let result = crate::screenshot::write_screenshot(
                renderer,
                self.app.world(),
                camera,
                std::path::Path::new(crate::screenshot::SCREENSHOT_DIR),
            );
            self.app.world_mut().resource_mut::<ViewerState>().message = Some(match result {
                Ok(path) => format!("screenshot written to {}", path.display()),
                Err(e) => format!("screenshot failed: {e}"),
            });
        }
        let state = self.app.world().resource::<ViewerState>();
        if state.quit_confirmed {
            event_loop.exit();
        }
        if let Some(exit) = self.app.should_exit() {
            self.exit = Some(exit);
            event_loop.exit();
        }
        repaint
    }
}

/// The viewport's rectangle in whole pixels inside a window of `size` (all of it when the UI has not said).
fn viewport_pixels(viewport: Option<[f32; 4]>, size: (u32, u32)) -> [u32; 4] {
    let Some([x, y, w, h]) = viewport else {
        return [0, 0, size.0, size.1];
    };
    let clamp = |v: f32, max: u32| (v.round().max(0.0) as u32).min(max);
    let (x, y) = (clamp(x, size.0), clamp(y, size.1));
    let (w, h) = (clamp(w, size.0 - x).max(1), clamp(h, size.1 - y).max(1));
    [x, y, w, h]
}

impl Drop for ViewerLoop {
    fn drop(&mut self) {
        // Nothing will draw them now.
        self.pending_textures.clear();
    }
}

impl ApplicationHandler<WakeUp> for ViewerLoop {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        if let Err(e) = self.open(event_loop) {
            self.fail(event_loop, format!("the viewer cannot start: {e}"));
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let (Some(window), Some(input)) = (self.window.clone(), self.input.as_mut()) else {
            return;
        };
        let response = input.on_window_event(&window, &event);
        match event {
            WindowEvent::CloseRequested => {
                let mut state = self.app.world_mut().resource_mut::<ViewerState>();
                if state.edited && !state.quit_confirmed {
                    state.quit_asked = true;
                    window.request_redraw();
                } else {
                    event_loop.exit();
                }
            }
            WindowEvent::Resized(_) | WindowEvent::ScaleFactorChanged { .. } => window.request_redraw(),
            WindowEvent::Occluded(occluded) => {
                self.occluded = occluded;
                if !occluded {
                    window.request_redraw();
                }
            }
            WindowEvent::RedrawRequested => {
                let delay = self.redraw(event_loop);
                // Minimised or hidden: nothing is seen, so nothing plays on until it is again.
                let size = window.inner_size();
                let hidden = self.occluded || size.width == 0 || size.height == 0;
                let busy = !hidden && crate::wants_continuous_redraw(self.app.world_mut());
                self.egui_deadline = None;
                match delay {
                    _ if busy => window.request_redraw(),
                    Some(d) if d.is_zero() => window.request_redraw(),
                    Some(d) if d < Duration::from_secs(3600) => self.egui_deadline = Some(Instant::now() + d),
                    _ => {}
                }
                return;
            }
            WindowEvent::DroppedFile(path) => {
                let world = self.app.world_mut();
                if let Err(e) = crate::document::open(world, &path) {
                    world.resource_mut::<ViewerState>().message = Some(format!("cannot open: {e}"));
                }
                window.request_redraw();
            }
            _ => {}
        }
        if response.repaint {
            window.request_redraw();
        }
    }

    fn user_event(&mut self, _: &ActiveEventLoop, _: WakeUp) {
        if crate::document::watch_document(self.app.world_mut())
            && let Some(window) = &self.window
        {
            window.request_redraw();
        }
    }

    /// Sleeps until input, egui's next wanted frame, a change of the opened file, or — where notify cannot watch
    /// it — the next look at its modification time.
    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let mut wake = self.egui_deadline;
        let polled = self
            .app
            .world()
            .get_resource::<crate::document::Document>()
            .is_some_and(|d| !d.is_watched());
        if polled {
            let watch = Instant::now() + crate::document::WATCH_INTERVAL;
            wake = Some(wake.map_or(watch, |d| d.min(watch)));
        }
        event_loop.set_control_flow(match wake {
            Some(at) => ControlFlow::WaitUntil(at),
            None => ControlFlow::Wait,
        });
    }

    fn new_events(&mut self, _: &ActiveEventLoop, cause: winit::event::StartCause) {
        let winit::event::StartCause::ResumeTimeReached { .. } = cause else {
            return;
        };
        let Some(window) = self.window.clone() else { return };
        if crate::document::watch_document(self.app.world_mut()) {
            window.request_redraw();
        }
        if self.egui_deadline.is_some_and(|d| d <= Instant::now()) {
            self.egui_deadline = None;
            window.request_redraw();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::viewport_pixels;

    #[test]
    fn the_viewport_rectangle_is_whole_pixels_inside_the_window() {
        assert_eq!(viewport_pixels(None, (640, 480)), [0, 0, 640, 480]);
        assert_eq!(
            viewport_pixels(Some([10.4, 20.6, 300.2, 200.0]), (640, 480)),
            [10, 21, 300, 200]
        );
        assert_eq!(
            viewport_pixels(Some([600.0, 0.0, 300.0, 900.0]), (640, 480)),
            [600, 0, 40, 480]
        );
        assert_eq!(
            viewport_pixels(Some([900.0, -5.0, 10.0, 10.0]), (640, 480)),
            [640, 0, 1, 10]
        );
    }
}

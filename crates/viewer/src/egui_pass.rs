//! The user interface's pass: egui's shapes tessellated and drawn by egui-wgpu's renderer on the scene renderer's
//! device, on the frame's encoder, over the scene — or into any texture (the benchmark, tests).

use glint_render::Overlay;

/// egui-wgpu's renderer for one device and one target format, made again when either changes (a lost device, a
/// switch of output encoding).
#[derive(Default)]
pub struct EguiPass {
    renderer: Option<(egui_wgpu::Renderer, wgpu::Device, wgpu::TextureFormat)>,
    /// The renderer was replaced since the UI last ran: its textures (the font atlas) must be sent again, so the
    /// caller gives egui a fresh context before the next frame.
    pub textures_lost: bool,
}

impl std::fmt::Debug for EguiPass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EguiPass")
            .field("format", &self.renderer.as_ref().map(|r| r.2))
            .finish()
    }
}

/// One frame of the user interface, tessellated: what [`EguiPass::paint`] draws.
#[derive(Debug, Default)]
pub struct UiFrame {
    /// The triangles, clipped.
    pub primitives: Vec<egui::ClippedPrimitive>,
    /// Textures to upload and to free.
    pub textures: egui::TexturesDelta,
    /// Physical pixels per egui point.
    pub pixels_per_point: f32,
}

impl UiFrame {
    /// Tessellates `output` of `ctx`'s last run (its platform output is left in it for the caller).
    pub fn tessellate(ctx: &egui::Context, output: &mut egui::FullOutput) -> Self {
        let shapes = std::mem::take(&mut output.shapes);
        Self {
            primitives: ctx.tessellate(shapes, output.pixels_per_point),
            textures: std::mem::take(&mut output.textures_delta),
            pixels_per_point: output.pixels_per_point,
        }
    }
}

impl EguiPass {
    /// Records `frame` on the overlay's encoder into its view, loading what is there (the scene), and applies its
    /// texture changes (which leaves them empty).
    pub fn paint(&mut self, overlay: Overlay<'_>, frame: &mut UiFrame) {
        let Overlay {
            device,
            queue,
            encoder,
            view,
            format,
            size,
        } = overlay;
        let fits = matches!(&self.renderer, Some((_, d, f)) if d == device && *f == format);
        if !fits {
            if self.renderer.is_some() {
                self.textures_lost = true;
            }
            let renderer = egui_wgpu::Renderer::new(device, format, egui_wgpu::RendererOptions::default());
            self.renderer = Some((renderer, device.clone(), format));
        }
        let Some((renderer, _, _)) = self.renderer.as_mut() else {
            return;
        };
        for (id, deltas) in &frame.textures.set {
            for delta in deltas {
                renderer.update_texture(device, queue, *id, delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [size.0, size.1],
            pixels_per_point: frame.pixels_per_point,
        };
        // No paint callbacks are used, so there are no extra command buffers to submit.
        let _ = renderer.update_buffers(device, queue, encoder, &frame.primitives, &screen);
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("glint viewer ui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Load,
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            renderer.render(&mut pass, &frame.primitives, &screen);
        }
        for id in &frame.textures.free {
            renderer.free_texture(id);
        }
        frame.textures.clear();
    }
}

//! The window target: a configured surface and its depth (and MSAA) attachments. It draws through the same
//! `Renderer::draw` as the headless target — everything below the surface is shared — and handles resizes and an
//! outdated or lost surface by reconfiguring it.

use bevy_ecs::{entity::Entity, world::World};
use glint_scene::{Camera, OutputEncoding};

use crate::target::Attachments;
use crate::{GpuContext, RenderError, Renderer};

/// What [`WindowTarget::present`] did with a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Presented {
    /// The frame was drawn and queued for display.
    Shown,
    /// The surface had no image to give (a timeout, or the window is occluded): try again next frame.
    Skipped,
}

/// What an overlay draws with: the frame's encoder, after the scene's pass, and the surface image it went into.
pub struct Overlay<'a> {
    /// The renderer's device.
    pub device: &'a wgpu::Device,
    /// The renderer's queue.
    pub queue: &'a wgpu::Queue,
    /// The frame's encoder: passes recorded here run after the scene's and are submitted with it.
    pub encoder: &'a mut wgpu::CommandEncoder,
    /// The surface image (single-sampled, already holding the scene): load it, do not clear it.
    pub view: &'a wgpu::TextureView,
    /// The surface image's format.
    pub format: wgpu::TextureFormat,
    /// The surface image's size, pixels.
    pub size: (u32, u32),
}

/// A window's surface, configured for one size and format, with its depth and MSAA attachments.
pub struct WindowTarget {
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    /// Depth (and MSAA colour) attachments of the surface's size.
    attachments: Option<Attachments>,
    /// The renderer's device-loss count the surface was configured under: a new device needs a new configuration.
    device_losses: u32,
    /// Where in the surface the scene is drawn (x, y, width, height in pixels; `None`: all of it).
    viewport: Option<[u32; 4]>,
}

impl std::fmt::Debug for WindowTarget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "WindowTarget({}×{}, {:?})",
            self.config.width, self.config.height, self.config.format
        )
    }
}

/// The surface format for an output encoding: the first the surface offers with (sRGB) or without (classic)
/// hardware sRGB encoding, else its first.
pub fn surface_format(formats: &[wgpu::TextureFormat], encoding: OutputEncoding) -> Option<wgpu::TextureFormat> {
    let srgb = encoding == OutputEncoding::Srgb;
    formats
        .iter()
        .copied()
        .find(|f| f.is_srgb() == srgb)
        .or_else(|| formats.first().copied())
}

impl WindowTarget {
    /// Configures `surface` (made with `context.instance.create_surface(window)`) for `width`×`height` pixels.
    pub fn new(
        context: &GpuContext,
        surface: wgpu::Surface<'static>,
        width: u32,
        height: u32,
    ) -> Result<Self, RenderError> {
        let config = surface
            .get_default_config(&context.adapter, width.max(1), height.max(1))
            .ok_or(RenderError::Gpu {
                during: "configuring the window",
                reason: "the adapter cannot draw to it".into(),
            })?;
        let target = Self {
            surface,
            config,
            attachments: None,
            device_losses: 0,
            viewport: None,
        };
        target.surface.configure(&context.device, &target.config);
        Ok(target)
    }

    /// Follows a window resize (a zero side is kept at 1 pixel until the window has an area again).
    pub fn resize(&mut self, context: &GpuContext, width: u32, height: u32) {
        self.config.width = width.max(1);
        self.config.height = height.max(1);
        self.surface.configure(&context.device, &self.config);
    }

    /// Draws the scene into the rectangle `viewport` (x, y, width, height in pixels, clipped to the surface) from
    /// now on, or into all of the surface for `None`; the rest is cleared to the camera's background. The camera's
    /// image size should follow the rectangle's (for the aspect ratio).
    pub fn set_viewport(&mut self, viewport: Option<[u32; 4]>) {
        self.viewport = viewport;
    }

    /// The configured size, pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// Draws what `camera` sees into the next surface image and presents it. The camera's encoding chooses the
    /// surface format; its image size should follow the window's (for the aspect ratio). An outdated, lost or
    /// suboptimal surface is reconfigured and the frame tried once more. After the renderer replaced a lost
    /// device, the surface is configured anew for the new one.
    pub fn present(
        &mut self,
        renderer: &mut Renderer,
        world: &World,
        camera: Entity,
    ) -> Result<Presented, RenderError> {
        self.present_with(renderer, world, camera, |_| {})
    }

    /// Like [`present`](Self::present), with `overlay` recording more passes (a user interface) on the frame's
    /// encoder after the scene's pass, into the surface image, before the one submission.
    pub fn present_with(
        &mut self,
        renderer: &mut Renderer,
        world: &World,
        camera: Entity,
        overlay: impl FnOnce(Overlay<'_>),
    ) -> Result<Presented, RenderError> {
        renderer.recover_lost_device()?;
        if self.device_losses != renderer.device_losses() {
            self.device_losses = renderer.device_losses();
            self.attachments = None;
            self.surface.configure(&renderer.context().device, &self.config);
        }
        let context = renderer.context();
        let cam = *world.get::<Camera>(camera).ok_or(RenderError::NotACamera {
            entity: camera,
            missing: "Camera",
        })?;
        let formats = self.surface.get_capabilities(&context.adapter).formats;
        if let Some(format) = surface_format(&formats, cam.encoding()).filter(|f| *f != self.config.format) {
            self.config.format = format;
            self.surface.configure(&context.device, &self.config);
        }
        let mut frame = None;
        for _ in 0..2 {
            match self.surface.get_current_texture() {
                wgpu::CurrentSurfaceTexture::Success(texture) => {
                    frame = Some(texture);
                    break;
                }
                wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                    return Ok(Presented::Skipped);
                }
                // Draw this one, reconfigure for the next.
                wgpu::CurrentSurfaceTexture::Suboptimal(texture) => {
                    self.surface.configure(&context.device, &self.config);
                    frame = Some(texture);
                    break;
                }
                wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                    self.surface.configure(&context.device, &self.config);
                }
                other => {
                    return Err(RenderError::Gpu {
                        during: "acquiring a window image",
                        reason: format!("{other:?}"),
                    });
                }
            }
        }
        let Some(frame) = frame else {
            return Ok(Presented::Skipped);
        };
        let (width, height, format, samples) = (self.config.width, self.config.height, self.config.format, cam.msaa());
        let attachments = match self.attachments.take() {
            Some(a) if a.fit(width, height, format, samples) => a,
            _ => Attachments::new(&renderer.context().device, width, height, format, samples),
        };
        let view = frame.texture.create_view(&Default::default());
        let mut views = attachments.views(&view);
        views.viewport = self.viewport.and_then(|[x, y, w, h]| {
            let (x, y) = (x.min(width), y.min(height));
            let (w, h) = (w.min(width - x), h.min(height - y));
            (w > 0 && h > 0).then_some([x, y, w, h])
        });
        let (device, queue) = (renderer.context().device.clone(), renderer.context().queue.clone());
        let size = (width, height);
        let drawn = renderer.draw(world, camera, &views, |encoder| {
            overlay(Overlay {
                device: &device,
                queue: &queue,
                encoder,
                view: &view,
                format,
                size,
            })
        });
        self.attachments = Some(attachments);
        let (_, submitted) = drawn?;
        renderer.context().queue.present(frame);
        renderer.finish_stats(submitted)?;
        Ok(Presented::Shown)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_surface_format_follows_the_encoding() {
        use wgpu::TextureFormat::*;
        let offered = [Bgra8UnormSrgb, Bgra8Unorm, Rgba16Float];
        assert_eq!(surface_format(&offered, OutputEncoding::Classic), Some(Bgra8Unorm));
        assert_eq!(surface_format(&offered, OutputEncoding::Srgb), Some(Bgra8UnormSrgb));
        assert_eq!(surface_format(&[Rgba16Float], OutputEncoding::Srgb), Some(Rgba16Float));
        assert_eq!(surface_format(&[], OutputEncoding::Classic), None);
    }
}

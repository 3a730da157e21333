//! The headless target: a colour and a depth texture, and the read-back of the colour into an `RgbaImage`.

use std::time::Duration;

use glint_scene::OutputEncoding;
use image::RgbaImage;

use crate::renderer::FrameViews;
use crate::{RenderError, pipelines::DEPTH_FORMAT};

/// The longest the renderer waits for the GPU to finish a frame and its copy. lavapipe on two cores renders a
/// 1280×720 frame of a million triangles well inside this.
pub const FRAME_TIMEOUT: Duration = Duration::from_secs(120);

/// The colour format for an output encoding: sRGB targets encode in hardware.
pub fn colour_format(encoding: OutputEncoding) -> wgpu::TextureFormat {
    match encoding {
        OutputEncoding::Classic => wgpu::TextureFormat::Rgba8Unorm,
        OutputEncoding::Srgb => wgpu::TextureFormat::Rgba8UnormSrgb,
    }
}

fn texture(
    device: &wgpu::Device,
    label: &str,
    (width, height): (u32, u32),
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
    sample_count: u32,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

/// What a pass needs besides the image it ends in: the depth attachment and, with MSAA, the multisampled colour
/// attachment that resolves into the image. Shared by the headless and the window target.
pub struct Attachments {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Colour format of the image.
    pub format: wgpu::TextureFormat,
    /// Samples per pixel (1, or 4 for MSAA).
    pub samples: u32,
    depth: wgpu::TextureView,
    multisampled: Option<wgpu::TextureView>,
}

impl Attachments {
    /// Depth (and MSAA colour) attachments for `width`×`height` pixels in `format` with `samples` per pixel.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, format: wgpu::TextureFormat, samples: u32) -> Self {
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let depth = texture(
            device,
            "glint depth",
            (width, height),
            DEPTH_FORMAT,
            attachment,
            samples,
        );
        let multisampled = (samples > 1).then(|| {
            texture(
                device,
                "glint colour (MSAA)",
                (width, height),
                format,
                attachment,
                samples,
            )
        });
        Self {
            width,
            height,
            format,
            samples,
            depth: depth.create_view(&Default::default()),
            multisampled: multisampled.map(|t| t.create_view(&Default::default())),
        }
    }

    /// True when these attachments fit an image of this size, format and sample count.
    pub fn fit(&self, width: u32, height: u32, format: wgpu::TextureFormat, samples: u32) -> bool {
        (self.width, self.height, self.format, self.samples) == (width, height, format, samples)
    }

    /// The views a frame is drawn into, ending in `image`: drawn there directly, or resolved there with MSAA.
    pub fn views<'a>(&'a self, image: &'a wgpu::TextureView) -> FrameViews<'a> {
        FrameViews {
            colour: self.multisampled.as_ref().unwrap_or(image),
            resolve: self.multisampled.as_ref().map(|_| image),
            depth: &self.depth,
            format: self.format,
            samples: self.samples,
            size: [self.width, self.height],
            viewport: None,
        }
    }
}

/// An offscreen image of one size and format with its attachments and read-back buffer.
pub struct ImageTarget {
    /// The depth and MSAA attachments; their size and format are the image's.
    pub attachments: Attachments,
    colour: wgpu::Texture,
    image: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

impl ImageTarget {
    /// An image, its attachments and a read-back buffer for `width`×`height` pixels in `format`, drawn with
    /// `samples` samples per pixel (1, or 4: then a multisampled attachment resolves into the image).
    pub fn new(device: &wgpu::Device, width: u32, height: u32, format: wgpu::TextureFormat, samples: u32) -> Self {
        let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
        let colour = texture(device, "glint colour", (width, height), format, usage, 1);
        let padded_row = (4 * width).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("glint read-back"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Self {
            attachments: Attachments::new(device, width, height, format, samples),
            image: colour.create_view(&Default::default()),
            colour,
            readback,
            padded_row,
        }
    }

    /// Bytes it holds on the GPU: the image, the read-back buffer, depth and MSAA attachments.
    pub fn gpu_bytes(&self) -> u64 {
        let a = &self.attachments;
        let (pixels, samples) = (u64::from(a.width) * u64::from(a.height), u64::from(a.samples));
        let multisampled = if samples > 1 { 4 * samples } else { 0 };
        self.readback.size() + pixels * (4 + 4 * samples + multisampled)
    }

    /// The views a frame is drawn into.
    pub fn views(&self) -> FrameViews<'_> {
        self.attachments.views(&self.image)
    }

    /// Records the copy of the colour texture into the read-back buffer.
    pub fn encode_copy(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_texture_to_buffer(
            self.colour.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.attachments.height),
                },
            },
            wgpu::Extent3d {
                width: self.attachments.width,
                height: self.attachments.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Waits (at most [`FRAME_TIMEOUT`]) for `submission` and returns the colour texture's pixels.
    pub fn read(&self, device: &wgpu::Device, submission: wgpu::SubmissionIndex) -> Result<RgbaImage, RenderError> {
        let slice = self.readback.slice(..);
        map_and_wait(device, &slice, Some(submission))?;
        let mut pixels = Vec::with_capacity((4 * self.attachments.width * self.attachments.height) as usize);
        {
            let view = slice.get_mapped_range().map_err(|e| RenderError::Gpu {
                during: "reading back the frame",
                reason: e.to_string(),
            })?;
            for row in view.chunks_exact(self.padded_row as usize) {
                pixels.extend_from_slice(&row[..(4 * self.attachments.width) as usize]);
            }
        }
        self.readback.unmap();
        RgbaImage::from_raw(self.attachments.width, self.attachments.height, pixels).ok_or(RenderError::Gpu {
            during: "reading back the frame",
            reason: "short read-back".into(),
        })
    }
}

/// Maps `slice` for reading and waits (at most [`FRAME_TIMEOUT`]) for `submission` (the latest one for `None`) and
/// for the mapping.
pub fn map_and_wait(
    device: &wgpu::Device,
    slice: &wgpu::BufferSlice,
    submission: Option<wgpu::SubmissionIndex>,
) -> Result<(), RenderError> {
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    let timeout = RenderError::Timeout {
        seconds: FRAME_TIMEOUT.as_secs(),
    };
    device
        .poll(wgpu::PollType::Wait {
            submission_index: submission,
            timeout: Some(FRAME_TIMEOUT),
        })
        .map_err(|e| match e {
            wgpu::PollError::Timeout => RenderError::Timeout {
                seconds: FRAME_TIMEOUT.as_secs(),
            },
            other => RenderError::Gpu {
                during: "waiting for the frame",
                reason: other.to_string(),
            },
        })?;
    receiver
        .recv_timeout(FRAME_TIMEOUT)
        .map_err(|_| timeout)?
        .map_err(|e| RenderError::Gpu {
            during: "mapping a read-back buffer",
            reason: e.to_string(),
        })
}
